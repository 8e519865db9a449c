// Validation and cleaning: each defect class on a hand-made mesh whose
// counts are known, detected by validateMesh and repaired by cleanMesh.
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "tests/test_util.h"

using namespace sb;

namespace {
TriMesh withFaces(TriMesh m, std::initializer_list<std::array<int, 3>> extra) {
  const Eigen::Index n = m.F.rows();
  m.F.conservativeResize(n + static_cast<Eigen::Index>(extra.size()), 3);
  Eigen::Index i = n;
  for (const auto& f : extra) m.F.row(i++) << f[0], f[1], f[2];
  return m;
}
} // namespace

TEST(Validate, CleanClosedCube) {
  const MeshReport r = validateMesh(test::unitCube());
  EXPECT_TRUE(r.clean());
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.boundaryLoops, 0);
  EXPECT_TRUE(r.problems().empty());
}

TEST(Validate, OpenSquareHasOneBoundaryLoopOfFourEdges) {
  const MeshReport r = validateMesh(test::unitSquare());
  EXPECT_EQ(r.boundaryEdges, 4);
  EXPECT_EQ(r.boundaryLoops, 1);
  EXPECT_FALSE(r.closed());
  EXPECT_TRUE(r.clean()); // open is allowed
}

TEST(Validate, CountsEachDefectClass) {
  TriMesh m = test::unitSquare();
  m.V.conservativeResize(6, 3);
  m.V.row(4) << std::numeric_limits<double>::quiet_NaN(), 0, 0;
  m.V.row(5) << 5, 5, 5; // isolated
  m = withFaces(m, {{0, 1, 9},     // out of range
                    {0, 0, 1},     // degenerate (repeated index)
                    {2, 1, 0}}); // duplicate of face 0 (reversed)
  const MeshReport r = validateMesh(m);
  EXPECT_EQ(r.nonFiniteVertices, 1);
  EXPECT_EQ(r.outOfRangeFaces, 1);
  EXPECT_EQ(r.degenerateFaces, 1);
  EXPECT_EQ(r.duplicateFaces, 1);
  EXPECT_EQ(r.isolatedVertices, 2); // the NaN vertex and (5,5,5)
  EXPECT_FALSE(r.clean());
  EXPECT_EQ(r.problems().size(), 5u);
}

TEST(Validate, ZeroAreaTriangleIsDegenerate) {
  TriMesh m;
  m.V.resize(3, 3);
  m.V << 0, 0, 0, 1, 0, 0, 2, 0, 0; // collinear
  m.F.resize(1, 3);
  m.F << 0, 1, 2;
  EXPECT_EQ(validateMesh(m).degenerateFaces, 1);
}

TEST(Validate, ThreeFacesOnOneEdgeIsNonManifold) {
  // A "book" of three pages on the edge (0,1).
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  m.F.resize(3, 3);
  m.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const MeshReport r = validateMesh(m);
  EXPECT_EQ(r.nonManifoldEdges, 1);
  EXPECT_FALSE(r.manifold());
}

TEST(Validate, BowTieVertexIsNonManifold) {
  // Two triangles touching at vertex 0 only.
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 3, 4;
  const MeshReport r = validateMesh(m);
  EXPECT_EQ(r.nonManifoldVertices, 1);
  EXPECT_EQ(r.nonManifoldEdges, 0);
  EXPECT_EQ(r.components, 1);
}

TEST(Clean, TriangulatesQuadAndPentagon) {
  PolygonSoup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {3.5, 1, 0}, {2.5, 2, 0}, {1.5, 1, 0}};
  s.polygons = {{0, 1, 2, 3}, {4, 5, 6, 7, 8}};
  const CleanResult r = cleanMesh(s);
  EXPECT_EQ(r.mesh.faceCount(), 2 + 3);
  EXPECT_EQ(r.report.polygonsTriangulated, 2);
  EXPECT_EQ(r.report.trianglesFromPolygons, 5);
  EXPECT_NEAR(surfaceArea(r.mesh), 1.0 + 2.5, 1e-12); // unit square + pentagon (shoelace: 2.5)
}

TEST(Clean, EarClippingHandlesAConcavePolygon) {
  // An L shape (area 3): a fan from vertex 0 would cover the notch.
  const std::vector<Eigen::Vector3d> L = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  const auto tris = triangulatePolygon(L);
  ASSERT_EQ(tris.size(), 4u);
  double area = 0;
  for (const auto& t : tris) {
    const Eigen::Vector3d n = (L[t[1]] - L[t[0]]).cross(L[t[2]] - L[t[0]]);
    EXPECT_GT(n.z(), 0) << "every ear keeps the polygon's orientation";
    area += 0.5 * n.norm();
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST(Clean, MergesDuplicateVerticesExactlyAndWithTolerance) {
  // Two triangles of a square stored as a soup (6 points, 2 shared twice).
  PolygonSoup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  s.polygons = {{0, 1, 2}, {3, 4, 5}};
  CleanResult r = cleanMesh(s);
  EXPECT_EQ(r.report.mergedVertices, 2);
  EXPECT_EQ(r.mesh.vertexCount(), 4);
  EXPECT_EQ(validateMesh(r.mesh).boundaryLoops, 1);
  // Near duplicates merge only with a tolerance.
  s.points[3] = {1e-7, 0, 0};
  EXPECT_EQ(cleanMesh(s).report.mergedVertices, 1);
  CleanParams p;
  p.mergeTolerance = 1e-4;
  EXPECT_EQ(cleanMesh(s, p).report.mergedVertices, 2);
}

TEST(Clean, RemovesEveryDefectAndTheResultValidatesClean) {
  TriMesh m = test::unitCube();
  m.V.conservativeResize(10, 3);
  m.V.row(8) << std::numeric_limits<double>::infinity(), 0, 0;
  m.V.row(9) << 7, 7, 7; // unreferenced
  m = withFaces(m, {{0, 2, 1},  // duplicate
                    {1, 1, 2},  // degenerate
                    {0, 8, 1}}); // touches the inf vertex
  const CleanResult r = cleanMesh(m);
  EXPECT_EQ(r.report.duplicateFacesRemoved, 1);
  EXPECT_EQ(r.report.degenerateFacesRemoved, 1);
  EXPECT_EQ(r.report.nonFiniteVerticesRemoved, 1);
  EXPECT_EQ(r.report.unreferencedVerticesRemoved, 1);
  EXPECT_TRUE(r.report.changed());
  EXPECT_EQ(r.mesh.vertexCount(), 8);
  EXPECT_EQ(r.mesh.faceCount(), 12);
  const MeshReport after = validateMesh(r.mesh);
  EXPECT_TRUE(after.clean());
  EXPECT_TRUE(after.closed());
}

TEST(Clean, OutOfRangeFacesAreDropped) {
  PolygonSoup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.polygons = {{0, 1, 2}, {0, 1, 7}, {0, -1, 2}, {0, 1}};
  const CleanResult r = cleanMesh(s);
  EXPECT_EQ(r.report.invalidFacesRemoved, 3);
  EXPECT_EQ(r.mesh.faceCount(), 1);
}

TEST(Clean, NonManifoldEdgeLosesItsThirdFace) {
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  m.F.resize(3, 3);
  m.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const CleanResult r = cleanMesh(m);
  EXPECT_EQ(r.report.nonManifoldFacesRemoved, 1);
  EXPECT_EQ(r.mesh.faceCount(), 2);
  EXPECT_EQ(validateMesh(r.mesh).nonManifoldEdges, 0);
}

TEST(Clean, BowTieVertexIsSplitIntoTwo) {
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 3, 4;
  m.setField("w", (Eigen::VectorXd(5) << 10, 1, 2, 3, 4).finished());
  const CleanResult r = cleanMesh(m);
  EXPECT_EQ(r.report.nonManifoldVerticesSplit, 1);
  EXPECT_EQ(r.mesh.vertexCount(), 6);
  const MeshReport after = validateMesh(r.mesh);
  EXPECT_EQ(after.nonManifoldVertices, 0);
  EXPECT_EQ(after.components, 2);
  // The copy carries the original's field value.
  const Eigen::VectorXd& w = r.mesh.fields.at("w");
  EXPECT_EQ((w.array() == 10).count(), 2);
}

TEST(Clean, NothingToDoReportsNoChange) {
  const CleanResult r = cleanMesh(test::unitCube());
  EXPECT_FALSE(r.report.changed());
  EXPECT_TRUE(r.report.changes().empty());
  EXPECT_EQ(r.mesh.V, test::unitCube().V);
  EXPECT_EQ(r.mesh.F, test::unitCube().F);
}

TEST(Clean, NegativeToleranceIsAnError) {
  CleanParams p;
  p.mergeTolerance = -1;
  EXPECT_THROW(cleanMesh(test::unitCube(), p), Error);
}

TEST(Triangulate, RejectsBadIndicesAndNaN) {
  PolygonSoup s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.polygons = {{0, 1, 3}};
  EXPECT_THROW(triangulate(s), Error);
  s.polygons = {{0, 1, 2}};
  s.points[1].x() = std::nan("");
  EXPECT_THROW(triangulate(s), Error);
}
