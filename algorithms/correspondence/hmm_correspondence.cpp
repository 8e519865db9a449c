#include "algorithms/correspondence/hmm_correspondence.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

#include <Eigen/Geometry>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"

namespace sb {

namespace {
// Edge-path distances from `source` to the band vertices within `radius`
// (Dijkstra over the whole mesh, not only the band: "along the mesh").
void bandNeighbours(const TriMesh& mesh, const std::vector<std::vector<int>>& adjacency, const std::vector<int>& state, int source,
                    double radius, std::vector<double>& dist, std::vector<int>& touched,
                    std::vector<std::pair<int, double>>& out) {
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[static_cast<std::size_t>(source)] = 0;
  touched.push_back(source);
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[static_cast<std::size_t>(v)]) continue;
    if (state[static_cast<std::size_t>(v)] >= 0) out.emplace_back(state[static_cast<std::size_t>(v)], d);
    for (int w : adjacency[static_cast<std::size_t>(v)]) {
      const double nd = d + (mesh.V.row(v) - mesh.V.row(w)).norm();
      if (nd > radius || nd >= dist[static_cast<std::size_t>(w)]) continue;
      if (dist[static_cast<std::size_t>(w)] == HUGE_VAL) touched.push_back(w);
      dist[static_cast<std::size_t>(w)] = nd;
      queue.push({nd, w});
    }
  }
  for (int v : touched) dist[static_cast<std::size_t>(v)] = HUGE_VAL;
  touched.clear();
}
} // namespace

Handles hmmCorrespondence(const TriMesh& mesh, const Camera& camera, const Polyline2& sketch, const HmmCorrespondenceParams& p,
                          HmmMatch* match) {
  const int m = static_cast<int>(sketch.points.size());
  if (m < 2) throw Error(ErrorCode::InvalidSketch, "the sketched curve has fewer than two points");
  OccludingContourParams op;
  op.bandThreshold = p.bandThreshold;
  const OccludingContours oc = occludingContours(mesh, camera, op);
  const std::vector<int>& band = oc.bandVertices;
  if (band.empty()) throw Error(ErrorCode::InvalidSketch, "the template has no contour vertices in this view");
  const int B = static_cast<int>(band.size());
  const Eigen::MatrixX3d N = mesh.hasNormals() ? mesh.N : vertexNormals(mesh);

  // States in the image, with the 2D direction of their normal.
  const double diag = boundingBox(mesh).diagonal();
  const double normalStep = 1e-3 * diag;
  std::vector<Eigen::Vector2d> px(static_cast<std::size_t>(B)), pn(static_cast<std::size_t>(B));
  std::vector<double> depth(static_cast<std::size_t>(B));
  for (int c = 0; c < B; ++c) {
    const Eigen::Vector3d v = mesh.V.row(band[static_cast<std::size_t>(c)]);
    px[static_cast<std::size_t>(c)] = camera.project(v, &depth[static_cast<std::size_t>(c)]);
    const Eigen::Vector2d tip = camera.project(v + normalStep * Eigen::Vector3d(N.row(band[static_cast<std::size_t>(c)]))) -
                                px[static_cast<std::size_t>(c)];
    pn[static_cast<std::size_t>(c)] = tip.norm() > 0 ? tip.normalized() : Eigen::Vector2d::Zero();
  }

  // The image's scale at the band (px per world unit, measured across the view).
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int v : band) centre += mesh.V.row(v).transpose();
  centre /= B;
  const Eigen::Vector3d viewDir = (camera.focalPoint - camera.position).normalized();
  const Eigen::Vector3d across = viewDir.unitOrthogonal();
  const double pxPerUnit = (camera.project(centre + 1e-3 * diag * across) - camera.project(centre)).norm() / (1e-3 * diag);
  if (!(pxPerUnit > 0)) throw Error(ErrorCode::InvalidArgument, "HMM correspondence: the camera maps the template to a point");

  // Transitions: band vertices close along the mesh, with their distances.
  double longestStep = 0;
  for (int i = 1; i < m; ++i) longestStep = std::max(longestStep, (sketch.points[static_cast<std::size_t>(i)] - sketch.points[static_cast<std::size_t>(i - 1)]).norm());
  const auto adjacency = vertexNeighbours(mesh);
  double edgeSum = 0;
  long long edges = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    for (int w : adjacency[static_cast<std::size_t>(v)])
      if (w > v) edgeSum += (mesh.V.row(v) - mesh.V.row(w)).norm(), ++edges;
  const double meanEdge = edges ? edgeSum / static_cast<double>(edges) : 0.0;
  const double radius = p.maxStepFactor * std::max(longestStep / pxPerUnit, meanEdge);
  std::vector<int> state(static_cast<std::size_t>(mesh.vertexCount()), -1);
  for (int c = 0; c < B; ++c) state[static_cast<std::size_t>(band[static_cast<std::size_t>(c)])] = c;
  std::vector<std::vector<std::pair<int, double>>> near(static_cast<std::size_t>(B)); // state -> (state, px along the mesh)
  {
    std::vector<double> dist(static_cast<std::size_t>(mesh.vertexCount()), HUGE_VAL);
    std::vector<int> touched;
    for (int c = 0; c < B; ++c) {
      bandNeighbours(mesh, adjacency, state, band[static_cast<std::size_t>(c)], radius, dist, touched, near[static_cast<std::size_t>(c)]);
      for (auto& [s, d] : near[static_cast<std::size_t>(c)]) d *= pxPerUnit;
    }
  }

  // Sketch normals: perpendicular to the local tangent, sign-free (|cos| used).
  auto sketchNormal = [&](int i) {
    const Eigen::Vector2d t = sketch.points[static_cast<std::size_t>(std::min(i + 1, m - 1))] - sketch.points[static_cast<std::size_t>(std::max(i - 1, 0))];
    return t.norm() > 0 ? Eigen::Vector2d(-t.y(), t.x()).normalized() : Eigen::Vector2d::Zero();
  };
  auto emission = [&](int i, int c) {
    const double d = (px[static_cast<std::size_t>(c)] - sketch.points[static_cast<std::size_t>(i)]).norm();
    const double cosine = std::abs(sketchNormal(i).dot(pn[static_cast<std::size_t>(c)]));
    return -0.5 * (d * d) / (p.sigmaDistancePx * p.sigmaDistancePx) - (1.0 - cosine) / p.sigmaNormal;
  };
  // Viterbi in log space over every band vertex.
  std::vector<double> score(static_cast<std::size_t>(B)), next(static_cast<std::size_t>(B));
  std::vector<std::vector<int>> back(static_cast<std::size_t>(m), std::vector<int>(static_cast<std::size_t>(B), -1));
  for (int c = 0; c < B; ++c) score[static_cast<std::size_t>(c)] = emission(0, c);
  for (int i = 1; i < m; ++i) {
    const double step2d = (sketch.points[static_cast<std::size_t>(i)] - sketch.points[static_cast<std::size_t>(i - 1)]).norm();
    std::fill(next.begin(), next.end(), -HUGE_VAL);
    // Push each state's score to the states near it along the mesh (the
    // relation is symmetric: edge-path distance).
    for (int j = 0; j < B; ++j) {
      const double sj = score[static_cast<std::size_t>(j)];
      if (sj == -HUGE_VAL) continue;
      for (const auto& [k, along] : near[static_cast<std::size_t>(j)]) {
        const double dt = (along - step2d) / p.sigmaStepPx;
        const double s = sj - 0.5 * dt * dt;
        if (s > next[static_cast<std::size_t>(k)]) {
          next[static_cast<std::size_t>(k)] = s;
          back[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = j;
        }
      }
    }
    for (int k = 0; k < B; ++k)
      if (next[static_cast<std::size_t>(k)] != -HUGE_VAL) next[static_cast<std::size_t>(k)] += emission(i, k);
    score.swap(next);
  }
  int k = static_cast<int>(std::max_element(score.begin(), score.end()) - score.begin());
  if (score[static_cast<std::size_t>(k)] == -HUGE_VAL)
    throw Error(ErrorCode::InvalidSketch, "HMM correspondence: no chain of contour vertices follows the sketch");
  std::vector<int> path(static_cast<std::size_t>(m)), states(static_cast<std::size_t>(m));
  for (int i = m - 1; i >= 0; --i) {
    states[static_cast<std::size_t>(i)] = k;
    path[static_cast<std::size_t>(i)] = band[static_cast<std::size_t>(k)];
    if (i > 0) k = back[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
  }
  if (match) {
    match->band = band;
    match->path = path;
    match->transitionRadius = radius;
  }

  std::vector<Eigen::Vector3d> targets(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i)
    targets[static_cast<std::size_t>(i)] =
        camera.unproject(sketch.points[static_cast<std::size_t>(i)], depth[static_cast<std::size_t>(states[static_cast<std::size_t>(i)])]);
  return mergeHandleTargets(path, targets);
}

} // namespace sb
