// Line figures (evaluation/line_figures.h): lines land on the pixels they
// pass through, in their colours, on white.
#include <gtest/gtest.h>

#include "evaluation/line_figures.h"

using namespace sb;

namespace {
Polyline2 segment(double x0, double y0, double x1, double y1) {
  Polyline2 p;
  p.points = {Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1)};
  return p;
}
} // namespace

TEST(LineFigures, ContoursAreBlackAndSuggestiveContoursBlueOnWhite) {
  const cv::Mat img = contoursFigure(64, {segment(10, 20, 50, 20)}, {segment(10, 40, 50, 40)});
  ASSERT_EQ(img.rows, 64);
  ASSERT_EQ(img.cols, 64);
  ASSERT_EQ(img.type(), CV_8UC3);
  EXPECT_EQ(img.at<cv::Vec3b>(5, 5), cv::Vec3b(255, 255, 255));   // paper
  const cv::Vec3b black = img.at<cv::Vec3b>(20, 30); // on the occluding contour
  for (int c = 0; c < 3; ++c) EXPECT_LE(black[c], 30);
  // BGR (178, 114, 0), blended a little with the paper by the anti-aliasing of a 1 px line.
  const cv::Vec3b blue = img.at<cv::Vec3b>(40, 30);
  EXPECT_NEAR(blue[0], 178, 30);
  EXPECT_NEAR(blue[1], 114, 30);
  EXPECT_NEAR(blue[2], 0, 30);
  EXPECT_EQ(img.at<cv::Vec3b>(30, 30), cv::Vec3b(255, 255, 255)); // between the two
}

TEST(LineFigures, SketchSkeletonShowsStrokesBonesAndJoints) {
  Sketch sketch;
  sketch.canvasWidth = 80;
  sketch.canvasHeight = 60;
  Stroke st;
  st.points = {{Eigen::Vector2d(5, 50), 0, 1}, {Eigen::Vector2d(75, 50), 0.1, 1}};
  sketch.strokes.push_back(st);
  SketchSkeleton s;
  s.joints = {Eigen::Vector2d(20, 20), Eigen::Vector2d(60, 20)};
  s.jointRadius = {5, 5};
  s.jointDegree = {1, 1};
  s.bones = {{0, 1}};
  s.branches = {{Eigen::Vector2d(20, 20), Eigen::Vector2d(60, 20)}};
  const cv::Mat img = sketchSkeletonFigure(sketch, s);
  ASSERT_EQ(img.rows, 60);
  ASSERT_EQ(img.cols, 80);
  EXPECT_EQ(img.at<cv::Vec3b>(50, 40), cv::Vec3b(40, 40, 40));   // the stroke
  EXPECT_EQ(img.at<cv::Vec3b>(20, 40), cv::Vec3b(0, 94, 213));   // the bone, orange
  EXPECT_EQ(img.at<cv::Vec3b>(20, 20), cv::Vec3b(178, 114, 0));  // a joint, blue, over its bone
  EXPECT_EQ(img.at<cv::Vec3b>(35, 40), cv::Vec3b(255, 255, 255));
}
