#pragma once
// The solver settings of the box module's small dense least-squares problems
// (box_fit.cpp, line_of_action.cpp): dense QR, Levenberg-Marquardt, quiet.
// Ceres stays in the .cpp files: the problem is only forward-declared here.
#include <string>

namespace ceres {
class Problem;
}

namespace sb {

struct SmallDenseSolve {
  int maxIterations = 50;
  bool tight = false; // function, gradient and parameter tolerances 1e-16, 1e-16, 1e-14 (exact equations)
};

struct SmallDenseSummary {
  double finalCost = 0;
  int iterations = 0;
  bool usable = false;
  std::string report; // Ceres's brief report
};

SmallDenseSummary solveSmallDense(ceres::Problem& problem, const SmallDenseSolve& settings = {});

} // namespace sb
