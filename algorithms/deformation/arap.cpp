// The only translation unit that instantiates CGAL's ARAP (about 48 s and
// 2 GB to compile: PLATFORM.md, Machine limits).
#include "algorithms/deformation/arap.h"

#include <algorithm>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"
#include "algorithms/core/timer.h"

namespace sb {

namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Vd = Mesh::Vertex_index;
// CGAL's default solver (Eigen SparseLU). An LDLT solver cannot be used with
// CGAL 5.5: its system replaces the rows of constrained vertices by identity
// rows without eliminating their columns, so the matrix is not symmetric and
// an LDLT solve returns garbage (seen: 3.4 units of error with the handles at
// rest, on a unit sphere).
using Deform = CGAL::Surface_mesh_deformation<Mesh, CGAL::Default, CGAL::Default, CGAL::ORIGINAL_ARAP>;
} // namespace

struct ArapDeformer::Impl {
  Mesh mesh;
  std::vector<Vd> vertices;
  std::vector<int> handles;
  ArapParams params;
  std::unique_ptr<Deform> deform;
  double setupMs = 0;
  int unknowns = 0;
};

ArapDeformer::ArapDeformer(const TriMesh& m, std::vector<int> handles, const ArapParams& params)
    : impl_(std::make_unique<Impl>()) {
  Timer timer;
  Impl& d = *impl_;
  d.handles = std::move(handles);
  d.params = params;
  if (m.empty()) throw Error(ErrorCode::InvalidMesh, "ARAP needs a non-empty mesh");
  if (d.handles.empty()) throw Error(ErrorCode::InvalidArgument, "ARAP needs at least one handle");
  for (int h : d.handles)
    if (h < 0 || h >= m.vertexCount()) throw Error(ErrorCode::InvalidArgument, "handle vertex " + std::to_string(h) + " is out of range");
  for (int v = 0; v < m.vertexCount(); ++v) d.vertices.push_back(d.mesh.add_vertex(Point(m.V(v, 0), m.V(v, 1), m.V(v, 2))));
  for (int f = 0; f < m.faceCount(); ++f)
    if (d.mesh.add_face(d.vertices[m.F(f, 0)], d.vertices[m.F(f, 1)], d.vertices[m.F(f, 2)]) == Mesh::null_face())
      throw Error(ErrorCode::InvalidMesh, "ARAP: face " + std::to_string(f) + " makes the mesh non-manifold; clean it first");
  d.deform = std::make_unique<Deform>(d.mesh);
  const std::vector<int> comp = vertexComponents(m);
  std::vector<char> active(static_cast<std::size_t>(m.vertexCount()), 0);
  for (int h : d.handles) active[comp[h]] = 1;
  if (params.regionOfInterest.empty()) {
    for (int v = 0; v < m.vertexCount(); ++v)
      if (active[comp[v]]) d.deform->insert_roi_vertex(d.vertices[v]);
  } else {
    for (int v : params.regionOfInterest) {
      if (v < 0 || v >= m.vertexCount()) throw Error(ErrorCode::InvalidArgument, "region vertex " + std::to_string(v) + " is out of range");
      d.deform->insert_roi_vertex(d.vertices[v]);
    }
  }
  for (int h : d.handles) d.deform->insert_control_vertex(d.vertices[h]);
  d.unknowns = static_cast<int>(d.deform->roi_vertices().size());
  std::vector<int> controls = d.handles;
  std::sort(controls.begin(), controls.end());
  d.unknowns -= static_cast<int>(std::unique(controls.begin(), controls.end()) - controls.begin());
  if (!d.deform->preprocess())
    throw Error(ErrorCode::NumericalFailure, "ARAP: CGAL's LDLT factorisation of the deformation system failed");
  d.setupMs = timer.milliseconds();
}

ArapDeformer::~ArapDeformer() = default;
ArapDeformer::ArapDeformer(ArapDeformer&&) noexcept = default;
ArapDeformer& ArapDeformer::operator=(ArapDeformer&&) noexcept = default;
double ArapDeformer::setupMilliseconds() const { return impl_->setupMs; }
int ArapDeformer::unknowns() const { return impl_->unknowns; }

Eigen::MatrixX3d ArapDeformer::solve(const Eigen::MatrixX3d& targets) {
  Impl& d = *impl_;
  if (targets.rows() != static_cast<Eigen::Index>(d.handles.size()))
    throw Error(ErrorCode::InvalidArgument, "ARAP: " + std::to_string(targets.rows()) + " targets for " +
                                                std::to_string(d.handles.size()) + " handles");
  if (!targets.allFinite()) throw Error(ErrorCode::InvalidArgument, "ARAP: a handle target is not finite");
  for (std::size_t h = 0; h < d.handles.size(); ++h) {
    const auto t = targets.row(static_cast<Eigen::Index>(h));
    d.deform->set_target_position(d.vertices[d.handles[h]], Point(t(0), t(1), t(2)));
  }
  d.deform->deform(static_cast<unsigned int>(d.params.iterations), d.params.tolerance);
  Eigen::MatrixX3d out(static_cast<Eigen::Index>(d.vertices.size()), 3);
  for (std::size_t v = 0; v < d.vertices.size(); ++v) {
    const Point& p = d.mesh.point(d.vertices[v]);
    out.row(static_cast<Eigen::Index>(v)) << p.x(), p.y(), p.z();
  }
  if (!out.allFinite()) throw Error(ErrorCode::NumericalFailure, "ARAP produced non-finite positions");
  return out;
}

} // namespace sb
