#include "datasets/synthetic_session.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/core/error.h"
#include "algorithms/contours/silhouette.h"

namespace sb {

Session syntheticSession(const TriMesh& mesh, const SyntheticSessionParams& p) {
  if (!(p.fraction > 0 && p.fraction <= 1) || !(p.spacingPx > 0) || p.imageSize < 16)
    throw Error(ErrorCode::InvalidArgument, "synthetic session: fraction must be in (0, 1], spacing > 0, size >= 16");
  if (!(p.stretch > 0.1 && p.stretch < 10))
    throw Error(ErrorCode::InvalidArgument, "synthetic session: the stretch must lie between 0.1 and 10");
  Session s;
  s.camera = cameraForView(p.view, mesh, p.imageSize);
  s.sketch.canvasWidth = s.sketch.canvasHeight = p.imageSize;
  s.sketch.camera = s.camera;
  const OccludingContours oc = occludingContours(mesh, s.camera);
  // The visible outline: runs of contour points a person sees as the silhouette.
  std::vector<SilhouetteRun> runs;
  if (p.longestChain) {
    std::size_t longest = 0;
    const auto px = projectCurves(oc.curves, s.camera);
    for (std::size_t i = 0; i < px.size(); ++i)
      if (px[i].length() > px[longest].length()) longest = i;
    if (px.empty()) throw Error(ErrorCode::InvalidSketch, "synthetic session: the view shows no contour");
    SilhouetteRun all;
    all.chain = static_cast<int>(longest);
    Eigen::Vector3d c3;
    double r = 0;
    boundingSphere(mesh, c3, r);
    const Eigen::Vector2d centre2 = s.camera.project(c3);
    for (std::size_t i = 0; i < px[longest].size(); ++i) {
      all.points.push_back(static_cast<int>(i));
      all.outward.push_back((px[longest].points[i] - centre2).normalized()); // away from the centre
      if (i) all.lengthPx += (px[longest].points[i] - px[longest].points[i - 1]).norm();
    }
    runs.push_back(std::move(all));
  } else {
    // A person redraws one smooth stretch of outline at a time: the runs are
    // cut where the outline turns sharply (a crotch, an armpit, between toes),
    // or the bump would push the two sides of a corner into each other.
    for (const SilhouetteRun& r : silhouetteRuns(mesh, oc, s.camera)) {
      const Polyline3& chain = oc.curves[static_cast<std::size_t>(r.chain)];
      std::vector<Eigen::Vector2d> q;
      for (int i : r.points) q.push_back(s.camera.project(chain.points[static_cast<std::size_t>(i)]));
      std::vector<double> arc(q.size(), 0.0);
      for (std::size_t k = 1; k < q.size(); ++k) arc[k] = arc[k - 1] + (q[k] - q[k - 1]).norm();
      auto at = [&](double a) { // the point at arc length a (clamped)
        std::size_t k = static_cast<std::size_t>(std::lower_bound(arc.begin(), arc.end(), a) - arc.begin());
        return q[std::min(k, q.size() - 1)];
      };
      std::vector<char> corner(q.size(), 0);
      for (std::size_t k = 0; k < q.size(); ++k) {
        const Eigen::Vector2d in = q[k] - at(arc[k] - p.cornerWindowPx), out = at(arc[k] + p.cornerWindowPx) - q[k];
        if (in.norm() > 1e-9 && out.norm() > 1e-9 && in.normalized().dot(out.normalized()) < std::cos(p.cornerDeg * M_PI / 180))
          corner[k] = 1;
      }
      SilhouetteRun piece;
      piece.chain = r.chain;
      auto flush = [&] {
        if (piece.points.size() >= 2) runs.push_back(piece);
        piece.points.clear();
        piece.outward.clear();
        piece.lengthPx = 0;
      };
      for (std::size_t k = 0; k < q.size(); ++k) {
        if (corner[k]) {
          flush();
          continue;
        }
        if (!piece.points.empty()) piece.lengthPx += (q[k] - q[k - 1]).norm();
        piece.points.push_back(r.points[k]);
        piece.outward.push_back(r.outward[k]);
      }
      flush();
    }
    if (runs.empty()) throw Error(ErrorCode::InvalidSketch, "synthetic session: the view shows no outline");
  }
  if (runs.empty()) throw Error(ErrorCode::InvalidSketch, "synthetic session: the view shows no outline");
  std::size_t best = 0;
  int centreIndex = -1; // position within the run where the stretch is centred
  if (p.hasNear) {
    const Eigen::Vector2d target(p.near.x() * s.camera.width, p.near.y() * s.camera.height);
    double bestD = HUGE_VAL;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (runs[r].lengthPx < 20 * p.spacingPx) continue;
      const Polyline3& chain = oc.curves[static_cast<std::size_t>(runs[r].chain)];
      for (std::size_t k = 0; k < runs[r].points.size(); ++k) {
        const double dd = (s.camera.project(chain.points[static_cast<std::size_t>(runs[r].points[k])]) - target).norm();
        if (dd < bestD) bestD = dd, best = r, centreIndex = static_cast<int>(k);
      }
    }
    if (centreIndex < 0) throw Error(ErrorCode::InvalidSketch, "synthetic session: no outline long enough near the given point");
  } else {
    for (std::size_t r = 0; r < runs.size(); ++r)
      if (runs[r].lengthPx > runs[best].lengthPx) best = r;
  }
  const SilhouetteRun& run = runs[best];
  if (run.lengthPx < 20 * p.spacingPx) throw Error(ErrorCode::InvalidSketch, "synthetic session: the view shows no outline long enough");
  const Polyline3& chain = oc.curves[static_cast<std::size_t>(run.chain)];
  const int n = static_cast<int>(run.points.size());
  int used = std::min(n, std::max(8, static_cast<int>(std::round(p.fraction * n))));
  if (p.maxLengthPx > 0 && run.lengthPx > 0) used = std::min(used, std::max(8, static_cast<int>(n * p.maxLengthPx / run.lengthPx)));
  const double at = centreIndex >= 0 ? centreIndex : p.centre * n;
  const int start = std::clamp(static_cast<int>(std::round(at - used / 2.0)), 0, std::max(0, n - used));
  // The stretch of the chain, resampled uniformly by its arc length in the
  // image, as a stroke drawn on the surface in the 3D view and fitted with a
  // spline would be (edge crossings are spaced very unevenly).
  Polyline3 raw;
  std::vector<Eigen::Vector2d> rawOutward;
  for (int i = start; i < std::min(n, start + used); ++i) {
    raw.points.push_back(chain.points[static_cast<std::size_t>(run.points[static_cast<std::size_t>(i)])]);
    rawOutward.push_back(run.outward[static_cast<std::size_t>(i)]);
  }
  SessionCurve curve;
  {
    std::vector<double> a3(raw.size(), 0.0);
    for (std::size_t i = 1; i < raw.size(); ++i)
      a3[i] = a3[i - 1] + (s.camera.project(raw.points[i]) - s.camera.project(raw.points[i - 1])).norm();
    const double lenPx = a3.back();
    const int m = std::max(8, static_cast<int>(std::round(p.contourDensity * lenPx / p.spacingPx)));
    std::size_t seg = 0;
    for (int k = 0; k < m; ++k) {
      const double a = a3.back() * k / (m - 1);
      while (seg + 2 < a3.size() && a3[seg + 1] < a) ++seg;
      const double len = std::max(1e-300, a3[seg + 1] - a3[seg]);
      const double t = std::clamp((a - a3[seg]) / len, 0.0, 1.0);
      curve.guidedContour.points.push_back((1 - t) * raw.points[seg] + t * raw.points[seg + 1]);
    }
  }
  const int nc = static_cast<int>(curve.guidedContour.size());

  // Arc length of the projected stretch.
  std::vector<Eigen::Vector2d> q;
  for (const auto& x : curve.guidedContour.points) q.push_back(s.camera.project(x));
  std::vector<double> arc(q.size(), 0.0);
  for (std::size_t i = 1; i < q.size(); ++i) arc[i] = arc[i - 1] + (q[i] - q[i - 1]).norm();
  const double L = arc.back();
  if (L < 10 * p.spacingPx) throw Error(ErrorCode::InvalidSketch, "synthetic session: the chosen contour is too short in the image");
  // The outward side along the stretch, smoothed over a window so that one
  // noisy probe does not turn the push inwards.
  std::vector<double> rawArc(raw.size(), 0.0);
  for (std::size_t i = 1; i < raw.size(); ++i)
    rawArc[i] = rawArc[i - 1] + (s.camera.project(raw.points[i]) - s.camera.project(raw.points[i - 1])).norm();
  auto outwardAt = [&](double u) {
    const double a0 = u * rawArc.back();
    Eigen::Vector2d acc = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < raw.size(); ++i)
      if (std::abs(rawArc[i] - a0) <= 15.0) acc += rawOutward[i];
    return acc;
  };
  std::mt19937_64 rng(p.seed);
  std::normal_distribution<double> jitter(0.0, p.jitterPx);
  Stroke stroke;
  const int samples = std::max(3, static_cast<int>(std::round(L / p.spacingPx)) + 1);
  std::size_t seg = 0;
  for (int k = 0; k < samples; ++k) {
    const double a = L * k / (samples - 1);
    while (seg + 2 < arc.size() && arc[seg + 1] < a) ++seg;
    const double len = std::max(1e-12, arc[seg + 1] - arc[seg]);
    const double t = std::clamp((a - arc[seg]) / len, 0.0, 1.0);
    const Eigen::Vector2d pt = (1 - t) * q[seg] + t * q[seg + 1];
    Eigen::Vector2d tangent = (q[seg + 1] - q[seg]).normalized();
    Eigen::Vector2d normal(-tangent.y(), tangent.x());
    if (normal.dot(outwardAt(a / L)) < 0) normal = -normal;
    const double u = a / L;
    Eigen::Vector2d drawn = pt;
    switch (p.edit) {
    case SketchEdit::Bump: drawn += p.amplitudePx * std::sin(M_PI * u) * normal; break;
    case SketchEdit::Crossing: drawn += p.amplitudePx * std::sin(2 * M_PI * u) * normal; break;
    case SketchEdit::Stretch: drawn = q.front() + p.stretch * (pt - q.front()); break;
    }
    // The stretched stroke's far end moved too: it gets the hand's jitter like every inner point.
    const bool still = k == 0 || (k == samples - 1 && p.edit != SketchEdit::Stretch);
    const Eigen::Vector2d pos = drawn + (still ? Eigen::Vector2d::Zero() : Eigen::Vector2d(jitter(rng), jitter(rng)));
    stroke.points.push_back({pos, a / 900.0, 0.8});
  }
  s.sketch.strokes.push_back(stroke);
  curve.sketchStroke = 0;
  // Anchors evenly spaced by arc length on both curves.
  if (p.anchors < 0 || p.anchors > 10) throw Error(ErrorCode::InvalidArgument, "synthetic session: 0 to 10 anchors");
  for (int a = 1; a <= p.anchors; ++a) {
    const double u = static_cast<double>(a) / (p.anchors + 1);
    const int si = static_cast<int>(std::round(u * (samples - 1)));
    int ci = 0;
    while (ci + 1 < nc && arc[static_cast<std::size_t>(ci)] < u * L) ++ci;
    curve.anchors.emplace_back(si, std::clamp(ci, 1, nc - 2));
  }
  s.curves.push_back(curve);
  return s;
}

} // namespace sb
