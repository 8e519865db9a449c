#include "algorithms/boxes/small_dense_solve.h"

#include <ceres/ceres.h>

namespace sb {

SmallDenseSummary solveSmallDense(ceres::Problem& problem, const SmallDenseSolve& settings) {
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  opt.max_num_iterations = settings.maxIterations;
  opt.logging_type = ceres::SILENT;
  if (settings.tight) {
    opt.function_tolerance = 1e-16;
    opt.gradient_tolerance = 1e-16;
    opt.parameter_tolerance = 1e-14;
  }
  ceres::Solver::Summary sum;
  ceres::Solve(opt, &problem, &sum);
  return {sum.final_cost, static_cast<int>(sum.iterations.size()), sum.IsSolutionUsable(), sum.BriefReport()};
}

} // namespace sb
