// The modelling-from-a-sketch measures (evaluation/modelling_metrics.h) on
// hand-made masks, sketches and a square plate whose answers are known.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/correspondence/outline_matching.h"
#include "evaluation/modelling_metrics.h"
#include "tests/test_util.h"

using namespace sb;

namespace {

Stroke polyline(const std::vector<Eigen::Vector2d>& corners, double step = 2.0) {
  Stroke s;
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const Eigen::Vector2d a = corners[k], b = corners[k + 1];
    const int n = std::max(1, static_cast<int>((b - a).norm() / step));
    for (int i = 0; i < n; ++i) s.points.push_back({a + (b - a) * (static_cast<double>(i) / n), 0.0, 1.0});
  }
  s.points.push_back({corners.back(), 0.0, 1.0});
  return s;
}

Sketch squareSketch(double lo, double hi, int canvas) {
  Sketch sk;
  sk.canvasWidth = sk.canvasHeight = canvas;
  sk.strokes = {polyline({{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}, {lo, lo}})};
  return sk;
}

// A 2 x 2 plate at z = 0 seen from the front by an orthographic camera of
// 400 px and 100 px per unit: the plate covers pixels 100..300.
TriMesh plate() {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  return m;
}

Camera front400() {
  Camera c;
  c.position = {0, 0, 5};
  c.parallelScale = 2.0;
  c.width = c.height = 400;
  return c;
}

} // namespace

TEST(ModellingMetrics, MaskIoUIsTheIntersectionOverTheUnion) {
  cv::Mat a = cv::Mat::zeros(100, 100, CV_8U), b = a.clone();
  a.rowRange(0, 50).setTo(255);
  b.rowRange(25, 75).setTo(255);
  EXPECT_NEAR(maskIoU(a, b), 25.0 / 75.0, 1e-12);
  EXPECT_DOUBLE_EQ(maskIoU(a, a), 1.0);
  EXPECT_DOUBLE_EQ(maskIoU(cv::Mat::zeros(10, 10, CV_8U), cv::Mat::zeros(10, 10, CV_8U)), 0.0);
  test::expectError(ErrorCode::InvalidArgument, [&] { maskIoU(a, cv::Mat::zeros(10, 10, CV_8U)); }, "one size");
}

TEST(ModellingMetrics, TheSketchIoUMeasuresFromTheStrokesCentreLines) {
  // A square drawn from (100, 100) to (300, 300) against a model covering exactly that square.
  const Sketch sk = squareSketch(100, 300, 400);
  const cv::Mat region = sketchRegion(sk);
  cv::Mat model = cv::Mat::zeros(400, 400, CV_8U);
  model(cv::Rect(100, 100, 200, 200)).setTo(255);
  const double centre = sketchIoU(region, model), inked = maskIoU(region, model);
  EXPECT_GT(centre, 0.985);
  EXPECT_LT(inked, centre); // the ink band outside the lines counted against the model
  // A model 10 px narrower on every side: (180 / 200)^2 of the square.
  cv::Mat small = cv::Mat::zeros(400, 400, CV_8U);
  small(cv::Rect(110, 110, 180, 180)).setTo(255);
  EXPECT_NEAR(sketchIoU(region, small), 0.81, 0.015);
  // The same at the sketch set's canvas size.
  const cv::Mat big = sketchRegion(squareSketch(200, 800, 1024));
  cv::Mat exact = cv::Mat::zeros(1024, 1024, CV_8U);
  exact(cv::Rect(200, 200, 600, 600)).setTo(255);
  EXPECT_GT(sketchIoU(big, exact), 0.99);
}

TEST(ModellingMetrics, TheStrokeFitIsTheDistanceToTheProjectedOutlineIn1024PxUnits) {
  const TriMesh m = plate();
  const Camera cam = front400();
  // The plate's top edge redrawn exactly, then 10 px above it (25.6 px in a 1024 px view).
  Sketch sk;
  sk.canvasWidth = sk.canvasHeight = 400;
  sk.strokes = {polyline({{120, 100}, {280, 100}})};
  FitSummary on = summarizeFit(strokeToSilhouettePx(m, cam, sk));
  EXPECT_LT(on.meanPx, 1.5 * 2.56);
  sk.strokes = {polyline({{120, 90}, {280, 90}})};
  const FitSummary off = summarizeFit(strokeToSilhouettePx(m, cam, sk));
  EXPECT_NEAR(off.meanPx, 10 * 2.56, 1.5 * 2.56);
  EXPECT_NEAR(off.maxPx, off.meanPx, 2.56);
}
