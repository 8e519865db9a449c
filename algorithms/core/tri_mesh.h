#pragma once
// TriMesh: the triangle mesh every algorithm takes (ARCHITECTURE.md, Data types).
// Triangles only (polygons are split at load time by cleanMesh/triangulate).
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sb {

struct BoundingBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Vector3d center() const { return 0.5 * (min + max); }
  double diagonal() const { return (max - min).norm(); }
};

struct TriMesh {
  Eigen::MatrixX3d V;  // vertex positions, one row per vertex
  Eigen::MatrixX3i F;  // triangles as 0-based vertex indices, counter-clockwise
  Eigen::MatrixX3d N;  // optional per-vertex unit normals (0 rows when absent)
  std::map<std::string, Eigen::VectorXd> fields; // named per-vertex scalars

  int vertexCount() const { return static_cast<int>(V.rows()); }
  int faceCount() const { return static_cast<int>(F.rows()); }
  bool empty() const { return V.rows() == 0 || F.rows() == 0; }
  bool hasNormals() const { return N.rows() == V.rows() && N.rows() > 0; }

  // Adds or replaces a per-vertex field; throws sb::Error when its size is not vertexCount().
  void setField(const std::string& name, const Eigen::VectorXd& values);
};

// The meshes side by side in one (vertices and faces appended, indices shifted; no fields or normals).
TriMesh concatenateMeshes(const std::vector<TriMesh>& meshes);

// Axis-aligned bounds of the vertices (all zero for an empty mesh).
BoundingBox boundingBox(const TriMesh& mesh);

// Smallest sphere centre/radius approximation used by the view spec: the box
// centre and the largest distance of a vertex from it.
void boundingSphere(const TriMesh& mesh, Eigen::Vector3d& center, double& radius);

// Area-weighted vertex normals (unit length; zero for isolated vertices).
Eigen::MatrixX3d vertexNormals(const TriMesh& mesh);

// Unit face normals (zero for zero-area faces).
Eigen::MatrixX3d faceNormals(const TriMesh& mesh);

// Total surface area.
double surfaceArea(const TriMesh& mesh);

} // namespace sb
