#include "algorithms/correspondence/guided_contour.h"

#include <algorithm>
#include <cmath>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/contours/silhouette.h"
#include "algorithms/core/bspline.h"
#include "algorithms/core/error.h"
#include "algorithms/core/surface_locator.h"

namespace sb {

namespace {
int nearestIndex(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& q, double* dist) {
  int best = 0;
  double bd = HUGE_VAL;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double d = (pts[i] - q).squaredNorm();
    if (d < bd) {
      bd = d;
      best = static_cast<int>(i);
    }
  }
  if (dist) *dist = std::sqrt(bd);
  return best;
}
} // namespace

SessionCurve guidedContourForStroke(const TriMesh& mesh, const Camera& camera, const Sketch& sketch, int strokeIndex,
                                    const GuidedContourParams& params) {
  if (strokeIndex < 0 || strokeIndex >= static_cast<int>(sketch.strokes.size()))
    throw Error(ErrorCode::InvalidSketch, "no stroke " + std::to_string(strokeIndex));
  const Stroke& stroke = sketch.strokes[static_cast<std::size_t>(strokeIndex)];
  if (stroke.points.size() < 2) throw Error(ErrorCode::InvalidSketch, "the stroke has fewer than two points");
  const OccludingContours all = occludingContours(mesh, camera);
  // Only what the user sees can be what they redraw: the visible stretches of
  // the contour chains, each a candidate of its own (a chain that runs behind
  // the face between two visible parts must not join them).
  OccludingContours oc;
  {
    SilhouetteParams sp;
    sp.outlineOnly = false;
    for (const SilhouetteRun& run : silhouetteRuns(mesh, all, camera, sp)) {
      Polyline3 part;
      const Polyline3& chain = all.curves[static_cast<std::size_t>(run.chain)];
      for (int i : run.points) part.points.push_back(chain.points[static_cast<std::size_t>(i)]);
      part.closed = chain.closed && static_cast<int>(run.points.size()) == static_cast<int>(chain.points.size());
      oc.curves.push_back(std::move(part));
    }
  }
  // The chain nearest to the stroke (mean distance of up to 16 stroke samples).
  int bestChain = -1;
  double bestScore = HUGE_VAL;
  std::vector<std::vector<Eigen::Vector2d>> px(oc.curves.size());
  for (std::size_t c = 0; c < oc.curves.size(); ++c) {
    for (const auto& p : oc.curves[c].points) px[c].push_back(camera.project(p));
    if (px[c].size() < 4) continue;
    double sum = 0;
    const int samples = static_cast<int>(std::min<std::size_t>(16, stroke.points.size()));
    for (int k = 0; k < samples; ++k) {
      const std::size_t i = (stroke.points.size() - 1) * static_cast<std::size_t>(k) / std::max(1, samples - 1);
      double d = 0;
      nearestIndex(px[c], stroke.points[i].position, &d);
      sum += d;
    }
    if (sum / samples < bestScore) {
      bestScore = sum / samples;
      bestChain = static_cast<int>(c);
    }
  }
  if (bestChain < 0 || bestScore > params.maxDistancePx)
    throw Error(ErrorCode::InvalidSketch, "stroke " + std::to_string(strokeIndex) +
                                              " is not near any visible occluding contour of the template in this view (nearest: " +
                                              (bestChain < 0 ? std::string("none") : std::to_string(static_cast<int>(bestScore)) + " px") +
                                              "); draw it along the silhouette shown under the sketch");
  const auto& chain = oc.curves[static_cast<std::size_t>(bestChain)];
  const auto& cp = px[static_cast<std::size_t>(bestChain)];
  const int n = static_cast<int>(cp.size());
  const int i0 = nearestIndex(cp, stroke.points.front().position, nullptr);
  const int i1 = nearestIndex(cp, stroke.points.back().position, nullptr);
  if (i0 == i1) throw Error(ErrorCode::InvalidSketch, "stroke " + std::to_string(strokeIndex) + " covers no stretch of the contour");
  // Walk from i0 to i1: forwards or backwards (closed chains: the shorter way round).
  std::vector<int> path;
  const int fwd = chain.closed ? (i1 - i0 + n) % n : i1 - i0;
  const int bwd = chain.closed ? (i0 - i1 + n) % n : i0 - i1;
  const bool forward = chain.closed ? fwd <= bwd : i1 > i0;
  const int steps = forward ? fwd : bwd;
  for (int k = 0; k <= steps; ++k) path.push_back(((forward ? i0 + k : i0 - k) % n + n) % n);
  // Uniform resampling by image arc length.
  std::vector<double> arc(path.size(), 0.0);
  for (std::size_t k = 1; k < path.size(); ++k) arc[k] = arc[k - 1] + (cp[path[k]] - cp[path[k - 1]]).norm();
  const int m = std::max(4, static_cast<int>(std::round(arc.back() / params.spacingPx)) + 1);
  SessionCurve out;
  out.sketchStroke = strokeIndex;
  std::size_t seg = 0;
  for (int k = 0; k < m; ++k) {
    const double a = arc.back() * k / (m - 1);
    while (seg + 2 < arc.size() && arc[seg + 1] < a) ++seg;
    const double len = std::max(1e-300, arc[seg + 1] - arc[seg]);
    const double t = std::clamp((a - arc[seg]) / len, 0.0, 1.0);
    out.guidedContour.points.push_back((1 - t) * chain.points[static_cast<std::size_t>(path[seg])] +
                                       t * chain.points[static_cast<std::size_t>(path[seg + 1])]);
  }
  return out;
}

Polyline3 guidedContourFromDrawing(const TriMesh& mesh, const Camera& camera, const Polyline2& drawnPx,
                                   const DrawnContourParams& params) {
  if (drawnPx.size() < 2) throw Error(ErrorCode::InvalidSketch, "the guided contour stroke has fewer than two points");
  const SurfaceLocator locator(mesh);
  Polyline3 picked;
  for (const auto& px : drawnPx.points) {
    const Eigen::Vector3d origin = camera.unproject(px, 0.0);
    const auto hit = locator.firstHit(origin, camera.unproject(px, 1.0) - origin);
    if (hit && (picked.points.empty() || (hit->point - picked.points.back()).norm() > 0)) picked.points.push_back(hit->point);
  }
  if (picked.size() < 2)
    throw Error(ErrorCode::InvalidSketch, "the guided contour stroke misses the template (" + std::to_string(picked.size()) +
                                              " of " + std::to_string(drawnPx.size()) + " points on it); draw over the mesh");
  const int controls = std::clamp(static_cast<int>(picked.size() / std::max(1.0, params.pointsPerControl)), 4, 64);
  const CubicBSpline spline = fitCubicBSpline(picked, controls);
  // Samples evenly spaced in the image.
  double lengthPx = 0;
  for (std::size_t i = 1; i < picked.size(); ++i) lengthPx += (camera.project(picked.points[i]) - camera.project(picked.points[i - 1])).norm();
  const int count = std::max(4, static_cast<int>(std::round(lengthPx / params.spacingPx)) + 1);
  Polyline3 out;
  for (const auto& p : spline.sample(count).points) out.points.push_back(locator.closest(p).point);
  return out;
}

Session sessionForTemplate(const TriMesh& mesh, const Sketch& sketch, const std::vector<SessionCurve>& drawn,
                           const std::vector<JointPair>& jointPairs, std::vector<int>* skipped, const GuidedContourParams& params) {
  if (!sketch.camera) throw Error(ErrorCode::InvalidSketch, "no sketch camera: sketch in a view of the template first (Template > Sketch in this view)");
  Session session;
  session.camera = *sketch.camera;
  session.sketch = sketch;
  session.jointPairs = jointPairs;
  for (int i = 0; i < static_cast<int>(sketch.strokes.size()); ++i) {
    const auto own = std::find_if(drawn.begin(), drawn.end(), [i](const SessionCurve& c) { return c.sketchStroke == i; });
    if (own != drawn.end()) {
      session.curves.push_back(*own);
      continue;
    }
    try {
      session.curves.push_back(guidedContourForStroke(mesh, session.camera, sketch, i, params));
    } catch (const Error&) {
      if (skipped) skipped->push_back(i);
    }
  }
  if (session.curves.empty())
    throw Error(ErrorCode::InvalidSketch, "no stroke lies along the template's silhouette in the sketch camera");
  return session;
}

} // namespace sb
