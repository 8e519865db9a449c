#include "algorithms/deformation/cage_deformation.h"

#include <cmath>

#include <Eigen/LU>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/core/timer.h"

namespace sb {

Eigen::VectorXd meanValueCoordinates(const TriMesh& cage, const Eigen::Vector3d& x) {
  const int n = cage.vertexCount();
  if (cage.faceCount() == 0) throw Error(ErrorCode::InvalidMesh, "mean value coordinates need a cage with faces");
  constexpr double eps = 1e-12;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Vector3d> u(static_cast<std::size_t>(n));
  std::vector<double> d(static_cast<std::size_t>(n));
  double scale = 0;
  for (int j = 0; j < n; ++j) scale = std::max(scale, (cage.V.row(j).transpose() - x).norm());
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d v = cage.V.row(j).transpose() - x;
    d[static_cast<std::size_t>(j)] = v.norm();
    if (d[static_cast<std::size_t>(j)] <= eps * std::max(1.0, scale)) { // x on a cage vertex
      w(j) = 1;
      return w;
    }
    u[static_cast<std::size_t>(j)] = v / d[static_cast<std::size_t>(j)];
  }
  for (int f = 0; f < cage.faceCount(); ++f) {
    const int id[3] = {cage.F(f, 0), cage.F(f, 1), cage.F(f, 2)};
    double theta[3], l[3];
    for (int i = 0; i < 3; ++i) {
      l[i] = (u[static_cast<std::size_t>(id[(i + 1) % 3])] - u[static_cast<std::size_t>(id[(i + 2) % 3])]).norm();
      theta[i] = 2.0 * std::asin(std::min(1.0, l[i] / 2.0));
    }
    const double h = 0.5 * (theta[0] + theta[1] + theta[2]);
    if (M_PI - h < 1e-10) {
      // x lies on this triangle: its 2D barycentric coordinates.
      Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
      for (int i = 0; i < 3; ++i)
        b(id[i]) = std::sin(theta[i]) * d[static_cast<std::size_t>(id[(i + 2) % 3])] * d[static_cast<std::size_t>(id[(i + 1) % 3])];
      return b / b.sum();
    }
    double c[3], s[3];
    Eigen::Matrix3d U;
    for (int i = 0; i < 3; ++i) U.col(i) = u[static_cast<std::size_t>(id[i])];
    const double sign = U.determinant() < 0 ? -1.0 : 1.0;
    bool coplanar = false;
    for (int i = 0; i < 3; ++i) {
      c[i] = 2.0 * std::sin(h) * std::sin(h - theta[i]) / (std::sin(theta[(i + 1) % 3]) * std::sin(theta[(i + 2) % 3])) - 1.0;
      s[i] = sign * std::sqrt(std::max(0.0, 1.0 - c[i] * c[i]));
      coplanar = coplanar || std::abs(s[i]) <= eps;
    }
    if (coplanar) continue; // x in the triangle's plane but outside it: no contribution
    for (int i = 0; i < 3; ++i) {
      const int ip = (i + 1) % 3, im = (i + 2) % 3;
      w(id[i]) += (theta[i] - c[ip] * theta[im] - c[im] * theta[ip]) /
                  (d[static_cast<std::size_t>(id[i])] * std::sin(theta[ip]) * s[im]);
    }
  }
  const double sum = w.sum();
  if (!(std::abs(sum) > 0) || !w.allFinite())
    throw Error(ErrorCode::NumericalFailure, "mean value coordinates: the weights do not sum to a usable value here");
  return w / sum;
}

CageDeformer::CageDeformer(const TriMesh& cage, const Eigen::MatrixX3d& points) {
  Timer t;
  const MeshReport r = validateMesh(cage);
  if (!r.closed() || !r.manifold())
    throw Error(ErrorCode::InvalidMesh, "a deformation cage must be a closed manifold triangle mesh (" +
                                            std::to_string(r.boundaryEdges) + " boundary edges)");
  W_.resize(points.rows(), cage.vertexCount());
  for (Eigen::Index i = 0; i < points.rows(); ++i) W_.row(i) = meanValueCoordinates(cage, points.row(i).transpose()).transpose();
  encodeMs_ = t.milliseconds();
}

Eigen::MatrixX3d CageDeformer::deform(const Eigen::MatrixX3d& deformedCage) const {
  if (deformedCage.rows() != W_.cols())
    throw Error(ErrorCode::InvalidArgument, "the deformed cage has " + std::to_string(deformedCage.rows()) + " vertices, the cage " +
                                                std::to_string(W_.cols()));
  return W_ * deformedCage;
}

} // namespace sb
