#include "algorithms/correspondence/hmm_correspondence.h"

#include <cmath>

#include <flann/flann.hpp>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/core/error.h"

namespace sb {

Handles hmmCorrespondence(const TriMesh& mesh, const Camera& camera, const Polyline2& sketch,
                          const HmmCorrespondenceParams& p) {
  const int m = static_cast<int>(sketch.points.size());
  if (m < 2) throw Error(ErrorCode::InvalidSketch, "the sketched curve has fewer than two points");
  OccludingContourParams op;
  op.bandThreshold = p.bandThreshold;
  const OccludingContours oc = occludingContours(mesh, camera, op);
  const std::vector<int>& cand = oc.bandVertices;
  if (cand.empty()) throw Error(ErrorCode::InvalidSketch, "the template has no contour vertices in this view");
  const Eigen::MatrixX3d N = mesh.hasNormals() ? mesh.N : vertexNormals(mesh);

  // Candidates in the image, with the 2D direction of their normal.
  const double normalStep = 1e-3 * boundingBox(mesh).diagonal();
  std::vector<double> xy(cand.size() * 2);
  std::vector<Eigen::Vector2d> px(cand.size()), pn(cand.size());
  for (std::size_t c = 0; c < cand.size(); ++c) {
    const Eigen::Vector3d v = mesh.V.row(cand[c]);
    px[c] = camera.project(v);
    Eigen::Vector2d tip = camera.project(v + normalStep * Eigen::Vector3d(N.row(cand[c]))) - px[c];
    pn[c] = tip.norm() > 0 ? tip.normalized() : Eigen::Vector2d::Zero();
    xy[2 * c] = px[c].x();
    xy[2 * c + 1] = px[c].y();
  }
  flann::Matrix<double> data(xy.data(), cand.size(), 2);
  flann::Index<flann::L2<double>> index(data, flann::KDTreeSingleIndexParams(12));
  index.buildIndex();
  const int K = std::min<int>(p.candidatesPerPoint, static_cast<int>(cand.size()));
  std::vector<double> q(static_cast<std::size_t>(m) * 2);
  for (int i = 0; i < m; ++i) {
    q[2 * i] = sketch.points[i].x();
    q[2 * i + 1] = sketch.points[i].y();
  }
  flann::Matrix<double> queries(q.data(), static_cast<std::size_t>(m), 2);
  std::vector<std::vector<size_t>> nn;
  std::vector<std::vector<double>> nd;
  index.knnSearch(queries, nn, nd, static_cast<std::size_t>(K), flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));

  // Sketch normals: perpendicular to the local tangent, sign-free (|cos| used).
  auto sketchNormal = [&](int i) {
    const Eigen::Vector2d t = (sketch.points[std::min(i + 1, m - 1)] - sketch.points[std::max(i - 1, 0)]);
    return t.norm() > 0 ? Eigen::Vector2d(-t.y(), t.x()).normalized() : Eigen::Vector2d::Zero();
  };
  auto emission = [&](int i, std::size_t c) {
    const double d = (px[c] - sketch.points[i]).norm();
    const double cosine = std::abs(sketchNormal(i).dot(pn[c]));
    return -0.5 * (d * d) / (p.sigmaDistancePx * p.sigmaDistancePx) - (1.0 - cosine) / p.sigmaNormal;
  };
  // Viterbi in log space.
  std::vector<std::vector<double>> score(static_cast<std::size_t>(m), std::vector<double>(static_cast<std::size_t>(K)));
  std::vector<std::vector<int>> back(static_cast<std::size_t>(m), std::vector<int>(static_cast<std::size_t>(K), 0));
  for (int k = 0; k < K; ++k) score[0][k] = emission(0, nn[0][k]);
  for (int i = 1; i < m; ++i) {
    const double step2d = (sketch.points[i] - sketch.points[i - 1]).norm();
    for (int k = 0; k < K; ++k) {
      const std::size_t ck = nn[i][k];
      double best = -HUGE_VAL;
      int arg = 0;
      for (int j = 0; j < K; ++j) {
        const std::size_t cj = nn[i - 1][j];
        const double step3d = (px[ck] - px[cj]).norm(); // the 3D step seen in the image
        const double dt = (step3d - step2d) / p.sigmaStepPx;
        const double s = score[i - 1][j] - 0.5 * dt * dt;
        if (s > best) {
          best = s;
          arg = j;
        }
      }
      score[i][k] = best + emission(i, ck);
      back[i][k] = arg;
    }
  }
  int k = 0;
  for (int j = 1; j < K; ++j)
    if (score[m - 1][j] > score[m - 1][k]) k = j;
  std::vector<int> path(static_cast<std::size_t>(m));
  for (int i = m - 1; i >= 0; --i) {
    path[i] = cand[nn[i][k]];
    k = back[i][k];
  }

  std::vector<Eigen::Vector3d> targets(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    double depth = 0;
    camera.project(mesh.V.row(path[i]).transpose(), &depth);
    targets[static_cast<std::size_t>(i)] = camera.unproject(sketch.points[i], depth);
  }
  return mergeHandleTargets(path, targets);
}

} // namespace sb
