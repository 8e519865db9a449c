// Base-mesh primitives (thesis 4.3.1): exact radii on a straight spine, closed
// caps, twist-free frames, the ellipsoid and the box.
#include <gtest/gtest.h>

#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/primitives/primitives.h"
#include "tests/test_util.h"
#include "workbench/project/project.h"

using namespace sb;

namespace {
std::vector<Eigen::Vector3d> straight() { return {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 0, 0}}; }
void expectClosed(const TriMesh& m) {
  const MeshReport r = validateMesh(m);
  EXPECT_TRUE(r.closed()) << r.boundaryEdges << " boundary edges";
  EXPECT_TRUE(r.manifold());
  EXPECT_EQ(r.components, 1);
}
} // namespace

TEST(Primitives, AStraightCylinderHasItsExactRadiusAndClosedCaps) {
  GeneralizedCylinderParams p;
  p.subdivisions = 2;
  p.sectionPoints = 32;
  const GeneralizedCylinder c = generalizedCylinder(straight(), {SectionControl{2.0, 2.0, 0.0}}, p);
  EXPECT_EQ(c.spine.size(), 3u * 4 + 1); // (controls - 1) x 2^level + 1 rings
  expectClosed(c.mesh);
  int onTube = 0;
  for (int v = 0; v < c.mesh.vertexCount(); ++v) {
    const Eigen::Vector3d q = c.mesh.V.row(v).transpose();
    if (q.x() < -1e-9 || q.x() > 30 + 1e-9) continue; // cap vertices
    EXPECT_NEAR(std::hypot(q.y(), q.z()), 2.0, 1e-9);
    ++onTube;
  }
  EXPECT_EQ(onTube, 13 * 32);
  // The caps reach one radius beyond the ends; the volume is the capsule's (less the polygon's deficit).
  EXPECT_NEAR(c.mesh.V.col(0).minCoeff(), -2.0, 1e-9);
  EXPECT_NEAR(c.mesh.V.col(0).maxCoeff(), 32.0, 1e-9);
  const double capsule = M_PI * 4 * 30 + 4.0 / 3 * M_PI * 8;
  EXPECT_GT(meshVolume(c.mesh), 0.97 * capsule);
  EXPECT_LT(meshVolume(c.mesh), capsule);
  EXPECT_FALSE(meshSelfIntersects(c.mesh));
}

TEST(Primitives, SectionsAreScaledRotatedAndInterpolatedAlongTheSpine) {
  // An ellipse 3 x 1 turned 90 degrees at the far end: its long axis swaps from b to n.
  const std::vector<SectionControl> s = {{3, 1, 0}, {3, 1, M_PI / 6}, {3, 1, M_PI / 3}, {3, 1, M_PI / 2}};
  GeneralizedCylinderParams p;
  p.caps = false;
  p.sectionPoints = 4; // r = 0, 90, 180, 270 degrees
  p.subdivisions = 0;
  const GeneralizedCylinder c = generalizedCylinder(straight(), s, p);
  const Frame& f0 = c.frames.front();
  const Frame& f3 = c.frames.back();
  // r = 0 at the first ring: u = 1, v = 0 -> u_t = 3 along b; at the last (theta = 90): v_t = 3 along n.
  EXPECT_NEAR((c.mesh.V.row(0).transpose() - (c.spine[0] + 3 * f0.b)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((c.mesh.V.row(12).transpose() - (c.spine[3] + 3 * f3.n)).norm(), 0.0, 1e-9);
  EXPECT_THROW(generalizedCylinder(straight(), {{3, 1, 0}, {3, 1, 0}}, p), Error); // 2 sections for 4 controls
  EXPECT_THROW(generalizedCylinder(straight(), {{0, 1, 0}}), Error);
  EXPECT_THROW(generalizedCylinder({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{1, 1, 0}}), Error);
  GeneralizedCylinderParams bad;
  bad.subdivisions = 6;
  EXPECT_THROW(generalizedCylinder(straight(), {{1, 1, 0}}, bad), Error);
}

TEST(Primitives, RotationMinimisingFramesDoNotTwistOnAPlanarCurve) {
  std::vector<Eigen::Vector3d> arc;
  for (int k = 0; k <= 40; ++k) arc.emplace_back(20 * std::cos(0.05 * k), 20 * std::sin(0.05 * k), 0.0);
  const auto f = rotationMinimisingFrames(arc);
  // The first normal is arbitrary; its angle to the plane's normal z stays constant along a planar curve.
  const double a0 = f.front().n.dot(Eigen::Vector3d::UnitZ());
  for (const auto& fr : f) {
    EXPECT_NEAR(fr.n.dot(Eigen::Vector3d::UnitZ()), a0, 1e-9);
    EXPECT_NEAR(fr.t.dot(fr.n), 0.0, 1e-12);
    EXPECT_NEAR(fr.b.norm(), 1.0, 1e-12);
  }
}

TEST(Primitives, ACylinderFromABentStrokeIsClosedWithoutSelfIntersections) {
  Polyline2 stroke;
  for (int k = 0; k <= 30; ++k) stroke.points.emplace_back(100 + 5 * k, 200 - 30 * std::sin(0.1 * k));
  GeneralizedCylinderParams p;
  for (int level = 0; level <= 5; ++level) {
    p.subdivisions = level;
    const GeneralizedCylinder c = cylinderFromStroke(stroke, 8.0, 5, p);
    expectClosed(c.mesh);
    EXPECT_EQ(c.spine.size(), 4u * (1u << level) + 1);
  }
  EXPECT_FALSE(meshSelfIntersects(cylinderFromStroke(stroke, 8.0, 5).mesh));
}

TEST(Primitives, TheEllipsoidAndTheBoxAreClosedWithTheirVolumes) {
  const TriMesh e = ellipsoidMesh({3, 2, 1}, 48, 96);
  expectClosed(e);
  EXPECT_NEAR(meshVolume(e), 4.0 / 3 * M_PI * 6, 0.01 * 4.0 / 3 * M_PI * 6);
  for (int v = 0; v < e.vertexCount(); ++v) {
    const Eigen::Vector3d q = e.V.row(v).transpose();
    EXPECT_NEAR(q.x() * q.x() / 9 + q.y() * q.y() / 4 + q.z() * q.z(), 1.0, 1e-12); // eq 4.4
  }
  const TriMesh b = boxPrimitive({1, 2, 3}, {2, 4, 6});
  expectClosed(b);
  EXPECT_NEAR(meshVolume(b), 48.0, 1e-12);
  EXPECT_NEAR(b.V.col(2).minCoeff(), 0.0, 1e-12);
  EXPECT_THROW(ellipsoidMesh({1, 0, 1}), Error);
  EXPECT_THROW(boxPrimitive({0, 0, 0}, {1, -1, 1}), Error);
}

TEST(Primitives, TheBaseMeshIsTheWatertightUnionOfTheProjectsPrimitives) {
  Project p;
  PrimitiveSpec torso;
  torso.type = "cylinder";
  torso.controls = {{0, 0, 0}, {0, 10, 0}, {0, 20, 0}, {0, 30, 0}};
  torso.sections = {{6, 4, 0}};
  torso.subdivisions = 2;
  PrimitiveSpec head;
  head.type = "ellipsoid";
  head.centre = Eigen::Vector3d(0, 37, 0); // on the torso's planes of symmetry: the union needs the perturbed retry
  head.size = Eigen::Vector3d(4, 5, 4);
  PrimitiveSpec foot;
  foot.type = "box";
  foot.centre = Eigen::Vector3d(0.2, -8, 1.1);
  foot.size = Eigen::Vector3d(5, 8, 6);
  p.primitives = {torso, head, foot};
  // Round trip through the project file.
  const Project q = projectFromString(projectToString(p, "/tmp"), "/tmp");
  ASSERT_EQ(q.primitives.size(), 3u);
  EXPECT_EQ(q.primitives[0].controls[3], torso.controls[3]);
  EXPECT_EQ(q.primitives[1].size, head.size);
  const BaseMeshResult b = baseMesh(q.primitives);
  expectClosed(b.mesh);
  EXPECT_FALSE(meshSelfIntersects(b.mesh));
  EXPECT_GE(b.perturbed, 1);
  const double parts = meshVolume(primitiveMesh(torso)) + meshVolume(ellipsoidMesh(head.size)) + meshVolume(primitiveMesh(foot));
  EXPECT_LT(meshVolume(b.mesh), parts); // they overlap
  EXPECT_GT(meshVolume(b.mesh), 0.8 * parts);
  // A bad type is refused when the project is read; a self-intersecting cylinder when the mesh is built.
  std::string text = projectToString(p, "/tmp");
  text.replace(text.find("\"ellipsoid\""), 11, "\"pyramid\"");
  EXPECT_THROW(projectFromString(text, "/tmp"), Error);
  PrimitiveSpec knot = torso;
  knot.controls = {{0, 0, 0}, {10, 0, 0}, {0, 0.5, 0}, {10, 0.5, 0}};
  knot.sections = {{3, 3, 0}};
  try {
    baseMesh({knot});
    ADD_FAILURE() << "a self-intersecting cylinder was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("primitive 0"), std::string::npos) << e.what();
  }
}

// The union reports each join before it runs (k / n for the k-th of n
// meshes, then 1) and stops at a cancel with ErrorCode::Cancelled, naming the
// union it did not start.
TEST(Primitives, TheUnionReportsEachJoinAndACancelStopsItByName) {
  PrimitiveSpec a, b, c;
  for (PrimitiveSpec* s : {&a, &b, &c}) {
    s->type = "ellipsoid";
    s->size = Eigen::Vector3d(3, 3, 3);
  }
  b.centre = Eigen::Vector3d(4, 0.3, 0.2);
  c.centre = Eigen::Vector3d(-4, 0.2, -0.3);
  std::vector<std::pair<double, std::string>> heard;
  const BaseMeshResult r = baseMesh({a, b, c}, [&](double f, const std::string& m) {
    heard.emplace_back(f, m);
    return true;
  });
  EXPECT_EQ(validateMesh(r.mesh).components, 1);
  ASSERT_EQ(heard.size(), 3u);
  EXPECT_DOUBLE_EQ(heard[0].first, 1.0 / 3.0);
  EXPECT_EQ(heard[0].second, "union with primitive 1 (ellipsoid)");
  EXPECT_DOUBLE_EQ(heard[1].first, 2.0 / 3.0);
  EXPECT_EQ(heard[1].second, "union with primitive 2 (ellipsoid)");
  EXPECT_DOUBLE_EQ(heard[2].first, 1.0);
  int calls = 0;
  test::expectError(ErrorCode::Cancelled,
                    [&] { baseMesh({a, b, c}, [&](double, const std::string&) { return ++calls < 2; }); },
                    "union with primitive 2");
  EXPECT_EQ(calls, 2);
}
