#include "evaluation/deformation_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Geometry>

#include "algorithms/contours/occluding_contours.h"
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
  const auto curves = projectCurves(occludingContours(mesh, cam).curves, cam);
  std::vector<double> out;
  for (const auto& c : session.curves)
    for (const auto& sp : session.sketch.strokes.at(static_cast<std::size_t>(c.sketchStroke)).points) {
      double best = HUGE_VAL;
      for (const auto& pl : curves) {
        const std::size_t n = pl.points.size();
        for (std::size_t k = 0; k + 1 < n + (pl.closed ? 1 : 0); ++k)
          best = std::min(best, segmentDistance(sp.position, pl.points[k], pl.points[(k + 1) % n]));
      }
      out.push_back(best * scale);
    }
  return out;
}

DeformationQuality deformationQuality(const TriMesh& rest, const TriMesh& deformed, const Session& session,
                                      const std::vector<int>& handles) {
  if (rest.vertexCount() != deformed.vertexCount() || rest.faceCount() != deformed.faceCount())
    throw Error(ErrorCode::InvalidArgument, "deformation quality: the meshes differ in size");
  DeformationQuality q;
  const std::vector<double> fit = contourFitErrorsPx(deformed, session);
  if (!fit.empty()) {
    q.fitMeanPx = std::accumulate(fit.begin(), fit.end(), 0.0) / fit.size();
    q.fitMaxPx = *std::max_element(fit.begin(), fit.end());
  }
  const auto nb = vertexNeighbours(rest);
  const Eigen::VectorXd d0 = laplacianMagnitudes(rest.V, nb), d1 = laplacianMagnitudes(deformed.V, nb);
  std::vector<char> isHandle(static_cast<std::size_t>(rest.vertexCount()), 0);
  for (int h : handles) isHandle[static_cast<std::size_t>(h)] = 1;
  double change = 0, base = 0;
  int n = 0;
  for (int i = 0; i < rest.vertexCount(); ++i) {
    if (isHandle[static_cast<std::size_t>(i)]) continue;
    change += std::abs(d1[i] - d0[i]);
    base += d0[i];
    ++n;
  }
  q.detailChange = base > 0 ? change / base : 0.0;
  const Eigen::MatrixX3d n0 = faceNormals(rest), n1 = faceNormals(deformed);
  for (Eigen::Index f = 0; f < n0.rows(); ++f) q.flippedFaces += n0.row(f).dot(n1.row(f)) < 0 ? 1 : 0;
  const auto angles = minAnglesDeg(deformed);
  q.minAngleDeg = angles.empty() ? 0.0 : *std::min_element(angles.begin(), angles.end());
  return q;
}

} // namespace sb
