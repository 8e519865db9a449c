// Occluding contours on shapes whose contour is known exactly.
#include <cmath>

#include <gtest/gtest.h>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/core/error.h"
#include "tests/test_util.h"

using namespace sb;

TEST(OccludingContours, SphereSeenAlongMinusZHasItsEquatorAsOneClosedCurve) {
  // 15 stacks: no vertex ring on the equator. With vertex normals n = p/r,
  // g = n.v = z/r is linear along every edge, so the crossings lie exactly on z = 0.
  TriMesh s = test::uvSphere(2.0, 15, 24);
  s.N = s.V / 2.0;
  const Camera cam = cameraForView({0, 90}, Eigen::Vector3d::Zero(), 2.0, 512); // looking down -Y ...
  (void)cam;
  Camera front = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 2.0, 512);      // ... and along -Z
  const OccludingContours c = occludingContours(s, front);
  ASSERT_EQ(c.curves.size(), 1u);
  EXPECT_TRUE(c.curves[0].closed);
  // The equator band of 24 slices: one crossing per vertical edge and per diagonal between the two rings.
  EXPECT_EQ(c.curves[0].size(), 48u);
  for (const auto& p : c.curves[0].points) {
    EXPECT_NEAR(p.z(), 0.0, 1e-12);
    EXPECT_LE(p.head<2>().norm(), 2.0 + 1e-12);
    EXPECT_GE(p.head<2>().norm(), 2.0 * std::cos(M_PI / 24) * std::sin(M_PI * 7 / 15) - 1e-9);
  }
  // Band |n.v| <= 0.3: the rings whose |cos(theta)| <= 0.3, i.e. theta in [72.54, 107.46] degrees.
  int expected = 0;
  for (int i = 1; i < 15; ++i) expected += std::abs(std::cos(M_PI * i / 15)) <= 0.3 ? 24 : 0;
  EXPECT_EQ(static_cast<int>(c.bandVertices.size()), expected);
  // Each point records the edge it lies on, with t in (0, 1).
  for (const auto& q : c.points[0]) {
    EXPECT_GT(q.t, 0.0);
    EXPECT_LT(q.t, 1.0);
  }
}

TEST(OccludingContours, ProjectionOfTheEquatorIsACircleInTheImage) {
  TriMesh s = test::uvSphere(1.0, 11, 32);
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.0, 1000);
  const auto curves2 = projectCurves(occludingContours(s, cam).curves, cam);
  ASSERT_EQ(curves2.size(), 1u);
  for (const auto& p : curves2[0].points) {
    const double r = (p - Eigen::Vector2d(500, 500)).norm();
    EXPECT_LT(r, 500 / 1.05 + 1e-6);
    EXPECT_GT(r, 0.95 * 500 / 1.05);
  }
}

TEST(OccludingContours, PerspectiveContourOfASphereLiesBehindTheEquator) {
  // Seen from a finite distance the contour is a small circle on the near
  // side of the equator (z > 0 for an eye on +z).
  TriMesh s = test::uvSphere(1.0, 31, 48);
  s.N = s.V;
  Camera cam = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.0, 512);
  cam.orthographic = false;
  cam.position = {0, 0, 4};
  const OccludingContours c = occludingContours(s, cam);
  ASSERT_EQ(c.curves.size(), 1u);
  // Exact: the tangent cone from distance 4 touches the unit sphere at z = 1/4.
  double meanZ = 0;
  for (const auto& p : c.curves[0].points) meanZ += p.z();
  meanZ /= c.curves[0].size();
  EXPECT_NEAR(meanZ, 0.25, 0.02);
}

TEST(OccludingContours, BadInput) {
  EXPECT_THROW(occludingContours(TriMesh{}, Camera{}), Error);
  OccludingContourParams p;
  p.bandThreshold = 2;
  EXPECT_THROW(occludingContours(test::unitCube(), Camera{}, p), Error);
}
