// Line-of-action posing (thesis 5.3.1.8-5.3.1.9, eq 5.4-5.5).
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "algorithms/boxes/line_of_action.h"
#include "algorithms/core/error.h"

using namespace sb;

namespace {
Polyline2 strokeThrough(const std::vector<Eigen::Vector2d>& pts, int perSegment = 20) {
  Polyline2 s;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i)
    for (int k = 0; k < perSegment; ++k) s.points.push_back(pts[i] + (pts[i + 1] - pts[i]) * (double(k) / perSegment));
  s.points.push_back(pts.back());
  return s;
}
} // namespace

TEST(LineOfAction, ABentChainStraightensAlongAStraightStroke) {
  BoneChain2D c;
  c.root = {0, 0};
  c.lengths = {40, 30, 50};
  c.angles = {0.5, -0.6, 0.9};
  const LineOfActionResult r = fitLineOfAction(c, strokeThrough({{0, 10}, {120, 10}}));
  for (double a : r.chain.angles) EXPECT_NEAR(std::remainder(a, 2 * M_PI), 0.0, 1e-3);
  for (const auto& j : chainJoints(r.chain)) EXPECT_NEAR(j.y(), 10.0, 0.05);
  EXPECT_LT(r.fitErrorPx, 0.05);
  EXPECT_LE(r.iterations, 20);
}

TEST(LineOfAction, APoseDrawnAsAStrokeIsRecovered) {
  BoneChain2D target;
  target.root = {100, 100};
  target.lengths = {60, 45, 50, 40};
  target.angles = {0.3, -0.2, 0.6, 1.1};
  BoneChain2D start = target;
  start.angles = {0, 0, 0, 0};
  start.root = {90, 110};
  const auto joints = chainJoints(target);
  // The stroke bends at the target's joints, where its Hermite tangent is the mean of the two bones': the
  // tangent term (eq 5.4) then pulls a few px off the exact pose; without it the pose is exact.
  const LineOfActionResult r = fitLineOfAction(start, strokeThrough(joints));
  EXPECT_LT(r.fitErrorPx, 3.0);
  const auto got = chainJoints(r.chain);
  for (std::size_t i = 0; i < joints.size(); ++i) EXPECT_LT((got[i] - joints[i]).norm(), 6.0) << i;
  LineOfActionParams positionsOnly;
  positionsOnly.lambdaT = 0;
  const LineOfActionResult exact = fitLineOfAction(start, strokeThrough(joints), positionsOnly);
  EXPECT_LT(exact.fitErrorPx, 0.1);
  const auto gotExact = chainJoints(exact.chain);
  for (std::size_t i = 0; i < joints.size(); ++i) EXPECT_LT((gotExact[i] - joints[i]).norm(), 0.5) << i;
}

TEST(LineOfAction, BoxesTurnAboutTheViewAxisToFollowTheStroke) {
  // Three boxes in a row along x (long edge x), as a limb drawn sideways.
  std::vector<BoxSolution> boxes(3);
  for (int i = 0; i < 3; ++i) {
    boxes[i].lengths = Eigen::Vector3d(60, 20, 20);
    boxes[i].rotation = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix(); // a little depth
    boxes[i].originPx = Eigen::Vector2d(100 + 60 * i, 300);
  }
  // A vertical stroke downwards on the screen (pixels, y down).
  Polyline2 stroke = strokeThrough({{100, 300}, {100, 480}});
  LineOfActionResult r;
  const auto posed = poseBoxChain(boxes, stroke, {}, &r);
  EXPECT_LT(r.fitErrorPx, 1.0);
  for (const auto& b : posed) {
    EXPECT_NEAR(b.rotation.determinant(), 1.0, 1e-12);
    // The long edge now points along the stroke in the image (|y| component ~ 1 in the view frame).
    EXPECT_GT(std::abs(b.rotation.col(0).normalized().y()), 0.95);
    EXPECT_EQ(b.lengths, boxes[0].lengths);
  }
  Polyline2 dot;
  dot.points = {Eigen::Vector2d(1, 1)};
  EXPECT_THROW(poseBoxChain(boxes, dot), Error);
  EXPECT_THROW(fitLineOfAction(BoneChain2D{}, stroke), Error);
}
