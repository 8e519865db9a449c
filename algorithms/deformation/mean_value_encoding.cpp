#include "algorithms/deformation/mean_value_encoding.h"

#include <cmath>

#include <Eigen/Geometry>

#include "algorithms/core/error.h"
#include "algorithms/core/sparse_spd_solver.h"
#include "algorithms/core/mesh_topology.h"
#include "algorithms/core/timer.h"

namespace sb {

using SpMat = Eigen::SparseMatrix<double>;

struct MeanValueDeformer::Impl {
  TriMesh rest;
  MeanValueParams params;
  std::vector<int> handles;
  std::vector<std::vector<int>> rings;
  std::vector<std::vector<double>> weights; // per vertex, aligned with rings
  Eigen::MatrixX3d offset;                  // (h, r, s) per vertex in (n, t, b)
  Eigen::VectorXd heights;
  std::vector<int> column;                  // vertex -> unknown, -1 when fixed (handle or no-handle component)
  std::vector<int> unknownVertex;
  SpMat M;                                  // (I - W) rows of the equations, columns = unknowns
  SpMat Mfixed;                             // (I - W) columns of the fixed vertices
  std::vector<int> equationVertex;          // vertex of each equation row
  SparseSpdSolver solver;
  mutable int iterationsRun = 0;
  mutable double lastStepShare = 0, lastEnergy = 0;
  double setupMs = 0;

  // Per-vertex frames of V: normal, tangent towards the first ring neighbour, binormal.
  void frames(const Eigen::MatrixX3d& V, Eigen::MatrixX3d& n, Eigen::MatrixX3d& t, Eigen::MatrixX3d& b) const {
    TriMesh m;
    m.V = V;
    m.F = rest.F;
    n = vertexNormals(m);
    t.resize(V.rows(), 3);
    b.resize(V.rows(), 3);
    for (Eigen::Index i = 0; i < V.rows(); ++i) {
      const Eigen::Vector3d ni = n.row(i);
      Eigen::Vector3d ti = Eigen::Vector3d::UnitX();
      if (!rings[static_cast<std::size_t>(i)].empty()) {
        const Eigen::Vector3d e = V.row(rings[static_cast<std::size_t>(i)][0]) - V.row(i);
        ti = e - e.dot(ni) * ni;
      }
      if (ti.norm() < 1e-300) ti = ni.unitOrthogonal();
      ti.normalize();
      t.row(i) = ti;
      b.row(i) = ni.cross(ti);
    }
  }
};

bool meanValueCoordinates(const std::vector<Eigen::Vector2d>& p, const Eigen::Vector2d& x, std::vector<double>& w) {
  const std::size_t k = p.size();
  std::vector<Eigen::Vector2d> d(k);
  std::vector<double> r(k), tanHalf(k);
  for (std::size_t j = 0; j < k; ++j) {
    d[j] = p[j] - x;
    r[j] = d[j].norm();
    if (r[j] < 1e-14) return false;
  }
  for (std::size_t j = 0; j < k; ++j) {
    const Eigen::Vector2d& a = d[j];
    const Eigen::Vector2d& c = d[(j + 1) % k];
    const double cross = a.x() * c.y() - a.y() * c.x();
    const double dot = a.dot(c);
    const double angle = std::atan2(cross, dot);
    if (std::abs(std::abs(angle) - M_PI) < 1e-12) return false; // x on the edge
    tanHalf[j] = std::tan(0.5 * angle);
  }
  w.assign(k, 0.0);
  double sum = 0;
  for (std::size_t j = 0; j < k; ++j) {
    w[j] = (tanHalf[(j + k - 1) % k] + tanHalf[j]) / r[j];
    sum += w[j];
  }
  if (!(std::abs(sum) > 1e-300) || !std::isfinite(sum)) return false;
  for (double& v : w) v /= sum;
  return true;
}

MeanValueDeformer::MeanValueDeformer(const TriMesh& rest, std::vector<int> handles, const MeanValueParams& params)
    : impl_(std::make_unique<Impl>()) {
  Timer timer;
  Impl& d = *impl_;
  d.rest = rest;
  d.params = params;
  d.handles = std::move(handles);
  const int nv = rest.vertexCount();
  if (rest.empty()) throw Error(ErrorCode::InvalidMesh, "mean-value encoding needs a non-empty mesh");
  if (d.handles.empty()) throw Error(ErrorCode::InvalidArgument, "mean-value deformation needs at least one handle");
  if (params.iterations < 1) throw Error(ErrorCode::InvalidArgument, "mean-value deformation needs at least one iteration");
  for (int h : d.handles)
    if (h < 0 || h >= nv) throw Error(ErrorCode::InvalidArgument, "handle vertex " + std::to_string(h) + " is out of range");

  std::vector<char> closed;
  orderedOneRings(rest, d.rings, closed);
  d.weights.resize(static_cast<std::size_t>(nv));
  Eigen::MatrixX3d n, t, b;
  d.frames(rest.V, n, t, b);
  d.offset.setZero(nv, 3);
  d.heights.setZero(nv);
  for (int i = 0; i < nv; ++i) {
    const auto& ring = d.rings[static_cast<std::size_t>(i)];
    auto& w = d.weights[static_cast<std::size_t>(i)];
    if (ring.empty()) continue;
    bool mvc = false;
    if (closed[static_cast<std::size_t>(i)] && ring.size() >= 3) {
      // Project the ring and the vertex onto the plane through the vertex, normal n_i.
      const Eigen::Vector3d vi = rest.V.row(i), ni = n.row(i), ti = t.row(i), bi = b.row(i);
      std::vector<Eigen::Vector2d> poly;
      for (int j : ring) {
        const Eigen::Vector3d e = Eigen::Vector3d(rest.V.row(j)) - vi;
        poly.emplace_back(e.dot(ti), e.dot(bi));
      }
      mvc = meanValueCoordinates(poly, Eigen::Vector2d::Zero(), w);
      // A ring that is not star-shaped around the vertex in its tangent plane
      // (thin fingers, creases) gives negative mean-value weights; the solve
      // is then ill-conditioned and grows spikes. Such vertices take the
      // mean-value weights of their 3D angles instead (below): the encoding
      // stays exact, the offset absorbs the difference.
      if (mvc)
        for (double x : w)
          if (!(x > 0)) {
            mvc = false;
            break;
          }
      (void)ni;
    }
    if (!mvc && closed[static_cast<std::size_t>(i)] && ring.size() >= 3) {
      // Floater's mean-value weights from the 3D angles at the vertex: always
      // positive and geometry-aware (uniform ones let slivers fold).
      const Eigen::Vector3d vi = rest.V.row(i);
      const std::size_t k = ring.size();
      std::vector<double> angle(k);
      bool ok = true;
      for (std::size_t j = 0; j < k; ++j) {
        const Eigen::Vector3d a = Eigen::Vector3d(rest.V.row(ring[j])) - vi, c = Eigen::Vector3d(rest.V.row(ring[(j + 1) % k])) - vi;
        if (!(a.norm() > 1e-300 && c.norm() > 1e-300)) ok = false;
        angle[j] = std::atan2(a.cross(c).norm(), a.dot(c));
      }
      double sum = 0;
      w.assign(k, 0.0);
      for (std::size_t j = 0; ok && j < k; ++j) {
        w[j] = (std::tan(0.5 * angle[(j + k - 1) % k]) + std::tan(0.5 * angle[j])) /
               (Eigen::Vector3d(rest.V.row(ring[j])) - vi).norm();
        sum += w[j];
      }
      if (ok && sum > 0 && std::isfinite(sum)) {
        for (double& x : w) x /= sum;
        mvc = true;
      }
    }
    if (!mvc) w.assign(ring.size(), 1.0 / ring.size()); // boundary or degenerate rings
    Eigen::Vector3d avg = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < ring.size(); ++k) avg += w[k] * Eigen::Vector3d(rest.V.row(ring[k]));
    const Eigen::Vector3d e = Eigen::Vector3d(rest.V.row(i)) - avg;
    d.offset.row(i) << e.dot(Eigen::Vector3d(n.row(i))), e.dot(Eigen::Vector3d(t.row(i))), e.dot(Eigen::Vector3d(b.row(i)));
    d.heights[i] = d.offset(i, 0);
    if (params.fixedHeight) d.offset.row(i) << params.fixedHeightValue, 0, 0;
  }

  // Unknowns: non-handle vertices of components that hold a handle.
  const std::vector<int> comp = vertexComponents(rest);
  std::vector<char> active(static_cast<std::size_t>(nv), 0), isHandle(static_cast<std::size_t>(nv), 0);
  for (int h : d.handles) {
    active[comp[h]] = 1;
    isHandle[h] = 1;
  }
  std::vector<char> inRegion(static_cast<std::size_t>(nv), params.regionOfInterest.empty() ? 1 : 0);
  for (int v : params.regionOfInterest) {
    if (v < 0 || v >= nv) throw Error(ErrorCode::InvalidArgument, "region vertex " + std::to_string(v) + " is out of range");
    inRegion[static_cast<std::size_t>(v)] = 1;
  }
  d.column.assign(static_cast<std::size_t>(nv), -1);
  for (int v = 0; v < nv; ++v)
    if (active[comp[v]] && inRegion[v] && !isHandle[v] && !d.rings[v].empty()) {
      d.column[v] = static_cast<int>(d.unknownVertex.size());
      d.unknownVertex.push_back(v);
    }
  // One equation v_i - sum_j w_ij v_j = c_i per vertex of an active component.
  std::vector<Eigen::Triplet<double>> tu, tf;
  for (int v = 0; v < nv; ++v) {
    if (!active[comp[v]] || d.rings[v].empty() || !inRegion[v]) continue;
    const int row = static_cast<int>(d.equationVertex.size());
    d.equationVertex.push_back(v);
    auto put = [&](int u, double value) {
      if (d.column[u] >= 0) tu.emplace_back(row, d.column[u], value);
      else tf.emplace_back(row, u, value);
    };
    put(v, 1.0);
    for (std::size_t k = 0; k < d.rings[v].size(); ++k) put(d.rings[v][k], -d.weights[v][k]);
  }
  const int rows = static_cast<int>(d.equationVertex.size());
  d.M.resize(rows, static_cast<Eigen::Index>(d.unknownVertex.size()));
  d.M.setFromTriplets(tu.begin(), tu.end());
  d.Mfixed.resize(rows, nv);
  d.Mfixed.setFromTriplets(tf.begin(), tf.end());
  if (!d.unknownVertex.empty()) {
    const SpMat A = SpMat(d.M.transpose()) * d.M;
    d.solver.compute(A);
    if (d.solver.info() != Eigen::Success)
      throw Error(ErrorCode::NumericalFailure, "mean-value deformation: the sparse Cholesky factorisation of the " +
                                                   std::to_string(d.unknownVertex.size()) + "-unknown system failed");
  }
  d.setupMs = timer.milliseconds();
}

MeanValueDeformer::~MeanValueDeformer() = default;
MeanValueDeformer::MeanValueDeformer(MeanValueDeformer&&) noexcept = default;
MeanValueDeformer& MeanValueDeformer::operator=(MeanValueDeformer&&) noexcept = default;

int MeanValueDeformer::iterationsRun() const { return impl_->iterationsRun; }
double MeanValueDeformer::lastStepShare() const { return impl_->lastStepShare; }
double MeanValueDeformer::lastEnergy() const { return impl_->lastEnergy; }
int MeanValueDeformer::unknowns() const { return static_cast<int>(impl_->unknownVertex.size()); }
double MeanValueDeformer::setupMilliseconds() const { return impl_->setupMs; }
const Eigen::VectorXd& MeanValueDeformer::heights() const { return impl_->heights; }

Eigen::MatrixX3d MeanValueDeformer::reconstruct(const Eigen::MatrixX3d& V) const {
  const Impl& d = *impl_;
  if (V.rows() != d.rest.V.rows()) throw Error(ErrorCode::InvalidArgument, "reconstruct: vertex count differs from the encoding");
  Eigen::MatrixX3d n, t, b;
  d.frames(V, n, t, b);
  Eigen::MatrixX3d out = V;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    const auto& ring = d.rings[static_cast<std::size_t>(i)];
    if (ring.empty()) continue;
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < ring.size(); ++k) acc += d.weights[static_cast<std::size_t>(i)][k] * Eigen::Vector3d(V.row(ring[k]));
    out.row(i) = acc.transpose() + d.offset(i, 0) * n.row(i) + d.offset(i, 1) * t.row(i) + d.offset(i, 2) * b.row(i);
  }
  return out;
}

Eigen::MatrixX3d MeanValueDeformer::solve(const Eigen::MatrixX3d& targets, const Eigen::MatrixX3d* initial) const {
  const Impl& d = *impl_;
  if (targets.rows() != static_cast<Eigen::Index>(d.handles.size()))
    throw Error(ErrorCode::InvalidArgument, "mean-value deformation: " + std::to_string(targets.rows()) + " targets for " +
                                                std::to_string(d.handles.size()) + " handles");
  if (!targets.allFinite()) throw Error(ErrorCode::InvalidArgument, "mean-value deformation: a handle target is not finite");
  if (initial && initial->rows() != d.rest.V.rows())
    throw Error(ErrorCode::InvalidArgument, "mean-value deformation: the initial mesh has a different vertex count");
  Eigen::MatrixX3d V = initial ? *initial : d.rest.V;
  for (std::size_t h = 0; h < d.handles.size(); ++h) V.row(d.handles[h]) = targets.row(static_cast<Eigen::Index>(h));
  d.iterationsRun = 0;
  d.lastStepShare = d.lastEnergy = 0;
  if (d.unknownVertex.empty()) return V;
  const double diag = boundingBox(d.rest).diagonal();
  // G(V) = 1/2 sum |v_i - F_i(V)|^2 over the equation vertices (eq 3.10-3.11), frames of V itself.
  auto energy = [&](const Eigen::MatrixX3d& X, Eigen::MatrixX3d& n, Eigen::MatrixX3d& t, Eigen::MatrixX3d& b) {
    d.frames(X, n, t, b);
    double g = 0;
    for (int i : d.equationVertex) {
      Eigen::RowVector3d f = d.offset(i, 0) * n.row(i) + d.offset(i, 1) * t.row(i) + d.offset(i, 2) * b.row(i);
      const auto& ring = d.rings[static_cast<std::size_t>(i)];
      for (std::size_t k = 0; k < ring.size(); ++k) f += d.weights[static_cast<std::size_t>(i)][k] * X.row(ring[k]);
      g += 0.5 * (X.row(i) - f).squaredNorm();
    }
    return g;
  };
  Eigen::MatrixX3d n, t, b;
  double g = energy(V, n, t, b);
  for (int it = 0; it < d.params.iterations; ++it) {
    // Lagged frames (those of the current V) are fixed during this linear step.
    Eigen::MatrixX3d c(d.equationVertex.size(), 3);
    for (std::size_t r = 0; r < d.equationVertex.size(); ++r) {
      const int i = d.equationVertex[r];
      c.row(static_cast<Eigen::Index>(r)) = d.offset(i, 0) * n.row(i) + d.offset(i, 1) * t.row(i) + d.offset(i, 2) * b.row(i);
    }
    const Eigen::MatrixX3d rhs = SpMat(d.M.transpose()) * (c - d.Mfixed * V);
    const Eigen::MatrixX3d x = d.solver.solve(rhs);
    if (d.solver.info() != Eigen::Success || !x.allFinite())
      throw Error(ErrorCode::NumericalFailure, "mean-value deformation: the back-substitution failed");
    // The lagged step can overshoot where frames turn fast (thin fingers grew
    // spikes): take it only as far as G decreases, halving up to 5 times.
    Eigen::MatrixX3d step(d.unknownVertex.size(), 3);
    for (std::size_t k = 0; k < d.unknownVertex.size(); ++k)
      step.row(static_cast<Eigen::Index>(k)) = x.row(static_cast<Eigen::Index>(k)) - V.row(d.unknownVertex[k]);
    double scale = 1.0;
    bool accepted = false;
    Eigen::MatrixX3d trial = V;
    for (int halving = 0; halving <= 5 && !accepted; ++halving, scale *= 0.5) {
      for (std::size_t k = 0; k < d.unknownVertex.size(); ++k)
        trial.row(d.unknownVertex[k]) = V.row(d.unknownVertex[k]) + scale * step.row(static_cast<Eigen::Index>(k));
      Eigen::MatrixX3d tn, tt, tb;
      const double gt = energy(trial, tn, tt, tb);
      if (gt <= g || it == 0) { // the first step moves off the rest mesh, whose handles jumped: always taken
        accepted = true;
        V = trial;
        g = gt;
        n = std::move(tn);
        t = std::move(tt);
        b = std::move(tb);
      }
    }
    ++d.iterationsRun;
    const double proposed = step.rowwise().norm().maxCoeff();
    const double moved = accepted ? scale * 2 * proposed : 0.0;
    // The residual: the lagged step this iteration proposed, taken or not (a
    // step refused by the line search leaves the run short of its fixed point).
    d.lastStepShare = diag > 0 ? proposed / diag : 0.0;
    if (!accepted || moved <= d.params.tolerance * diag) break;
  }
  d.lastEnergy = g;
  return V;
}

} // namespace sb
