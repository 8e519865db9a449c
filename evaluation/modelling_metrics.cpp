#include "evaluation/modelling_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "algorithms/contours/silhouette.h"
#include "algorithms/core/error.h"
#include "algorithms/descriptors/shape3d.h"

namespace sb {

cv::Mat projectionMask(const TriMesh& mesh, const Camera& camera) {
  return depthBuffer(mesh, camera) < std::numeric_limits<float>::infinity();
}

double maskIoU(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != CV_8U || b.type() != CV_8U) throw Error(ErrorCode::InvalidArgument, "maskIoU: masks of one size and type CV_8U are needed");
  const int inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
  return uni > 0 ? static_cast<double>(inter) / uni : 0.0;
}

double sketchIoU(const cv::Mat& sketchRegion, const cv::Mat& projection) {
  if (sketchRegion.type() != CV_8U) throw Error(ErrorCode::InvalidArgument, "sketch IoU: the sketch region must be CV_8U");
  cv::Mat centre;
  // sketchRegion's 3 px lines reach 2 px beyond their centre once the inside is filled (measured: a square drawn
  // on 100..300 fills 98..302, on any canvas: the line width is in canvas pixels).
  cv::erode(sketchRegion, centre, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
  return maskIoU(centre, projection);
}

std::vector<double> strokeToSilhouettePx(const TriMesh& mesh, const Camera& camera, const Sketch& sketch, const cv::Mat* region,
                                         double tolPx) {
  const cv::Mat mask = projectionMask(mesh, camera);
  cv::Mat inner;
  cv::erode(mask, inner, cv::Mat());
  cv::Mat dist;
  cv::distanceTransform(~(mask & ~inner), dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat toBorder;
  if (region) {
    if (region->size() != mask.size()) throw Error(ErrorCode::InvalidArgument, "stroke fit: the sketch region and the camera differ in size");
    cv::Mat rin;
    cv::erode(*region, rin, cv::Mat());
    cv::distanceTransform(~(*region & ~rin), toBorder, cv::DIST_L2, 3);
  }
  const double scale = 1024.0 / std::max(camera.width, camera.height);
  std::vector<double> out;
  for (const auto& s : sketch.strokes)
    for (const auto& p : s.points) {
      const int x = std::clamp(static_cast<int>(std::floor(p.position.x())), 0, dist.cols - 1);
      const int y = std::clamp(static_cast<int>(std::floor(p.position.y())), 0, dist.rows - 1);
      if (region && toBorder.at<float>(y, x) > tolPx) continue; // an interior line
      // Beyond the image the clamp undercounts: add the distance to the image.
      const double outside = std::hypot(p.position.x() - (x + 0.5), p.position.y() - (y + 0.5));
      out.push_back((dist.at<float>(y, x) + (outside > 1.0 ? outside : 0.0)) * scale);
    }
  return out;
}

FitSummary summarizeFit(std::vector<double> d) {
  FitSummary s;
  if (d.empty()) return s;
  std::sort(d.begin(), d.end());
  double sum = 0;
  for (double v : d) sum += v;
  s.meanPx = sum / static_cast<double>(d.size());
  s.p95Px = d[std::min(d.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(d.size()))) - 1)];
  s.maxPx = d.back();
  return s;
}

namespace {

double pixelsPerUnit(const Camera& c, double depth) {
  if (c.orthographic) return 0.5 * c.height / c.parallelScale;
  return 0.5 * c.height / (depth * std::tan(0.5 * c.viewAngleDeg * 3.14159265358979323846 / 180.0));
}

// Points of `from` (seen by camera a) carried into the world of camera b.
Eigen::MatrixX3d carry(const Eigen::MatrixX3d& pts, const Camera& a, double za, const Camera& b, double zb) {
  Eigen::MatrixX3d out(pts.rows(), 3);
  const double ratio = pixelsPerUnit(a, za) / pixelsPerUnit(b, zb);
  for (Eigen::Index i = 0; i < pts.rows(); ++i) {
    double z = 0;
    const Eigen::Vector2d px = a.project(pts.row(i).transpose(), &z);
    out.row(i) = b.unproject(px, zb + (z - za) * ratio).transpose();
  }
  return out;
}

double meanDepth(const Eigen::MatrixX3d& pts, const Camera& c) {
  double s = 0;
  for (Eigen::Index i = 0; i < pts.rows(); ++i) {
    double z = 0;
    c.project(pts.row(i).transpose(), &z);
    s += z;
  }
  return pts.rows() ? s / static_cast<double>(pts.rows()) : 0.0;
}

double meanNearest(const Eigen::MatrixX3d& a, const Eigen::MatrixX3d& b) {
  double sum = 0;
  for (Eigen::Index i = 0; i < a.rows(); ++i) sum += std::sqrt((b.rowwise() - a.row(i)).rowwise().squaredNorm().minCoeff());
  return a.rows() ? sum / static_cast<double>(a.rows()) : 0.0;
}

} // namespace

double alignedSurfaceDistancePercent(const TriMesh& model, const Camera& modelCamera, const TriMesh& truth,
                                     const Camera& truthCamera, int samples) {
  if (model.empty() || truth.empty()) throw Error(ErrorCode::InvalidMesh, "surface distance: an empty mesh");
  const Eigen::MatrixX3d m = sampleSurface(model, samples, 7), t = sampleSurface(truth, samples, 11);
  const double zm = meanDepth(m, modelCamera), zt = meanDepth(t, truthCamera);
  const Eigen::MatrixX3d mInT = carry(m, modelCamera, zm, truthCamera, zt);
  const double d = 0.5 * (meanNearest(mInT, t) + meanNearest(t, mInT));
  return 100.0 * d / boundingBox(truth).diagonal();
}

} // namespace sb
