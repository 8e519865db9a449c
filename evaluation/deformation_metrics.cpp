#include "evaluation/deformation_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Geometry>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/contours/silhouette.h"
#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"
#include "evaluation/mesh_quality.h"

namespace sb {

namespace {
double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

Eigen::VectorXd laplacianMagnitudes(const Eigen::MatrixX3d& V, const std::vector<std::vector<int>>& nb) {
  Eigen::VectorXd m(V.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    Eigen::Vector3d avg = Eigen::Vector3d::Zero();
    for (int j : nb[static_cast<std::size_t>(i)]) avg += V.row(j).transpose();
    m[i] = nb[static_cast<std::size_t>(i)].empty() ? 0.0 : (V.row(i).transpose() - avg / nb[static_cast<std::size_t>(i)].size()).norm();
  }
  return m;
}
} // namespace

std::vector<double> contourFitErrorsPx(const TriMesh& mesh, const Session& session) {
  const Camera& cam = session.camera;
  const double scale = 1024.0 / std::max(cam.width, cam.height);
  const OccludingContours oc = occludingContours(mesh, cam);
  const auto curves = projectCurves(oc.curves, cam);
  // Only what the session's view shows: the depth-tested runs of every chain,
  // the interior ones included (an arm in front of the body), not the folds
  // behind the face that a person never sees nor draws.
  SilhouetteParams sp;
  sp.outlineOnly = false;
  std::vector<std::vector<Eigen::Vector2d>> visible;
  for (const SilhouetteRun& run : silhouetteRuns(mesh, oc, cam, sp)) {
    std::vector<Eigen::Vector2d> pts;
    for (int i : run.points) pts.push_back(curves[static_cast<std::size_t>(run.chain)].points[static_cast<std::size_t>(i)]);
    visible.push_back(std::move(pts));
  }
  std::vector<double> out;
  for (const auto& c : session.curves)
    for (const auto& sp2 : session.sketch.strokes.at(static_cast<std::size_t>(c.sketchStroke)).points) {
      double best = HUGE_VAL;
      for (const auto& pts : visible) {
        if (pts.size() == 1) best = std::min(best, (sp2.position - pts[0]).norm());
        for (std::size_t k = 0; k + 1 < pts.size(); ++k) best = std::min(best, segmentDistance(sp2.position, pts[k], pts[k + 1]));
      }
      out.push_back(best * scale);
    }
  return out;
}

void meshDamage(const TriMesh& rest, const TriMesh& deformed, const std::vector<int>& handles,
                const DeformationQualityParams& params, DeformationQuality& q) {
  if (rest.vertexCount() != deformed.vertexCount() || rest.faceCount() != deformed.faceCount())
    throw Error(ErrorCode::InvalidArgument, "deformation quality: the meshes differ in size");
  const int nv = rest.vertexCount();
  const double diag = boundingBox(rest).diagonal();
  const double radius = params.farRadius * diag;
  // Edge-path distance from the handles: within the radius is the moved region, beyond it "far".
  const std::vector<double> dist = geodesicDistances(rest, handles, radius);
  const auto nb = vertexNeighbours(rest);
  const Eigen::VectorXd d0 = laplacianMagnitudes(rest.V, nb), d1 = laplacianMagnitudes(deformed.V, nb);
  std::vector<char> isHandle(static_cast<std::size_t>(nv), 0);
  for (int h : handles)
    if (h >= 0 && h < nv) isHandle[static_cast<std::size_t>(h)] = 1;
  double change = 0, base = 0, regionChange = 0, regionBase = 0;
  q.farVertices = q.farMoved = 0;
  q.farMoveMax = 0;
  for (int i = 0; i < nv; ++i) {
    const bool far = !(dist[static_cast<std::size_t>(i)] <= radius);
    if (far) {
      const double moved = (deformed.V.row(i) - rest.V.row(i)).norm() / diag;
      ++q.farVertices;
      q.farMoveMax = std::max(q.farMoveMax, moved);
      q.farMoved += moved > params.farMoveTolerance ? 1 : 0;
    }
    if (isHandle[static_cast<std::size_t>(i)]) continue;
    change += std::abs(d1[i] - d0[i]);
    base += d0[i];
    if (!far) {
      regionChange += std::abs(d1[i] - d0[i]);
      regionBase += d0[i];
    }
  }
  q.detailChange = base > 0 ? change / base : 0.0;
  q.regionDetailChange = regionBase > 0 ? regionChange / regionBase : 0.0;
  // Flips: the deformed normal against the template's (a degenerate face has no normal: not counted here, but its
  // smallest angle collapses).
  const Eigen::MatrixX3d n0 = faceNormals(rest), n1 = faceNormals(deformed);
  q.flippedFaces = 0;
  for (Eigen::Index f = 0; f < n0.rows(); ++f) q.flippedFaces += n0.row(f).dot(n1.row(f)) < 0 ? 1 : 0;
  const auto a0 = minAnglesDeg(rest), a1 = minAnglesDeg(deformed);
  int collapsed = 0;
  for (std::size_t f = 0; f < a0.size(); ++f) collapsed += a1[f] < 0.5 * a0[f] ? 1 : 0;
  q.collapsedShare = a0.empty() ? 0.0 : static_cast<double>(collapsed) / a0.size();
  q.minAngleDeg = a1.empty() ? 0.0 : *std::min_element(a1.begin(), a1.end());
  q.maxEdgeStretch = q.maxEdgeCompression = 1;
  for (int v = 0; v < nv; ++v)
    for (int u : nb[static_cast<std::size_t>(v)]) {
      if (u <= v) continue;
      const double l0 = (rest.V.row(u) - rest.V.row(v)).norm();
      if (!(l0 > 0)) continue;
      const double ratio = (deformed.V.row(u) - deformed.V.row(v)).norm() / l0;
      q.maxEdgeStretch = std::max(q.maxEdgeStretch, ratio);
      q.maxEdgeCompression = std::min(q.maxEdgeCompression, ratio);
    }
}

DeformationQuality deformationQuality(const TriMesh& rest, const TriMesh& deformed, const Session& session,
                                      const std::vector<int>& handles, const DeformationQualityParams& params) {
  DeformationQuality q;
  meshDamage(rest, deformed, handles, params, q);
  const std::vector<double> fit = contourFitErrorsPx(deformed, session);
  if (!fit.empty()) {
    q.fitMeanPx = std::accumulate(fit.begin(), fit.end(), 0.0) / fit.size();
    q.fitMaxPx = *std::max_element(fit.begin(), fit.end());
  }
  q.plausible = q.flippedFaces == 0 && q.farMoved == 0 && !fit.empty() && q.fitMeanPx < params.maxFitPx;
  return q;
}

HandleShift handleShift(const Camera& camera, const TriMesh& rest, const std::vector<int>& vertices, const Eigen::MatrixX3d& targets) {
  if (targets.rows() != static_cast<Eigen::Index>(vertices.size()))
    throw Error(ErrorCode::InvalidArgument, "handle shift: " + std::to_string(vertices.size()) + " handles but " +
                                                std::to_string(targets.rows()) + " targets");
  HandleShift s;
  for (std::size_t h = 0; h < vertices.size(); ++h) {
    if (vertices[h] < 0 || vertices[h] >= rest.vertexCount())
      throw Error(ErrorCode::InvalidArgument, "handle shift: vertex " + std::to_string(vertices[h]) + " is not a vertex of the mesh");
    const double d = (camera.project(targets.row(static_cast<Eigen::Index>(h)).transpose()) -
                      camera.project(rest.V.row(vertices[h]).transpose())).norm();
    s.meanPx += d / static_cast<double>(vertices.size());
    s.maxPx = std::max(s.maxPx, d);
  }
  return s;
}

} // namespace sb
