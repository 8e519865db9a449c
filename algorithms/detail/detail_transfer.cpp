#include "algorithms/detail/detail_transfer.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"
#include "algorithms/core/surface_locator.h"
#include "algorithms/core/timer.h"
#include "algorithms/detail/exponential_map.h"

namespace sb {

int refineFaces(TriMesh& mesh, std::vector<char>& faces, double edgeLength, int maxPasses, int maxVertices,
                std::vector<std::pair<int, int>>* parents) {
  if (parents) parents->clear();
  if (static_cast<int>(faces.size()) != mesh.faceCount()) throw Error(ErrorCode::InvalidArgument, "refine: one flag per face");
  if (!(edgeLength > 0) || !std::isfinite(edgeLength)) throw Error(ErrorCode::InvalidArgument, "refine: the edge length must be positive");
  std::vector<Eigen::Vector3d> V(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v) V[v] = mesh.V.row(v).transpose();
  std::vector<Eigen::Vector3i> F(mesh.faceCount());
  for (int f = 0; f < mesh.faceCount(); ++f) F[f] = mesh.F.row(f).transpose();
  const auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  int passes = 0;
  for (; passes < maxPasses; ++passes) {
    std::map<std::pair<int, int>, int> mid; // split edges and their midpoint vertex
    for (std::size_t f = 0; f < F.size(); ++f) {
      if (!faces[f]) continue;
      for (int k = 0; k < 3; ++k) {
        const int a = F[f][k], b = F[f][(k + 1) % 3];
        if ((V[a] - V[b]).norm() > edgeLength) mid.emplace(key(a, b), -1);
      }
    }
    if (mid.empty()) break;
    if (V.size() + mid.size() > static_cast<std::size_t>(maxVertices))
      throw Error(ErrorCode::InvalidArgument, "refine: reaching edge length " + std::to_string(edgeLength) + " needs more than " +
                                                  std::to_string(maxVertices) + " vertices (" + std::to_string(V.size() + mid.size()) +
                                                  " after this pass); choose a coarser edge length or a smaller region");
    for (auto& [e, id] : mid) {
      id = static_cast<int>(V.size());
      V.push_back(0.5 * (V[e.first] + V[e.second]));
      if (parents) parents->push_back(e);
    }
    std::vector<Eigen::Vector3i> G;
    std::vector<char> gflag;
    G.reserve(F.size() * 2);
    const auto midOf = [&](int a, int b) {
      const auto it = mid.find(key(a, b));
      return it == mid.end() ? -1 : it->second;
    };
    for (std::size_t f = 0; f < F.size(); ++f) {
      const auto emit = [&](int a, int b, int c) {
        G.emplace_back(a, b, c);
        gflag.push_back(faces[f]);
      };
      int v[3] = {F[f][0], F[f][1], F[f][2]};
      int m[3] = {midOf(v[0], v[1]), midOf(v[1], v[2]), midOf(v[2], v[0])};
      const int splits = (m[0] >= 0) + (m[1] >= 0) + (m[2] >= 0);
      if (splits == 0) {
        emit(v[0], v[1], v[2]);
      } else if (splits == 3) {
        emit(v[0], m[0], m[2]);
        emit(m[0], v[1], m[1]);
        emit(m[2], m[1], v[2]);
        emit(m[0], m[1], m[2]);
      } else {
        // Rotate so that edge 0 (v0 v1) is split and, with two splits, edge 2 (v2 v0) is not.
        int r = 0;
        if (splits == 1) {
          while (m[r] < 0) ++r;
        } else {
          while (!(m[r] >= 0 && m[(r + 2) % 3] < 0)) ++r;
        }
        const int a = v[r], b = v[(r + 1) % 3], c = v[(r + 2) % 3], mab = m[r], mbc = m[(r + 1) % 3];
        if (splits == 1) {
          emit(a, mab, c);
          emit(mab, b, c);
        } else {
          emit(mab, b, mbc);
          // The quad a, mab, mbc, c by its shorter diagonal.
          if ((V[a] - V[mbc]).squaredNorm() <= (V[mab] - V[c]).squaredNorm()) {
            emit(a, mab, mbc);
            emit(a, mbc, c);
          } else {
            emit(a, mab, c);
            emit(mab, mbc, c);
          }
        }
      }
    }
    F.swap(G);
    faces.swap(gflag);
  }
  mesh.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (std::size_t v = 0; v < V.size(); ++v) mesh.V.row(static_cast<Eigen::Index>(v)) = V[v].transpose();
  mesh.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (std::size_t f = 0; f < F.size(); ++f) mesh.F.row(static_cast<Eigen::Index>(f)) = F[f].transpose();
  mesh.N.resize(0, 3);
  mesh.fields.clear(); // per-vertex fields do not survive new vertices
  return passes;
}

struct ReliefSampler::Impl {
  explicit Impl(const TriMesh& m) : locator(m) {}
  SurfaceLocator locator;
  double top = 0, base = 0;
};

ReliefSampler::ReliefSampler(const TriMesh& relief) {
  if (relief.empty()) throw Error(ErrorCode::InvalidMesh, "relief: the mesh is empty");
  box_ = boundingBox(relief);
  if (!(box_.max.x() - box_.min.x() > 0) || !(box_.max.y() - box_.min.y() > 0))
    throw Error(ErrorCode::InvalidMesh, "relief: the mesh is edge-on in the xy plane (a relief faces +z)");
  double sum = 0;
  for (int f = 0; f < relief.faceCount(); ++f)
    for (int k = 0; k < 3; ++k) sum += (relief.V.row(relief.F(f, k)) - relief.V.row(relief.F(f, (k + 1) % 3))).leftCols<2>().norm();
  spacing_ = sum / (3.0 * relief.faceCount());
  impl_ = new Impl(relief);
  // Height 0 is the level of the relief's rim (the median z of its border
  // vertices), so a relief on a ground meets the target where its disk ends;
  // the lowest vertex for a relief without a border.
  std::map<std::pair<int, int>, int> edgeUses;
  for (int f = 0; f < relief.faceCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = relief.F(f, k), b = relief.F(f, (k + 1) % 3);
      ++edgeUses[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<char> onRim(static_cast<std::size_t>(relief.vertexCount()), 0);
  for (const auto& [e, uses] : edgeUses)
    if (uses == 1) onRim[static_cast<std::size_t>(e.first)] = onRim[static_cast<std::size_t>(e.second)] = 1;
  std::vector<double> rim;
  for (int v = 0; v < relief.vertexCount(); ++v)
    if (onRim[static_cast<std::size_t>(v)]) rim.push_back(relief.V(v, 2));
  if (rim.empty()) {
    impl_->base = box_.min.z();
  } else {
    std::nth_element(rim.begin(), rim.begin() + static_cast<std::ptrdiff_t>(rim.size() / 2), rim.end());
    impl_->base = rim[rim.size() / 2];
  }
  impl_->top = box_.max.z() + 1.0 + box_.diagonal();
}

ReliefSampler::~ReliefSampler() { delete impl_; }

bool ReliefSampler::sample(double x, double y, double& height) const {
  if (x < box_.min.x() || x > box_.max.x() || y < box_.min.y() || y > box_.max.y()) return false;
  const auto hit = impl_->locator.firstHit(Eigen::Vector3d(x, y, impl_->top), Eigen::Vector3d(0, 0, -1));
  if (!hit) return false;
  height = hit->point.z() - impl_->base;
  return true;
}

DetailResult transferDetail(const TriMesh& target, const TriMesh& relief, const DetailParams& p) {
  if (target.empty()) throw Error(ErrorCode::InvalidMesh, "detail: the target mesh is empty");
  if (p.seed < 0 || p.seed >= target.vertexCount())
    throw Error(ErrorCode::InvalidArgument, "detail: seed vertex " + std::to_string(p.seed) + " is out of range (0.." + std::to_string(target.vertexCount() - 1) + ")");
  if (!(p.radius > 0) || !std::isfinite(p.radius)) throw Error(ErrorCode::InvalidArgument, "detail: the radius must be positive");
  if (!std::isfinite(p.scale) || !(p.feather >= 0 && p.feather <= 1) || p.tileSize < 0)
    throw Error(ErrorCode::InvalidArgument, "detail: scale finite, feather in [0, 1], tile size >= 0");
  if (!p.painted.empty() && static_cast<int>(p.painted.size()) != target.vertexCount())
    throw Error(ErrorCode::InvalidArgument, "detail: the painted region needs one flag per target vertex");
  const ReliefSampler sampler(relief);
  const BoundingBox& rb = sampler.bounds();
  const double rw = rb.max.x() - rb.min.x(), rh = rb.max.y() - rb.min.y();
  // Relief units per target unit: the disk of `radius` onto the relief's inscribed circle, or one tile per tileSize.
  const double s = p.tile ? rw / (p.tileSize > 0 ? p.tileSize : p.radius) : 0.5 * std::min(rw, rh) / p.radius;

  DetailResult out;
  out.mesh = target;
  out.mesh.N.resize(0, 3);
  Timer t;
  std::vector<std::pair<int, int>> parents; // of the refinement's new vertices
  {
    std::vector<char> region(target.vertexCount(), 0);
    // Edge paths overestimate distances on a coarse mesh (a diamond instead of
    // a disk): refine a margin beyond the radius so the whole mapped disk is fine.
    for (int v : geodesicRegion(target, {p.seed}, 1.5 * p.radius))
      if (p.painted.empty() || p.painted[v]) region[v] = 1;
    std::vector<char> faces(target.faceCount(), 0);
    for (int f = 0; f < target.faceCount(); ++f)
      faces[f] = region[target.F(f, 0)] || region[target.F(f, 1)] || region[target.F(f, 2)];
    const double L = p.edgeLength > 0 ? p.edgeLength : sampler.spacing() / s;
    if (p.edgeLength >= 0) out.refinePasses = refineFaces(out.mesh, faces, L, 12, p.maxVertices, &parents);
    out.addedVertices = out.mesh.vertexCount() - target.vertexCount();
  }
  out.msRefine = t.milliseconds();
  t.restart();
  std::vector<char> painted;
  if (!p.painted.empty()) { // a new vertex is painted when both ends of the edge it split are
    painted.assign(p.painted.begin(), p.painted.end());
    for (const auto& [a, b] : parents) painted.push_back(painted[a] && painted[b]);
  }
  // The map reaches past the radius (Dijkstra's edge paths overestimate, most
  // along the diagonals of a refined grid: a disk of Dijkstra radius is a
  // diamond); the disk itself is |u| <= radius, the map's own geodesic distance.
  ExpMapParams mp;
  mp.radius = 1.5 * p.radius;
  mp.seedTangent = p.tangent;
  const ExponentialMap map = discreteExponentialMap(out.mesh, p.seed, mp, painted.empty() ? nullptr : &painted);
  out.rescaled = map.rescaled;
  out.msMap = t.milliseconds();
  t.restart();
  // The directions of displacement: vertex normals, averaged over their one
  // rings inside the mapped region a few rounds. On a base mesh from a
  // boolean union the raw normals jump along rows of slivers, and a relief
  // pushed along them shows those rows as cracks.
  Eigen::MatrixX3d N = vertexNormals(out.mesh);
  if (p.normalSmoothing > 0) {
    std::vector<char> inMap(static_cast<std::size_t>(out.mesh.vertexCount()), 0);
    for (int v : map.order) inMap[static_cast<std::size_t>(v)] = 1;
    for (int round = 0; round < p.normalSmoothing; ++round) {
      Eigen::MatrixX3d sum = Eigen::MatrixX3d::Zero(N.rows(), 3);
      for (int f = 0; f < out.mesh.faceCount(); ++f)
        for (int k = 0; k < 3; ++k) {
          const int a = out.mesh.F(f, k), b = out.mesh.F(f, (k + 1) % 3);
          if (inMap[static_cast<std::size_t>(a)]) sum.row(a) += N.row(b);
          if (inMap[static_cast<std::size_t>(b)]) sum.row(b) += N.row(a);
        }
      for (int v : map.order) {
        const Eigen::RowVector3d n = N.row(v) + sum.row(v);
        if (n.norm() > 1e-12) N.row(v) = n.normalized();
      }
    }
  }
  const double c = std::cos(p.rotationDeg * M_PI / 180), sn = std::sin(p.rotationDeg * M_PI / 180);
  const double cx = 0.5 * (rb.min.x() + rb.max.x()), cy = 0.5 * (rb.min.y() + rb.max.y());
  Eigen::MatrixX3d moved = out.mesh.V;
  for (int v : map.order) {
    const double u0 = map.uv(v, 0), u1 = map.uv(v, 1);
    const double a = c * u0 - sn * u1, b = sn * u0 + c * u1;
    double x = 0, y = 0;
    if (p.tile) {
      const auto wrap = [](double value, double period) { return value - period * std::floor(value / period); };
      x = rb.min.x() + wrap(a * s, rw);
      y = rb.min.y() + wrap(b * s, rh);
    } else {
      x = cx + a * s;
      y = cy + b * s;
    }
    const double dist = std::hypot(u0, u1);
    if (dist > p.radius) continue;
    double h = 0;
    if (!sampler.sample(x, y, h)) continue;
    double fade = 1.0;
    const double rimStart = (1.0 - p.feather) * p.radius;
    if (p.feather > 0 && dist > rimStart) fade = std::max(0.0, (p.radius - dist) / (p.radius - rimStart));
    fade = fade * fade * (3 - 2 * fade); // smoothstep
    const double d = p.scale * h / s * fade;
    if (d == 0) continue;
    moved.row(v) += d * N.row(v);
    out.maxDisplacement = std::max(out.maxDisplacement, std::abs(d));
    ++out.displaced;
  }
  out.mesh.V = moved;
  out.msDisplace = t.milliseconds();
  return out;
}

const ParamSchema<DetailParams>& detailTransferSchema() {
  using P = DetailParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("detail transfer", "thesis 4.3.2.2; Schmidt et al. 2006 (discrete exponential map)");
    s.integer("Seed", "Seed vertex", +[](P& p) -> int& { return p.seed; }, 0, 2147483647, "", "target vertex at the relief's centre")
        .real("Radius", "Radius", +[](P& p) -> double& { return p.radius; }, 1e-9, 1e9, "target units",
              "geodesic radius of the region the relief covers")
        .real("Scale", "Height scale", +[](P& p) -> double& { return p.scale; }, -1e6, 1e6, "", "1: the relief's own proportions")
        .real("Rotation", "Rotation", +[](P& p) -> double& { return p.rotationDeg; }, -360, 360, "deg", "turn of the relief about the seed normal")
        .flag("Tile", "Tile", +[](P& p) -> bool& { return p.tile; }, "repeat the relief instead of one copy over the disk", "thesis Fig. 49")
        .real("TileSize", "Tile size", +[](P& p) -> double& { return p.tileSize; }, 0, 1e9, "target units",
              "relief width per tile when tiling; 0: the radius")
        .real("Feather", "Feather", +[](P& p) -> double& { return p.feather; }, 0, 1, "share of the radius",
              "the rim over which the displacement fades out")
        .real("EdgeLength", "Refinement edge", +[](P& p) -> double& { return p.edgeLength; }, -1, 1e9, "target units",
              "refinement target; 0: one relief sample spacing; negative: no refinement")
        .integer("NormalSmoothing", "Normal smoothing", +[](P& p) -> int& { return p.normalSmoothing; }, 0, 100, "rounds",
                 "one-ring averaging of the displacement normals (0: the raw vertex normals)");
    return s;
  }();
  return schema;
}


double paintedRegionRadius(const TriMesh& mesh, int seed, const std::vector<char>& painted) {
  if (seed < 0 || seed >= mesh.vertexCount()) throw Error(ErrorCode::InvalidArgument, "painted region: the centre vertex " + std::to_string(seed) + " is not on the mesh");
  if (static_cast<int>(painted.size()) != mesh.vertexCount())
    throw Error(ErrorCode::InvalidArgument, "painted region: " + std::to_string(painted.size()) + " flags for " + std::to_string(mesh.vertexCount()) + " vertices");
  const std::vector<double> d = geodesicDistances(mesh, {seed}, HUGE_VAL);
  double r = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (painted[static_cast<std::size_t>(v)] && std::isfinite(d[static_cast<std::size_t>(v)])) r = std::max(r, d[static_cast<std::size_t>(v)]);
  if (!(r > 0)) throw Error(ErrorCode::InvalidArgument, "painted region: nothing painted around its centre");
  return r;
}

} // namespace sb
