// Offscreen rendering (needs an X display: skipped without one).
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <vtkPolyData.h>

#include "algorithms/core/camera.h"
#include "algorithms/core/error.h"
#include "workbench/filters/offscreen_renderer.h"
#include "workbench/filters/vtk_conversions.h"
#include "tests/test_util.h"

using namespace sb;

namespace {
int darkPixels(const cv::Mat& bgr) {
  int n = 0;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) n += bgr.at<cv::Vec3b>(y, x)[0] < 128 ? 1 : 0;
  return n;
}
} // namespace

TEST(Rendering, SilhouetteOfACubeFromTheFrontIsASquare) {
  SB_REQUIRE_DISPLAY();
  const TriMesh cube = test::unitCube();
  const Camera cam = cameraForView({0, 0}, cube, 101);
  OffscreenRenderer r;
  RenderOptions opt;
  opt.style = RenderStyle::Silhouette;
  const cv::Mat img = r.render(toPolyData(cube), cam, opt);
  ASSERT_EQ(img.rows, 101);
  ASSERT_EQ(img.cols, 101);
  // The unit face spans 1 of the 2 * 1.05 * sqrt(3)/2 world units of the view:
  // about 101 / 1.8187 = 55.5 px a side.
  const double side = 101.0 / (2 * 1.05 * std::sqrt(3.0) / 2.0);
  EXPECT_NEAR(darkPixels(img), side * side, 0.06 * side * side);
  EXPECT_LT(img.at<cv::Vec3b>(50, 50)[0], 50);  // centre is black
  EXPECT_GT(img.at<cv::Vec3b>(2, 2)[0], 200);   // corner is background
}

TEST(Rendering, LineDrawingHasOnlyThinLinesAndSurfaceIsShaded) {
  SB_REQUIRE_DISPLAY();
  const TriMesh cube = test::unitCube();
  const Camera cam = cameraForView({30, 20}, cube, 128);
  OffscreenRenderer r;
  RenderOptions lines;
  lines.style = RenderStyle::Lines;
  const cv::Mat l = r.render(toPolyData(cube), cam, lines);
  const int ink = darkPixels(l);
  EXPECT_GT(ink, 100);                 // the cube's visible edges
  EXPECT_LT(ink, 128 * 128 / 8);       // but no filled area
  const cv::Mat s = r.render(toPolyData(cube), cam, RenderOptions{});
  cv::Scalar mean, stddev;
  cv::meanStdDev(s, mean, stddev);
  EXPECT_GT(stddev[0], 10.0) << "a shaded surface on a white background is not uniform";
}

TEST(Rendering, EmptyMeshIsAnError) {
  SB_REQUIRE_DISPLAY();
  OffscreenRenderer r;
  EXPECT_THROW(r.render(toPolyData(TriMesh{}), Camera{}, {}), Error);
}
