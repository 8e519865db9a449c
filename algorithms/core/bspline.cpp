#include "algorithms/core/bspline.h"

#include <algorithm>

#include <Eigen/Dense>

#include "algorithms/core/error.h"

namespace sb {

namespace {
// The four non-zero cubic basis values at t and the index of the first (Cox-de Boor, The NURBS Book A2.2).
int basis(const std::vector<double>& U, int n, double t, double N[4]) {
  const int p = 3;
  int span = p;
  if (t >= U[static_cast<std::size_t>(n)]) span = n - 1;
  else
    while (span < n - 1 && t >= U[static_cast<std::size_t>(span + 1)]) ++span;
  double left[4], right[4];
  N[0] = 1;
  for (int j = 1; j <= p; ++j) {
    left[j] = t - U[static_cast<std::size_t>(span + 1 - j)];
    right[j] = U[static_cast<std::size_t>(span + j)] - t;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      const double den = right[r + 1] + left[j - r];
      const double tmp = den > 0 ? N[r] / den : 0;
      N[r] = saved + right[r + 1] * tmp;
      saved = left[j - r] * tmp;
    }
    N[j] = saved;
  }
  return span - p;
}
} // namespace

Eigen::Vector3d CubicBSpline::evaluate(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  double N[4];
  const int first = basis(knots, static_cast<int>(control.size()), t, N);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) p += N[k] * control[static_cast<std::size_t>(first + k)];
  return p;
}

Polyline3 CubicBSpline::sample(int count) const {
  Polyline3 out;
  for (int i = 0; i < count; ++i) out.points.push_back(evaluate(count > 1 ? static_cast<double>(i) / (count - 1) : 0.0));
  return out;
}

CubicBSpline fitCubicBSpline(const Polyline3& pts, int n, double smoothing) {
  if (n < 4) throw Error(ErrorCode::InvalidArgument, "a cubic B-spline needs at least 4 control points");
  const int m = static_cast<int>(pts.size());
  std::vector<double> t(static_cast<std::size_t>(m), 0.0);
  for (int i = 1; i < m; ++i) t[static_cast<std::size_t>(i)] = t[static_cast<std::size_t>(i - 1)] + (pts.points[static_cast<std::size_t>(i)] - pts.points[static_cast<std::size_t>(i - 1)]).norm();
  if (m < 2 || !(t.back() > 0)) throw Error(ErrorCode::InvalidArgument, "a curve fit needs at least two distinct points");
  for (double& v : t) v /= t.back();

  CubicBSpline s;
  s.knots.assign(4, 0.0);
  for (int k = 1; k < n - 3; ++k) s.knots.push_back(static_cast<double>(k) / (n - 3));
  s.knots.insert(s.knots.end(), 4, 1.0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n);
  Eigen::MatrixXd P(m, 3);
  for (int i = 0; i < m; ++i) {
    double N[4];
    const int first = basis(s.knots, n, t[static_cast<std::size_t>(i)], N);
    for (int k = 0; k < 4; ++k) A(i, first + k) = N[k];
    P.row(i) = pts.points[static_cast<std::size_t>(i)].transpose();
  }
  // Second differences of the control polygon, scaled to the data term.
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(n - 2, n);
  for (int k = 0; k + 2 < n; ++k) D(k, k) = 1, D(k, k + 1) = -2, D(k, k + 2) = 1;
  const Eigen::MatrixXd AtA = A.transpose() * A;
  const double lambda = smoothing * std::max(1.0, AtA.trace() / n);
  // The ends are interpolated: clamped knots give A(0,0) = A(m-1,n-1) = 1; pin them by heavy weights.
  Eigen::MatrixXd M = AtA + lambda * D.transpose() * D;
  Eigen::MatrixXd rhs = A.transpose() * P;
  const double pin = 1e6 * std::max(1.0, AtA.maxCoeff());
  M(0, 0) += pin, rhs.row(0) += pin * P.row(0);
  M(n - 1, n - 1) += pin, rhs.row(n - 1) += pin * P.row(m - 1);
  const Eigen::MatrixXd C = M.ldlt().solve(rhs);
  if (!C.allFinite()) throw Error(ErrorCode::NumericalFailure, "the B-spline fit's normal equations are singular");
  for (int k = 0; k < n; ++k) s.control.emplace_back(C.row(k).transpose());
  return s;
}

} // namespace sb
