#include "algorithms/core/surface_locator.h"

#include <vector>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include "algorithms/core/error.h"

namespace sb {

namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using TriangleIt = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point toPoint(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d toEigen(const Point& p) { return {p.x(), p.y(), p.z()}; }
} // namespace

Eigen::Vector3d barycentricInTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      const Eigen::Vector3d& c) {
  const Eigen::Vector3d e0 = b - a, e1 = c - a, d = p - a;
  const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = d.dot(e0), d21 = d.dot(e1);
  const double den = d00 * d11 - d01 * d01;
  if (!(std::abs(den) > 1e-300)) return {1, 0, 0}; // degenerate triangle: its first vertex
  double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  Eigen::Vector3d bc(1 - v - w, v, w);
  bc = bc.cwiseMax(0.0);
  const double s = bc.sum();
  return s > 0 ? Eigen::Vector3d(bc / s) : Eigen::Vector3d(1, 0, 0);
}

struct SurfaceLocator::Impl {
  const TriMesh* mesh = nullptr;
  std::vector<Triangle> triangles;
  Tree tree;

  SurfacePoint make(const Point& p, TriangleIt it, double distance) const {
    SurfacePoint sp;
    sp.face = static_cast<int>(it - triangles.cbegin());
    sp.point = toEigen(p);
    const auto f = mesh->F.row(sp.face);
    sp.barycentric = barycentricInTriangle(sp.point, mesh->V.row(f(0)).transpose(), mesh->V.row(f(1)).transpose(),
                                           mesh->V.row(f(2)).transpose());
    sp.distance = distance;
    return sp;
  }
};

SurfaceLocator::SurfaceLocator(const TriMesh& mesh) : impl_(std::make_unique<Impl>()) {
  if (mesh.faceCount() == 0) throw Error(ErrorCode::InvalidMesh, "surface queries need a mesh with faces");
  impl_->mesh = &mesh;
  impl_->triangles.reserve(mesh.faceCount());
  for (int f = 0; f < mesh.faceCount(); ++f)
    impl_->triangles.emplace_back(toPoint(mesh.V.row(mesh.F(f, 0))), toPoint(mesh.V.row(mesh.F(f, 1))),
                                  toPoint(mesh.V.row(mesh.F(f, 2))));
  impl_->tree.insert(impl_->triangles.cbegin(), impl_->triangles.cend());
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
}

SurfaceLocator::~SurfaceLocator() = default;

SurfacePoint SurfaceLocator::closest(const Eigen::Vector3d& query) const {
  const auto [p, it] = impl_->tree.closest_point_and_primitive(toPoint(query));
  return impl_->make(p, it, (toEigen(p) - query).norm());
}

std::optional<SurfacePoint> SurfaceLocator::firstHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const {
  if (!(direction.norm() > 0)) return std::nullopt;
  const Kernel::Ray_3 ray(toPoint(origin), Kernel::Vector_3(direction.x(), direction.y(), direction.z()));
  const auto hit = impl_->tree.first_intersection(ray);
  if (!hit) return std::nullopt;
  Point p;
  if (const Point* pt = boost::get<Point>(&hit->first)) p = *pt;
  else if (const Kernel::Segment_3* seg = boost::get<Kernel::Segment_3>(&hit->first)) // the ray lies in the face's plane
    p = CGAL::squared_distance(seg->source(), ray.source()) <= CGAL::squared_distance(seg->target(), ray.source())
            ? seg->source()
            : seg->target();
  else return std::nullopt;
  return impl_->make(p, hit->second, (toEigen(p) - origin).norm());
}

} // namespace sb
