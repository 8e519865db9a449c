// Occluding contours on shapes whose contour is known exactly.
#include <cmath>

#include <gtest/gtest.h>

#include "algorithms/contours/curvature.h"
#include "algorithms/contours/occluding_contours.h"
#include "algorithms/contours/silhouette.h"
#include "algorithms/contours/suggestive_contours.h"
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

namespace {
// An open cylinder of radius r along Z (no caps).
TriMesh cylinder(double r, int slices, int rings, double height) {
  TriMesh m;
  m.V.resize(slices * (rings + 1), 3);
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < slices; ++j) {
      const double a = 2 * M_PI * j / slices;
      m.V.row(i * slices + j) << r * std::cos(a), r * std::sin(a), height * i / rings - height / 2;
    }
  m.F.resize(2 * slices * rings, 3);
  int k = 0;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < slices; ++j) {
      const int a = i * slices + j, b = i * slices + (j + 1) % slices, c = a + slices, d = b + slices;
      m.F.row(k++) << a, b, d;
      m.F.row(k++) << a, d, c;
    }
  return m;
}

// A height field z = h exp(-(x^2 + y^2)) on [-2, 2]^2 (a bump on a plane).
TriMesh bump(int n, double h) {
  TriMesh m = test::grid(n);
  for (int v = 0; v < m.vertexCount(); ++v) {
    const double x = m.V(v, 0) / n * 4 - 2, y = m.V(v, 1) / n * 4 - 2;
    m.V.row(v) << x, y, h * std::exp(-(x * x + y * y));
  }
  return m;
}
} // namespace

TEST(Curvature, SphereHasBothCurvaturesOneOverR) {
  const TriMesh s = test::uvSphere(2.0, 40, 80);
  const Curvatures c = principalCurvatures(s);
  int checked = 0;
  for (int v = 0; v < s.vertexCount(); ++v) {
    if (std::abs(s.V(v, 2)) > 1.6) continue; // away from the poles' fans
    EXPECT_NEAR(c.k1[v], 0.5, 0.02);
    EXPECT_NEAR(c.k2[v], 0.5, 0.02);
    EXPECT_LT(c.dcurv.row(v).cwiseAbs().maxCoeff(), 0.02); // constant curvature: no derivative
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(Curvature, CylinderHasOneOverRAroundAndZeroAlong) {
  const TriMesh cyl = cylinder(1.0, 64, 20, 4.0);
  const Curvatures c = principalCurvatures(cyl);
  for (int v = 64 * 5; v < 64 * 15; ++v) { // interior rings
    EXPECT_NEAR(c.k1[v], 1.0, 0.03);
    EXPECT_NEAR(c.k2[v], 0.0, 0.03);
    EXPECT_GT(std::abs(c.d2(v, 2)), 0.99) << "the flat direction is the axis";
  }
}

TEST(SuggestiveContours, NoneOnASphereSomeAroundABump) {
  const TriMesh s = test::uvSphere(1, 30, 60);
  const Camera cam = cameraForView({20, 10}, Eigen::Vector3d::Zero(), 1.0, 512);
  EXPECT_TRUE(suggestiveContours(s, cam).curves.empty()) << "kr > 0 everywhere on a sphere";
  // A Gaussian bump seen obliquely: its suggestive contours lie on the concave
  // skirt around it (radial inflection of exp(-r^2) at r = 0.71), in front of the eye side.
  const TriMesh b = bump(80, 1.0);
  Camera oblique = cameraForView({0, 0}, b, 512);
  oblique.position = Eigen::Vector3d(0, -6, 4);
  oblique.focalPoint = Eigen::Vector3d(0, 0, 0);
  oblique.up = Eigen::Vector3d(0, 0, 1);
  const SuggestiveContours sc = suggestiveContours(b, oblique);
  ASSERT_FALSE(sc.curves.empty());
  std::size_t points = 0;
  for (const auto& c : sc.curves)
    for (const auto& p : c.points) {
      const double r = p.head<2>().norm();
      EXPECT_GT(r, 0.5);
      EXPECT_LT(r, 1.9);
      ++points;
    }
  EXPECT_GT(points, 10u);
}

// The visible outline (silhouette.h): a small sphere in front of a large one
// hides part of the large one's contour; no run may use a hidden point.
TEST(Silhouette, RunsKeepOnlyTheVisibleOutline) {
  const TriMesh both = test::sphereBeforeSphere();
  const Camera cam = test::sphereBeforeSphereCamera();
  const OccludingContours oc = occludingContours(both, cam);
  const auto runs = silhouetteRuns(both, oc, cam);
  ASSERT_FALSE(runs.empty());
  const Eigen::Vector2d smallCentre = cam.project(Eigen::Vector3d(0.9, 0, 1.5));
  const double smallRadiusPx = 0.4 * 256 / 1.6;
  double outlineLength = 0;
  for (const auto& r : runs) {
    outlineLength += r.lengthPx;
    for (std::size_t k = 0; k < r.points.size(); ++k) {
      const Eigen::Vector3d p = oc.curves[static_cast<std::size_t>(r.chain)].points[static_cast<std::size_t>(r.points[k])];
      const Eigen::Vector2d q = cam.project(p);
      // A point of the big sphere's rim behind the small sphere's disk is hidden.
      if (p.z() < 1.0) {
        EXPECT_GT((q - smallCentre).norm(), smallRadiusPx - 3) << "hidden rim point used at " << q.transpose();
      }
      // Outward normals point away from the shape that owns the point.
      const Eigen::Vector2d owner = p.z() < 1.0 ? cam.project(Eigen::Vector3d::Zero()) : smallCentre;
      if (r.outward[k].norm() > 0) {
        EXPECT_GT(r.outward[k].dot(q - owner), 0.0);
      }
    }
  }
  // Most of the outline is found: the big circle less the hidden arc, plus the small circle's outer arc.
  EXPECT_GT(outlineLength, 0.6 * 2 * M_PI * 160);
}
