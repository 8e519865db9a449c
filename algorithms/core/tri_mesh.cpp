#include "algorithms/core/tri_mesh.h"

#include <Eigen/Geometry>

#include "algorithms/core/error.h"

namespace sb {

void TriMesh::setField(const std::string& name, const Eigen::VectorXd& values) {
  if (values.size() != V.rows())
    throw Error(ErrorCode::InvalidArgument, "field '" + name + "' has " + std::to_string(values.size()) +
                                                " values but the mesh has " + std::to_string(V.rows()) + " vertices");
  fields[name] = values;
}

BoundingBox boundingBox(const TriMesh& mesh) {
  BoundingBox box;
  if (mesh.V.rows() == 0) return box;
  box.min = mesh.V.colwise().minCoeff().transpose();
  box.max = mesh.V.colwise().maxCoeff().transpose();
  return box;
}

void boundingSphere(const TriMesh& mesh, Eigen::Vector3d& center, double& radius) {
  center = boundingBox(mesh).center();
  radius = 0.0;
  if (mesh.V.rows() > 0) radius = (mesh.V.rowwise() - center.transpose()).rowwise().norm().maxCoeff();
}

Eigen::MatrixX3d faceNormals(const TriMesh& mesh) {
  Eigen::MatrixX3d n(mesh.F.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    Eigen::Vector3d cr = (b - a).cross(c - a);
    const double len = cr.norm();
    n.row(f) = len > 0 ? Eigen::Vector3d(cr / len) : Eigen::Vector3d::Zero();
  }
  return n;
}

Eigen::MatrixX3d vertexNormals(const TriMesh& mesh) {
  Eigen::MatrixX3d n = Eigen::MatrixX3d::Zero(mesh.V.rows(), 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const Eigen::Vector3d cr = (b - a).cross(c - a); // length = 2 * area: area weighting
    for (int k = 0; k < 3; ++k) n.row(mesh.F(f, k)) += cr;
  }
  for (Eigen::Index v = 0; v < n.rows(); ++v) {
    const double len = n.row(v).norm();
    if (len > 0) n.row(v) /= len;
  }
  return n;
}

double surfaceArea(const TriMesh& mesh) {
  double area = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

TriMesh concatenateMeshes(const std::vector<TriMesh>& meshes) {
  TriMesh all;
  all.V.resize(0, 3);
  all.F.resize(0, 3);
  for (const auto& m : meshes) {
    const int base = all.vertexCount();
    all.V.conservativeResize(base + m.vertexCount(), 3);
    all.V.bottomRows(m.vertexCount()) = m.V;
    all.F.conservativeResize(all.faceCount() + m.faceCount(), 3);
    all.F.bottomRows(m.faceCount()) = m.F.array() + base;
  }
  return all;
}

} // namespace sb
