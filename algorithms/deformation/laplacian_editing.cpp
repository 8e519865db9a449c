#include "algorithms/deformation/laplacian_editing.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "algorithms/core/error.h"
#include "algorithms/core/sparse_spd_solver.h"
#include "algorithms/core/mesh_topology.h"
#include "algorithms/core/timer.h"

namespace sb {

using SpMat = Eigen::SparseMatrix<double>;

struct LaplacianEditor::Impl {
  TriMesh mesh;
  LaplacianEditParams params;
  std::vector<int> handles;
  std::vector<int> roi;       // unknown -> vertex
  std::vector<int> column;    // vertex -> unknown, or -1 (fixed)
  std::vector<std::vector<std::pair<int, double>>> rows; // per unknown: (vertex, weight), diagonal 1
  SpMat LR, LC;               // L restricted to unknown / fixed columns (rows = unknowns)
  Eigen::MatrixX3d delta0;    // rest Laplacian coordinates per unknown
  Eigen::MatrixX3d fixedPos;  // positions of all vertices (fixed ones used)
  SparseSpdSolver solver;
  std::vector<int> handleUnknown;
  double setupMs = 0;
};

namespace {

double cotangent(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Cotangent of the angle at a in triangle (a, b, c).
  const Eigen::Vector3d u = b - a, v = c - a;
  const double s = u.cross(v).norm();
  return s > 1e-300 ? u.dot(v) / s : 0.0;
}

// The Laplacian rows of `vertices` (laplacianWeights), in their order, from the
// mesh's sorted one-rings `nb`: the editor asks for its region's rows only.
std::vector<std::vector<std::pair<int, double>>> laplacianRows(const TriMesh& mesh, LaplacianWeights weights,
                                                               const std::vector<std::vector<int>>& nb,
                                                               const std::vector<int>& vertices) {
  std::vector<std::vector<std::pair<int, double>>> rows(vertices.size());
  const auto uniform = [&](int v, std::vector<std::pair<int, double>>& row) {
    row.clear();
    for (int u : nb[v]) row.emplace_back(u, 1.0 / static_cast<double>(nb[v].size())); // nb[v] is sorted
  };
  if (weights == LaplacianWeights::Uniform) {
    for (std::size_t i = 0; i < vertices.size(); ++i) uniform(vertices[i], rows[i]);
    return rows;
  }
  // Accumulate (cot a + cot b)/2 per edge from the faces.
  std::vector<std::vector<std::pair<int, double>>> cot(static_cast<std::size_t>(mesh.vertexCount()));
  for (int f = 0; f < mesh.faceCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3), c = mesh.F(f, (k + 2) % 3);
      const double w = 0.5 * cotangent(mesh.V.row(c), mesh.V.row(a), mesh.V.row(b));
      cot[a].emplace_back(b, w);
      cot[b].emplace_back(a, w);
    }
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const int v = vertices[i];
    auto& row = rows[i];
    auto& acc = cot[static_cast<std::size_t>(v)];
    if (acc.empty()) {
      uniform(v, row);
      continue;
    }
    std::sort(acc.begin(), acc.end());
    for (const auto& e : acc) {
      if (!row.empty() && row.back().first == e.first) row.back().second += e.second;
      else row.push_back(e);
    }
    // An edge opposite two obtuse angles has a negative cotangent weight: the
    // Laplacian is then no longer an M-matrix and the solution overshoots
    // (a wrist's far side moved by 17 mm for a 1 mm handle move). Clamp
    // those weights at zero, as in the intrinsic-Delaunay-free practice of
    // Pinkall & Polthier's weights on bad meshes.
    double sum = 0;
    for (auto& [u, w] : row) {
      w = std::max(w, 0.0);
      sum += w;
    }
    if (!(sum > 1e-12)) uniform(v, row); // a row of only clamped weights has nothing left
    else
      for (auto& [u, w] : row) w /= sum;
  }
  return rows;
}

} // namespace

std::vector<std::vector<std::pair<int, double>>> laplacianWeights(const TriMesh& mesh, LaplacianWeights weights) {
  std::vector<int> all(static_cast<std::size_t>(mesh.vertexCount()));
  for (int v = 0; v < mesh.vertexCount(); ++v) all[static_cast<std::size_t>(v)] = v;
  return laplacianRows(mesh, weights, vertexNeighbours(mesh), all);
}

LaplacianEditor::LaplacianEditor(const TriMesh& mesh, std::vector<int> handles, const LaplacianEditParams& params)
    : impl_(std::make_unique<Impl>()) {
  Timer timer;
  Impl& d = *impl_;
  d.mesh = mesh;
  d.params = params;
  d.handles = std::move(handles);
  const int nv = mesh.vertexCount();
  if (mesh.empty()) throw Error(ErrorCode::InvalidMesh, "Laplacian editing needs a non-empty mesh");
  if (d.handles.empty()) throw Error(ErrorCode::InvalidArgument, "Laplacian editing needs at least one handle");
  if (!(params.handleWeight > 0)) throw Error(ErrorCode::InvalidArgument, "the handle weight must be positive");
  for (int h : d.handles)
    if (h < 0 || h >= nv) throw Error(ErrorCode::InvalidArgument, "handle vertex " + std::to_string(h) + " is out of range");

  // Region of interest.
  d.column.assign(static_cast<std::size_t>(nv), -1);
  if (params.regionOfInterest.empty()) {
    const std::vector<int> comp = vertexComponents(mesh);
    std::vector<char> withHandle(static_cast<std::size_t>(nv), 0);
    for (int h : d.handles) withHandle[comp[h]] = 1;
    for (int v = 0; v < nv; ++v)
      if (withHandle[comp[v]]) d.roi.push_back(v);
  } else {
    d.roi = params.regionOfInterest;
    std::sort(d.roi.begin(), d.roi.end());
    d.roi.erase(std::unique(d.roi.begin(), d.roi.end()), d.roi.end());
    for (int v : d.roi)
      if (v < 0 || v >= nv) throw Error(ErrorCode::InvalidArgument, "region vertex " + std::to_string(v) + " is out of range");
  }
  for (std::size_t i = 0; i < d.roi.size(); ++i) d.column[d.roi[i]] = static_cast<int>(i);
  for (int h : d.handles) {
    if (d.column[h] < 0)
      throw Error(ErrorCode::InvalidArgument, "handle vertex " + std::to_string(h) + " lies outside the region of interest");
    d.handleUnknown.push_back(d.column[h]);
  }

  // Every connected part of the region needs a handle or a fixed neighbour,
  // or the system has a translation null space (a singular factorisation).
  const auto nb = vertexNeighbours(mesh);
  {
    std::vector<int> parent(d.roi.size());
    for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
    auto find = [&](int x) {
      while (parent[static_cast<std::size_t>(x)] != x) x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      return x;
    };
    std::vector<char> anchored(d.roi.size(), 0);
    for (std::size_t i = 0; i < d.roi.size(); ++i)
      for (int u : nb[d.roi[i]]) {
        if (d.column[u] >= 0) parent[static_cast<std::size_t>(find(static_cast<int>(i)))] = find(d.column[u]);
        else anchored[i] = 1;
      }
    for (int u : d.handleUnknown) anchored[static_cast<std::size_t>(u)] = 1;
    std::vector<char> rootAnchored(d.roi.size(), 0);
    for (std::size_t i = 0; i < d.roi.size(); ++i)
      if (anchored[i]) rootAnchored[static_cast<std::size_t>(find(static_cast<int>(i)))] = 1;
    int free = 0;
    for (std::size_t i = 0; i < d.roi.size(); ++i)
      if (find(static_cast<int>(i)) == static_cast<int>(i) && !rootAnchored[i]) ++free;
    if (free > 0)
      throw Error(ErrorCode::InvalidArgument, "Laplacian editing: the region of interest is disconnected: " +
                                                  std::to_string(free) + " part(s) have neither a handle nor a fixed neighbour");
  }

  // Laplacian rows of the unknowns.
  d.rows = laplacianRows(mesh, params.weights, nb, d.roi);
  const int n = static_cast<int>(d.roi.size());
  std::vector<Eigen::Triplet<double>> tr, tc;
  for (int i = 0; i < n; ++i) {
    const auto& row = d.rows[static_cast<std::size_t>(i)];
    tr.emplace_back(i, i, 1.0);
    for (const auto& [u, w] : row) {
      if (d.column[u] >= 0) tr.emplace_back(i, d.column[u], -w);
      else tc.emplace_back(i, u, -w);
    }
  }
  d.LR.resize(n, n);
  d.LR.setFromTriplets(tr.begin(), tr.end());
  d.LC.resize(n, nv);
  d.LC.setFromTriplets(tc.begin(), tc.end());
  d.fixedPos = mesh.V;
  Eigen::MatrixX3d x0(n, 3);
  for (int i = 0; i < n; ++i) x0.row(i) = mesh.V.row(d.roi[static_cast<std::size_t>(i)]);
  d.delta0 = d.LR * x0 + d.LC * mesh.V;

  // Normal equations, factored once.
  SpMat A = SpMat(d.LR.transpose()) * d.LR;
  const double w2 = params.handleWeight * params.handleWeight;
  for (int u : d.handleUnknown) A.coeffRef(u, u) += w2;
  d.solver.compute(A);
  if (d.solver.info() != Eigen::Success)
    throw Error(ErrorCode::NumericalFailure,
                "Laplacian editing: the sparse Cholesky factorisation of the " + std::to_string(n) +
                    "-vertex system failed (a part of the region has neither a handle nor a fixed neighbour)");
  d.setupMs = timer.milliseconds();
}

LaplacianEditor::~LaplacianEditor() = default;
LaplacianEditor::LaplacianEditor(LaplacianEditor&&) noexcept = default;
LaplacianEditor& LaplacianEditor::operator=(LaplacianEditor&&) noexcept = default;

int LaplacianEditor::regionSize() const { return static_cast<int>(impl_->roi.size()); }
double LaplacianEditor::setupMilliseconds() const { return impl_->setupMs; }
const std::vector<int>& LaplacianEditor::handles() const { return impl_->handles; }

Eigen::MatrixX3d LaplacianEditor::solve(const Eigen::MatrixX3d& targets) const {
  const Impl& d = *impl_;
  if (targets.rows() != static_cast<Eigen::Index>(d.handles.size()))
    throw Error(ErrorCode::InvalidArgument, "Laplacian editing: " + std::to_string(targets.rows()) + " targets for " +
                                                std::to_string(d.handles.size()) + " handles");
  if (!targets.allFinite()) throw Error(ErrorCode::InvalidArgument, "Laplacian editing: a handle target is not finite");
  const int n = static_cast<int>(d.roi.size());
  const double w2 = d.params.handleWeight * d.params.handleWeight;
  const Eigen::MatrixX3d fixedTerm = d.LC * d.fixedPos;
  auto solveFor = [&](const Eigen::MatrixX3d& delta) {
    Eigen::MatrixX3d rhs = SpMat(d.LR.transpose()) * (delta - fixedTerm);
    for (std::size_t h = 0; h < d.handleUnknown.size(); ++h) rhs.row(d.handleUnknown[h]) += w2 * targets.row(static_cast<Eigen::Index>(h));
    Eigen::MatrixX3d x = d.solver.solve(rhs);
    if (d.solver.info() != Eigen::Success || !x.allFinite())
      throw Error(ErrorCode::NumericalFailure, "Laplacian editing: the back-substitution failed");
    return x;
  };
  Eigen::MatrixX3d x = solveFor(d.delta0);

  // Rotation-invariant variant: rotate each delta by the rotation that best
  // maps the vertex's rest one-ring onto its current one (local step), then
  // solve again with the same factorisation (global step).
  for (int it = 0; it < d.params.rotationIterations; ++it) {
    Eigen::MatrixX3d delta(n, 3);
    auto current = [&](int v) -> Eigen::Vector3d {
      const int c = d.column[v];
      return c >= 0 ? Eigen::Vector3d(x.row(c)) : Eigen::Vector3d(d.fixedPos.row(v));
    };
    for (int i = 0; i < n; ++i) {
      const int v = d.roi[static_cast<std::size_t>(i)];
      Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
      const Eigen::Vector3d pi0 = d.mesh.V.row(v), pi = x.row(i);
      for (const auto& [u, w] : d.rows[static_cast<std::size_t>(i)])
        S += w * (Eigen::Vector3d(d.mesh.V.row(u)) - pi0) * (current(u) - pi).transpose();
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d R = svd.matrixV() * svd.matrixU().transpose();
      if (R.determinant() < 0) {
        Eigen::Matrix3d Vm = svd.matrixV();
        Vm.col(2) *= -1;
        R = Vm * svd.matrixU().transpose();
      }
      delta.row(i) = (R * d.delta0.row(i).transpose()).transpose();
    }
    x = solveFor(delta);
  }
  Eigen::MatrixX3d out = d.fixedPos;
  for (int i = 0; i < n; ++i) out.row(d.roi[static_cast<std::size_t>(i)]) = x.row(i);
  return out;
}

Eigen::MatrixX3d laplacianEdit(const TriMesh& mesh, const std::vector<int>& handles, const Eigen::MatrixX3d& targets,
                               const LaplacianEditParams& params) {
  return LaplacianEditor(mesh, handles, params).solve(targets);
}

} // namespace sb
