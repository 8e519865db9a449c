#include "algorithms/contours/silhouette.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>

#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"

namespace sb {

cv::Mat depthBuffer(const TriMesh& mesh, const Camera& camera, cv::Mat* faceIds) {
  if (mesh.empty()) throw Error(ErrorCode::InvalidMesh, "cannot render an empty mesh");
  const int W = camera.width, H = camera.height;
  cv::Mat depth(H, W, CV_32F, cv::Scalar(std::numeric_limits<float>::infinity()));
  if (faceIds) *faceIds = cv::Mat(H, W, CV_32S, cv::Scalar(-1));
  const int n = mesh.vertexCount();
  Eigen::MatrixX3d P(n, 3); // pixel x, y, depth
  for (int i = 0; i < n; ++i) {
    double d = 0;
    const Eigen::Vector2d p = camera.project(mesh.V.row(i).transpose(), &d);
    P.row(i) << p.x(), p.y(), d;
  }
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d a = P.row(mesh.F(f, 0)), b = P.row(mesh.F(f, 1)), c = P.row(mesh.F(f, 2));
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (!(std::abs(area) > 1e-12)) continue; // edge-on or degenerate: covered by its neighbours
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(W - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(H - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int y = y0; y <= y1; ++y) {
      float* row = depth.ptr<float>(y);
      const double py = y + 0.5;
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5;
        // Barycentric coordinates of the pixel centre (either winding).
        const double wa = ((b.x() - px) * (c.y() - py) - (b.y() - py) * (c.x() - px)) / area;
        const double wb = ((c.x() - px) * (a.y() - py) - (c.y() - py) * (a.x() - px)) / area;
        const double wc = 1.0 - wa - wb;
        if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
        const float z = static_cast<float>(wa * a.z() + wb * b.z() + wc * c.z());
        if (z < row[x]) {
          row[x] = z;
          if (faceIds) faceIds->at<int>(y, x) = f;
        }
      }
    }
  }
  return depth;
}

namespace {

// Edge-path distances from an edge's two end vertices, limited to `radius`;
// `dist` is a scratch array of +inf that is restored before returning.
class LocalDistances {
public:
  LocalDistances(const TriMesh& mesh, const std::vector<std::vector<int>>& nb)
      : mesh_(mesh), nb_(nb), dist_(static_cast<std::size_t>(mesh.vertexCount()), HUGE_VAL) {}
  // True when a vertex of one of `faces` lies within `radius` of edge (a, b).
  bool anyNear(int a, int b, const std::vector<int>& faces, double radius) {
    bool found = false;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    auto seed = [&](int v) {
      if (v >= 0 && dist_[static_cast<std::size_t>(v)] > 0) {
        dist_[static_cast<std::size_t>(v)] = 0;
        touched_.push_back(v);
        q.emplace(0.0, v);
      }
    };
    seed(a);
    seed(b);
    targets_.clear();
    for (int f : faces)
      for (int k = 0; k < 3; ++k) targets_.push_back(mesh_.F(f, k));
    std::sort(targets_.begin(), targets_.end());
    while (!q.empty() && !found) {
      const auto [d, v] = q.top();
      q.pop();
      if (d > dist_[static_cast<std::size_t>(v)]) continue;
      if (std::binary_search(targets_.begin(), targets_.end(), v)) found = true;
      for (int u : nb_[static_cast<std::size_t>(v)]) {
        const double nd = d + (mesh_.V.row(u) - mesh_.V.row(v)).norm();
        if (nd <= radius && nd < dist_[static_cast<std::size_t>(u)]) {
          if (dist_[static_cast<std::size_t>(u)] == HUGE_VAL) touched_.push_back(u);
          dist_[static_cast<std::size_t>(u)] = nd;
          q.emplace(nd, u);
        }
      }
    }
    for (int v : touched_) dist_[static_cast<std::size_t>(v)] = HUGE_VAL;
    touched_.clear();
    return found;
  }

private:
  const TriMesh& mesh_;
  const std::vector<std::vector<int>>& nb_;
  std::vector<double> dist_;
  std::vector<int> touched_, targets_;
};

} // namespace

std::vector<SilhouetteRun> silhouetteRuns(const TriMesh& mesh, const OccludingContours& oc, const Camera& camera,
                                          const SilhouetteParams& params) {
  cv::Mat ids;
  const cv::Mat depth = depthBuffer(mesh, camera, &ids);
  const double tolerance = params.depthTolerance * (camera.orthographic ? camera.parallelScale : 1.0);
  Eigen::Vector3d centre;
  double radius = 0;
  boundingSphere(mesh, centre, radius);
  const double localRadius = params.localRadius * radius;
  const auto nb = vertexNeighbours(mesh);
  LocalDistances local(mesh, nb);
  auto depthAt = [&](const Eigen::Vector2d& p) {
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    if (x < 0 || y < 0 || x >= depth.cols || y >= depth.rows) return std::numeric_limits<float>::infinity();
    return depth.at<float>(y, x);
  };
  // Distance of every covered pixel to the nearest background pixel: a point
  // is on the outline when it lies within probePx of the background.
  cv::Mat covered(depth.rows, depth.cols, CV_8U);
  for (int y = 0; y < depth.rows; ++y)
    for (int x = 0; x < depth.cols; ++x) covered.at<std::uint8_t>(y, x) = std::isfinite(depth.at<float>(y, x)) ? 255 : 0;
  cv::Mat toBackground;
  cv::distanceTransform(covered, toBackground, cv::DIST_L2, 3);
  auto backgroundDistance = [&](const Eigen::Vector2d& p) {
    const int cx = static_cast<int>(std::floor(p.x())), cy = static_cast<int>(std::floor(p.y()));
    float best = std::numeric_limits<float>::infinity();
    for (int y = cy - 1; y <= cy + 1; ++y)
      for (int x = cx - 1; x <= cx + 1; ++x) {
        if (x < 0 || y < 0 || x >= depth.cols || y >= depth.rows) return 0.0f;
        best = std::min(best, toBackground.at<float>(y, x));
      }
    return best;
  };
  std::vector<SilhouetteRun> out;
  std::vector<int> owners;
  for (std::size_t c = 0; c < oc.curves.size(); ++c) {
    const auto& pts = oc.curves[c].points;
    const int m = static_cast<int>(pts.size());
    if (m < 3) continue;
    const bool closed = oc.curves[c].closed;
    const bool located = c < oc.points.size() && oc.points[c].size() == pts.size();
    std::vector<Eigen::Vector2d> q(static_cast<std::size_t>(m));
    std::vector<double> d(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) q[static_cast<std::size_t>(i)] = camera.project(pts[static_cast<std::size_t>(i)], &d[static_cast<std::size_t>(i)]);
    auto at = [&](int i) -> const Eigen::Vector2d& {
      return q[static_cast<std::size_t>(closed ? (i % m + m) % m : std::clamp(i, 0, m - 1))];
    };
    std::vector<char> on(static_cast<std::size_t>(m), 0);
    std::vector<Eigen::Vector2d> outward(static_cast<std::size_t>(m), Eigen::Vector2d::Zero());
    for (int i = 0; i < m; ++i) {
      const Eigen::Vector2d& p = q[static_cast<std::size_t>(i)];
      // Visible: nothing in front of the point in its 3 x 3 pixel neighbourhood ...
      float nearest = std::numeric_limits<float>::infinity();
      owners.clear();
      const int cx = static_cast<int>(std::floor(p.x())), cy = static_cast<int>(std::floor(p.y()));
      for (int y = cy - 1; y <= cy + 1; ++y)
        for (int x = cx - 1; x <= cx + 1; ++x) {
          if (x < 0 || y < 0 || x >= depth.cols || y >= depth.rows) continue;
          nearest = std::min(nearest, depth.at<float>(y, x));
          if (ids.at<int>(y, x) >= 0) owners.push_back(ids.at<int>(y, x));
        }
      bool visible = !std::isfinite(nearest) || d[static_cast<std::size_t>(i)] <= nearest + tolerance;
      // ... or the nearer surface there is the point's own sheet.
      if (!visible && located) {
        const ContourPoint& cp = oc.points[c][static_cast<std::size_t>(i)];
        visible = local.anyNear(cp.edgeA, cp.edgeB, owners, localRadius);
      }
      if (!visible) continue;
      const bool outline = backgroundDistance(p) <= params.probePx;
      if (!outline && params.outlineOnly) continue;
      on[static_cast<std::size_t>(i)] = 1;
      if (!outline) continue;
      // The outward side: along the chain's normal (its tangent taken over a few
      // points: the zero set zigzags across edges), the side that reaches the background first.
      const Eigen::Vector2d t = at(i + 4) - at(i - 4);
      if (!(t.norm() > 1e-9)) continue;
      const Eigen::Vector2d n = Eigen::Vector2d(-t.y(), t.x()).normalized();
      for (double k = 1; k <= 3 * params.probePx; k += 1) {
        const bool plus = !std::isfinite(depthAt(p + k * n)), minus = !std::isfinite(depthAt(p - k * n));
        if (plus == minus) continue;
        outward[static_cast<std::size_t>(i)] = plus ? n : Eigen::Vector2d(-n);
        break;
      }
    }
    // Runs of silhouette points, bridging short gaps.
    std::vector<std::pair<int, int>> runs; // [first, last] in unwrapped indices
    int first = -1, last = -1;
    for (int i = 0; i < m; ++i) {
      if (!on[static_cast<std::size_t>(i)]) continue;
      if (first >= 0 && i - last - 1 <= params.maxGap) last = i;
      else {
        if (first >= 0) runs.emplace_back(first, last);
        first = last = i;
      }
    }
    if (first >= 0) runs.emplace_back(first, last);
    if (closed && runs.size() >= 2 && runs.front().first + (m - 1 - runs.back().second) <= params.maxGap) {
      runs.front().first = runs.back().first - m; // wrap the last run onto the first
      runs.pop_back();
    } else if (closed && runs.size() == 1 && runs.front().first + (m - 1 - runs.front().second) <= params.maxGap) {
      runs.front() = {0, m - 1};
    }
    for (const auto& [f, l] : runs) {
      SilhouetteRun r;
      r.chain = static_cast<int>(c);
      for (int k = f; k <= l; ++k) {
        const int i = (k % m + m) % m;
        r.points.push_back(i);
        Eigen::Vector2d o = outward[static_cast<std::size_t>(i)];
        if (!on[static_cast<std::size_t>(i)]) o = r.outward.empty() ? Eigen::Vector2d::Zero() : r.outward.back();
        r.outward.push_back(o);
        if (r.points.size() > 1) r.lengthPx += (q[static_cast<std::size_t>(i)] - q[static_cast<std::size_t>(r.points[r.points.size() - 2])]).norm();
      }
      if (r.points.size() >= 2) out.push_back(std::move(r));
    }
  }
  return out;
}

} // namespace sb
