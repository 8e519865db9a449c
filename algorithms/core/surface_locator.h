#pragma once
// Point and ray queries on a triangle mesh, answered by CGAL's AABB tree:
// the closest surface point of a query point (with the face and its
// barycentric coordinates, so vertex attributes can be interpolated there)
// and the first surface hit of a ray (picking a stroke onto the template,
// thesis 3.3.3). CGAL stays inside the .cpp (ARCHITECTURE.md, build speed).
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "algorithms/core/tri_mesh.h"

namespace sb {

struct SurfacePoint {
  int face = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero(); // weights of the face's three vertices, sum 1
  double distance = 0; // from the query point (closest) or the ray origin (hit)
};

class SurfaceLocator {
public:
  // Throws sb::Error (InvalidMesh) for a mesh without faces.
  explicit SurfaceLocator(const TriMesh& mesh);
  ~SurfaceLocator();
  SurfaceLocator(const SurfaceLocator&) = delete;
  SurfaceLocator& operator=(const SurfaceLocator&) = delete;

  SurfacePoint closest(const Eigen::Vector3d& query) const;
  // The first intersection of the ray origin + t * direction, t > 0; none when it misses.
  std::optional<SurfacePoint> firstHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Barycentric coordinates of p's projection onto the plane of triangle (a, b, c), clamped to the triangle.
Eigen::Vector3d barycentricInTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      const Eigen::Vector3d& c);

} // namespace sb
