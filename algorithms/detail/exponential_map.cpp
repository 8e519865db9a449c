#include "algorithms/detail/exponential_map.h"

#include <cmath>
#include <limits>
#include <queue>

#include <Eigen/Geometry>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"

namespace sb {

namespace {

// The frame e1 turned by the minimal rotation taking the normal `from` to `to`, re-orthogonalised against `to`.
Eigen::Vector3d transport(const Eigen::Vector3d& e1, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  Eigen::Vector3d t = Eigen::Quaterniond::FromTwoVectors(from, to) * e1;
  t -= t.dot(to) * to;
  const double n = t.norm();
  if (n < 1e-12) { // degenerate: any tangent will do
    t = to.unitOrthogonal();
    return t;
  }
  return t / n;
}

} // namespace

ExponentialMap discreteExponentialMap(const TriMesh& mesh, int seed, const ExpMapParams& params, const std::vector<char>* region) {
  const int n = mesh.vertexCount();
  if (mesh.empty()) throw Error(ErrorCode::InvalidMesh, "exponential map: the mesh is empty");
  if (seed < 0 || seed >= n) throw Error(ErrorCode::InvalidArgument, "exponential map: seed vertex " + std::to_string(seed) + " is out of range (0.." + std::to_string(n - 1) + ")");
  if (region && static_cast<int>(region->size()) != n) throw Error(ErrorCode::InvalidArgument, "exponential map: the region needs one flag per vertex");
  if (region && !(*region)[seed]) throw Error(ErrorCode::InvalidArgument, "exponential map: the seed is outside the painted region");
  if (!std::isfinite(params.radius) || !(params.rescaleTolerance > 0))
    throw Error(ErrorCode::InvalidArgument, "exponential map: the radius must be finite and the rescale tolerance positive");

  const Eigen::MatrixX3d N = mesh.hasNormals() ? mesh.N : vertexNormals(mesh);
  const std::vector<std::vector<int>> nbr = vertexNeighbours(mesh);
  if (nbr[seed].empty()) throw Error(ErrorCode::InvalidArgument, "exponential map: the seed vertex is on no triangle");
  const auto normalOf = [&](int v) -> Eigen::Vector3d {
    const Eigen::Vector3d x = N.row(v).transpose();
    return x.allFinite() && x.norm() > 1e-12 ? Eigen::Vector3d(x.normalized()) : Eigen::Vector3d::Zero();
  };
  const auto pos = [&](int v) -> Eigen::Vector3d { return mesh.V.row(v).transpose(); };

  ExponentialMap m;
  m.seed = seed;
  m.uv = Eigen::MatrixX2d::Constant(n, 2, std::numeric_limits<double>::quiet_NaN());
  m.distance.assign(n, std::numeric_limits<double>::infinity());
  m.origin = pos(seed);
  m.normal = normalOf(seed);
  if (m.normal.isZero()) throw Error(ErrorCode::InvalidMesh, "exponential map: the seed's normal is undefined (degenerate faces around it)");
  Eigen::Vector3d t = params.seedTangent;
  if (t.isZero()) t = pos(nbr[seed].front()) - m.origin;
  t -= t.dot(m.normal) * m.normal;
  if (t.norm() < 1e-12) t = m.normal.unitOrthogonal();
  m.e1 = t.normalized();
  m.e2 = m.normal.cross(m.e1);

  std::vector<Eigen::Vector3d> e1(n, Eigen::Vector3d::Zero()), nrm(n, Eigen::Vector3d::Zero());
  std::vector<int> parent(n, -1);
  std::vector<char> frozen(n, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  m.distance[seed] = 0;
  heap.emplace(0.0, seed);
  const double radius = params.radius > 0 ? params.radius : std::numeric_limits<double>::infinity();
  while (!heap.empty()) {
    const auto [d, p] = heap.top();
    heap.pop();
    if (frozen[p] || d > m.distance[p]) continue;
    frozen[p] = 1;
    m.order.push_back(p);
    const Eigen::Vector3d xp = pos(p);
    nrm[p] = normalOf(p);
    if (p == seed) {
      e1[p] = m.e1;
      m.uv.row(p).setZero();
    } else {
      const int par = parent[p];
      if (nrm[p].isZero()) nrm[p] = nrm[par]; // a vertex on degenerate faces inherits its parent's plane
      e1[p] = transport(e1[par], nrm[par], nrm[p]);
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      double wsum = 0;
      for (int q : nbr[p]) {
        if (!frozen[q] || q == p) continue;
        const Eigen::Vector3d v = xp - pos(q);
        const double len = v.norm();
        Eigen::Vector3d vt = v - v.dot(nrm[q]) * nrm[q];
        const double lt = vt.norm();
        if (lt > 1e-15) vt *= len / lt;
        const Eigen::Vector3d e2q = nrm[q].cross(e1[q]);
        const double w = 1.0 / (len + 1e-12);
        sum += w * (m.uv.row(q).transpose() + Eigen::Vector2d(vt.dot(e1[q]), vt.dot(e2q)));
        wsum += w;
      }
      Eigen::Vector2d u = sum / wsum;
      const double r2 = u.squaredNorm(), d2 = d * d;
      if (d2 > 0 && std::abs(r2 / d2 - 1.0) > params.rescaleTolerance && r2 > 0) {
        u *= d / std::sqrt(r2);
        ++m.rescaled;
      }
      m.uv.row(p) = u.transpose();
    }
    for (int q : nbr[p]) {
      if (frozen[q] || (region && !(*region)[q])) continue;
      const double dq = d + (pos(q) - xp).norm();
      if (dq > radius || dq >= m.distance[q]) continue;
      m.distance[q] = dq;
      parent[q] = p;
      heap.emplace(dq, q);
    }
  }
  return m;
}


const ParamSchema<ExpMapOptions>& exponentialMapSchema() {
  using P = ExpMapOptions;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("discrete exponential map", "Schmidt et al. 2006; thesis 4.3.2.2");
    s.integer("Seed", "Seed vertex", +[](P& p) -> int& { return p.seed; }, 0, 2147483647, "", "the map's origin")
        .real("Radius", "Radius", +[](P& p) -> double& { return p.map.radius; }, 0, 1e9, "mesh units",
              "Dijkstra radius of the map; 0 = the seed's whole component")
        .real("RescaleTolerance", "Rescale tolerance", +[](P& p) -> double& { return p.map.rescaleTolerance; }, 0, 100, "",
              "| |u|^2 / d^2 - 1 | above which u is rescaled to the Dijkstra distance d");
    return s;
  }();
  return schema;
}
} // namespace sb
