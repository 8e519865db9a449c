#pragma once
// Cubic B-spline curves fitted by least squares (used for the guided
// occluding contour drawn on the template, thesis 3.3.3): clamped uniform
// knots, chord-length parameters, so the curve starts and ends at the first
// and last points and smooths the hand's jitter in between.
#include "algorithms/core/polyline.h"

namespace sb {

struct CubicBSpline {
  std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>> control;
  std::vector<double> knots; // control.size() + 4, clamped: four 0s ... four 1s

  Eigen::Vector3d evaluate(double t) const; // t in [0, 1], clamped
  // `count` points at parameters evenly spaced in [0, 1].
  Polyline3 sample(int count) const;
};

// The B-spline of `controlPoints` (>= 4) control points nearest to `points`
// in the least-squares sense, with a small second-difference penalty on the
// control polygon (`smoothing`, relative) so sparse data stays well posed.
// Throws sb::Error (InvalidArgument) for fewer than 2 distinct points or
// controlPoints < 4.
CubicBSpline fitCubicBSpline(const Polyline3& points, int controlPoints, double smoothing = 1e-6);

} // namespace sb
