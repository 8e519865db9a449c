// Synthetic sessions (datasets/synthetic_session.h): the session kinds the
// deformation bench draws, checked on a sphere, whose outline in the view
// along -Z is a circle about the image centre, so every kind's answer is known.
#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/core/error.h"
#include "datasets/synthetic_session.h"
#include "tests/test_util.h"

using namespace sb;

namespace {
struct Circle {
  Eigen::Vector2d centre;
  double radius = 0;
};

Circle outlineOf(const Session& s) {
  const Eigen::Vector2d c = s.camera.project(Eigen::Vector3d::Zero());
  return {c, (s.camera.project(Eigen::Vector3d(1, 0, 0)) - c).norm()};
}

double length(const std::vector<Eigen::Vector2d>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}
} // namespace

TEST(SyntheticSession, EachKindRedrawsTheOutlineAsItSays) {
  const TriMesh sphere = test::uvSphere(1.0, 31, 96);
  SyntheticSessionParams p;
  p.jitterPx = 0; // exact answers
  // Bump: R + 12 sin(pi u) from the centre, the ends on the outline.
  const Session bump = syntheticSession(sphere, p);
  const Circle circle = outlineOf(bump);
  ASSERT_GT(circle.radius, 100.0);
  const auto& pts = bump.sketch.strokes.at(0).points;
  ASSERT_GT(pts.size(), 20u);
  double farthest = 0;
  for (const auto& sp : pts) farthest = std::max(farthest, (sp.position - circle.centre).norm() - circle.radius);
  EXPECT_NEAR(farthest, 12.0, 1.0);
  EXPECT_NEAR((pts.front().position - circle.centre).norm(), circle.radius, 1.0);
  EXPECT_NEAR((pts.back().position - circle.centre).norm(), circle.radius, 1.0);
  // Crossing: out along the first half, in along the second.
  p.edit = SketchEdit::Crossing;
  const Session crossing = syntheticSession(sphere, p);
  const auto& cross = crossing.sketch.strokes.at(0).points;
  const std::size_t n = cross.size();
  EXPECT_NEAR((cross[n / 4].position - circle.centre).norm() - circle.radius, 12.0, 1.0);
  EXPECT_NEAR((cross[3 * n / 4].position - circle.centre).norm() - circle.radius, -12.0, 1.0);
  EXPECT_NEAR((cross[n / 2].position - circle.centre).norm(), circle.radius, 1.0);
  // Stretch: the outline scaled 1.2 about its first point, so 1.2 times as long, starting on it.
  p.edit = SketchEdit::Stretch;
  const Session stretched = syntheticSession(sphere, p);
  std::vector<Eigen::Vector2d> drawn, contour;
  for (const auto& sp : stretched.sketch.strokes.at(0).points) drawn.push_back(sp.position);
  for (const auto& x : stretched.curves.at(0).guidedContour.points) contour.push_back(stretched.camera.project(x));
  EXPECT_NEAR(length(drawn) / length(contour), 1.2, 0.01);
  EXPECT_LT((drawn.front() - contour.front()).norm(), 1e-6);
  EXPECT_NEAR((drawn.back() - drawn.front()).norm() / (contour.back() - contour.front()).norm(), 1.2, 0.01);
  // Every kind keeps the session's structure: one curve, its anchors inside both.
  for (const Session& s : {bump, stretched}) {
    ASSERT_EQ(s.curves.size(), 1u);
    EXPECT_EQ(s.curves[0].anchors.size(), 4u);
  }
  p.stretch = 0;
  test::expectError(ErrorCode::InvalidArgument, [&] { syntheticSession(sphere, p); }, "stretch");
}
