#pragma once
// Suggestive contours (DeCarlo, Finkelstein, Rusinkiewicz & Santella 2003):
// the zero set of the radial curvature kappa_r on front-facing parts of the
// surface where its derivative along the projected view direction is
// positive. With w the view vector's projection onto the tangent plane and
// (u, v) its components along the principal directions,
//   kr = k1 u^2 + k2 v^2          (radial curvature times sin^2 theta)
// and the derivative test uses the curvature-derivative tensor (Rusinkiewicz
// 2004): D_w kr ~ C(w, w, w) / |w|^3 (the variation of w itself along the
// surface is neglected, as in DeCarlo 2003's derivative test). Contour points
// are kept where that test exceeds `threshold` / featureSize^2 (DeCarlo et al.
// 2004's fading threshold relative to the feature size) and where
// n.v > minNdotV (near the occluding contour w is ill-defined).
#include <vector>

#include "algorithms/core/param_schema.h"
#include "algorithms/contours/curvature.h"
#include "algorithms/contours/zero_set.h"
#include "algorithms/core/camera.h"

namespace sb {

struct SuggestiveContourParams {
  double threshold = 0.05;         // derivative-test threshold, in units of 1 / featureSize^2
  double featureSizeFraction = 0.1;  // feature size as a fraction of the bounding-box diagonal
  double minNdotV = 0.05;          // skip faces this close to the occluding contour
  int minPoints = 3;
};

const ParamSchema<SuggestiveContourParams>& suggestiveContourSchema();

struct SuggestiveContours {
  std::vector<Polyline3> curves;
  std::vector<std::vector<ContourPoint>> points;
  Eigen::VectorXd kr;     // per vertex: radial curvature times sin^2
  Eigen::VectorXd dwkr;   // per vertex: the derivative test C(w,w,w)/|w|^3
};

SuggestiveContours suggestiveContours(const TriMesh& mesh, const Camera& camera, const Curvatures& curvatures,
                                      const SuggestiveContourParams& params = {});
// Computes the curvatures itself.
SuggestiveContours suggestiveContours(const TriMesh& mesh, const Camera& camera, const SuggestiveContourParams& params = {});

} // namespace sb
