#pragma once
// Line-of-action posing of a chain of boxes (thesis 5.3.1.8-5.3.1.9, eq
// 5.4-5.5, after Guay et al. 2013). The boxes' principal axes are the bones
// of a planar chain in the view plane (joint = connection of adjacent boxes),
// rotations restricted to the view axis (the thesis's answer to the depth
// ambiguity). Given a 2D stroke, the pose (root position and one in-plane
// angle per box) minimises, with Ceres,
//   sum_i lambdaP |x_c(s_i) - x_loa(w_i)|^2 + lambdaT |T_c(s_i) - T_loa(w_i)|^2   (eq 5.4)
// where x_loa and T_loa are the stroke, parameterised as a cubic Hermite
// (Catmull-Rom) curve, and its unit tangent; alternated with the
// correspondence w_i of joints to stroke parameters (eq 5.5: each joint's
// closest stroke point, kept in order along the stroke), until the w stop
// moving.
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/param_schema.h"
#include "algorithms/boxes/box_inference.h"
#include "algorithms/core/polyline.h"

namespace sb {

struct BoneChain2D {
  Eigen::Vector2d root = Eigen::Vector2d::Zero(); // the chain's first joint
  std::vector<double> lengths;                     // one per box (bone)
  std::vector<double> angles;                      // absolute direction of each bone, radians (x right, y up)
};

// The m + 1 joints of the chain.
std::vector<Eigen::Vector2d> chainJoints(const BoneChain2D& chain);

struct LineOfActionParams {
  double lambdaP = 1.0;   // position term, per px^2
  double lambdaT = 0.1;   // tangent term, times the mean bone length squared (keeps both in px^2)
  int maxIterations = 20; // alternations of pose and correspondence
  double tolerancePx = 0.25; // stop when no stroke parameter moves more than this (arc length, px)
};

const ParamSchema<LineOfActionParams>& lineOfActionSchema();

struct LineOfActionResult {
  BoneChain2D chain;
  std::vector<double> strokeParams; // w_i: arc length along the stroke of each joint's match, px
  double fitErrorPx = 0;            // RMS distance of the joints to their stroke points
  int iterations = 0;
};

// The stroke in the same frame as the chain (x right, y up). Throws
// sb::Error (InvalidSketch) for a stroke of fewer than 2 distinct points or a
// chain without bones.
LineOfActionResult fitLineOfAction(const BoneChain2D& start, const Polyline2& stroke, const LineOfActionParams& params = {});

// The same on boxes (view-frame pixels, box_inference.h): each box's longest
// edge is its bone, oriented along the chain; the boxes turn about the view
// axis and move so that the chain follows `strokePx` (view pixels, y down).
// Returns the posed boxes.
std::vector<BoxSolution> poseBoxChain(const std::vector<BoxSolution>& boxes, const Polyline2& strokePx,
                                      const LineOfActionParams& params = {}, LineOfActionResult* result = nullptr);

} // namespace sb
