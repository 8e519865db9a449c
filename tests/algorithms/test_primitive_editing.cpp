// Editing the hybrid modeller's primitives (thesis 4.3.1.2-4.3.1.4): from
// strokes, connected, mirrored, transformed, outlined, and the falloff vertex
// editor, on inputs whose answers are known.
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/primitives/primitive_editing.h"
#include "algorithms/primitives/primitives.h"

using namespace sb;

namespace {
Polyline2 line(Eigen::Vector2d a, Eigen::Vector2d b, int n = 20) {
  Polyline2 p;
  for (int k = 0; k <= n; ++k) p.points.push_back(a + (b - a) * (static_cast<double>(k) / n));
  return p;
}
} // namespace

TEST(PrimitiveEditing, StrokesGiveTheirPrimitives) {
  const PrimitiveSpec e = primitiveFromStroke("ellipsoid", line({100, 200}, {160, 240}));
  EXPECT_EQ(e.type, "ellipsoid");
  EXPECT_NEAR((e.centre - Eigen::Vector3d(130, -220, 0)).norm(), 0.0, 1e-12); // world = (x, -y, 0)
  EXPECT_NEAR((e.size - Eigen::Vector3d(30, 20, 20)).norm(), 0.0, 1e-12);
  const PrimitiveSpec b = primitiveFromStroke("box", line({0, 0}, {40, 10}));
  EXPECT_NEAR((b.size - Eigen::Vector3d(40, 10, 10)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(meshVolume(primitiveMesh(b)), 4000.0, 1e-9);
  const PrimitiveSpec c = primitiveFromStroke("cylinder", line({0, 100}, {200, 100}), 12, 5);
  ASSERT_EQ(c.controls.size(), 5u);
  EXPECT_NEAR(c.controls.front().x(), 0.0, 1e-6);
  EXPECT_NEAR(c.controls.back().x(), 200.0, 1e-6);
  EXPECT_NEAR(c.controls[2].y(), -100.0, 1e-6);
  EXPECT_TRUE(validateMesh(primitiveMesh(c)).closed());
  EXPECT_THROW(primitiveFromStroke("ellipsoid", line({0, 0}, {40, 0})), Error); // no height
  EXPECT_THROW(primitiveFromStroke("cone", line({0, 0}, {40, 30})), Error);
  Polyline2 dot;
  dot.points = {Eigen::Vector2d(1, 1)};
  EXPECT_THROW(primitiveFromStroke("cylinder", dot), Error);
}

// An arm whose stroke starts on the torso's rim is drawn halfway into it; one
// that starts far away is left alone.
TEST(PrimitiveEditing, TouchingStrokesConnect) {
  PrimitiveSpec torso;
  torso.type = "ellipsoid";
  torso.centre = Eigen::Vector3d(0, 0, 0);
  torso.size = Eigen::Vector3d(50, 80, 40);
  PrimitiveSpec arm = primitiveFromStroke("cylinder", line({52, 0}, {150, 0}), 8);
  const std::vector<int> hit = connectToPrimitives(arm, {torso}, 6.0);
  ASSERT_EQ(hit, std::vector<int>{0});
  EXPECT_NEAR(arm.controls.front().x(), 25.0, 1e-9); // halfway between the centre and the rim along x
  EXPECT_NEAR(arm.controls.back().x(), 150.0, 1e-6); // the far end stays
  const BaseMeshResult u = baseMesh({torso, arm});
  EXPECT_TRUE(validateMesh(u.mesh).closed());
  EXPECT_EQ(validateMesh(u.mesh).components, 1);
  PrimitiveSpec far = primitiveFromStroke("cylinder", line({80, 0}, {150, 0}), 8);
  EXPECT_TRUE(connectToPrimitives(far, {torso}, 6.0).empty());
  // Onto a cylinder: the end goes to its spine's nearest sample, half its radius away.
  const PrimitiveSpec leg = primitiveFromStroke("cylinder", line({0, 0}, {0, 200}), 10);
  PrimitiveSpec foot = primitiveFromStroke("cylinder", line({8, 195}, {60, 195}), 5);
  ASSERT_EQ(connectToPrimitives(foot, {leg}, 4.0).size(), 1u);
  EXPECT_LE(std::abs(foot.controls.front().x()), 5.0 + 1e-9);
}

// A neck drawn up from inside a torso whose top is a round cap: its lower
// end is inside (left where it is), its upper end lies beyond the cap's reach
// (the cap's depth, not the section's width, counts past the spine's end), so
// it is not pulled back down through the neck, which would fold the spine and
// make the cylinder intersect itself.
TEST(PrimitiveEditing, AnEndBeyondACylindersCapIsNotPulledBackThroughItsOwnSpine) {
  PrimitiveSpec torso = primitiveFromStroke("cylinder", line({512, 330}, {512, 480}), 90);
  torso.sections = {Eigen::Vector3d(122, 62, 0), Eigen::Vector3d(112, 60, 0), Eigen::Vector3d(82, 52, 0), Eigen::Vector3d(92, 54, 0)};
  // The cap reaches 0.5 (122 + 62) = 92 px above the spine's top (y 330): to y 238.
  PrimitiveSpec neck = primitiveFromStroke("cylinder", line({512, 208}, {512, 340}), 26);
  const PrimitiveSpec drawn = neck;
  const std::vector<int> hit = connectToPrimitives(neck, {torso}, 13.0);
  EXPECT_EQ(hit, std::vector<int>{0}); // the lower end, inside the torso
  EXPECT_NEAR((neck.controls.front() - drawn.controls.front()).norm(), 0.0, 1e-9); // the top end stays at y 208
  EXPECT_NEAR(neck.controls.back().y(), drawn.controls.back().y(), 1e-9);
  EXPECT_NO_THROW(baseMesh({torso, neck}));
  EXPECT_TRUE(validateMesh(baseMesh({torso, neck}).mesh).closed());
  // An end near the cap's pole (within the tolerance of the cap's surface) still connects, moved along the axis only.
  PrimitiveSpec head = primitiveFromStroke("cylinder", line({512, 150}, {512, 232}), 20);
  ASSERT_EQ(connectToPrimitives(head, {torso}, 13.0), std::vector<int>{0});
  EXPECT_NEAR(head.controls.back().x(), 512.0, 1e-6);
  EXPECT_LT(head.controls.back().y(), head.controls[head.controls.size() - 2].y()); // still below its neighbour (world y up): no fold
  EXPECT_LT(head.controls.back().y(), -238.0);                                        // drawn into the torso, past the cap's pole
}

// A click at a front-view pixel picks the vertex under it on the side facing the viewer.
TEST(PrimitiveEditing, AFrontClickPicksTheVertexFacingTheViewer) {
  const TriMesh ball = ellipsoidMesh(Eigen::Vector3d(50, 50, 50), 24, 48);
  TriMesh moved = ball;
  moved.V.rowwise() += Eigen::RowVector3d(200, -300, 0); // centred at pixel (200, 300)
  const int v = frontVertexAtPixel(moved, Eigen::Vector2d(200, 300));
  ASSERT_GE(v, 0);
  EXPECT_NEAR(moved.V(v, 2), 50.0, 1e-9); // the pole facing +z, not the one behind
  const int w = frontVertexAtPixel(moved, Eigen::Vector2d(230, 300));
  ASSERT_GE(w, 0);
  EXPECT_GT(moved.V(w, 2), 0.0);
  EXPECT_NEAR(moved.V(w, 0), 230.0, 8.0);
  EXPECT_EQ(frontVertexAtPixel(moved, Eigen::Vector2d(300, 300)), -1); // beside the ball
}

TEST(PrimitiveEditing, MirrorTransformAndOutline) {
  PrimitiveSpec arm = primitiveFromStroke("cylinder", line({60, 10}, {150, 30}), 8);
  arm.sections = {Eigen::Vector3d(8, 5, 0.3)};
  const PrimitiveSpec m = mirrorPrimitive(arm, 0.0);
  for (std::size_t k = 0; k < arm.controls.size(); ++k) {
    EXPECT_NEAR(m.controls[k].x(), -arm.controls[k].x(), 1e-12);
    EXPECT_NEAR(m.controls[k].y(), arm.controls[k].y(), 1e-12);
  }
  EXPECT_NEAR(m.sections[0].z(), -0.3, 1e-12);
  EXPECT_NEAR(meshVolume(primitiveMesh(m)), meshVolume(primitiveMesh(arm)), 1e-6 * meshVolume(primitiveMesh(arm)));
  PrimitiveSpec s = arm;
  scalePrimitive(s, 2.0);
  EXPECT_NEAR(meshVolume(primitiveMesh(s)), 8.0 * meshVolume(primitiveMesh(arm)), 1e-3 * meshVolume(primitiveMesh(s)));
  EXPECT_NEAR((primitiveCentre(s) - primitiveCentre(arm)).norm(), 0.0, 1e-9);
  PrimitiveSpec t = arm;
  translatePrimitive(t, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR((primitiveCentre(t) - primitiveCentre(arm) - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 1e-12);
  PrimitiveSpec r = arm;
  rotatePrimitive(r, Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  EXPECT_NEAR((r.controls.back() - r.controls.front()).norm(), (arm.controls.back() - arm.controls.front()).norm(), 1e-9);
  PrimitiveSpec box = primitiveFromStroke("box", line({0, 0}, {40, 10}));
  rotatePrimitive(box, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  EXPECT_NEAR((box.size - Eigen::Vector3d(10, 40, 10)).norm(), 0.0, 1e-9);
  EXPECT_THROW(rotatePrimitive(box, Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix()), Error);
  // The outline encloses the primitive's projection; picking finds the last one drawn.
  const PrimitiveSpec e = primitiveFromStroke("ellipsoid", line({100, 100}, {200, 160}));
  const Polyline2 o = primitiveOutlinePx(e);
  EXPECT_GT(o.points.size(), 10u);
  EXPECT_EQ(o.points.front(), o.points.back());
  EXPECT_EQ(primitiveAt({arm, e}, {150, 130}), 1);
  EXPECT_EQ(primitiveAt({arm, e}, {100, 19}), 0); // on the arm, drawn from (60, 10) to (150, 30)
  EXPECT_EQ(primitiveAt({arm, e}, {400, 400}), -1);
}

// On a flat grid: the picked vertex moves by the full transform, the rim not
// at all, and the weights follow (1 - (d/r)^2)^2.
TEST(PrimitiveEditing, FalloffEditBlendsTheTransform) {
  TriMesh g;
  const int n = 21;
  g.V.resize(n * n, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g.V.row(i * n + j) << j, i, 0;
  std::vector<Eigen::Vector3i> F;
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      F.emplace_back(i * n + j, i * n + j + 1, (i + 1) * n + j + 1);
      F.emplace_back(i * n + j, (i + 1) * n + j + 1, (i + 1) * n + j);
    }
  g.F.resize(static_cast<int>(F.size()), 3);
  for (std::size_t k = 0; k < F.size(); ++k) g.F.row(static_cast<int>(k)) = F[k].transpose();
  const int centre = 10 * n + 10;
  FalloffTransform t;
  t.translation = Eigen::Vector3d(0, 0, 4);
  std::vector<double> w;
  const TriMesh pulled = falloffEdit(g, centre, 5.0, t, &w);
  EXPECT_NEAR(pulled.V(centre, 2), 4.0, 1e-12);
  EXPECT_NEAR(w[centre + 3], std::pow(1 - 9.0 / 25, 2), 1e-12); // 3 edges along the row
  EXPECT_EQ(pulled.V(centre + 5, 2), 0.0);                      // on the rim: w = 0
  EXPECT_EQ(pulled.V(0, 2), 0.0);
  FalloffTransform s;
  s.scale = 2.0;
  const TriMesh grown = falloffEdit(g, centre, 5.0, s);
  EXPECT_NEAR(grown.V(centre + 1, 0) - 10, 1 + std::pow(1 - 1.0 / 25, 2), 1e-12); // 1 x (1 + w)
  FalloffTransform r;
  r.angleRad = M_PI / 2;
  const TriMesh turned = falloffEdit(g, centre, 100.0, r);
  EXPECT_NEAR((turned.V.row(centre) - g.V.row(centre)).norm(), 0.0, 1e-12); // the pivot stays
  EXPECT_THROW(falloffEdit(g, -1, 5.0, t), Error);
  EXPECT_THROW(falloffEdit(g, centre, 0.0, t), Error);
}

// The Hybrid workspace's editing rules, shared by its commands and the scenarios:
// a section per control once one is edited, and Mirror's plane the first unselected primitive.
TEST(PrimitiveEditing, SectionsAndTheMirrorPlaneFollowTheWorkspacesRules) {
  PrimitiveSpec c = primitiveFromStroke("cylinder", line({0, 0}, {0, 200}), 10);
  ASSERT_EQ(c.sections.size(), 1u);
  setPrimitiveSection(c, 2, Eigen::Vector3d(20, 12, 0));
  ASSERT_EQ(c.sections.size(), c.controls.size());
  EXPECT_NEAR(c.sections[2].x(), 20.0, 1e-12);
  EXPECT_NEAR(c.sections[0].x(), 10.0, 1e-12); // the others keep the old section
  setPrimitiveSection(c, -1, Eigen::Vector3d(7, 5, 0));
  for (const auto& s : c.sections) EXPECT_NEAR(s.x(), 7.0, 1e-12);
  EXPECT_THROW(setPrimitiveSection(c, 99, Eigen::Vector3d(7, 5, 0)), Error);
  PrimitiveSpec e = primitiveFromStroke("ellipsoid", line({0, 0}, {40, 30}));
  EXPECT_THROW(setPrimitiveSection(e, -1, Eigen::Vector3d(7, 5, 0)), Error);
  EXPECT_EQ(mirrorPlanePrimitive({c, e, c}, {0, 2}), 1);
  EXPECT_EQ(mirrorPlanePrimitive({c, e}, {1}), 0);
  EXPECT_THROW(mirrorPlanePrimitive({c, e}, {0, 1}), Error);
  // A drawn primitive is connected as the tool connects it, and refused when it cannot be built.
  std::vector<int> joined;
  const PrimitiveSpec arm = drawnPrimitive("cylinder", line({5, 100}, {120, 100}), 6, 2, {c}, &joined);
  EXPECT_EQ(joined, std::vector<int>{0});
  EXPECT_EQ(arm.subdivisions, 2);
  EXPECT_THROW(drawnPrimitive("cone", line({5, 100}, {120, 100}), 6, 2, {c}), Error);
}
