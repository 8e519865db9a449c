#include "algorithms/core/mesh_validation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include <Eigen/Geometry>

#include "algorithms/core/error.h"

namespace sb {

namespace {

// Union-find with path halving.
struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

std::array<int, 3> sortedFace(const Eigen::Vector3i& f) {
  std::array<int, 3> s{f[0], f[1], f[2]};
  std::sort(s.begin(), s.end());
  return s;
}

struct FaceKeyHash {
  std::size_t operator()(const std::array<int, 3>& k) const {
    std::size_t h = 1469598103934665603ull;
    for (int v : k) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
};

double triangleDoubleArea(const Eigen::MatrixX3d& V, const Eigen::Vector3i& f) {
  const Eigen::Vector3d a = V.row(f[0]), b = V.row(f[1]), c = V.row(f[2]);
  return (b - a).cross(c - a).norm();
}

// Per vertex: how many separate fans its faces form (faces joined across edges at that vertex).
std::vector<int> fanCounts(int nv, const std::vector<Eigen::Vector3i>& faces, std::vector<std::vector<int>>* fanOfCorner) {
  std::vector<std::vector<int>> incident(nv);
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    for (int k = 0; k < 3; ++k) incident[faces[f][k]].push_back(f);
  std::vector<int> counts(nv, 0);
  if (fanOfCorner) fanOfCorner->assign(faces.size(), std::vector<int>(3, 0));
  for (int v = 0; v < nv; ++v) {
    const auto& inc = incident[v];
    if (inc.empty()) continue;
    DisjointSets ds(static_cast<int>(inc.size()));
    std::unordered_map<int, int> firstFaceByNeighbour; // other endpoint of an edge at v -> local face
    for (int i = 0; i < static_cast<int>(inc.size()); ++i) {
      const auto& f = faces[inc[i]];
      for (int k = 0; k < 3; ++k) {
        const int w = f[k];
        if (w == v) continue;
        auto [it, fresh] = firstFaceByNeighbour.emplace(w, i);
        if (!fresh) ds.unite(i, it->second);
      }
    }
    std::unordered_map<int, int> fanId;
    for (int i = 0; i < static_cast<int>(inc.size()); ++i) {
      const int root = ds.find(i);
      auto [it, fresh] = fanId.emplace(root, static_cast<int>(fanId.size()));
      if (fanOfCorner) {
        const auto& f = faces[inc[i]];
        for (int k = 0; k < 3; ++k)
          if (f[k] == v) (*fanOfCorner)[inc[i]][k] = it->second;
      }
    }
    counts[v] = static_cast<int>(fanId.size());
  }
  return counts;
}

} // namespace

std::vector<std::string> MeshReport::problems() const {
  std::vector<std::string> out;
  auto add = [&](int n, const char* what) {
    if (n > 0) out.push_back(std::to_string(n) + " " + what);
  };
  add(nonFiniteVertices, "vertices with NaN or infinite coordinates");
  add(outOfRangeFaces, "faces with out-of-range vertex indices");
  add(degenerateFaces, "degenerate faces (repeated vertex or zero area)");
  add(duplicateFaces, "duplicate faces");
  add(nonManifoldEdges, "non-manifold edges (shared by more than two faces)");
  add(nonManifoldVertices, "non-manifold vertices (more than one fan of faces)");
  add(isolatedVertices, "isolated vertices");
  return out;
}

MeshReport validateMesh(const TriMesh& mesh) {
  MeshReport r;
  const int nv = mesh.vertexCount();
  r.vertices = nv;
  r.faces = mesh.faceCount();
  std::vector<char> finite(nv, 1);
  for (int v = 0; v < nv; ++v)
    if (!mesh.V.row(v).allFinite()) {
      finite[v] = 0;
      ++r.nonFiniteVertices;
    }
  const BoundingBox box = boundingBox(mesh);
  const double diag = std::isfinite(box.diagonal()) ? box.diagonal() : 0.0;

  // Faces usable for topology: in range; degenerate ones are counted but kept
  // out of the edge analysis so that they do not hide real defects.
  std::vector<Eigen::Vector3i> good;
  std::vector<char> referenced(nv, 0);
  std::unordered_map<std::array<int, 3>, int, FaceKeyHash> seen;
  for (int f = 0; f < r.faces; ++f) {
    const Eigen::Vector3i face = mesh.F.row(f);
    if ((face.array() < 0).any() || (face.array() >= nv).any()) {
      ++r.outOfRangeFaces;
      continue;
    }
    for (int k = 0; k < 3; ++k) referenced[face[k]] = 1;
    const bool repeated = face[0] == face[1] || face[1] == face[2] || face[0] == face[2];
    const bool allFinite = finite[face[0]] && finite[face[1]] && finite[face[2]];
    if (repeated || (allFinite && triangleDoubleArea(mesh.V, face) <= 2e-14 * diag * diag)) {
      ++r.degenerateFaces;
      continue;
    }
    if (!seen.emplace(sortedFace(face), f).second) {
      ++r.duplicateFaces;
      continue;
    }
    good.push_back(face);
  }
  for (int v = 0; v < nv; ++v) r.isolatedVertices += referenced[v] ? 0 : 1;

  std::unordered_map<std::uint64_t, int> edgeFaces;
  edgeFaces.reserve(good.size() * 3);
  for (const auto& f : good)
    for (int k = 0; k < 3; ++k) ++edgeFaces[edgeKey(f[k], f[(k + 1) % 3])];
  DisjointSets boundary(nv);
  std::vector<char> onBoundary(nv, 0);
  for (const auto& [key, count] : edgeFaces) {
    if (count > 2) ++r.nonManifoldEdges;
    if (count == 1) {
      ++r.boundaryEdges;
      const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      boundary.unite(a, b);
      onBoundary[a] = onBoundary[b] = 1;
    }
  }
  for (int v = 0; v < nv; ++v)
    if (onBoundary[v] && boundary.find(v) == v) ++r.boundaryLoops;

  const auto fans = fanCounts(nv, good, nullptr);
  for (int v = 0; v < nv; ++v) r.nonManifoldVertices += fans[v] > 1 ? 1 : 0;

  DisjointSets comp(nv);
  std::vector<char> used(nv, 0);
  for (const auto& f : good) {
    comp.unite(f[0], f[1]);
    comp.unite(f[1], f[2]);
    used[f[0]] = used[f[1]] = used[f[2]] = 1;
  }
  for (int v = 0; v < nv; ++v)
    if (used[v] && comp.find(v) == v) ++r.components;
  return r;
}

bool CleanReport::changed() const { return !changes().empty(); }

std::vector<std::string> CleanReport::changes() const {
  std::vector<std::string> out;
  auto add = [&](int n, const std::string& what) {
    if (n > 0) out.push_back(what + ": " + std::to_string(n));
  };
  if (polygonsTriangulated > 0)
    out.push_back("polygons triangulated: " + std::to_string(polygonsTriangulated) + " (into " +
                  std::to_string(trianglesFromPolygons) + " triangles)");
  add(nonFiniteVerticesRemoved, "vertices with NaN/inf coordinates removed");
  add(invalidFacesRemoved, "faces with out-of-range indices or < 3 corners removed");
  add(mergedVertices, "duplicate vertices merged");
  add(degenerateFacesRemoved, "degenerate faces removed");
  add(duplicateFacesRemoved, "duplicate faces removed");
  add(nonManifoldFacesRemoved, "faces on non-manifold edges removed");
  add(nonManifoldVerticesSplit, "non-manifold vertices split");
  add(unreferencedVerticesRemoved, "unreferenced vertices removed");
  return out;
}

std::vector<Eigen::Vector3i> triangulatePolygon(const std::vector<Eigen::Vector3d>& poly) {
  const int n = static_cast<int>(poly.size());
  std::vector<Eigen::Vector3i> tris;
  if (n < 3) return tris;
  if (n == 3) return {Eigen::Vector3i(0, 1, 2)};
  // Newell normal -> 2D coordinates in the polygon's plane.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % n];
    normal += Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                              (a.x() - b.x()) * (a.y() + b.y()));
  }
  auto fan = [&] {
    std::vector<Eigen::Vector3i> f;
    for (int i = 1; i + 1 < n; ++i) f.emplace_back(0, i, i + 1);
    return f;
  };
  if (normal.norm() == 0) return fan();
  normal.normalize();
  const Eigen::Vector3d u = normal.unitOrthogonal(), w = normal.cross(u);
  std::vector<Eigen::Vector2d> p(n);
  for (int i = 0; i < n; ++i) p[i] = {poly[i].dot(u), poly[i].dot(w)};
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  int guard = 0;
  while (idx.size() > 3 && guard < n * n) {
    ++guard;
    bool clipped = false;
    const int m = static_cast<int>(idx.size());
    for (int i = 0; i < m; ++i) {
      const int a = idx[(i + m - 1) % m], b = idx[i], c = idx[(i + 1) % m];
      if (cross(p[a], p[b], p[c]) <= 0) continue; // reflex or flat corner (polygon is CCW about normal)
      bool inside = false;
      for (int k : idx) {
        if (k == a || k == b || k == c) continue;
        if (cross(p[a], p[b], p[k]) >= 0 && cross(p[b], p[c], p[k]) >= 0 && cross(p[c], p[a], p[k]) >= 0) {
          inside = true;
          break;
        }
      }
      if (inside) continue;
      tris.emplace_back(a, b, c);
      idx.erase(idx.begin() + i);
      clipped = true;
      break;
    }
    if (!clipped) return fan(); // self-intersecting or numerically flat: fall back
  }
  if (idx.size() == 3) tris.emplace_back(idx[0], idx[1], idx[2]);
  return tris;
}

TriMesh triangulate(const PolygonSoup& soup, int* polygonsSplit) {
  const int nv = static_cast<int>(soup.points.size());
  TriMesh mesh;
  mesh.V.resize(nv, 3);
  for (int v = 0; v < nv; ++v) {
    if (!soup.points[v].allFinite())
      throw Error(ErrorCode::InvalidMesh, "vertex " + std::to_string(v) + " has a NaN or infinite coordinate");
    mesh.V.row(v) = soup.points[v];
  }
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(soup.polygons.size());
  int split = 0;
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    const auto& poly = soup.polygons[f];
    for (int i : poly)
      if (i < 0 || i >= nv)
        throw Error(ErrorCode::InvalidMesh, "face " + std::to_string(f) + " uses vertex " + std::to_string(i) +
                                                " but there are only " + std::to_string(nv) + " vertices");
    if (poly.size() < 3)
      throw Error(ErrorCode::InvalidMesh, "face " + std::to_string(f) + " has fewer than 3 corners");
    if (poly.size() == 3) {
      tris.emplace_back(poly[0], poly[1], poly[2]);
      continue;
    }
    ++split;
    std::vector<Eigen::Vector3d> pts;
    for (int i : poly) pts.push_back(soup.points[i]);
    for (const auto& t : triangulatePolygon(pts)) tris.emplace_back(poly[t[0]], poly[t[1]], poly[t[2]]);
  }
  mesh.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t i = 0; i < tris.size(); ++i) mesh.F.row(static_cast<Eigen::Index>(i)) = tris[i];
  if (polygonsSplit) *polygonsSplit = split;
  return mesh;
}

namespace {

// The shared core of both cleanMesh overloads. `source` maps every output
// vertex to the input vertex whose attributes it carries.
CleanResult cleanImpl(const std::vector<Eigen::Vector3d>& points, const std::vector<std::vector<int>>& polygons,
                      const CleanParams& params, std::vector<int>& source) {
  if (!(params.mergeTolerance >= 0) || !(params.degenerateAreaTolerance >= 0))
    throw Error(ErrorCode::InvalidArgument, "clean tolerances must be non-negative");
  CleanResult out;
  CleanReport& rep = out.report;
  const int nv = static_cast<int>(points.size());

  // 1. Non-finite vertices; faces touching them or out of range go.
  std::vector<char> finite(nv);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = Eigen::Vector3d::Constant(-HUGE_VAL);
  for (int v = 0; v < nv; ++v) {
    finite[v] = points[v].allFinite();
    if (!finite[v]) {
      ++rep.nonFiniteVerticesRemoved;
      continue;
    }
    lo = lo.cwiseMin(points[v]);
    hi = hi.cwiseMax(points[v]);
  }
  const double diag = (hi - lo).allFinite() ? (hi - lo).norm() : 0.0;
  std::vector<std::vector<int>> faces;
  faces.reserve(polygons.size());
  for (const auto& poly : polygons) {
    bool ok = poly.size() >= 3;
    for (int i : poly) ok = ok && i >= 0 && i < nv && finite[i];
    if (!ok) {
      const bool rangeOk = std::all_of(poly.begin(), poly.end(), [&](int i) { return i >= 0 && i < nv; });
      if (poly.size() < 3 || !rangeOk) ++rep.invalidFacesRemoved; // NaN-touching faces go with their vertices
      continue;
    }
    faces.push_back(poly);
  }

  // 2. Merge duplicate vertices (grid hashing; exact when the tolerance is 0).
  std::vector<int> rep_of(nv, -1);
  {
    const double tol = params.mergeTolerance * diag;
    if (tol > 0) {
      struct CellHash {
        std::size_t operator()(const std::array<long long, 3>& c) const {
          return static_cast<std::size_t>(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
        }
      };
      std::unordered_map<std::array<long long, 3>, std::vector<int>, CellHash> grid;
      for (int v = 0; v < nv; ++v) {
        if (!finite[v]) continue;
        const std::array<long long, 3> c{static_cast<long long>(std::floor(points[v].x() / tol)),
                                         static_cast<long long>(std::floor(points[v].y() / tol)),
                                         static_cast<long long>(std::floor(points[v].z() / tol))};
        int found = -1;
        for (long long dx = -1; dx <= 1 && found < 0; ++dx)
          for (long long dy = -1; dy <= 1 && found < 0; ++dy)
            for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
              auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
              if (it == grid.end()) continue;
              for (int w : it->second)
                if ((points[w] - points[v]).norm() <= tol) {
                  found = w;
                  break;
                }
            }
        rep_of[v] = found >= 0 ? found : v;
        if (found < 0) grid[c].push_back(v);
      }
    } else {
      struct PointHash {
        std::size_t operator()(const Eigen::Vector3d& p) const {
          std::hash<double> h;
          return h(p.x()) ^ (h(p.y()) * 31) ^ (h(p.z()) * 131);
        }
      };
      struct PointEq {
        bool operator()(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const { return a == b; }
      };
      std::unordered_map<Eigen::Vector3d, int, PointHash, PointEq> exact;
      for (int v = 0; v < nv; ++v)
        if (finite[v]) rep_of[v] = exact.emplace(points[v], v).first->second;
    }
  }
  // Merging counts only vertices that faces actually used (a later pass removes unused ones).
  {
    std::vector<char> used(nv, 0);
    for (const auto& f : faces)
      for (int i : f) used[i] = 1;
    for (int v = 0; v < nv; ++v)
      if (used[v] && rep_of[v] != v) ++rep.mergedVertices;
  }

  // 3. Triangulate (after remapping; corners that merged into one collapse).
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(faces.size());
  for (auto poly : faces) {
    for (int& i : poly) i = rep_of[i];
    std::vector<int> ring;
    for (std::size_t k = 0; k < poly.size(); ++k)
      if (ring.empty() || ring.back() != poly[k]) ring.push_back(poly[k]);
    while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    if (ring.size() < 3) {
      ++rep.degenerateFacesRemoved;
      continue;
    }
    if (ring.size() == 3) {
      tris.emplace_back(ring[0], ring[1], ring[2]);
      continue;
    }
    ++rep.polygonsTriangulated;
    std::vector<Eigen::Vector3d> pts;
    for (int i : ring) pts.push_back(points[i]);
    for (const auto& t : triangulatePolygon(pts)) {
      tris.emplace_back(ring[t[0]], ring[t[1]], ring[t[2]]);
      ++rep.trianglesFromPolygons;
    }
  }

  // 4-5. Degenerate and duplicate triangles.
  std::vector<Eigen::Vector3i> kept;
  kept.reserve(tris.size());
  std::unordered_map<std::array<int, 3>, int, FaceKeyHash> seen;
  for (const auto& t : tris) {
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    double area2 = 0;
    if (!repeated) area2 = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]).norm();
    if (repeated || area2 <= 2 * params.degenerateAreaTolerance * diag * diag) {
      ++rep.degenerateFacesRemoved;
      continue;
    }
    if (!seen.emplace(sortedFace(t), 0).second) {
      ++rep.duplicateFacesRemoved;
      continue;
    }
    kept.push_back(t);
  }

  // 6. Non-manifold edges: keep the first two faces of each edge.
  if (params.removeNonManifoldFaces) {
    std::unordered_map<std::uint64_t, int> count;
    std::vector<Eigen::Vector3i> manifold;
    manifold.reserve(kept.size());
    for (const auto& t : kept) {
      bool over = false;
      for (int k = 0; k < 3; ++k) over = over || count[edgeKey(t[k], t[(k + 1) % 3])] >= 2;
      if (over) {
        ++rep.nonManifoldFacesRemoved;
        continue;
      }
      for (int k = 0; k < 3; ++k) ++count[edgeKey(t[k], t[(k + 1) % 3])];
      manifold.push_back(t);
    }
    kept.swap(manifold);
  }

  // 7. Non-manifold vertices: every fan after the first gets its own copy.
  source.assign(nv, 0);
  std::iota(source.begin(), source.end(), 0);
  std::vector<Eigen::Vector3d> pts(points.begin(), points.end());
  if (params.splitNonManifoldVertices) {
    std::vector<std::vector<int>> fanOfCorner;
    const auto fans = fanCounts(nv, kept, &fanOfCorner);
    std::vector<std::vector<int>> copies(nv);
    for (int v = 0; v < nv; ++v)
      if (fans[v] > 1) {
        ++rep.nonManifoldVerticesSplit;
        copies[v].push_back(v);
        for (int k = 1; k < fans[v]; ++k) {
          copies[v].push_back(static_cast<int>(pts.size()));
          pts.push_back(points[v]);
          source.push_back(v);
        }
      }
    for (std::size_t f = 0; f < kept.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int v = kept[f][k];
        if (!copies[v].empty()) kept[f][k] = copies[v][fanOfCorner[f][k]];
      }
  }

  // 8. Compact: drop vertices no face uses.
  const int np = static_cast<int>(pts.size());
  std::vector<int> newIndex(np, -1);
  std::vector<char> used(np, 0);
  for (const auto& t : kept)
    for (int k = 0; k < 3; ++k) used[t[k]] = 1;
  std::vector<int> order;
  for (int v = 0; v < np; ++v) {
    if (used[v] || (!params.removeUnreferencedVertices && v < nv && finite[v] && rep_of[v] == v)) {
      newIndex[v] = static_cast<int>(order.size());
      order.push_back(v);
    }
  }
  // Merged-away and NaN vertices are not "unreferenced" removals; count the rest.
  for (int v = 0; v < nv; ++v)
    if (newIndex[v] < 0 && finite[v] && rep_of[v] == v) ++rep.unreferencedVerticesRemoved;
  out.mesh.V.resize(static_cast<Eigen::Index>(order.size()), 3);
  std::vector<int> finalSource(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    out.mesh.V.row(static_cast<Eigen::Index>(i)) = pts[order[i]];
    finalSource[i] = source[order[i]];
  }
  out.mesh.F.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t f = 0; f < kept.size(); ++f)
    for (int k = 0; k < 3; ++k) out.mesh.F(static_cast<Eigen::Index>(f), k) = newIndex[kept[f][k]];
  source.swap(finalSource);
  return out;
}

} // namespace

CleanResult cleanMesh(const PolygonSoup& soup, const CleanParams& params) {
  std::vector<int> source;
  return cleanImpl(soup.points, soup.polygons, params, source);
}

CleanResult cleanMesh(const TriMesh& mesh, const CleanParams& params) {
  std::vector<Eigen::Vector3d> points(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v) points[v] = mesh.V.row(v);
  std::vector<std::vector<int>> polys(mesh.faceCount());
  for (int f = 0; f < mesh.faceCount(); ++f) polys[f] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
  std::vector<int> source;
  CleanResult r = cleanImpl(points, polys, params, source);
  const Eigen::Index n = r.mesh.V.rows();
  if (mesh.hasNormals()) {
    r.mesh.N.resize(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) r.mesh.N.row(i) = mesh.N.row(source[i]);
  }
  for (const auto& [name, values] : mesh.fields) {
    Eigen::VectorXd f(n);
    for (Eigen::Index i = 0; i < n; ++i) f[i] = values[source[i]];
    r.mesh.fields[name] = f;
  }
  return r;
}

const ParamSchema<CleanParams>& cleanSchema() {
  using P = CleanParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("mesh clean", "docs/bad-input.md");
    s.real("MergeTolerance", "Merge tolerance", +[](P& p) -> double& { return p.mergeTolerance; }, 0.0, 0.1,
           "fraction of bbox diagonal", "vertices closer than this merge; 0 merges exact duplicates only")
        .real("DegenerateAreaTolerance", "Degenerate area", +[](P& p) -> double& { return p.degenerateAreaTolerance; }, 0.0, 1e-2,
              "fraction of diagonal^2", "triangles with a smaller area count as degenerate and are dropped")
        .flag("RemoveNonManifoldFaces", "Remove non-manifold faces", +[](P& p) -> bool& { return p.removeNonManifoldFaces; },
              "drop the third and later faces of an edge shared by more than two")
        .flag("SplitNonManifoldVertices", "Split non-manifold vertices", +[](P& p) -> bool& { return p.splitNonManifoldVertices; },
              "give each extra fan of faces around a vertex its own copy of the vertex")
        .flag("RemoveUnreferencedVertices", "Remove unused vertices", +[](P& p) -> bool& { return p.removeUnreferencedVertices; },
              "drop vertices that no face uses");
    return s;
  }();
  return schema;
}

} // namespace sb
