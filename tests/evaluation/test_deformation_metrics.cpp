// The damage measures of a deformation (evaluation/deformation_metrics.h) on
// hand-made meshes whose answers are known: flipped faces, collapsed
// triangles, edge stretch, far-vertex displacement, plausibility.
#include <gtest/gtest.h>

#include "algorithms/core/camera.h"
#include "algorithms/core/error.h"
#include "algorithms/core/session.h"
#include "evaluation/deformation_metrics.h"
#include "tests/test_util.h"

using namespace sb;

using sb::test::grid;

TEST(DeformationDamage, UnchangedMeshHasNoDamage) {
  const TriMesh m = grid(4);
  DeformationQuality q;
  meshDamage(m, m, {0}, {}, q);
  EXPECT_EQ(q.flippedFaces, 0);
  EXPECT_EQ(q.collapsedShare, 0.0);
  EXPECT_DOUBLE_EQ(q.maxEdgeStretch, 1.0);
  EXPECT_DOUBLE_EQ(q.maxEdgeCompression, 1.0);
  EXPECT_EQ(q.farMoveMax, 0.0);
  EXPECT_EQ(q.regionDetailChange, 0.0);
}

TEST(DeformationDamage, CountsExactlyTheFacesAVertexDraggedAcrossTurned) {
  // Two triangles (0,1,2) and (1,3,2) of a unit square; vertex 3 pulled across the diagonal 1-2 past vertex 0
  // turns the second face over (its normal now -z) and leaves the first as it was.
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 1, 3, 2;
  TriMesh d = m;
  d.V.row(3) << -0.5, -0.5, 0;
  DeformationQuality q;
  meshDamage(m, d, {3}, {}, q);
  EXPECT_EQ(q.flippedFaces, 1);

  // On a 4 x 4 grid, the centre vertex (12) moved by 1.5 along x past its right neighbour: the faces of its
  // one-ring on the right fold over, those on the left are stretched.
  const TriMesh g = grid(4);
  TriMesh h = g;
  h.V(12, 0) += 1.5;
  meshDamage(g, h, {12}, {}, q);
  // One-ring of (2,2) in this triangulation: faces (a,b,d)/(a,d,c) of the four squares around it. Those with the
  // vertex on their left side flip: the two faces of square (2,2) that hold it (left edge) and face (a,b,d) of
  // square (2,1) (vertex 12 is its d, and b = 8 lies at x = 3 only in row 1: the face turns).
  int expected = 0;
  const Eigen::MatrixX3d n0 = faceNormals(g), n1 = faceNormals(h);
  for (int f = 0; f < g.faceCount(); ++f) expected += n0.row(f).dot(n1.row(f)) < 0 ? 1 : 0;
  EXPECT_EQ(q.flippedFaces, expected);
  EXPECT_GE(q.flippedFaces, 2);
  EXPECT_GT(q.collapsedShare, 0.0);
  EXPECT_NEAR(q.maxEdgeStretch, 2.5, 1e-12);      // the edge to the left neighbour: 1 -> 2.5
  EXPECT_NEAR(q.maxEdgeCompression, 0.5, 1e-12);  // to the right neighbour: 1 -> 0.5
}

TEST(DeformationDamage, FarVerticesAreThoseBeyondTheRadiusAndTheirLargestMoveIsReported) {
  // A 10 x 10 grid; the handle is vertex 0 at (0, 0); the diagonal is sqrt(200).
  const TriMesh g = grid(10);
  const double diag = std::sqrt(200.0);
  DeformationQualityParams p;
  p.farRadius = 5.0 / diag; // edge-path distance 5: vertices with x + y > 5 (along grid edges and diagonals) are far
  TriMesh d = g;
  // Moving only the handle's own neighbour keeps every far vertex still.
  d.V(1, 2) = 0.3;
  DeformationQuality q;
  meshDamage(g, d, {0}, p, q);
  EXPECT_GT(q.farVertices, 0);
  EXPECT_EQ(q.farMoveMax, 0.0);
  EXPECT_EQ(q.farMoved, 0);
  EXPECT_GT(q.regionDetailChange, 0.0);
  // The last vertex (10, 10) is far from vertex 0 by any path: moving it by 0.2 shows as 0.2 / diag.
  const int last = g.vertexCount() - 1;
  d.V(last, 2) = 0.2;
  meshDamage(g, d, {0}, p, q);
  EXPECT_NEAR(q.farMoveMax, 0.2 / diag, 1e-12);
  EXPECT_EQ(q.farMoved, 1);
  // Within tolerance it is not counted as moved.
  d.V(last, 2) = 0.5e-3 * diag;
  meshDamage(g, d, {0}, p, q);
  EXPECT_EQ(q.farMoved, 0);
}

TEST(DeformationDamage, PlausibleNeedsNoFlipsNoFarMovesAndAFit) {
  // A sphere seen along -z: its occluding contour is the equator. A stroke drawn on the equator fits.
  const TriMesh m = sb::test::uvSphere(1.0, 31, 96);
  Session s;
  s.camera.position = Eigen::Vector3d(0, 0, 10);
  s.camera.focalPoint = Eigen::Vector3d(0, 0, 0);
  s.camera.up = Eigen::Vector3d(0, 1, 0);
  s.camera.parallelScale = 3;
  s.camera.width = s.camera.height = 1024;
  Stroke st;
  for (int k = 0; k <= 40; ++k) {
    const double a = M_PI * k / 80.0;
    st.points.push_back({s.camera.project(Eigen::Vector3d(std::cos(a), std::sin(a), 0)), 0.0, 1.0});
  }
  s.sketch.strokes.push_back(st);
  SessionCurve c;
  c.sketchStroke = 0;
  s.curves.push_back(c);
  const DeformationQuality ok = deformationQuality(m, m, s, {1});
  EXPECT_LT(ok.fitMeanPx, 1.0);
  EXPECT_TRUE(ok.plausible);
  // The south pole (far from the handle at the north cap) dragged sideways past its ring: the faces on the far
  // side of its fan turn over.
  TriMesh torn = m;
  torn.V.row(m.vertexCount() - 1) += Eigen::RowVector3d(1.0, 0, 0);
  const DeformationQuality bad = deformationQuality(m, torn, s, {1});
  EXPECT_GT(bad.flippedFaces, 10);
  EXPECT_LT(bad.flippedFaces, 96);
  EXPECT_EQ(bad.farMoved, 1);
  EXPECT_NEAR(bad.farMoveMax, 1.0 / boundingBox(m).diagonal(), 1e-12);
  EXPECT_FALSE(bad.plausible);
  // A sketch 20 px off the outline: no damage, but no fit either.
  Session off = s;
  for (auto& p : off.sketch.strokes[0].points) p.position.x() += 20;
  EXPECT_FALSE(deformationQuality(m, m, off, {1}).plausible);
}

// The default camera is orthographic with a parallel scale of 1: the 1024 px
// image spans 2 world units, 512 px per unit. A handle pushed 0.5 sideways
// moves 256 px; one pushed along the view direction does not move at all.
TEST(HandleShift, IsTheProjectedDistanceOfEachHandleToItsTarget) {
  const TriMesh square = test::unitSquare();
  const Camera cam;
  Eigen::MatrixX3d targets(2, 3);
  targets.row(0) = square.V.row(0) + Eigen::RowVector3d(0.5, 0, 0);
  targets.row(1) = square.V.row(2) + Eigen::RowVector3d(0, 0, 3);
  const HandleShift s = handleShift(cam, square, {0, 2}, targets);
  EXPECT_NEAR(s.maxPx, 256.0, 1e-9);
  EXPECT_NEAR(s.meanPx, 128.0, 1e-9);
  const HandleShift none = handleShift(cam, square, {}, Eigen::MatrixX3d(0, 3));
  EXPECT_EQ(none.meanPx, 0.0);
  EXPECT_EQ(none.maxPx, 0.0);
}

TEST(HandleShift, RefusesMismatchedTargetsAndUnknownVertices) {
  const TriMesh square = test::unitSquare();
  try {
    handleShift(Camera{}, square, {0, 1}, Eigen::MatrixX3d::Zero(1, 3));
    ADD_FAILURE() << "no error for 2 handles and 1 target";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("2 handles but 1 targets"), std::string::npos) << e.what();
  }
  try {
    handleShift(Camera{}, square, {7}, Eigen::MatrixX3d::Zero(1, 3));
    ADD_FAILURE() << "no error for vertex 7 of a 4-vertex mesh";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("vertex 7"), std::string::npos) << e.what();
  }
}

// The fit error reads only what the session's view shows: a stroke
// redrawing the big sphere's rim where the small sphere in front hides it is
// 0.19-0.3 units (60-95 px at 1024) from every visible contour, though the
// hidden rim itself lies under it; the same stroke on a visible stretch fits.
TEST(DeformationFit, CountsOnlyTheVisibleContours) {
  const TriMesh m = sb::test::sphereBeforeSphere();
  Session s;
  s.camera = sb::test::sphereBeforeSphereCamera();
  auto arcStroke = [&](double from, double to) {
    Stroke st;
    for (int k = 0; k <= 40; ++k) {
      const double a = from + (to - from) * k / 40.0;
      st.points.push_back({s.camera.project(Eigen::Vector3d(std::cos(a), std::sin(a), 0)), 0.0, 1.0});
    }
    return st;
  };
  s.sketch.strokes = {arcStroke(-0.2, 0.2), arcStroke(2.0, 2.5)};
  SessionCurve hidden, shown;
  hidden.sketchStroke = 0;
  shown.sketchStroke = 1;
  s.curves = {hidden};
  const std::vector<double> behind = contourFitErrorsPx(m, s);
  ASSERT_EQ(behind.size(), 41u);
  const double pxPerUnit = 1024.0 / (2 * 1.6);
  for (double d : behind) {
    EXPECT_GT(d, 0.17 * pxPerUnit);
    EXPECT_LT(d, 0.31 * pxPerUnit);
  }
  s.curves = {shown};
  for (double d : contourFitErrorsPx(m, s)) EXPECT_LT(d, 1.5);
}
