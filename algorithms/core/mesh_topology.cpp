#include "algorithms/core/mesh_topology.h"

#include "algorithms/core/error.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <numeric>
#include <unordered_map>

namespace sb {

std::vector<std::vector<int>> vertexNeighbours(const TriMesh& mesh) {
  std::vector<std::vector<int>> nb(static_cast<std::size_t>(mesh.vertexCount()));
  for (int f = 0; f < mesh.faceCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      nb[static_cast<std::size_t>(a)].push_back(b);
      nb[static_cast<std::size_t>(b)].push_back(a);
    }
  for (auto& n : nb) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  return nb;
}

std::vector<int> vertexComponents(const TriMesh& mesh, int* count) {
  const int nv = mesh.vertexCount();
  std::vector<int> parent(static_cast<std::size_t>(nv));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int f = 0; f < mesh.faceCount(); ++f)
    for (int k = 0; k < 2; ++k) parent[find(mesh.F(f, k))] = find(mesh.F(f, k + 1));
  std::vector<int> id(static_cast<std::size_t>(nv), -1), comp(static_cast<std::size_t>(nv));
  int n = 0;
  for (int v = 0; v < nv; ++v) {
    const int r = find(v);
    if (id[r] < 0) id[r] = n++;
    comp[v] = id[r];
  }
  if (count) *count = n;
  return comp;
}

std::vector<int> geodesicRegion(const TriMesh& mesh, const std::vector<int>& seeds, double radius) {
  const std::vector<double> dist = geodesicDistances(mesh, seeds, radius);
  std::vector<int> out;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (dist[v] <= radius) out.push_back(v);
  return out;
}

std::vector<int> geodesicRegion(const TriMesh& mesh, const std::vector<int>& seeds, const std::vector<double>& radii) {
  if (seeds.size() != radii.size()) throw Error(ErrorCode::InvalidArgument, "geodesic region: one radius per seed is needed");
  const auto nb = vertexNeighbours(mesh);
  std::vector<double> slack(static_cast<std::size_t>(mesh.vertexCount()), HUGE_VAL); // d(s, v) - radius_s
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const int s = seeds[i];
    if (s < 0 || s >= mesh.vertexCount() || !(radii[i] >= 0)) continue;
    if (-radii[i] < slack[static_cast<std::size_t>(s)]) {
      slack[static_cast<std::size_t>(s)] = -radii[i];
      queue.emplace(-radii[i], s);
    }
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > slack[static_cast<std::size_t>(v)] || d > 0) continue;
    for (int u : nb[static_cast<std::size_t>(v)]) {
      const double nd = d + (mesh.V.row(u) - mesh.V.row(v)).norm();
      if (nd < slack[static_cast<std::size_t>(u)] && nd <= 0) {
        slack[static_cast<std::size_t>(u)] = nd;
        queue.emplace(nd, u);
      }
    }
  }
  std::vector<int> out;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (slack[static_cast<std::size_t>(v)] <= 0) out.push_back(v);
  return out;
}

std::vector<double> geodesicDistances(const TriMesh& mesh, const std::vector<int>& seeds, double radius) {
  const auto nb = vertexNeighbours(mesh);
  std::vector<double> dist(static_cast<std::size_t>(mesh.vertexCount()), HUGE_VAL);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int s : seeds)
    if (s >= 0 && s < mesh.vertexCount() && dist[s] > 0) {
      dist[s] = 0;
      queue.emplace(0.0, s);
    }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v] || d > radius) continue;
    for (int u : nb[v]) {
      const double nd = d + (mesh.V.row(u) - mesh.V.row(v)).norm();
      if (nd < dist[u] && nd <= radius) {
        dist[u] = nd;
        queue.emplace(nd, u);
      }
    }
  }
  return dist; // entries beyond the radius were never set: +inf
}

void orderedOneRings(const TriMesh& mesh, std::vector<std::vector<int>>& rings, std::vector<char>& closed) {
  const int nv = mesh.vertexCount();
  // For vertex v, each incident face (v, a, b) in CCW order gives the step a -> b.
  std::vector<std::vector<std::pair<int, int>>> steps(static_cast<std::size_t>(nv));
  for (int f = 0; f < mesh.faceCount(); ++f)
    for (int k = 0; k < 3; ++k)
      steps[mesh.F(f, k)].emplace_back(mesh.F(f, (k + 1) % 3), mesh.F(f, (k + 2) % 3));
  rings.assign(static_cast<std::size_t>(nv), {});
  closed.assign(static_cast<std::size_t>(nv), 0);
  const auto neighbours = vertexNeighbours(mesh);
  for (int v = 0; v < nv; ++v) {
    const auto& st = steps[v];
    std::unordered_map<int, int> next;
    bool manifold = !st.empty();
    for (const auto& [a, b] : st)
      if (!next.emplace(a, b).second) manifold = false;
    if (manifold && next.size() == st.size()) {
      std::vector<int> ring{st.front().first};
      while (ring.size() <= st.size()) {
        auto it = next.find(ring.back());
        if (it == next.end()) break;
        if (it->second == ring.front()) break;
        ring.push_back(it->second);
      }
      auto it = next.find(ring.back());
      if (ring.size() == st.size() && it != next.end() && it->second == ring.front()) {
        rings[v] = std::move(ring);
        closed[v] = 1;
        continue;
      }
    }
    rings[v] = neighbours[v];
  }
}

} // namespace sb
