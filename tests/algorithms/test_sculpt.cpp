// Sculpting operations (thesis 5.3.2.2): closed manifold results, volumes as expected on boxes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"

using namespace sb;

namespace {
TriMesh cube2() {
  BoxSolution b;
  b.lengths = Eigen::Vector3d(2, 2, 2);
  b.originPx = Eigen::Vector2d(0, 0); // view frame corner at (0, 0, 0): the cube spans x in [0,2], y in [0,2], z in [0,2]
  return boxMesh(b);
}
void expectClosed(const TriMesh& m) {
  const MeshReport r = validateMesh(m);
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
}
} // namespace

TEST(Sculpt, ACutKeepsTheNegativeSideClosedWithItsVolume) {
  const TriMesh c = cube2();
  EXPECT_NEAR(meshVolume(c), 8.0, 1e-12);
  const TriMesh half = cutMesh(c, {Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(1, 0, 0)});
  expectClosed(half);
  EXPECT_NEAR(meshVolume(half), 0.5 * 4.0, 1e-9);
  EXPECT_LE(half.V.col(0).maxCoeff(), 0.5 + 1e-12);
  EXPECT_THROW(cutMesh(c, {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0)}), Error); // nothing left
  TriMesh open = c;
  open.F.conservativeResize(11, 3);
  EXPECT_THROW(cutMesh(open, {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 0, 0)}), Error);
}

TEST(Sculpt, ABreakGivesTwoClosedPiecesWhoseVolumesAddUp) {
  const TriMesh c = cube2();
  const auto [a, b] = breakMesh(c, {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, 1, 0).normalized()});
  expectClosed(a);
  expectClosed(b);
  EXPECT_NEAR(meshVolume(a) + meshVolume(b), 8.0, 1e-9);
  EXPECT_NEAR(meshVolume(a), 4.0, 1e-9); // the diagonal plane halves the cube
}

TEST(Sculpt, AStrokeAcrossTheFrontFaceCutsPerpendicularToIt) {
  const TriMesh c = cube2();
  // Seen from +z the cube covers x in [0,2], view y in [0,2] (pixels y down: [-2, 0]); a vertical stroke at x = 1.5.
  Polyline2 stroke;
  for (int k = 0; k <= 10; ++k) stroke.points.emplace_back(1.5, -0.1 - 0.18 * k);
  const CutPlane p = cutPlaneFromStroke(c, stroke);
  EXPECT_NEAR(std::abs(p.normal.x()), 1.0, 1e-9); // the plane x = 1.5, perpendicular to the front face z = 2
  EXPECT_NEAR(p.point.x(), 1.5, 1e-9);
  const TriMesh piece = cutMesh(c, p);
  expectClosed(piece);
  const double v = meshVolume(piece);
  // The stroke runs up the view (+y) over the front face (+z): the plane's normal is y x z = +x, and the
  // piece kept is the one opposite it, x < 1.5: 1.5 x 2 x 2.
  EXPECT_NEAR(v, 6.0, 1e-9);
  Polyline2 miss;
  miss.points = {Eigen::Vector2d(10, -10), Eigen::Vector2d(12, -10)};
  EXPECT_THROW(cutPlaneFromStroke(c, miss), Error);
}

TEST(Sculpt, StretchAndContractScaleTheVolume) {
  const TriMesh c = cube2();
  const TriMesh s = stretchMesh(c, Eigen::Vector3d(0, 0, 1), 1.5);
  expectClosed(s);
  EXPECT_NEAR(meshVolume(s), 12.0, 1e-9);
  EXPECT_NEAR(s.V.col(2).minCoeff(), 0.0, 1e-12); // the opposite face stays
  EXPECT_NEAR(meshVolume(stretchMesh(c, Eigen::Vector3d(1, 0, 0), 0.5)), 4.0, 1e-9);
  EXPECT_THROW(stretchMesh(c, Eigen::Vector3d(1, 0, 0), 0.0), Error);
}

TEST(Sculpt, TwoStrokesFixThePlaneAndAJoinRestoresTheBrokenBox) {
  const TriMesh c = cube2();
  // Seen from +z only the front face is hit: two strokes on it fix that face's own plane, z = 2.
  Polyline2 s1, s2;
  for (int k = 0; k <= 10; ++k) {
    s1.points.emplace_back(0.5, -0.1 - 0.18 * k);
    s2.points.emplace_back(1.5, -0.1 - 0.18 * k);
  }
  const CutPlane p = cutPlaneFromTwoStrokes(c, s1, s2);
  EXPECT_NEAR(std::abs(p.normal.z()), 1.0, 1e-9);
  EXPECT_NEAR(p.point.z(), 2.0, 1e-9);
  Polyline2 same = s1;
  EXPECT_THROW(cutPlaneFromTwoStrokes(c, s1, same), Error); // one line: no plane
  // Join: the two halves of a break are one box again.
  const auto [a, b] = breakMesh(c, {Eigen::Vector3d(1.0, 0, 0), Eigen::Vector3d(1, 0, 0)});
  const TriMesh j = joinMeshes(a, b);
  expectClosed(j);
  EXPECT_NEAR(meshVolume(j), 8.0, 1e-9);
  // A known limit (docs/methods/sculpting.md): pieces whose shared face is coplanar only up to rounding
  // (a break at x = 0.7) may not give a valid union with CGAL's inexact-construction kernel; then the
  // reason is reported, never a broken mesh.
  const auto [a7, b7] = breakMesh(c, {Eigen::Vector3d(0.7, 0, 0), Eigen::Vector3d(1, 0, 0)});
  try {
    const TriMesh j7 = joinMeshes(a7, b7);
    expectClosed(j7);
    EXPECT_NEAR(meshVolume(j7), 8.0, 1e-9);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not a valid solid"), std::string::npos) << e.what();
  }
  TriMesh open = c;
  open.F.conservativeResize(11, 3);
  EXPECT_THROW(joinMeshes(open, a), Error);
}

namespace {
// A box of 40 x 10 x 10 along x (view frame x in [0, 40], y in [0, 10], z in [0, 10]).
TriMesh bar() {
  BoxSolution b;
  b.lengths = Eigen::Vector3d(40, 10, 10);
  return boxMesh(b);
}
Polyline2 px(std::initializer_list<Eigen::Vector2d> viewPts) { // view frame (y up) -> pixels (y down)
  Polyline2 p;
  for (const auto& q : viewPts) p.points.emplace_back(q.x(), -q.y());
  return p;
}
} // namespace

TEST(Sculpt, SplittingAlongAPlaneKeepsTheMeshClosedAndNoTriangleStraddles) {
  const TriMesh c = cube2();
  const TriMesh s = splitAlongPlane(c, {Eigen::Vector3d(0.7, 0, 0), Eigen::Vector3d(1, 0, 0)});
  expectClosed(s);
  EXPECT_NEAR(meshVolume(s), 8.0, 1e-12);
  EXPECT_GT(s.faceCount(), c.faceCount());
  for (int f = 0; f < s.faceCount(); ++f) {
    double lo = 1e9, hi = -1e9;
    for (int k = 0; k < 3; ++k) {
      lo = std::min(lo, s.V(s.F(f, k), 0) - 0.7);
      hi = std::max(hi, s.V(s.F(f, k), 0) - 0.7);
    }
    EXPECT_FALSE(lo < -1e-12 && hi > 1e-12) << "face " << f;
  }
  // A plane through vertices (x = 0) changes nothing.
  EXPECT_EQ(splitAlongPlane(c, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)}).faceCount(), c.faceCount());
}

TEST(Sculpt, ABendLaysTheBarAlongTheStrokeWithMitredJointsAndKeepsItsVolume) {
  const TriMesh b = bar();
  const double c60 = std::cos(M_PI / 3), s60 = std::sin(M_PI / 3);
  // Along the axis (y = 5) to x = 20, then 60 degrees up.
  const Polyline2 stroke = px({{-5, 5}, {20, 5}, {20 + 25 * c60, 5 + 25 * s60}});
  const BendResult r = bendMesh(b, stroke);
  expectClosed(r.mesh);
  EXPECT_EQ(r.pieces, 2);
  ASSERT_EQ(r.jointAnglesDeg.size(), 1u);
  EXPECT_NEAR(r.jointAnglesDeg[0], 60.0, 1e-3); // (the stroke passes float through approxPolyDP)
  EXPECT_NEAR(meshVolume(r.mesh), 4000.0, 1e-6 * 4000); // a prism centred on the axis keeps its volume
  EXPECT_FALSE(meshSelfIntersects(r.mesh));
  Eigen::Vector2d nearEnd = Eigen::Vector2d::Zero(), farEnd = Eigen::Vector2d::Zero();
  for (int v : {0, 2, 4, 6}) { // x = 0: the first piece does not move
    EXPECT_NEAR((r.mesh.V.row(v) - b.V.row(v)).norm(), 0.0, 1e-4);
    nearEnd += r.mesh.V.row(v).head<2>().transpose() / 4;
  }
  for (int v : {1, 3, 5, 7}) farEnd += r.mesh.V.row(v).head<2>().transpose() / 4; // x = 40: 20 px along the second segment
  EXPECT_NEAR((farEnd - Eigen::Vector2d(20 + 20 * c60, 5 + 20 * s60)).norm(), 0.0, 1e-3);
  EXPECT_NEAR((nearEnd - Eigen::Vector2d(0, 5)).norm(), 0.0, 1e-4);
}

TEST(Sculpt, ABendRefusesStraightTightAndMissingStrokes) {
  const TriMesh b = bar();
  EXPECT_THROW(bendMesh(b, px({{-5, 5}, {20, 5.5}, {45, 5}})), Error); // straight after simplification
  try { // two 90-degree corners 6 px apart on a bar 10 px thick
    bendMesh(b, px({{-5, 5}, {15, 5}, {15, 11}, {5, 11}}));
    ADD_FAILURE() << "a bend tighter than the bar was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tight"), std::string::npos) << e.what();
  }
  EXPECT_THROW(bendMesh(b, px({{60, 5}, {80, 5}, {90, 20}})), Error);         // no corner over the bar
  TriMesh open = b;
  open.F.conservativeResize(11, 3);
  EXPECT_THROW(bendMesh(open, px({{-5, 5}, {20, 5}, {30, 20}})), Error);
}

TEST(Sculpt, ExtrudingAnObliqueFaceAddsItsAreaTimesTheNormalDisplacement) {
  BoxSolution box;
  box.lengths = Eigen::Vector3d(20, 20, 20);
  box.rotation = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const TriMesh c = boxMesh(box); // the z = 1 face (normal (0.5, 0, 0.866)) covers view x in [10, 27.3], y in [0, 20]
  const auto stroke = [](std::initializer_list<Eigen::Vector2d> pts) {
    Polyline2 p;
    p.points.assign(pts.begin(), pts.end());
    return p;
  };
  const ExtrudeResult r = extrudeFace(c, stroke({{18, -10}, {33, -10}, {48, -10}}));
  expectClosed(r.mesh);
  EXPECT_EQ(r.faceTriangles, 2);
  EXPECT_NEAR(r.faceArea, 400.0, 1e-9);
  EXPECT_NEAR((r.displacement - Eigen::Vector3d(30, 0, 0)).norm(), 0.0, 1e-4);
  EXPECT_NEAR(meshVolume(r.mesh), 8000.0 + 400.0 * 30.0 * 0.5, 1e-2); // area x (displacement . normal)
  EXPECT_FALSE(meshSelfIntersects(r.mesh));
  EXPECT_THROW(extrudeFace(c, stroke({{18, -10}, {5, -10}})), Error);     // inwards
  EXPECT_THROW(extrudeFace(c, stroke({{18, -10}, {18.5, -10}})), Error);  // too short
  EXPECT_THROW(extrudeFace(c, stroke({{100, -10}, {140, -10}})), Error);  // off the mesh
  try { // out, then back through the box
    extrudeFace(c, stroke({{18, -10}, {60, -10}, {60, -2}, {-20, -2}}));
    ADD_FAILURE() << "an extrusion through the box was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("intersect"), std::string::npos) << e.what();
  }
}
