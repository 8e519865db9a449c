// The only translation unit that instantiates CGAL's clipping (corefinement).
#include "algorithms/boxes/sculpt.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Eigenvalues>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/core/surface_locator.h"

namespace sb {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

Mesh toSurfaceMesh(const TriMesh& m) {
  Mesh sm;
  std::vector<Mesh::Vertex_index> v;
  for (int i = 0; i < m.vertexCount(); ++i) v.push_back(sm.add_vertex({m.V(i, 0), m.V(i, 1), m.V(i, 2)}));
  for (int f = 0; f < m.faceCount(); ++f)
    if (sm.add_face(v[m.F(f, 0)], v[m.F(f, 1)], v[m.F(f, 2)]) == Mesh::null_face())
      throw Error(ErrorCode::InvalidMesh, "sculpting: face " + std::to_string(f) + " breaks the mesh's orientation");
  return sm;
}

TriMesh fromSurfaceMesh(const Mesh& sm) {
  TriMesh m;
  std::map<Mesh::Vertex_index, int> id;
  m.V.resize(static_cast<Eigen::Index>(sm.number_of_vertices()), 3);
  int k = 0;
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    m.V.row(k) << p.x(), p.y(), p.z();
    id[v] = k++;
  }
  m.F.resize(static_cast<Eigen::Index>(sm.number_of_faces()), 3);
  int f = 0;
  for (auto face : sm.faces()) {
    int c = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(face), sm)) {
      if (c < 3) m.F(f, c) = id[v];
      ++c;
    }
    if (c != 3) throw Error(ErrorCode::Internal, "sculpting: the clip produced a non-triangle face");
    ++f;
  }
  return m;
}

void requireClosed(const TriMesh& mesh, const char* what) {
  const MeshReport r = validateMesh(mesh);
  if (!r.closed() || !r.manifold())
    throw Error(ErrorCode::InvalidMesh, std::string(what) + " needs a closed manifold mesh (" + std::to_string(r.boundaryEdges) +
                                            " boundary edges)");
}
} // namespace

bool meshSelfIntersects(const TriMesh& mesh) { return PMP::does_self_intersect(toSurfaceMesh(mesh)); }

double meshVolume(const TriMesh& m) {
  double v = 0;
  for (int f = 0; f < m.faceCount(); ++f)
    v += m.V.row(m.F(f, 0)).dot(m.V.row(m.F(f, 1)).cross(m.V.row(m.F(f, 2)))) / 6.0;
  return v;
}

CutPlane cutPlaneFromStroke(const TriMesh& mesh, const Polyline2& strokePx) {
  const SurfaceLocator loc(mesh);
  const double zTop = mesh.V.col(2).maxCoeff() + 1.0;
  std::vector<Eigen::Vector3d> hits, normals; // (the face normals too, so not pickFromViewer)
  const Eigen::MatrixX3d fn = faceNormals(mesh);
  for (const auto& px : strokePx.points) {
    const auto h = loc.firstHit(Eigen::Vector3d(px.x(), -px.y(), zTop), Eigen::Vector3d(0, 0, -1));
    if (!h) continue;
    hits.push_back(h->point);
    normals.push_back(fn.row(h->face).transpose());
  }
  if (hits.size() < 2) throw Error(ErrorCode::InvalidSketch, "the cut stroke does not cross the mesh (fewer than two points on it)");
  const Eigen::Vector3d dir = hits.back() - hits.front();
  if (dir.norm() < 1e-9) throw Error(ErrorCode::InvalidSketch, "the cut stroke is too short");
  Eigen::Vector3d faceN = Eigen::Vector3d::Zero();
  for (const auto& n : normals) faceN += n;
  faceN = faceN.norm() > 1e-12 ? Eigen::Vector3d(faceN.normalized()) : Eigen::Vector3d::UnitZ();
  CutPlane p;
  p.point = 0.5 * (hits.front() + hits.back());
  p.normal = dir.cross(faceN);
  if (p.normal.norm() < 1e-12) throw Error(ErrorCode::InvalidSketch, "the cut stroke runs along the face normal");
  p.normal.normalize();
  return p;
}

namespace {
std::vector<Eigen::Vector3d> pickFromViewer(const TriMesh& mesh, const SurfaceLocator& loc, const Polyline2& strokePx) {
  const double zTop = mesh.V.col(2).maxCoeff() + 1.0;
  std::vector<Eigen::Vector3d> hits;
  for (const auto& px : strokePx.points) {
    const auto h = loc.firstHit(Eigen::Vector3d(px.x(), -px.y(), zTop), Eigen::Vector3d(0, 0, -1));
    if (h) hits.push_back(h->point);
  }
  return hits;
}
} // namespace

CutPlane cutPlaneFromTwoStrokes(const TriMesh& mesh, const Polyline2& firstPx, const Polyline2& secondPx) {
  const SurfaceLocator loc(mesh);
  std::vector<Eigen::Vector3d> pts = pickFromViewer(mesh, loc, firstPx);
  const std::size_t first = pts.size();
  const std::vector<Eigen::Vector3d> more = pickFromViewer(mesh, loc, secondPx);
  if (first < 2 || more.size() < 2) throw Error(ErrorCode::InvalidSketch, "each cut stroke must cross the mesh (two points or more on it)");
  pts.insert(pts.end(), more.begin(), more.end());
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : pts) c += p / static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - c) * (p - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  if (!(eig.eigenvalues()(1) > 1e-9 * std::max(1.0, eig.eigenvalues()(2))))
    throw Error(ErrorCode::InvalidSketch, "the two cut strokes lie on one line: they do not fix a plane");
  CutPlane p;
  p.point = c;
  p.normal = eig.eigenvectors().col(0).normalized(); // the direction of least spread
  return p;
}

TriMesh joinMeshes(const TriMesh& a, const TriMesh& b) {
  requireClosed(a, "a join");
  requireClosed(b, "a join");
  Mesh ma = toSurfaceMesh(a), mb = toSurfaceMesh(b), out;
  if (PMP::does_self_intersect(ma) || PMP::does_self_intersect(mb))
    throw Error(ErrorCode::InvalidMesh, "a join needs pieces without self-intersections");
  if (!PMP::corefine_and_compute_union(ma, mb, out))
    throw Error(ErrorCode::NumericalFailure, "the union of the two pieces is not a valid solid");
  TriMesh u = fromSurfaceMesh(out);
  const MeshReport r = validateMesh(u); // e.g. a pinched vertex where the pieces touch, split by CGAL
  if (!r.closed() || !r.manifold())
    throw Error(ErrorCode::NumericalFailure, "the union of the two pieces is not a closed manifold (" + std::to_string(r.boundaryEdges) +
                                                 " boundary edges)");
  return u;
}

TriMesh cutMesh(const TriMesh& mesh, const CutPlane& plane) {
  requireClosed(mesh, "a cut");
  Mesh sm = toSurfaceMesh(mesh);
  if (PMP::does_self_intersect(sm)) throw Error(ErrorCode::InvalidMesh, "a cut needs a mesh without self-intersections");
  const Kernel::Plane_3 pl(Kernel::Point_3(plane.point.x(), plane.point.y(), plane.point.z()),
                           Kernel::Vector_3(plane.normal.x(), plane.normal.y(), plane.normal.z()));
  if (!PMP::clip(sm, pl, CGAL::parameters::clip_volume(true)))
    throw Error(ErrorCode::NumericalFailure, "CGAL's clip failed on this mesh");
  const TriMesh out = fromSurfaceMesh(sm);
  if (out.faceCount() == 0) throw Error(ErrorCode::InvalidSketch, "the cut leaves nothing on this side of the plane");
  return out;
}

std::pair<TriMesh, TriMesh> breakMesh(const TriMesh& mesh, const CutPlane& plane) {
  CutPlane flipped = plane;
  flipped.normal = -plane.normal;
  TriMesh a = cutMesh(mesh, plane), b = cutMesh(mesh, flipped);
  return {std::move(a), std::move(b)};
}

TriMesh stretchMesh(const TriMesh& mesh, const Eigen::Vector3d& faceNormal, double factor) {
  if (!(factor > 0)) throw Error(ErrorCode::InvalidArgument, "the stretch factor must be positive");
  if (!(faceNormal.norm() > 0)) throw Error(ErrorCode::InvalidArgument, "the stretch direction is zero");
  const Eigen::Vector3d n = faceNormal.normalized();
  const Eigen::VectorXd s = mesh.V * n;
  const double s0 = s.minCoeff();
  TriMesh out = mesh;
  for (int v = 0; v < mesh.vertexCount(); ++v) out.V.row(v) += ((factor - 1.0) * (s(v) - s0)) * n.transpose();
  out.N.resize(0, 3);
  return out;
}


const ParamSchema<SculptParams>& sculptSchema() {
  using P = SculptParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("sketch sculpting", "thesis 5.3.2.2");
    s.choice("Operation", "Operation", +[](P& p) -> std::string& { return p.operation; },
             {"cut", "break", "join", "stretch", "bend", "extrude"}, "the sculpting operation (thesis 5.3.2.2)")
        .real("Factor", "Stretch factor", +[](P& p) -> double& { return p.factor; }, 0.05, 20.0, "",
              "stretch (> 1) or contract (< 1) along the stroke's direction");
    return s;
  }();
  return schema;
}
} // namespace sb
