#include "algorithms/correspondence/outline_matching.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "algorithms/contours/silhouette.h"
#include "algorithms/core/error.h"
#include "algorithms/retrieval/region_layout.h"

namespace sb {

namespace {

constexpr double kPi = 3.14159265358979323846;

// A closed pixel chain resampled every `spacing` px of arc length (after a
// light smoothing that removes the staircase), with the depth of the nearest
// original pixel.
OutlineLoop resampleLoop(const std::vector<cv::Point>& chain, const cv::Mat& depth, const Camera& camera, double spacing) {
  const std::size_t n = chain.size();
  std::vector<Eigen::Vector2d> smooth(n);
  const int w = 2;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector2d s = Eigen::Vector2d::Zero();
    for (int k = -w; k <= w; ++k) {
      const cv::Point& p = chain[(i + n + static_cast<std::size_t>(k + static_cast<int>(n))) % n];
      s += Eigen::Vector2d(p.x + 0.5, p.y + 0.5);
    }
    smooth[i] = s / (2 * w + 1);
  }
  OutlineLoop loop;
  double carry = 0; // arc length since the last sample
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = smooth[i], b = smooth[(i + 1) % n];
    const double len = (b - a).norm();
    double t = loop.pixels.empty() ? 0.0 : spacing - carry;
    for (; t < len; t += spacing) {
      const double u = len > 0 ? t / len : 0.0;
      const Eigen::Vector2d p = a + u * (b - a);
      const cv::Point& src = u < 0.5 ? chain[i] : chain[(i + 1) % n];
      loop.pixels.push_back(p);
      loop.surface.push_back(camera.unproject(p, depth.at<float>(src.y, src.x)));
    }
    carry = len - (t - spacing);
    if (loop.pixels.empty()) carry = 0;
  }
  return loop;
}

double turnDeg(const std::vector<Eigen::Vector2d>& pts, int i, int w) {
  const int n = static_cast<int>(pts.size());
  const Eigen::Vector2d a = pts[static_cast<std::size_t>(((i - w) % n + n) % n)], b = pts[static_cast<std::size_t>(((i % n) + n) % n)],
                        c = pts[static_cast<std::size_t>(((i + w) % n + n) % n)];
  const Eigen::Vector2d u = b - a, v = c - b;
  if (u.norm() < 1e-9 || v.norm() < 1e-9) return 0;
  return std::acos(std::clamp(u.dot(v) / (u.norm() * v.norm()), -1.0, 1.0)) * 180.0 / kPi;
}

int wrap(int i, int n) { return ((i % n) + n) % n; }

} // namespace

std::vector<OutlineLoop> projectedOutline(const TriMesh& mesh, const Camera& camera, const OutlineParams& params) {
  if (!(params.spacingPx > 0)) throw Error(ErrorCode::InvalidArgument, "outline: the sample spacing must be positive");
  const cv::Mat depth = depthBuffer(mesh, camera);
  cv::Mat mask = depth < std::numeric_limits<float>::infinity();
  std::vector<std::vector<cv::Point>> chains;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask, chains, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  std::vector<OutlineLoop> out;
  for (std::size_t c = 0; c < chains.size(); ++c) {
    if (cv::arcLength(chains[c], true) < params.minLengthPx) continue;
    // Hole borders of RETR_CCOMP run along background pixels: take the object pixel beside each.
    std::vector<cv::Point> chain = chains[c];
    const bool hole = hierarchy[c][3] >= 0;
    if (hole) {
      for (auto& p : chain) {
        if (mask.at<uchar>(p.y, p.x)) continue;
        for (int dy = -1; dy <= 1 && !mask.at<uchar>(p.y, p.x); ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = p.x + dx, y = p.y + dy;
            if (x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<uchar>(y, x)) {
              p = cv::Point(x, y);
              break;
            }
          }
      }
    }
    OutlineLoop loop = resampleLoop(chain, depth, camera, params.spacingPx);
    loop.hole = hole;
    if (loop.pixels.size() >= 4) out.push_back(std::move(loop));
  }
  if (out.empty()) throw Error(ErrorCode::InvalidArgument, "outline: the mesh does not show in the camera's image");
  return out;
}

cv::Mat sketchRegion(const Sketch& sketch) {
  std::size_t points = 0;
  for (const auto& s : sketch.strokes) points += s.points.size();
  if (sketch.strokes.empty() || points == 0) throw Error(ErrorCode::InvalidSketch, "the sketch has no strokes");
  const int W = std::max(16, sketch.canvasWidth), H = std::max(16, sketch.canvasHeight);
  cv::Mat drawing(H, W, CV_8U, cv::Scalar(255));
  for (const auto& s : sketch.strokes) {
    std::vector<cv::Point> pts;
    for (const auto& p : s.points) pts.emplace_back(static_cast<int>(std::lround(p.position.x())), static_cast<int>(std::lround(p.position.y())));
    if (pts.size() == 1) pts.push_back(pts.front());
    cv::polylines(drawing, pts, false, cv::Scalar(0), 3, cv::LINE_8);
  }
  const int ink = cv::countNonZero(drawing < 160);
  if (ink == 0) throw Error(ErrorCode::InvalidSketch, "the sketch's strokes lie outside its canvas");
  LayoutParams lp;
  const cv::Mat region = drawingRegion(drawing, lp);
  // Enclosing something: some of the region lies well away from every line
  // (drawingRegion gives a line that encloses nothing back thickened).
  cv::Mat toInk;
  cv::distanceTransform(drawing >= 160, toInk, cv::DIST_L2, 3);
  double deepest = 0;
  cv::minMaxLoc(toInk, nullptr, &deepest, nullptr, nullptr, region);
  const double scale = std::max(W, H) / 256.0;
  if (cv::countNonZero(region) <= lp.minFill * ink || deepest <= 3.0 * scale + 2.0)
    throw Error(ErrorCode::InvalidSketch,
                "the strokes enclose no region: draw the character's outline as closed curves (gaps of a few pixels are bridged)");
  return region;
}

OutlineMatching matchStrokesToOutline(const Sketch& sketch, const cv::Mat& region, const std::vector<OutlineLoop>& outline,
                                      const OutlineMatchParams& params) {
  if (region.empty() || region.type() != CV_8U) throw Error(ErrorCode::InvalidArgument, "outline matching: a CV_8U sketch region is needed");
  if (outline.empty()) throw Error(ErrorCode::InvalidArgument, "outline matching: the template has no outline");
  if (params.maxAnchors < 2) throw Error(ErrorCode::InvalidArgument, "outline matching: at least the two end anchors are needed");
  // Distance of every canvas pixel to the region's border.
  cv::Mat inner;
  cv::erode(region, inner, cv::Mat());
  cv::Mat notBorder = ~(region & ~inner);
  cv::Mat toBorder;
  cv::distanceTransform(notBorder, toBorder, cv::DIST_L2, 3);
  auto borderDistance = [&](const Eigen::Vector2d& p) {
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    if (x < 0 || y < 0 || x >= toBorder.cols || y >= toBorder.rows) return 1e9;
    return static_cast<double>(toBorder.at<float>(y, x));
  };
  // All outline samples, for the nearest-sample search.
  struct Sample {
    int loop, index;
  };
  std::vector<Sample> samples;
  std::vector<Eigen::Vector2d> samplePx;
  for (int l = 0; l < static_cast<int>(outline.size()); ++l)
    for (int i = 0; i < static_cast<int>(outline[static_cast<std::size_t>(l)].pixels.size()); ++i) {
      samples.push_back({l, i});
      samplePx.push_back(outline[static_cast<std::size_t>(l)].pixels[static_cast<std::size_t>(i)]);
    }
  auto nearest = [&](const Eigen::Vector2d& p, double& dist) {
    int best = 0;
    double bd = HUGE_VAL;
    for (std::size_t k = 0; k < samplePx.size(); ++k) {
      const double d = (samplePx[k] - p).squaredNorm();
      if (d < bd) bd = d, best = static_cast<int>(k);
    }
    dist = std::sqrt(bd);
    return samples[static_cast<std::size_t>(best)];
  };
  double spacing = 0;
  {
    const auto& px = outline.front().pixels;
    for (std::size_t i = 1; i < px.size(); ++i) spacing += (px[i] - px[i - 1]).norm();
    spacing = px.size() > 1 ? spacing / static_cast<double>(px.size() - 1) : 1.0;
  }

  OutlineMatching out;
  std::vector<std::vector<int>> alongOf; // per piece: each stroke point's unwrapped outline position
  out.sketch = sketch;
  out.sketch.strokes.clear();
  for (int s = 0; s < static_cast<int>(sketch.strokes.size()); ++s) {
    const auto& pts = sketch.strokes[static_cast<std::size_t>(s)].points;
    const int n = static_cast<int>(pts.size());
    std::vector<char> onSilhouette(static_cast<std::size_t>(n), 0);
    int silhouette = 0;
    for (int i = 0; i < n; ++i) {
      onSilhouette[static_cast<std::size_t>(i)] = borderDistance(pts[static_cast<std::size_t>(i)].position) <= params.silhouetteTolPx;
      silhouette += onSilhouette[static_cast<std::size_t>(i)];
    }
    out.silhouettePoints += silhouette;
    if (silhouette < 2) {
      out.interiorStrokes.push_back(s);
      continue;
    }
    // Matches and the cuts between pieces.
    std::vector<Sample> match(static_cast<std::size_t>(n));
    std::vector<double> dist(static_cast<std::size_t>(n), HUGE_VAL);
    for (int i = 0; i < n; ++i)
      if (onSilhouette[static_cast<std::size_t>(i)]) match[static_cast<std::size_t>(i)] = nearest(pts[static_cast<std::size_t>(i)].position, dist[static_cast<std::size_t>(i)]);
    const std::size_t before = out.pieces.size();
    int start = -1;
    std::vector<int> unwrapped(static_cast<std::size_t>(n), 0);
    auto closePiece = [&](int first, int last) {
      if (first < 0 || last <= first) return;
      double strokeLen = 0, meanDist = 0;
      for (int i = first + 1; i <= last; ++i) strokeLen += (pts[static_cast<std::size_t>(i)].position - pts[static_cast<std::size_t>(i - 1)].position).norm();
      for (int i = first; i <= last; ++i) meanDist += dist[static_cast<std::size_t>(i)];
      meanDist /= (last - first + 1);
      const int from = unwrapped[static_cast<std::size_t>(first)], to = unwrapped[static_cast<std::size_t>(last)];
      if (strokeLen < params.minLengthPx || std::abs(to - from) * spacing < params.minLengthPx) return;
      if (meanDist > params.maxMeanDistancePx) return;
      {
        const OutlineLoop& loop = outline[static_cast<std::size_t>(match[static_cast<std::size_t>(first)].loop)];
        const int size = static_cast<int>(loop.pixels.size());
        const Eigen::Vector2d a = pts[static_cast<std::size_t>(last)].position - pts[static_cast<std::size_t>(first)].position;
        const Eigen::Vector2d b = loop.pixels[static_cast<std::size_t>(wrap(to, size))] - loop.pixels[static_cast<std::size_t>(wrap(from, size))];
        // A closed piece (a whole loop) has no chord: accept it.
        if (a.norm() > params.minLengthPx && b.norm() > params.minLengthPx && std::abs(a.dot(b)) < params.minDirectionCos * a.norm() * b.norm()) return;
      }
      StrokePiece piece;
      piece.stroke = s;
      piece.first = first;
      piece.last = last;
      piece.loop = match[static_cast<std::size_t>(first)].loop;
      piece.outlineFrom = from;
      piece.outlineTo = to;
      piece.meanDistancePx = meanDist;
      out.pieces.push_back(piece);
      alongOf.emplace_back(unwrapped.begin() + first, unwrapped.begin() + last + 1);
    };
    for (int i = 0; i < n; ++i) {
      const Sample& near = match[static_cast<std::size_t>(i)];
      const auto& excluded = outline[static_cast<std::size_t>(near.loop)].excluded;
      const bool usable = onSilhouette[static_cast<std::size_t>(i)] && dist[static_cast<std::size_t>(i)] <= params.maxDistancePx &&
                          !(static_cast<std::size_t>(near.index) < excluded.size() && excluded[static_cast<std::size_t>(near.index)]);
      if (!usable) {
        closePiece(start, i - 1);
        start = -1;
        continue;
      }
      const Sample& m = match[static_cast<std::size_t>(i)];
      if (start >= 0) {
        const Sample& p = match[static_cast<std::size_t>(i - 1)];
        const int size = static_cast<int>(outline[static_cast<std::size_t>(m.loop)].pixels.size());
        int step = m.index - p.index;
        if (m.loop == p.loop) step = wrap(step + size / 2, size) - size / 2; // the shorter way round
        const double strokeStep = (pts[static_cast<std::size_t>(i)].position - pts[static_cast<std::size_t>(i - 1)].position).norm();
        if (m.loop != p.loop || std::abs(step) * spacing > params.jumpPx + 2.0 * strokeStep) {
          closePiece(start, i - 1);
          start = -1;
        } else {
          unwrapped[static_cast<std::size_t>(i)] = unwrapped[static_cast<std::size_t>(i - 1)] + step;
        }
      }
      if (start < 0) {
        start = i;
        unwrapped[static_cast<std::size_t>(i)] = m.index;
      }
    }
    closePiece(start, n - 1);
    if (out.pieces.size() == before) out.unmatchedStrokes.push_back(s);
  }

  // Each piece as a session curve.
  const int window = std::max(1, static_cast<int>(std::lround(params.cornerWindowPx / spacing)));
  for (std::size_t k = 0; k < out.pieces.size(); ++k) {
    const StrokePiece& piece = out.pieces[k];
    const OutlineLoop& loop = outline[static_cast<std::size_t>(piece.loop)];
    const int size = static_cast<int>(loop.pixels.size());
    const auto& pts = sketch.strokes[static_cast<std::size_t>(piece.stroke)].points;
    Stroke stroke;
    stroke.points.assign(pts.begin() + piece.first, pts.begin() + piece.last + 1);
    SessionCurve curve;
    curve.sketchStroke = static_cast<int>(out.sketch.strokes.size());
    const int dir = piece.outlineTo >= piece.outlineFrom ? 1 : -1;
    const int count = std::abs(piece.outlineTo - piece.outlineFrom) + 1;
    for (int j = 0; j < count; ++j) curve.guidedContour.points.push_back(loop.surface[static_cast<std::size_t>(wrap(piece.outlineFrom + dir * j, size))]);
    const std::vector<int>& along = alongOf[k];
    // Corners of the outline stretch, sharpest first, as anchors where the stroke passes them in order.
    std::vector<std::pair<double, int>> corners; // (turn, contour index)
    for (int j = window; j + window < count; ++j) {
      const int at = wrap(piece.outlineFrom + dir * j, size);
      const double t = turnDeg(loop.pixels, at, window);
      if (t < params.cornerDeg) continue;
      if (turnDeg(loop.pixels, at - 1, window) > t || turnDeg(loop.pixels, at + 1, window) >= t) continue; // local maximum only
      corners.emplace_back(t, j);
    }
    std::sort(corners.begin(), corners.end(), std::greater<>());
    std::vector<std::pair<int, int>> anchors; // (stroke index, contour index), interior
    const int last = static_cast<int>(stroke.points.size()) - 1;
    for (const auto& [turn, j] : corners) {
      if (static_cast<int>(anchors.size()) + 2 >= params.maxAnchors) break;
      (void)turn;
      // The stroke point matched nearest to this contour position.
      const int target = piece.outlineFrom + dir * j;
      int best = -1, bestGap = 1 << 30;
      for (int i = 1; i < last; ++i) {
        const int g = std::abs(along[static_cast<std::size_t>(i)] - target);
        if (g < bestGap) bestGap = g, best = i;
      }
      if (best < 0 || bestGap * spacing > params.cornerWindowPx) continue;
      if ((stroke.points[static_cast<std::size_t>(best)].position - loop.pixels[static_cast<std::size_t>(wrap(target, size))]).norm() > params.maxDistancePx) continue;
      bool ordered = true;
      for (const auto& [si, ci] : anchors)
        ordered = ordered && si != best && ci != j && ((si < best) == (ci < j));
      if (ordered && j > 0 && j < count - 1) anchors.emplace_back(best, j);
    }
    std::sort(anchors.begin(), anchors.end());
    curve.anchors.emplace_back(0, 0);
    curve.anchors.insert(curve.anchors.end(), anchors.begin(), anchors.end());
    curve.anchors.emplace_back(last, count - 1);
    out.matchedPoints += static_cast<int>(stroke.points.size());
    out.sketch.strokes.push_back(std::move(stroke));
    out.curves.push_back(std::move(curve));
  }
  if (!out.interiorStrokes.empty())
    out.messages.push_back(std::to_string(out.interiorStrokes.size()) + " stroke(s) inside the outline ignored (interior lines, not silhouette)");
  if (!out.unmatchedStrokes.empty())
    out.messages.push_back(std::to_string(out.unmatchedStrokes.size()) + " silhouette stroke(s) lie farther than " +
                           std::to_string(static_cast<int>(params.maxDistancePx)) + " px from the template's outline: ignored");
  if (out.curves.empty())
    throw Error(ErrorCode::InvalidSketch, "no stroke of the sketch redraws the template's outline (after the alignment, no silhouette stroke lies within " +
                                              std::to_string(static_cast<int>(params.maxDistancePx)) + " px of it)");
  return out;
}

} // namespace sb
