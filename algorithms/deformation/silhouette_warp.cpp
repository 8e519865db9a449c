#include "algorithms/deformation/silhouette_warp.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SparseCore>
#include <opencv2/imgproc.hpp>

#include "algorithms/contours/silhouette.h"
#include "algorithms/core/error.h"
#include "algorithms/core/sparse_spd_solver.h"

namespace sb {

namespace {

// The outward normal of a mask's border at a pixel: minus the gradient of the blurred mask.
struct MaskNormals {
  cv::Mat gx, gy;
  explicit MaskNormals(const cv::Mat& mask) {
    cv::Mat f;
    mask.convertTo(f, CV_32F, 1.0 / 255.0);
    cv::GaussianBlur(f, f, cv::Size(0, 0), 2.0);
    cv::Sobel(f, gx, CV_32F, 1, 0, 3);
    cv::Sobel(f, gy, CV_32F, 0, 1, 3);
  }
  // Zero where the mask is flat.
  Eigen::Vector2d at(int x, int y) const {
    const Eigen::Vector2d g(gx.at<float>(y, x), gy.at<float>(y, x));
    const double n = g.norm();
    return n > 1e-6 ? Eigen::Vector2d(-g / n) : Eigen::Vector2d::Zero();
  }
};

bool inside(const cv::Mat& m, const Eigen::Vector2d& p, int& x, int& y) {
  x = static_cast<int>(std::floor(p.x()));
  y = static_cast<int>(std::floor(p.y()));
  return x >= 0 && y >= 0 && x < m.cols && y < m.rows;
}

} // namespace

namespace {

// silhouetteWarpPairs on the mesh's depth buffer (the warp's grid reads the same one).
std::vector<WarpPair> pairsOnDepth(const cv::Mat& depth, const cv::Mat& region, const SilhouetteWarpParams& params) {
  if (region.size() != depth.size())
    throw Error(ErrorCode::InvalidArgument, "silhouette warp: the sketch region is " + std::to_string(region.cols) + " x " +
                                                std::to_string(region.rows) + " px, the camera's image " +
                                                std::to_string(depth.cols) + " x " + std::to_string(depth.rows));
  const cv::Mat body = depth < std::numeric_limits<float>::infinity();
  if (cv::countNonZero(body) == 0) throw Error(ErrorCode::InvalidArgument, "silhouette warp: the mesh does not show in the camera");
  cv::Mat sketch = region > 0;
  if (params.regionInsetPx > 0) {
    const int r = static_cast<int>(std::lround(params.regionInsetPx));
    cv::erode(sketch, sketch, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
  }
  std::vector<cv::Point> ink;
  cv::findNonZero(sketch, ink);
  if (ink.empty()) return {};
  const double maxDistance = params.maxDistanceShare * cv::boundingRect(ink).height;
  const MaskNormals bodyNormals(body), sketchNormals(sketch);
  cv::Mat toBackground;
  cv::distanceTransform(body, toBackground, cv::DIST_L2, 3);

  std::vector<std::vector<cv::Point>> loops;
  cv::findContours(body.clone(), loops, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  const int step = std::max(1, static_cast<int>(std::lround(params.sampleStepPx)));
  std::vector<WarpPair> pairs;
  for (const auto& loop : loops) {
    if (loop.size() < 8) continue; // specks
    std::vector<WarpPair> made;
    std::vector<std::size_t> at; // sample index along the loop
    for (std::size_t i = 0; i < loop.size(); i += static_cast<std::size_t>(step)) {
      const cv::Point px = loop[i];
      const Eigen::Vector2d n = bodyNormals.at(px.x, px.y);
      if (n.isZero()) continue;
      const Eigen::Vector2d from(px.x + 0.5, px.y + 0.5);
      // Inside the sketch: the border lies outward; outside: inward.
      const bool within = sketch.at<uchar>(px.y, px.x) != 0;
      const double dir = within ? 1.0 : -1.0;
      bool found = false;
      Eigen::Vector2d to;
      for (int t = 1; t <= static_cast<int>(std::ceil(maxDistance)); ++t) {
        int x, y;
        const Eigen::Vector2d q = from + dir * t * n;
        if (!inside(body, q, x, y)) break;
        const bool onBody = body.at<uchar>(y, x) != 0, onSketch = sketch.at<uchar>(y, x) != 0;
        // The way out may not cross another part of the body (an arm beside
        // the trunk), the way in may not leave it (a gap between the legs);
        // the first two pixels are the border's own rasterisation.
        if (t > 2 && onBody != !within) break;
        if (onSketch != within) {
          to = from + dir * (t - 0.5) * n;
          found = true;
          break;
        }
      }
      if (!found) continue;
      int x, y;
      if (!inside(sketch, to, x, y)) continue;
      const Eigen::Vector2d m = sketchNormals.at(x, y);
      if (m.dot(n) < params.minNormalCos) continue; // another border: the far side of a part, a hole
      // The part's half width here: the deepest body pixel straight inward.
      // A part is made at most 1 + maxStretch times as wide on this side: a
      // thin neck inside a big drawn head is not blown up to the head's size.
      double halfWidth = 0;
      for (int t = 0; t <= static_cast<int>(std::ceil(maxDistance)); ++t) {
        int bx, by;
        if (!inside(body, from - t * n, bx, by) || !body.at<uchar>(by, bx)) break;
        halfWidth = std::max(halfWidth, static_cast<double>(toBackground.at<float>(by, bx)));
      }
      if ((to - from).norm() > params.maxStretch * std::max(halfWidth, 2.0)) continue;
      made.push_back({from, to});
      at.push_back(i);
    }
    // Both borders are rasterised and their normals estimated: the
    // displacements are averaged over the pairs within smoothPx along the loop.
    const double n = static_cast<double>(loop.size());
    for (std::size_t a = 0; a < made.size(); ++a) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      int count = 0;
      for (std::size_t b = 0; b < made.size(); ++b) {
        const double gap = std::abs(static_cast<double>(at[a]) - static_cast<double>(at[b]));
        if (std::min(gap, n - gap) <= params.smoothPx) sum += made[b].to - made[b].from, ++count;
      }
      pairs.push_back({made[a].from, made[a].from + sum / count});
    }
  }
  return pairs;
}

} // namespace

std::vector<WarpPair> silhouetteWarpPairs(const TriMesh& mesh, const Camera& camera, const cv::Mat& region,
                                          const SilhouetteWarpParams& params) {
  return pairsOnDepth(depthBuffer(mesh, camera), region, params);
}

namespace {

// What the warp needs of a mesh and its camera whatever the pairs: the grid
// cells the body covers, each vertex's pixel, depth and mid-depth, and the
// cells' Laplacian. The fold release solves several pair sets on one.
struct WarpGrid {
  int g = 4, gw = 0, gh = 0;
  std::vector<int> index;            // cell (j * gw + i) -> unknown, -1 off the body
  std::vector<Eigen::Vector2i> cells; // unknown -> cell
  std::vector<Eigen::Vector2d> pixel; // per vertex
  std::vector<double> vdepth, mid;    // per vertex: depth, the body's mid-depth at its pixel (NaN: none)
  Eigen::SparseMatrix<double> bending; // L^T L

  int size() const { return static_cast<int>(cells.size()); }
  bool cellOf(const Eigen::Vector2d& p, int& i, int& j) const {
    i = static_cast<int>(std::floor(p.x() / g));
    j = static_cast<int>(std::floor(p.y() / g));
    return i >= 0 && j >= 0 && i < gw && j < gh;
  }
  int neighbour(int k, int di, int dj) const {
    const int i = cells[static_cast<std::size_t>(k)].x() + di, j = cells[static_cast<std::size_t>(k)].y() + dj;
    return i >= 0 && j >= 0 && i < gw && j < gh ? index[static_cast<std::size_t>(j) * gw + i] : -1;
  }

  // `depth`: the mesh's depth buffer in `camera`.
  WarpGrid(const TriMesh& mesh, const Camera& camera, int gridPx, const cv::Mat& depth) : g(gridPx) {
    gw = (camera.width + g - 1) / g, gh = (camera.height + g - 1) / g;
    // The cells the body covers: its rasterised projection and its vertices' pixels.
    index.assign(static_cast<std::size_t>(gw) * gh, -1);
    auto activate = [&](int i, int j) {
      int& k = index[static_cast<std::size_t>(j) * gw + i];
      if (k < 0) {
        k = static_cast<int>(cells.size());
        cells.emplace_back(i, j);
      }
    };
    for (int y = 0; y < depth.rows; ++y)
      for (int x = 0; x < depth.cols; ++x)
        if (depth.at<float>(y, x) < std::numeric_limits<float>::infinity()) activate(x / g, y / g);
    const Eigen::Index nv = mesh.vertexCount();
    pixel.resize(static_cast<std::size_t>(nv));
    vdepth.resize(static_cast<std::size_t>(nv));
    for (Eigen::Index v = 0; v < nv; ++v) {
      pixel[static_cast<std::size_t>(v)] = camera.project(mesh.V.row(v).transpose(), &vdepth[static_cast<std::size_t>(v)]);
      int i, j;
      if (cellOf(pixel[static_cast<std::size_t>(v)], i, j)) activate(i, j);
    }
    const int n = size();
    // Bending energy |L d|^2 over the cells (L: the graph Laplacian of
    // neighbouring body cells; linear fields cost nothing inside, so a part
    // widened on both sides stretches about evenly and no kink forms at a pair;
    // the one-sided rows at the border charge them a little, and keep thin
    // parts, a few cells wide, in one piece).
    std::vector<Eigen::Triplet<double>> triplets;
    for (int k = 0; k < n; ++k) {
      int degree = 0;
      for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
        const int m = neighbour(k, di, dj);
        if (m < 0) continue;
        triplets.emplace_back(k, m, -1.0);
        ++degree;
      }
      triplets.emplace_back(k, k, static_cast<double>(degree));
    }
    Eigen::SparseMatrix<double> L(n, n);
    L.setFromTriplets(triplets.begin(), triplets.end());
    bending = Eigen::SparseMatrix<double>(L.transpose() * L);
    // The body's mid-depth per pixel: halfway between its front (the depth
    // buffer) and its back (the depth buffer of the mesh mirrored through the
    // focal plane; exact for orthographic cameras, which model from sketch
    // uses), blurred inside the projection so parts blend without a step.
    const Eigen::Vector3d f = camera.viewDirection();
    double focalDepth = 0;
    camera.project(camera.focalPoint, &focalDepth);
    TriMesh mirrored = mesh;
    for (Eigen::Index v = 0; v < nv; ++v) {
      const Eigen::Vector3d q = mesh.V.row(v).transpose();
      mirrored.V.row(v) = (q - 2.0 * (q - camera.focalPoint).dot(f) * f).transpose();
    }
    const cv::Mat backMirrored = depthBuffer(mirrored, camera);
    const cv::Mat body = depth < std::numeric_limits<float>::infinity();
    cv::Mat weight, midSum(depth.size(), CV_32F, cv::Scalar(0));
    body.convertTo(weight, CV_32F, 1.0 / 255.0);
    for (int y = 0; y < depth.rows; ++y)
      for (int x = 0; x < depth.cols; ++x)
        if (body.at<uchar>(y, x))
          midSum.at<float>(y, x) = 0.5f * (depth.at<float>(y, x) + static_cast<float>(2.0 * focalDepth) - backMirrored.at<float>(y, x));
    const double sigma = std::max(2.0, 1.5 * g);
    cv::GaussianBlur(midSum, midSum, cv::Size(0, 0), sigma);
    cv::GaussianBlur(weight, weight, cv::Size(0, 0), sigma);
    mid.assign(static_cast<std::size_t>(nv), std::numeric_limits<double>::quiet_NaN());
    for (Eigen::Index v = 0; v < nv; ++v) {
      const Eigen::Vector2d& p = pixel[static_cast<std::size_t>(v)];
      const int x = std::clamp(static_cast<int>(std::floor(p.x())), 0, depth.cols - 1), y = std::clamp(static_cast<int>(std::floor(p.y())), 0, depth.rows - 1);
      const float w = weight.at<float>(y, x);
      if (w > 1e-4f) mid[static_cast<std::size_t>(v)] = midSum.at<float>(y, x) / w;
    }
  }

  // The bending energy + the pairs at their cells (soft) + a tiny pull to
  // rest (parts without a pair stay; the system stays definite); then every
  // vertex moved by the field at its pixel and scaled in depth.
  TriMesh apply(const TriMesh& mesh, const Camera& camera, const std::vector<WarpPair>& pairs, const WarpField& field) const {
    const int n = size();
    if (n == 0) return mesh;
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
    Eigen::VectorXd diagonal = Eigen::VectorXd::Constant(n, 1e-6);
    for (const WarpPair& p : pairs) {
      int i, j;
      if (!cellOf(p.from, i, j)) continue;
      const int k = index[static_cast<std::size_t>(j) * gw + i];
      if (k < 0) continue;
      diagonal[k] += field.pairWeight;
      rhs.row(k) += field.pairWeight * (p.to - p.from).transpose();
    }
    Eigen::SparseMatrix<double> A = bending;
    for (int k = 0; k < n; ++k) A.coeffRef(k, k) += diagonal[k];
    A.makeCompressed();
    SparseSpdSolver solver;
    solver.compute(A);
    if (solver.info() != Eigen::Success) throw Error(ErrorCode::NumericalFailure, "silhouette warp: the field's system could not be factored");
    const Eigen::MatrixX2d d = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !d.allFinite())
      throw Error(ErrorCode::NumericalFailure, "silhouette warp: the field's system could not be solved");

    // The field's area ratio per cell (central differences where both
    // neighbours are body, one-sided at the border), averaged over neighbours.
    std::vector<double> area(static_cast<std::size_t>(n), 1.0);
    for (int k = 0; k < n; ++k) {
      Eigen::Matrix2d J = Eigen::Matrix2d::Identity();
      for (int axis = 0; axis < 2; ++axis) {
        const int a = neighbour(k, axis == 0 ? 1 : 0, axis == 0 ? 0 : 1), b = neighbour(k, axis == 0 ? -1 : 0, axis == 0 ? 0 : -1);
        Eigen::Vector2d diff = Eigen::Vector2d::Zero();
        if (a >= 0 && b >= 0) diff = 0.5 * (d.row(a) - d.row(b)).transpose();
        else if (a >= 0) diff = (d.row(a) - d.row(k)).transpose();
        else if (b >= 0) diff = (d.row(k) - d.row(b)).transpose();
        J.col(axis) += diff / g;
      }
      area[static_cast<std::size_t>(k)] = std::clamp(J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0), 0.5, 2.0);
    }
    const std::pair<int, int> around[4] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (int pass = 0; pass < 3; ++pass) {
      std::vector<double> next = area;
      for (int k = 0; k < n; ++k) {
        double s = area[static_cast<std::size_t>(k)];
        int c = 1;
        for (const auto& [di, dj] : around) {
          const int m = neighbour(k, di, dj);
          if (m >= 0) s += area[static_cast<std::size_t>(m)], ++c;
        }
        next[static_cast<std::size_t>(k)] = s / c;
      }
      area.swap(next);
    }

    // Each vertex: the field bilinear between the centres of the body's cells around it.
    TriMesh out = mesh;
    for (Eigen::Index v = 0; v < mesh.vertexCount(); ++v) {
      const Eigen::Vector2d& p = pixel[static_cast<std::size_t>(v)];
      const double fx = p.x() / g - 0.5, fy = p.y() / g - 0.5;
      const int i0 = static_cast<int>(std::floor(fx)), j0 = static_cast<int>(std::floor(fy));
      const double ax = fx - i0, ay = fy - j0;
      Eigen::Vector2d shift = Eigen::Vector2d::Zero();
      double ratio = 0, wsum = 0;
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
          const int i = i0 + di, j = j0 + dj;
          if (i < 0 || j < 0 || i >= gw || j >= gh) continue;
          const int k = index[static_cast<std::size_t>(j) * gw + i];
          if (k < 0) continue;
          const double w = (di ? ax : 1 - ax) * (dj ? ay : 1 - ay) + 1e-9;
          shift += w * d.row(k).transpose();
          ratio += w * area[static_cast<std::size_t>(k)];
          wsum += w;
        }
      if (wsum <= 0) continue; // no body cell around: off the image
      shift /= wsum, ratio /= wsum;
      const double z = vdepth[static_cast<std::size_t>(v)];
      const double centre = std::isnan(mid[static_cast<std::size_t>(v)]) ? z : mid[static_cast<std::size_t>(v)];
      const double zNew = centre + std::pow(ratio, field.depthExponent) * (z - centre);
      out.V.row(v) = camera.unproject(p + shift, zNew).transpose();
    }
    out.N.resize(0, 3);
    return out;
  }
};

} // namespace

TriMesh silhouetteWarp(const TriMesh& mesh, const Camera& camera, const std::vector<WarpPair>& pairs, const WarpField& field) {
  if (pairs.empty() || mesh.empty()) return mesh;
  if (field.gridPx < 1) throw Error(ErrorCode::InvalidArgument, "silhouette warp: the grid's cell must be at least 1 px");
  return WarpGrid(mesh, camera, field.gridPx, depthBuffer(mesh, camera)).apply(mesh, camera, pairs, field);
}

std::vector<int> turnedOverFaces(const Eigen::MatrixX3d& before, const Eigen::MatrixX3d& after, const Eigen::MatrixX3d* reference) {
  if (after.rows() != before.rows() || (reference && reference->rows() != before.rows()))
    throw Error(ErrorCode::InvalidArgument, "turned-over faces: the normals are of meshes with different faces");
  std::vector<int> out;
  for (Eigen::Index f = 0; f < before.rows(); ++f)
    if (before.row(f).dot(after.row(f)) < 0 ||
        (reference && reference->row(f).dot(before.row(f)) >= 0 && reference->row(f).dot(after.row(f)) < 0))
      out.push_back(static_cast<int>(f));
  return out;
}

SilhouetteWarpResult silhouetteWarpToRegion(const TriMesh& mesh, const Camera& camera, const cv::Mat& region,
                                            const SilhouetteWarpParams& params, const Eigen::MatrixX3d* reference) {
  if (reference && reference->rows() != mesh.faceCount())
    throw Error(ErrorCode::InvalidArgument, "silhouette warp: the reference normals do not match the mesh's faces");
  SilhouetteWarpResult r;
  const cv::Mat depth = depthBuffer(mesh, camera);
  r.pairs = pairsOnDepth(depth, region, params);
  if (r.pairs.empty()) {
    r.mesh = mesh;
    return r;
  }
  if (params.field.gridPx < 1) throw Error(ErrorCode::InvalidArgument, "silhouette warp: the grid's cell must be at least 1 px");
  const WarpGrid grid(mesh, camera, params.field.gridPx, depth); // once: the rounds differ only in their pairs
  const Eigen::MatrixX3d rest = faceNormals(mesh);
  for (int round = 0;; ++round) {
    r.mesh = grid.apply(mesh, camera, r.pairs, params.field);
    std::vector<Eigen::Vector2d> folds; // where the turned-over faces lay in the image
    for (int f : turnedOverFaces(rest, faceNormals(r.mesh), reference))
      folds.push_back(camera.project((mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))).transpose() / 3.0));
    r.flippedFaces = static_cast<int>(folds.size());
    if (folds.empty() || round >= params.foldReleaseRounds) break;
    const double radius = params.foldReleasePx * (round + 1);
    cv::Mat near(camera.height, camera.width, CV_8U, cv::Scalar(0));
    for (const Eigen::Vector2d& c : folds) cv::circle(near, cv::Point2d(c.x(), c.y()), static_cast<int>(std::ceil(radius)), cv::Scalar(255), cv::FILLED);
    std::vector<WarpPair> kept;
    for (const WarpPair& p : r.pairs) {
      int x, y;
      if (inside(near, p.from, x, y) && near.at<uchar>(y, x)) continue;
      kept.push_back(p);
    }
    if (kept.size() == r.pairs.size()) break; // the folds lie away from every pair
    r.releasedPairs += static_cast<int>(r.pairs.size() - kept.size());
    r.pairs.swap(kept);
    ++r.rounds;
  }
  return r;
}

} // namespace sb
