#pragma once
// Internal to the .cpp files of algorithms/boxes that use Ceres (never
// include it from a public header: Ceres stays out of them, build speed).
#include <ceres/ceres.h>

namespace sb {

// The small dense problems of the box module: dense QR, Levenberg-Marquardt, quiet.
inline ceres::Solver::Options smallDenseProblemOptions(int maxIterations = 50) {
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  opt.max_num_iterations = maxIterations;
  opt.logging_type = ceres::SILENT;
  return opt;
}

} // namespace sb
