#include "evaluation/line_figures.h"

#include <opencv2/imgproc.hpp>

#include "algorithms/correspondence/outline_matching.h"
#include "algorithms/deformation/model_from_sketch.h"

namespace sb {

namespace {
void drawLines(cv::Mat& img, const std::vector<Polyline2>& lines, const cv::Scalar& colour) {
  for (const auto& c : lines) {
    std::vector<cv::Point> pts;
    for (const auto& q : c.points) pts.emplace_back(cvRound(q.x()), cvRound(q.y()));
    cv::polylines(img, pts, c.closed, colour, 1, cv::LINE_AA);
  }
}
} // namespace

cv::Mat contoursFigure(int size, const std::vector<Polyline2>& occluding, const std::vector<Polyline2>& suggestive) {
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  drawLines(img, occluding, cv::Scalar(0, 0, 0));
  drawLines(img, suggestive, cv::Scalar(178, 114, 0));
  return img;
}

cv::Mat sketchSkeletonFigure(const Sketch& sketch, const SketchSkeleton& s) {
  cv::Mat img(sketch.canvasHeight, sketch.canvasWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  for (const auto& st : sketch.strokes) {
    std::vector<cv::Point> pts;
    for (const auto& q : st.points) pts.emplace_back(cvRound(q.position.x()), cvRound(q.position.y()));
    cv::polylines(img, pts, false, cv::Scalar(40, 40, 40), 2, cv::LINE_AA);
  }
  for (const auto& b : s.branches)
    for (std::size_t i = 1; i < b.size(); ++i)
      cv::line(img, cv::Point(cvRound(b[i - 1].x()), cvRound(b[i - 1].y())), cv::Point(cvRound(b[i].x()), cvRound(b[i].y())),
               cv::Scalar(0, 94, 213), 2, cv::LINE_AA);
  for (const auto& q : s.joints) cv::circle(img, cv::Point(cvRound(q.x()), cvRound(q.y())), 5, cv::Scalar(178, 114, 0), -1);
  return img;
}

cv::Mat modelMatchingFigure(const ModelFromSketchResult& r) {
  const Camera& cam = r.session.camera;
  cv::Mat img(cam.height, cam.width, CV_8UC3, cv::Scalar(255, 255, 255));
  img.setTo(cv::Scalar(225, 225, 225), r.region);
  for (const auto& loop : projectedOutline(r.skinned, cam)) {
    std::vector<cv::Point> pts;
    for (const auto& p : loop.pixels) pts.emplace_back(cvRound(p.x()), cvRound(p.y()));
    cv::polylines(img, pts, true, cv::Scalar(200, 90, 30), 1, cv::LINE_AA);
  }
  for (const auto& c : r.session.curves) {
    const Stroke& st = r.session.sketch.strokes[static_cast<std::size_t>(c.sketchStroke)];
    std::vector<cv::Point> pts;
    for (const auto& p : st.points) pts.emplace_back(cvRound(p.position.x()), cvRound(p.position.y()));
    cv::polylines(img, pts, false, cv::Scalar(40, 40, 220), 2, cv::LINE_AA);
    for (const auto& [si, ci] : c.anchors) {
      const Eigen::Vector2d a = st.points[static_cast<std::size_t>(si)].position;
      const Eigen::Vector2d b = cam.project(c.guidedContour.points[static_cast<std::size_t>(ci)]);
      cv::line(img, cv::Point(cvRound(a.x()), cvRound(a.y())), cv::Point(cvRound(b.x()), cvRound(b.y())), cv::Scalar(40, 170, 40), 1, cv::LINE_AA);
      cv::circle(img, cv::Point(cvRound(a.x()), cvRound(a.y())), 3, cv::Scalar(40, 170, 40), -1);
    }
  }
  // The skeleton step's limbs: the template's before the step (magenta), the sketch's (orange), targets (dots).
  auto poly = [&](const std::vector<Eigen::Vector2d>& path, const cv::Scalar& colour) {
    std::vector<cv::Point> pts;
    for (const auto& p : path) pts.emplace_back(cvRound(p.x()), cvRound(p.y()));
    cv::polylines(img, pts, false, colour, 1, cv::LINE_AA);
  };
  for (const auto& l : r.limbs.rig) poly(l.path, cv::Scalar(200, 40, 200));
  for (const auto& l : r.limbs.sketch) poly(l.path, cv::Scalar(0, 140, 255));
  for (const auto& j : r.limbs.sketchJoints) cv::circle(img, cv::Point(cvRound(j.position.x()), cvRound(j.position.y())), 2, cv::Scalar(0, 100, 200), -1);
  for (const auto& [s, t] : r.limbs.pairs) {
    const auto& a = r.limbs.sketch[static_cast<std::size_t>(s)].path.back();
    const auto& b = r.limbs.rig[static_cast<std::size_t>(t)].path.back();
    cv::line(img, cv::Point(cvRound(a.x()), cvRound(a.y())), cv::Point(cvRound(b.x()), cvRound(b.y())), cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return img;
}

} // namespace sb
