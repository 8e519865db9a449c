// The Ceres parts of box inference: the axis-angle by Levenberg-Marquardt on
// the rotation-matrix equations, and the least-squares cuboid fit to noisy
// corners. Ceres stays in this .cpp (ARCHITECTURE.md, build speed).
#include <cmath>
#include <optional>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/cuboid_params.h"
#include "algorithms/boxes/small_dense_solve.h"
#include "algorithms/core/error.h"

namespace sb {


namespace {
struct RotationResidual {
  Eigen::Matrix3d R;
  template <class T> bool operator()(const T* w, T* res) const {
    T M[9];
    ceres::AngleAxisToRotationMatrix(w, ceres::ColumnMajorAdapter3x3(M));
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) res[3 * c + r] = M[3 * c + r] - T(R(r, c));
    return true;
  }
};

struct CornerResidual {
  Eigen::Vector3d offset;   // in edge units
  Eigen::Vector2d observed; // view frame (y up)
  template <class T> bool operator()(const T* w, const T* len, const T* origin, T* res) const {
    const T local[3] = {T(offset.x()) * len[0], T(offset.y()) * len[1], T(offset.z()) * len[2]};
    T p[3];
    ceres::AngleAxisRotatePoint(w, local, p);
    res[0] = origin[0] + p[0] - T(observed.x());
    res[1] = origin[1] + p[1] - T(observed.y());
    return true;
  }
};

} // namespace

CuboidParams::CuboidParams(const BoxSolution& start) {
  Eigen::Vector3d axis;
  double angle = 0;
  rotationAxisAngle(start.rotation, axis, angle);
  for (int i = 0; i < 3; ++i) w[i] = axis(i) * angle, len[i] = start.lengths(i);
  origin[0] = start.originPx.x();
  origin[1] = -start.originPx.y();
}

BoxSolution CuboidParams::solution(const BoxSolution& start) const {
  double M[9];
  ceres::AngleAxisToRotationMatrix(w, ceres::ColumnMajorAdapter3x3(M));
  BoxSolution s = start;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) s.rotation(r, c) = M[3 * c + r];
  s.lengths = Eigen::Vector3d(len[0], len[1], len[2]);
  s.originPx = Eigen::Vector2d(origin[0], -origin[1]);
  rotationAxisAngle(s.rotation, s.axis, s.angleDeg);
  s.angleDeg *= 180.0 / M_PI;
  return s;
}

Eigen::Vector3d rotationAxisAngleLM(const Eigen::Matrix3d& R, int* iterations) {
  if (!R.allFinite() || std::abs(R.determinant() - 1.0) > 1e-6 || !(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-6))
    throw Error(ErrorCode::InvalidArgument, "axis-angle: the matrix is not a rotation");
  // Two starts: a rotation by pi is a saddle of the residual seen from the identity.
  const double starts[2][3] = {{1e-3, 2e-3, 3e-3}, {M_PI / 2, 0.3, -0.2}};
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double bestCost = HUGE_VAL;
  int its = 0;
  for (const auto& s : starts) {
    double w[3] = {s[0], s[1], s[2]};
    ceres::Problem problem;
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<RotationResidual, 9, 3>(new RotationResidual{R}), nullptr, w);
    const SmallDenseSummary sum = solveSmallDense(problem, {100, true});
    its += sum.iterations;
    if (sum.finalCost < bestCost) {
      bestCost = sum.finalCost;
      best = Eigen::Vector3d(w[0], w[1], w[2]);
    }
    if (bestCost < 1e-20) break;
  }
  if (iterations) *iterations = its;
  return best;
}

BoxSolution fitBox(const std::map<char, Eigen::Vector2d>& corners, const BoxSolution& start) {
  if (corners.size() < 6) throw Error(ErrorCode::InvalidSketch, "a least-squares box fit needs at least 6 corners");
  CuboidParams x(start);
  double* w = x.w;
  double* len = x.len;
  double* origin = x.origin;
  ceres::Problem problem;
  for (const auto& [c, px] : corners) {
    if (!px.allFinite()) throw Error(ErrorCode::InvalidSketch, std::string("box corner ") + c + " is not a finite point");
    auto* cost = new ceres::AutoDiffCostFunction<CornerResidual, 2, 3, 3, 2>(
        new CornerResidual{boxCornerOffset(c).cast<double>(), Eigen::Vector2d(px.x(), -px.y())});
    problem.AddResidualBlock(cost, nullptr, w, len, origin);
  }
  for (int i = 0; i < 3; ++i) problem.SetParameterLowerBound(len, i, 1e-6);
  const SmallDenseSummary sum = solveSmallDense(problem);
  if (!sum.usable) throw Error(ErrorCode::NumericalFailure, "the box fit did not converge: " + sum.report);
  BoxSolution s = x.solution(start);
  s.residualPx = std::sqrt(2.0 * sum.finalCost / static_cast<double>(corners.size()));
  return s;
}

BoxSolution fitBoxFromCorners(const std::map<char, Eigen::Vector2d>& corners) {
  std::optional<BoxSolution> best;
  std::string reason = "no corner can root the box";
  for (char root : boxRoots(corners)) {
    try {
      const BoxSolution s = fitBox(corners, inferBox(corners, root).answer);
      if (!best || s.residualPx < best->residualPx) best = s;
    } catch (const Error& e) {
      reason = e.what();
    }
  }
  if (!best) throw Error(ErrorCode::InvalidSketch, reason);
  return *best;
}

} // namespace sb
