// Line-drawing views (thesis 3.3.2.2): a CPU depth buffer, the contours of the
// contour modules, visibility by depth test along every line, rasterisation.
#include "algorithms/retrieval/line_drawing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <opencv2/imgproc.hpp>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/core/error.h"

namespace sb {

std::vector<ViewSpec> viewSpecs(const ViewRing& ring) {
  if (ring.azimuths <= 0 || ring.elevationsDeg.empty())
    throw Error(ErrorCode::InvalidArgument, "a view ring needs at least one elevation and one azimuth");
  std::vector<ViewSpec> out;
  for (double el : ring.elevationsDeg)
    for (int a = 0; a < ring.azimuths; ++a) out.push_back({360.0 * a / ring.azimuths, el});
  return out;
}

namespace {

// An occluding-contour point this close to the background (pixels) lies on the silhouette.
constexpr float kOutlinePx = 1.5f;

// How a line point is tested against the depth buffer's 3 x 3 pixels around it.
enum class Visibility {
  NothingNearer,   // no pixel nearer than the point (lines on the surface: suggestive contours)
  SomethingFarther // some pixel not nearer (occluding contours, whose near side is always nearer)
};

// Keeps the visible runs of a 3D curve (visibility sampled at most a pixel
// apart); with `toBackground` (pixels to the background), points within
// kOutlinePx of it are left out.
void appendVisibleRuns(const Polyline3& curve, const Camera& camera, const cv::Mat& depth, double tolerance, Visibility test,
                       const cv::Mat& toBackground, std::vector<Polyline2>& out) {
  const std::size_t m = curve.points.size();
  if (m < 2) return;
  auto visible = [&](const Eigen::Vector2d& p, double d) {
    const int cx = static_cast<int>(std::floor(p.x())), cy = static_cast<int>(std::floor(p.y()));
    if (!toBackground.empty() && (cx < 0 || cy < 0 || cx >= toBackground.cols || cy >= toBackground.rows ||
                                  toBackground.at<float>(cy, cx) <= kOutlinePx))
      return false;
    float nearest = std::numeric_limits<float>::infinity(), farthest = -nearest;
    for (int y = cy - 1; y <= cy + 1; ++y)
      for (int x = cx - 1; x <= cx + 1; ++x)
        if (x >= 0 && y >= 0 && x < depth.cols && y < depth.rows) {
          nearest = std::min(nearest, depth.at<float>(y, x));
          farthest = std::max(farthest, depth.at<float>(y, x));
        }
    if (test == Visibility::SomethingFarther) return farthest == -std::numeric_limits<float>::infinity() || d <= farthest + tolerance;
    return !std::isfinite(nearest) || d <= nearest + tolerance;
  };
  Polyline2 run;
  auto flush = [&] {
    if (run.points.size() >= 2) out.push_back(run);
    run.points.clear();
  };
  const std::size_t segments = curve.closed ? m : m - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const Eigen::Vector3d& A = curve.points[s];
    const Eigen::Vector3d& B = curve.points[(s + 1) % m];
    double da = 0, db = 0;
    const Eigen::Vector2d a = camera.project(A, &da), b = camera.project(B, &db);
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm())));
    for (int k = (s == 0 ? 0 : 1); k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const Eigen::Vector2d p = (1 - t) * a + t * b;
      if (visible(p, (1 - t) * da + t * db)) {
        if (run.points.empty() || k == steps || k == 0) run.points.push_back(p);
        else if ((p - run.points.back()).norm() >= 2.0) run.points.push_back(p); // keep about one point per 2 px
      } else {
        flush();
      }
    }
    if (!run.points.empty() && (run.points.back() - b).norm() > 1e-9 && visible(b, db)) run.points.push_back(b);
  }
  flush();
}

} // namespace

std::vector<Polyline2> visibleLines(const TriMesh& mesh, const Camera& camera, const Curvatures* curvatures,
                                    const LineDrawingParams& params) {
  const cv::Mat depth = depthBuffer(mesh, camera);
  std::vector<Polyline2> out;
  if (params.silhouette) {
    cv::Mat mask = depth < std::numeric_limits<float>::infinity();
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_LIST, cv::CHAIN_APPROX_TC89_L1);
    for (const auto& c : contours) {
      if (c.size() < 3) continue;
      Polyline2 p;
      p.closed = true;
      for (const cv::Point& q : c) p.points.emplace_back(q.x + 0.5, q.y + 0.5);
      out.push_back(std::move(p));
    }
  }
  const double tolerance = params.depthTolerance * (camera.orthographic ? camera.parallelScale : 1.0);
  if (params.occluding) {
    // Beside an occluding contour the surface turns away at a grazing angle, so
    // the pixels on the contour's near side are much nearer than the contour
    // point though nothing hides it (the test of the other lines dropped a
    // ball's whole rim in front of a wall). A contour point is visible when its
    // 3 x 3 pixels show something that is not nearer: its far side, the
    // background or a surface behind it; an occluder covers all nine.
    // Where the silhouette is drawn, the stretches along it would draw the
    // outline twice, a pixel apart: those are left to the silhouette.
    cv::Mat toBackground;
    if (params.silhouette) {
      const cv::Mat covered = depth < std::numeric_limits<float>::infinity();
      cv::distanceTransform(covered, toBackground, cv::DIST_L2, 3);
    }
    const OccludingContours oc = occludingContours(mesh, camera);
    for (const Polyline3& c : oc.curves) appendVisibleRuns(c, camera, depth, tolerance, Visibility::SomethingFarther, toBackground, out);
  }
  if (params.suggestive && curvatures) {
    const SuggestiveContours sc = suggestiveContours(mesh, camera, *curvatures, params.suggestiveParams);
    for (const Polyline3& c : sc.curves) appendVisibleRuns(c, camera, depth, tolerance, Visibility::NothingNearer, cv::Mat(), out);
  }
  return out;
}

Fit2 fitDrawing(const std::vector<Polyline2>& lines, int size, double fill) {
  if (size <= 0 || !(fill > 0 && fill <= 1))
    throw Error(ErrorCode::InvalidArgument, "a drawing needs a positive size and a fill in (0, 1]");
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& l : lines)
    for (const auto& p : l.points) {
      if (!p.allFinite()) throw Error(ErrorCode::InvalidSketch, "a stroke point is not finite");
      lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 1e-9)) throw Error(ErrorCode::InvalidSketch, "the drawing is empty or a single point: nothing to describe");
  Fit2 fit;
  fit.scale = fill * size / extent;
  fit.offset = Eigen::Vector2d::Constant(size / 2.0) - fit.scale * (lo + hi) / 2.0;
  return fit;
}

std::vector<Polyline2> applyFit(const std::vector<Polyline2>& lines, const Fit2& fit) {
  std::vector<Polyline2> out = lines;
  for (auto& l : out)
    for (auto& p : l.points) p = fit.scale * p + fit.offset;
  return out;
}

cv::Mat rasterizeLines(const std::vector<Polyline2>& lines, int size, int lineWidth) {
  if (size <= 0) throw Error(ErrorCode::InvalidArgument, "image size must be positive");
  cv::Mat img(size, size, CV_8U, cv::Scalar(255));
  constexpr int kShift = 4; // 1/16 pixel precision
  for (const auto& l : lines) {
    if (l.points.size() < 2) continue;
    std::vector<cv::Point> pts;
    pts.reserve(l.points.size());
    for (const auto& p : l.points)
      pts.emplace_back(static_cast<int>(std::lround((p.x() - 0.5) * (1 << kShift))),
                       static_cast<int>(std::lround((p.y() - 0.5) * (1 << kShift))));
    cv::polylines(img, pts, l.closed, cv::Scalar(0), std::max(1, lineWidth), cv::LINE_AA, kShift);
  }
  return img;
}

cv::Mat renderLineDrawing(const TriMesh& mesh, const Camera& camera, const Curvatures* curvatures,
                          const LineDrawingParams& params) {
  const std::vector<Polyline2> lines = visibleLines(mesh, camera, curvatures, params);
  const int size = std::max(camera.width, camera.height);
  return rasterizeLines(applyFit(lines, fitDrawing(lines, size, params.fill)), size, params.lineWidth);
}

cv::Mat normalizeDrawingImage(const cv::Mat& gray, int size, double fill) {
  if (gray.empty() || gray.type() != CV_8U) throw Error(ErrorCode::InvalidArgument, "a drawing image must be 8-bit grey and not empty");
  if (size <= 0 || !(fill > 0 && fill <= 1)) throw Error(ErrorCode::InvalidArgument, "a drawing needs a positive size and a fill in (0, 1]");
  // Paper is what most of the border is.
  const int r = gray.rows, c = gray.cols;
  int bright = 0, total = 0;
  for (int x = 0; x < c; ++x) bright += (gray.at<uchar>(0, x) > 127) + (gray.at<uchar>(r - 1, x) > 127), total += 2;
  for (int y = 0; y < r; ++y) bright += (gray.at<uchar>(y, 0) > 127) + (gray.at<uchar>(y, c - 1) > 127), total += 2;
  cv::Mat ink = 2 * bright >= total ? 255 - gray : gray.clone();
  std::vector<cv::Point> pts;
  cv::findNonZero(ink > 64, pts);
  if (pts.empty()) throw Error(ErrorCode::InvalidSketch, "the drawing image has no lines (it is all paper)");
  const cv::Rect box = cv::boundingRect(pts);
  const double extent = std::max(box.width, box.height);
  const double s = fill * size / extent;
  cv::Mat scaled;
  cv::resize(ink(box), scaled, cv::Size(std::max(1, static_cast<int>(std::lround(box.width * s))), std::max(1, static_cast<int>(std::lround(box.height * s)))), 0, 0,
             s < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  double maxInk = 0;
  cv::minMaxLoc(scaled, nullptr, &maxInk);
  if (maxInk > 0) scaled.convertTo(scaled, CV_8U, 255.0 / maxInk); // thin lines stay dark after shrinking
  cv::Mat canvas(size, size, CV_8U, cv::Scalar(0));
  const int ox = (size - scaled.cols) / 2, oy = (size - scaled.rows) / 2;
  scaled.copyTo(canvas(cv::Rect(ox, oy, scaled.cols, scaled.rows))); // cols, rows <= fill * size
  return 255 - canvas;
}

std::vector<Polyline2> sketchify(const std::vector<Polyline2>& lines, const SketchNoise& noise, std::uint64_t seed) {
  if (!(noise.spacing > 0) || !(noise.wavelength > 0) || noise.jitter < 0 || noise.breakProbability < 0 || noise.breakProbability > 1 ||
      noise.overStroke < 0 || noise.overStroke > 1)
    throw Error(ErrorCode::InvalidArgument, "sketch noise parameters out of range");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  constexpr double kTwoPi = 6.283185307179586;
  std::vector<Polyline2> out;
  for (const Polyline2& line : lines) {
    // Resample by arc length.
    std::vector<Eigen::Vector2d> pts(line.points.begin(), line.points.end());
    if (line.closed && pts.size() > 2) pts.push_back(pts.front());
    if (pts.size() < 2) continue;
    std::vector<Eigen::Vector2d> rs{pts.front()};
    double carry = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const Eigen::Vector2d d = pts[i] - pts[i - 1];
      const double len = d.norm();
      double t = noise.spacing - carry;
      while (t <= len) rs.push_back(pts[i - 1] + d * (t / len)), t += noise.spacing;
      carry = len - (t - noise.spacing);
    }
    if ((rs.back() - pts.back()).norm() > 1e-9) rs.push_back(pts.back());
    // Smooth wobble: two random sinusoids in arc length.
    const double f1 = kTwoPi / (noise.wavelength * (0.7 + 0.6 * U(rng))), f2 = 2.3 * f1;
    const double p1 = kTwoPi * U(rng), p2 = kTwoPi * U(rng);
    std::vector<Eigen::Vector2d> wob(rs.size());
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const Eigen::Vector2d tan = (rs[std::min(i + 1, rs.size() - 1)] - rs[i == 0 ? 0 : i - 1]).normalized();
      const Eigen::Vector2d nrm(-tan.y(), tan.x());
      const double s = noise.spacing * static_cast<double>(i);
      const double w = noise.jitter * (0.7 * std::sin(f1 * s + p1) + 0.3 * std::sin(f2 * s + p2));
      wob[i] = tan.allFinite() ? Eigen::Vector2d(rs[i] + nrm * w) : rs[i];
    }
    // Breaks.
    std::vector<std::vector<Eigen::Vector2d>> pieces(1);
    for (std::size_t i = 0; i < wob.size(); ++i) {
      pieces.back().push_back(wob[i]);
      if (i + 1 < wob.size() && U(rng) < noise.breakProbability) {
        pieces.emplace_back();
        i += static_cast<std::size_t>(std::ceil(noise.gap / noise.spacing)); // skip the gap
      }
    }
    for (auto& piece : pieces) {
      double len = 0;
      for (std::size_t i = 1; i < piece.size(); ++i) len += (piece[i] - piece[i - 1]).norm();
      if (piece.size() < 2 || len < noise.minLength) continue;
      Polyline2 p;
      p.points.assign(piece.begin(), piece.end());
      out.push_back(p);
      if (U(rng) < noise.overStroke) { // a second pass, offset and overshooting both ends a little
        const Eigen::Vector2d shift(noise.jitter * (U(rng) - 0.5), noise.jitter * (U(rng) - 0.5));
        Polyline2 q;
        const Eigen::Vector2d a = piece.front() - (piece[1] - piece.front()), b = piece.back() + (piece.back() - piece[piece.size() - 2]);
        q.points.push_back(a + shift);
        for (const auto& v : piece) q.points.push_back(v + shift);
        q.points.push_back(b + shift);
        out.push_back(q);
      }
    }
  }
  return out;
}

} // namespace sb
