#include "algorithms/contours/curvature.h"

#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "algorithms/core/error.h"

namespace sb {

namespace {

// The rotation that takes unit vector `from` to unit vector `to` (minimal angle).
Eigen::Matrix3d rotationBetween(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const double c = from.dot(to);
  if (c < -0.999999) { // opposite: half turn about any perpendicular axis
    return Eigen::AngleAxisd(M_PI, from.unitOrthogonal()).toRotationMatrix();
  }
  return Eigen::Quaterniond::FromTwoVectors(from, to).toRotationMatrix();
}

// Symmetric 2x2 tensor [e f; f g] of frame (u, v) expressed in frame (u2, v2)
// (all in one plane): II'(a, b) = II(a, b) with a, b the new axes in old coordinates.
Eigen::Vector3d transformTensor(const Eigen::Vector3d& efg, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  auto II = [&](const Eigen::Vector2d& x, const Eigen::Vector2d& y) {
    return efg[0] * x[0] * y[0] + efg[1] * (x[0] * y[1] + x[1] * y[0]) + efg[2] * x[1] * y[1];
  };
  return {II(a, a), II(a, b), II(b, b)};
}

} // namespace

double curvatureDerivative(const Eigen::Vector4d& c, const Eigen::Vector2d& x, const Eigen::Vector2d& y,
                           const Eigen::Vector2d& z) {
  return c[0] * x[0] * y[0] * z[0] + c[1] * (x[0] * y[0] * z[1] + x[0] * y[1] * z[0] + x[1] * y[0] * z[0]) +
         c[2] * (x[0] * y[1] * z[1] + x[1] * y[0] * z[1] + x[1] * y[1] * z[0]) + c[3] * x[1] * y[1] * z[1];
}

Curvatures principalCurvatures(const TriMesh& mesh) {
  if (mesh.empty()) throw Error(ErrorCode::InvalidMesh, "curvatures need a non-empty mesh");
  const int nv = mesh.vertexCount(), nf = mesh.faceCount();
  Curvatures out;
  out.normals = mesh.hasNormals() ? mesh.N : vertexNormals(mesh);
  const Eigen::MatrixX3d& N = out.normals;
  // Initial vertex frames.
  Eigen::MatrixX3d pu(nv, 3), pv(nv, 3);
  for (int v = 0; v < nv; ++v) {
    const Eigen::Vector3d n = N.row(v);
    const Eigen::Vector3d u = n.unitOrthogonal();
    pu.row(v) = u;
    pv.row(v) = n.cross(u);
  }
  // Per face: frame, second fundamental form, and the corner weights.
  std::vector<Eigen::Vector3d> ft(nf), fb(nf), fn(nf), fII(nf);
  std::vector<double> area(nf);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d p[3] = {mesh.V.row(mesh.F(f, 0)), mesh.V.row(mesh.F(f, 1)), mesh.V.row(mesh.F(f, 2))};
    const Eigen::Vector3d e[3] = {p[2] - p[1], p[0] - p[2], p[1] - p[0]};
    Eigen::Vector3d n = e[0].cross(e[1]);
    area[f] = 0.5 * n.norm();
    if (area[f] <= 0 || e[0].norm() == 0) {
      fII[f].setZero();
      ft[f] = fb[f] = fn[f] = Eigen::Vector3d::Zero();
      continue;
    }
    n.normalize();
    const Eigen::Vector3d t = e[0].normalized(), b = n.cross(t);
    ft[f] = t;
    fb[f] = b;
    fn[f] = n;
    Eigen::Matrix<double, 6, 3> A = Eigen::Matrix<double, 6, 3>::Zero();
    Eigen::Matrix<double, 6, 1> rhs;
    for (int i = 0; i < 3; ++i) {
      const int a = (i + 1) % 3, c = (i + 2) % 3; // e[i] = p[c] - p[a]
      const Eigen::Vector3d dn = N.row(mesh.F(f, c)) - N.row(mesh.F(f, a));
      const double u = e[i].dot(t), w = e[i].dot(b);
      A.row(2 * i) << u, w, 0;
      A.row(2 * i + 1) << 0, u, w;
      rhs(2 * i) = dn.dot(t);
      rhs(2 * i + 1) = dn.dot(b);
    }
    fII[f] = A.colPivHouseholderQr().solve(rhs);
  }
  // Accumulate into vertex frames.
  Eigen::MatrixX3d acc = Eigen::MatrixX3d::Zero(nv, 3);
  Eigen::VectorXd wsum = Eigen::VectorXd::Zero(nv);
  auto faceToVertex = [&](int f, int v, const Eigen::Vector3d& efg) {
    // Rotate the vertex frame into the face plane, then re-express the tensor.
    const Eigen::Matrix3d R = rotationBetween(Eigen::Vector3d(N.row(v)), fn[f]);
    const Eigen::Vector3d u = R * Eigen::Vector3d(pu.row(v)), w = R * Eigen::Vector3d(pv.row(v));
    return transformTensor(efg, {u.dot(ft[f]), u.dot(fb[f])}, {w.dot(ft[f]), w.dot(fb[f])});
  };
  for (int f = 0; f < nf; ++f) {
    if (area[f] <= 0) continue;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F(f, k);
      acc.row(v) += (area[f] / 3.0) * faceToVertex(f, v, fII[f]).transpose();
      wsum[v] += area[f] / 3.0;
    }
  }
  out.k1.resize(nv);
  out.k2.resize(nv);
  out.d1.resize(nv, 3);
  out.d2.resize(nv, 3);
  for (int v = 0; v < nv; ++v) {
    Eigen::Matrix2d II;
    if (wsum[v] > 0) II << acc(v, 0) / wsum[v], acc(v, 1) / wsum[v], acc(v, 1) / wsum[v], acc(v, 2) / wsum[v];
    else II.setZero();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(II);
    // The tensor is the derivative of the normal: convex surfaces (normals
    // spreading along the surface) have positive II with outward normals.
    const Eigen::Vector2d e1 = es.eigenvectors().col(1), e2 = es.eigenvectors().col(0);
    out.k1[v] = es.eigenvalues()[1];
    out.k2[v] = es.eigenvalues()[0];
    Eigen::Vector3d d1 = e1[0] * Eigen::Vector3d(pu.row(v)) + e1[1] * Eigen::Vector3d(pv.row(v));
    Eigen::Vector3d n = N.row(v);
    if (d1.norm() == 0) d1 = n.unitOrthogonal();
    d1.normalize();
    out.d1.row(v) = d1;
    out.d2.row(v) = n.cross(d1);
    (void)e2;
  }
  // Derivative tensor: per face, fitted to the differences of the vertex tensors along the edges.
  Eigen::MatrixX4d cacc = Eigen::MatrixX4d::Zero(nv, 4);
  for (int f = 0; f < nf; ++f) {
    if (area[f] <= 0) continue;
    Eigen::Vector3d vII[3];
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F(f, k);
      const Eigen::Matrix3d R = rotationBetween(Eigen::Vector3d(N.row(v)), fn[f]);
      const Eigen::Vector3d a = R * Eigen::Vector3d(out.d1.row(v)), b = R * Eigen::Vector3d(out.d2.row(v));
      // Principal tensor diag(k1, k2) in the face frame: axes of the face frame in (a, b) coordinates.
      const Eigen::Vector3d kk(out.k1[v], 0, out.k2[v]);
      vII[k] = transformTensor(kk, {ft[f].dot(a), ft[f].dot(b)}, {fb[f].dot(a), fb[f].dot(b)});
    }
    const Eigen::Vector3d p[3] = {mesh.V.row(mesh.F(f, 0)), mesh.V.row(mesh.F(f, 1)), mesh.V.row(mesh.F(f, 2))};
    Eigen::Matrix<double, 9, 4> A = Eigen::Matrix<double, 9, 4>::Zero();
    Eigen::Matrix<double, 9, 1> rhs;
    for (int i = 0; i < 3; ++i) {
      const int a = (i + 1) % 3, c = (i + 2) % 3;
      const Eigen::Vector3d e = p[c] - p[a];
      const double u = e.dot(ft[f]), w = e.dot(fb[f]);
      const Eigen::Vector3d d = vII[c] - vII[a];
      A.row(3 * i) << u, w, 0, 0;
      A.row(3 * i + 1) << 0, u, w, 0;
      A.row(3 * i + 2) << 0, 0, u, w;
      rhs.segment<3>(3 * i) = d;
    }
    const Eigen::Vector4d C = A.colPivHouseholderQr().solve(rhs);
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F(f, k);
      const Eigen::Matrix3d R = rotationBetween(Eigen::Vector3d(N.row(v)), fn[f]);
      const Eigen::Vector3d a = R * Eigen::Vector3d(out.d1.row(v)), b = R * Eigen::Vector3d(out.d2.row(v));
      const Eigen::Vector2d x(a.dot(ft[f]), a.dot(fb[f])), y(b.dot(ft[f]), b.dot(fb[f]));
      const Eigen::Vector4d Cv(curvatureDerivative(C, x, x, x), curvatureDerivative(C, x, x, y),
                               curvatureDerivative(C, x, y, y), curvatureDerivative(C, y, y, y));
      cacc.row(v) += (area[f] / 3.0) * Cv.transpose();
    }
  }
  out.dcurv.resize(nv, 4);
  for (int v = 0; v < nv; ++v) out.dcurv.row(v) = wsum[v] > 0 ? Eigen::RowVector4d(cacc.row(v) / wsum[v]) : Eigen::RowVector4d::Zero();
  return out;
}

} // namespace sb
