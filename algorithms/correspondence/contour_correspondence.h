#pragma once
// Correspondences between a sketched curve and the guided occluding contour
// (thesis 3.3.4). Anchor pairs split both curves into sub-curves; each pair of
// sub-curves is brought to the same number of points with the subdivision
// rules of the thesis (eq 3.7, 3.8; ALGORITHMS.md, chapter 3 item 8):
//  - odd rule (4 p_i + 4 p_{i+1}) / 8: a midpoint inserted into the longest
//    segment of the sub-curve with fewer points, one at a time, until both
//    counts are equal;
//  - even rule (p_{i-1} + 6 p_i + p_{i+1}) / 8: then the interior points of
//    both are repositioned, anchors and sub-curve ends fixed.
// Points are matched one to one; the mesh vertex of each contour point is its
// nearest vertex by a FLANN KD-tree, and contour points landing on one vertex
// become one handle with the mean of their targets.
#include <vector>

#include "algorithms/core/camera.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct AnchorPair {
  int sketchIndex = 0;  // index into the sketch polyline
  int contourIndex = 0; // index into the contour polyline
};

struct CorrespondenceParams {
  int evenRulePasses = 1; // applications of eq 3.8 after the counts are equal (0 = none)
  int maxAnchors = 10;    // the thesis allows up to 10 anchor pairs
  // Gaussian smoothing (sigma, px of sketch arc length) of the 2D offsets that
  // move the handles (HandleTargets::ContourOffset). A hand-drawn line wobbles
  // by a fraction of a pixel from point to point; neighbouring handle vertices
  // a tenth of a pixel apart (a toe's slivers) must not be pulled apart by that
  // wobble, or their faces turn over. 0 = off (the offsets exactly as drawn).
  double offsetSmoothingPx = 6.0;
};

// Both curves resampled to the same count; sketch[i] corresponds to contour[i].
struct CurveCorrespondence {
  Polyline2 sketch;
  Polyline3 contour;
  std::vector<int> anchorPoints; // indices of the anchors in the resampled curves
  std::vector<int> curveStarts;  // where each sketched curve starts when several are concatenated (empty: one)
  int insertedSketch = 0, insertedContour = 0; // midpoints added by the odd rule
};

// Throws sb::Error (InvalidSketch) for empty or one-point curves, more than
// maxAnchors anchors, anchors out of range or out of order on either curve.
CurveCorrespondence correspondCurves(const Polyline2& sketch, const Polyline3& contour,
                                     const std::vector<AnchorPair>& anchors, const CorrespondenceParams& params = {});

// The two subdivision rules, exposed for tests and reuse.
// Inserts midpoints into the longest segments until the curve has `count` points.
template <int D> void insertMidpointsTo(Polyline<D>& curve, std::size_t count, int* inserted = nullptr);
// One pass of the even rule on the interior points (the ends stay).
template <int D> void evenRule(Polyline<D>& curve);

struct Handles {
  std::vector<int> vertices;   // unique mesh vertices
  Eigen::MatrixX3d targets;    // one row per vertex: where it must go
  int mergedPoints = 0;        // contour points that shared a vertex with an earlier one
};

enum class HandleTargets {
  // The literal reading: the sketch point itself, unprojected at the handle's depth.
  SketchPoint,
  // The handle moved by the 2D offset from its contour point to the sketch
  // point (at its own depth). The contour runs between vertices, up to an
  // edge length (several px) from the nearest one; snapping vertices onto the
  // sketch line folds the faces that straddle the contour, while moving them
  // by the offset carries the contour itself onto the sketch.
  ContourOffset
};

// Handles from (vertex, target) pairs: one handle per distinct vertex, in the
// order of first appearance, with the mean of its targets; repeats are counted
// in mergedPoints.
Handles mergeHandleTargets(const std::vector<int>& vertices, const std::vector<Eigen::Vector3d>& targets);

// Nearest vertices (FLANN KD-tree) of the contour points with their targets,
// unprojected in `camera` at the depth each handle vertex has in that camera
// (ALGORITHMS.md, item 11).
// With `offsetSmoothingPx` > 0 the ContourOffset offsets are smoothed along
// each curve first (see CorrespondenceParams::offsetSmoothingPx).
Handles handlesFromCorrespondence(const TriMesh& mesh, const CurveCorrespondence& corr, const Camera& camera,
                                  HandleTargets targets = HandleTargets::ContourOffset, double offsetSmoothingPx = 0.0);

// Gaussian smoothing of per-point 2D values along polylines given by their
// points (arc length in the same units as sigma); `starts` splits the
// sequence into independent curves. Exposed for tests.
std::vector<Eigen::Vector2d> smoothAlongCurve(const std::vector<Eigen::Vector2d, Eigen::aligned_allocator<Eigen::Vector2d>>& points,
                                              const std::vector<Eigen::Vector2d>& values,
                                              double sigma, const std::vector<int>& starts = {});

} // namespace sb
