#include "evaluation/deformation_gallery.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "workbench/filters/offscreen_renderer.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb {

std::vector<Camera> galleryCameras(const Session& session, int tile) {
  if (tile < 32) throw Error(ErrorCode::InvalidArgument, "gallery tiles must be at least 32 px");
  const Camera& c = session.camera;
  Camera view = c;
  view.width = view.height = tile;
  if (c.width != c.height) view.parallelScale = c.parallelScale * std::max(c.width, c.height) / c.height;
  // Close-up: the sketch's bounding box with a margin, centred.
  Eigen::Vector2d lo(HUGE_VAL, HUGE_VAL), hi(-HUGE_VAL, -HUGE_VAL);
  for (const auto& curve : session.curves)
    for (const auto& p : session.sketch.strokes.at(static_cast<std::size_t>(curve.sketchStroke)).points) {
      lo = lo.cwiseMin(p.position);
      hi = hi.cwiseMax(p.position);
    }
  Camera zoom = view;
  if (lo.x() <= hi.x()) {
    const double depth = (c.focalPoint - c.position).norm();
    const Eigen::Vector3d centre = c.unproject(0.5 * (lo + hi), depth);
    const double extentPx = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 40.0});
    // World units per session pixel at the focal depth.
    const double perPx = (c.unproject(Eigen::Vector2d(1, 0), depth) - c.unproject(Eigen::Vector2d(0, 0), depth)).norm();
    const Eigen::Vector3d shift = centre - c.focalPoint;
    zoom.position += shift;
    zoom.focalPoint += shift;
    if (zoom.orthographic) zoom.parallelScale = 0.5 * 1.3 * extentPx * perPx;
    else zoom.viewAngleDeg = std::clamp(view.viewAngleDeg * 1.3 * extentPx / c.height, 2.0, view.viewAngleDeg);
  }
  Camera side = view;
  const Eigen::AngleAxisd turn(M_PI / 2, c.up.normalized());
  side.position = c.focalPoint + turn * (c.position - c.focalPoint);
  return {view, zoom, side};
}

cv::Mat deformationGallery(const std::vector<GalleryColumn>& columns, const Session& session, int tile,
                           OffscreenRenderer& renderer, const Sketch* wholeSketch) {
  if (columns.empty()) throw Error(ErrorCode::InvalidArgument, "a deformation gallery needs at least one mesh");
  const std::vector<Camera> cams = galleryCameras(session, tile);
  const int label = 28;
  cv::Mat out(label + static_cast<int>(cams.size()) * tile, static_cast<int>(columns.size()) * tile, CV_8UC3,
              cv::Scalar(255, 255, 255));
  for (std::size_t col = 0; col < columns.size(); ++col) {
    const auto poly = toPolyData(columns[col].mesh);
    cv::putText(out, columns[col].label, cv::Point(static_cast<int>(col) * tile + 8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.6,
                cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    for (std::size_t row = 0; row < cams.size(); ++row) {
      cv::Mat img = renderer.render(poly, cams[row]);
      if (img.channels() == 1) cv::cvtColor(img, img, cv::COLOR_GRAY2BGR);
      if (row < 2 && (col == 0 || wholeSketch)) {
        // The sketch, mapped from the session camera into this one.
        const double depth = (session.camera.focalPoint - session.camera.position).norm();
        auto draw = [&](const Stroke& stroke) {
          std::vector<cv::Point> line;
          for (const auto& p : stroke.points) {
            const Eigen::Vector2d q = cams[row].project(session.camera.unproject(p.position, depth));
            line.emplace_back(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
          }
          cv::polylines(img, line, false, cv::Scalar(30, 30, 220), 1, cv::LINE_AA);
        };
        if (wholeSketch)
          for (const auto& stroke : wholeSketch->strokes) draw(stroke);
        else
          for (const auto& curve : session.curves) draw(session.sketch.strokes.at(static_cast<std::size_t>(curve.sketchStroke)));
      }
      cv::rectangle(img, cv::Rect(0, 0, img.cols, img.rows), cv::Scalar(210, 210, 210), 1);
      img.copyTo(out(cv::Rect(static_cast<int>(col) * tile, label + static_cast<int>(row) * tile, tile, tile)));
    }
  }
  return out;
}

} // namespace sb
