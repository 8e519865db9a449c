// Sculpting operations (thesis 5.3.2.2): closed manifold results, volumes as expected on boxes.
#include <gtest/gtest.h>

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
  EXPECT_TRUE(std::abs(v - 6.0) < 1e-9 || std::abs(v - 2.0) < 1e-9) << v;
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
