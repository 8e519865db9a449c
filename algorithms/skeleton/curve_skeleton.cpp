// The only translation unit that instantiates CGAL's mean-curvature-flow
// skeletonization (Tagliasacchi et al. 2012).
#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/skeleton/skin_weights.h"

namespace sb {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Skeleton = CGAL::Mean_curvature_flow_skeletonization<Mesh>::Skeleton;
} // namespace

Rig curveSkeletonRig(const TriMesh& mesh, const CurveSkeletonParams& params) {
  const MeshReport report = validateMesh(mesh);
  if (!report.manifold()) throw Error(ErrorCode::InvalidMesh, "curve skeleton: the mesh is not manifold; clean it first");
  if (report.boundaryLoops > 0)
    throw Error(ErrorCode::InvalidMesh, "curve skeleton: the mesh is open (" + std::to_string(report.boundaryLoops) +
                                            " boundary loops); fill its holes first");
  if (report.components != 1)
    throw Error(ErrorCode::InvalidMesh, "curve skeleton: the mesh has " + std::to_string(report.components) +
                                            " connected components; one is needed");

  Mesh sm;
  std::vector<Mesh::Vertex_index> vid(static_cast<std::size_t>(mesh.vertexCount()));
  for (int v = 0; v < mesh.vertexCount(); ++v) vid[static_cast<std::size_t>(v)] = sm.add_vertex({mesh.V(v, 0), mesh.V(v, 1), mesh.V(v, 2)});
  for (int f = 0; f < mesh.faceCount(); ++f)
    if (sm.add_face(vid[static_cast<std::size_t>(mesh.F(f, 0))], vid[static_cast<std::size_t>(mesh.F(f, 1))],
                    vid[static_cast<std::size_t>(mesh.F(f, 2))]) == Mesh::null_face())
      throw Error(ErrorCode::InvalidMesh, "curve skeleton: face " + std::to_string(f) + " breaks the mesh's orientation");
  Skeleton sk;
  try {
    CGAL::extract_mean_curvature_flow_skeleton(sm, sk);
  } catch (const std::exception& e) {
    throw Error(ErrorCode::NumericalFailure, std::string("curve skeleton: CGAL's mean-curvature flow failed: ") + e.what());
  }
  const int nodes = static_cast<int>(boost::num_vertices(sk));
  if (nodes < 2) throw Error(ErrorCode::NumericalFailure, "curve skeleton: the flow collapsed the mesh to a point");

  auto point = [&](int s) {
    const auto& p = sk[static_cast<Skeleton::vertex_descriptor>(s)].point;
    return Eigen::Vector3d(p.x(), p.y(), p.z());
  };
  std::vector<std::vector<int>> adj(static_cast<std::size_t>(nodes));
  for (auto [e, end] = boost::edges(sk); e != end; ++e) {
    const int a = static_cast<int>(boost::source(*e, sk)), b = static_cast<int>(boost::target(*e, sk));
    adj[static_cast<std::size_t>(a)].push_back(b);
    adj[static_cast<std::size_t>(b)].push_back(a);
  }

  // Key nodes (ends and junctions) cut the graph into branches.
  std::vector<char> key(static_cast<std::size_t>(nodes), 0);
  bool anyKey = false;
  for (int s = 0; s < nodes; ++s)
    if (adj[static_cast<std::size_t>(s)].size() != 2) key[static_cast<std::size_t>(s)] = 1, anyKey = true;
  if (!anyKey) key[0] = 1; // a single loop

  // Trace every branch once (as a node path from a key node to a key node).
  std::vector<std::vector<int>> branches;
  std::map<std::pair<int, int>, bool> usedEdge;
  for (int s = 0; s < nodes; ++s) {
    if (!key[static_cast<std::size_t>(s)]) continue;
    for (int first : adj[static_cast<std::size_t>(s)]) {
      if (usedEdge[{std::min(s, first), std::max(s, first)}]) continue;
      std::vector<int> path{s};
      int prev = s, cur = first;
      usedEdge[{std::min(prev, cur), std::max(prev, cur)}] = true;
      while (!key[static_cast<std::size_t>(cur)]) {
        path.push_back(cur);
        const auto& nb = adj[static_cast<std::size_t>(cur)];
        const int next = nb[0] == prev ? nb[1] : nb[0];
        prev = cur;
        cur = next;
        usedEdge[{std::min(prev, cur), std::max(prev, cur)}] = true;
      }
      path.push_back(cur);
      branches.push_back(std::move(path));
    }
  }

  // Short end branches (spurs of the flow) are pruned; their nodes join the nearest bone below.
  const Eigen::Vector3d lo = mesh.V.colwise().minCoeff(), hi = mesh.V.colwise().maxCoeff();
  const double diagonal = (hi - lo).norm();
  auto branchLength = [&](const std::vector<int>& path) {
    double len = 0;
    for (std::size_t i = 1; i < path.size(); ++i) len += (point(path[i]) - point(path[i - 1])).norm();
    return len;
  };
  if (branches.size() > 1) {
    std::vector<std::vector<int>> kept;
    for (const auto& path : branches) {
      const bool end = adj[static_cast<std::size_t>(path.front())].size() == 1 || adj[static_cast<std::size_t>(path.back())].size() == 1;
      if (!(end && branchLength(path) < params.pruneLengthRatio * diagonal)) kept.push_back(path);
    }
    if (!kept.empty()) branches.swap(kept);
  }
  // Degree within the kept branches decides what a junction is.
  std::vector<int> degree(static_cast<std::size_t>(nodes), 0);
  for (const auto& path : branches) ++degree[static_cast<std::size_t>(path.front())], ++degree[static_cast<std::size_t>(path.back())];

  // Joints: branch ends plus cuts that keep bones under the maximum length.
  const double maxLen = std::max(1e-12, params.maxBoneLengthRatio * diagonal);
  std::vector<char> joint(static_cast<std::size_t>(nodes), 0);
  for (const auto& path : branches) joint[static_cast<std::size_t>(path.front())] = joint[static_cast<std::size_t>(path.back())] = 1;
  for (const auto& path : branches) {
    std::vector<double> arc{0};
    for (std::size_t i = 1; i < path.size(); ++i) arc.push_back(arc.back() + (point(path[i]) - point(path[i - 1])).norm());
    const int parts = std::max(1, static_cast<int>(std::ceil(arc.back() / maxLen)));
    for (int k = 1; k < parts; ++k) {
      const double want = arc.back() * k / parts;
      std::size_t best = 1;
      for (std::size_t i = 1; i + 1 < path.size(); ++i)
        if (std::abs(arc[i] - want) < std::abs(arc[best] - want)) best = i;
      if (best + 1 < path.size()) joint[static_cast<std::size_t>(path[best])] = 1;
    }
  }

  // Bone edges between consecutive joints along each branch, with the nodes they cover.
  struct Edge {
    int a, b;
    std::vector<int> interior;
  };
  std::vector<Edge> edges;
  std::vector<std::vector<int>> jointEdges(static_cast<std::size_t>(nodes));
  for (const auto& path : branches) {
    std::size_t start = 0;
    for (std::size_t i = 1; i < path.size(); ++i) {
      if (!joint[static_cast<std::size_t>(path[i])]) continue;
      Edge e{path[start], path[i], {}};
      for (std::size_t k = start + 1; k < i; ++k) e.interior.push_back(path[k]);
      if (e.a != e.b || !e.interior.empty()) {
        jointEdges[static_cast<std::size_t>(e.a)].push_back(static_cast<int>(edges.size()));
        jointEdges[static_cast<std::size_t>(e.b)].push_back(static_cast<int>(edges.size()));
        edges.push_back(std::move(e));
      }
      start = i;
    }
  }
  if (edges.empty()) throw Error(ErrorCode::NumericalFailure, "curve skeleton: no bones in the skeleton");

  // Root: the junction (else any joint) nearest the mesh's centre; breadth first from there.
  const Eigen::Vector3d centre = mesh.V.colwise().mean();
  int root = -1;
  for (int pass = 0; pass < 2 && root < 0; ++pass)
    for (int s = 0; s < nodes; ++s) {
      if (!joint[static_cast<std::size_t>(s)] || jointEdges[static_cast<std::size_t>(s)].empty()) continue;
      if (pass == 0 && degree[static_cast<std::size_t>(s)] < 3) continue;
      if (root < 0 || (point(s) - centre).norm() < (point(root) - centre).norm()) root = s;
    }
  Rig rig;
  std::vector<int> boneOfEdge(edges.size(), -1), boneEndingAt(static_cast<std::size_t>(nodes), -1);
  std::vector<char> seen(static_cast<std::size_t>(nodes), 0);
  std::deque<int> queue{root};
  seen[static_cast<std::size_t>(root)] = 1;
  while (!queue.empty()) {
    const int j = queue.front();
    queue.pop_front();
    for (int ei : jointEdges[static_cast<std::size_t>(j)]) {
      if (boneOfEdge[static_cast<std::size_t>(ei)] >= 0) continue;
      Edge& e = edges[static_cast<std::size_t>(ei)];
      if (e.a != j) {
        std::swap(e.a, e.b);
        std::reverse(e.interior.begin(), e.interior.end());
      }
      Bone bone;
      bone.name = "b" + std::to_string(rig.bones.size());
      bone.parent = boneEndingAt[static_cast<std::size_t>(j)];
      bone.head = point(e.a);
      bone.tail = point(e.b);
      boneOfEdge[static_cast<std::size_t>(ei)] = static_cast<int>(rig.bones.size());
      rig.bones.push_back(bone);
      if (!seen[static_cast<std::size_t>(e.b)]) {
        seen[static_cast<std::size_t>(e.b)] = 1;
        boneEndingAt[static_cast<std::size_t>(e.b)] = boneOfEdge[static_cast<std::size_t>(ei)];
        queue.push_back(e.b);
      }
    }
  }
  // (Parts of the skeleton not reachable from the root cannot occur: the mesh is one component.)

  // Hard assignment: a node's mesh vertices go to the bone covering it; a joint's to the bone ending there.
  std::vector<int> boneOfNode(static_cast<std::size_t>(nodes), -1);
  for (std::size_t ei = 0; ei < edges.size(); ++ei) {
    const int b = boneOfEdge[ei];
    if (b < 0) continue;
    for (int s : edges[ei].interior) boneOfNode[static_cast<std::size_t>(s)] = b;
    if (boneOfNode[static_cast<std::size_t>(edges[ei].b)] < 0) boneOfNode[static_cast<std::size_t>(edges[ei].b)] = b;
  }
  if (boneOfNode[static_cast<std::size_t>(root)] < 0 && !jointEdges[static_cast<std::size_t>(root)].empty())
    boneOfNode[static_cast<std::size_t>(root)] = boneOfEdge[static_cast<std::size_t>(jointEdges[static_cast<std::size_t>(root)][0])];
  // Nodes of pruned spurs take the bone of the nearest assigned node along the skeleton.
  std::deque<int> grow;
  for (int s = 0; s < nodes; ++s)
    if (boneOfNode[static_cast<std::size_t>(s)] >= 0) grow.push_back(s);
  while (!grow.empty()) {
    const int s = grow.front();
    grow.pop_front();
    for (int t : adj[static_cast<std::size_t>(s)])
      if (boneOfNode[static_cast<std::size_t>(t)] < 0) {
        boneOfNode[static_cast<std::size_t>(t)] = boneOfNode[static_cast<std::size_t>(s)];
        grow.push_back(t);
      }
  }
  std::vector<int> boneOfVertex(static_cast<std::size_t>(mesh.vertexCount()), -1);
  for (int s = 0; s < nodes; ++s)
    for (const auto vd : sk[static_cast<Skeleton::vertex_descriptor>(s)].vertices)
      if (static_cast<int>(vd) < mesh.vertexCount()) boneOfVertex[static_cast<std::size_t>(vd)] = boneOfNode[static_cast<std::size_t>(s)];
  rig.weights = diffuseSkinWeights(mesh, boneOfVertex, static_cast<int>(rig.bones.size()), params.weightIterations);
  return rig;
}

} // namespace sb
