// Correspondence: the subdivision rules of eq 3.7/3.8 on hand-computed cases,
// anchors, and nearest-vertex handles.
#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/correspondence/contour_correspondence.h"
#include "algorithms/correspondence/guided_contour.h"
#include "algorithms/correspondence/hmm_correspondence.h"
#include "tests/test_util.h"

using namespace sb;

namespace {
Polyline2 line2(std::initializer_list<std::pair<double, double>> pts) {
  Polyline2 p;
  for (auto [x, y] : pts) p.points.emplace_back(x, y);
  return p;
}
Polyline3 line3(std::initializer_list<std::array<double, 3>> pts) {
  Polyline3 p;
  for (auto q : pts) p.points.emplace_back(q[0], q[1], q[2]);
  return p;
}
} // namespace

TEST(Correspondence, OddRuleInsertsMidpointsIntoTheLongestSegment) {
  Polyline2 c = line2({{0, 0}, {4, 0}});
  int inserted = 0;
  insertMidpointsTo(c, 4, &inserted);
  // First (2,0); then [0,2] and [2,4] tie at length 2 and the first wins: (1,0).
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c.points[1], Eigen::Vector2d(1, 0));
  EXPECT_EQ(c.points[2], Eigen::Vector2d(2, 0));
  EXPECT_EQ(inserted, 2);
}

TEST(Correspondence, EvenRuleRepositionsInteriorPointsWithEndsFixed) {
  Polyline2 c = line2({{0, 0}, {1, 0}, {2, 0}, {4, 0}});
  evenRule(c);
  EXPECT_EQ(c.points[0], Eigen::Vector2d(0, 0));
  EXPECT_DOUBLE_EQ(c.points[1].x(), (0 + 6 * 1 + 2) / 8.0); // 1
  EXPECT_DOUBLE_EQ(c.points[2].x(), (1 + 6 * 2 + 4) / 8.0); // 2.125
  EXPECT_EQ(c.points[3], Eigen::Vector2d(4, 0));
}

TEST(Correspondence, SubCurvesBetweenAnchorsGetEqualCounts) {
  // Sketch: 3 points then 2; contour: 2 points then 4. Anchor: sketch 2 <-> contour 1.
  const Polyline2 sketch = line2({{0, 0}, {1, 0}, {2, 0}, {6, 0}});
  const Polyline3 contour = line3({{0, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {6, 0, 0}});
  CorrespondenceParams p;
  p.evenRulePasses = 0;
  const CurveCorrespondence c = correspondCurves(sketch, contour, {{2, 1}}, p);
  // Sub-curve 1: 3 vs 2 points -> contour gets (1,0,0). Sub-curve 2: 2 vs 4 -> sketch gets 4, then 3 (2 inserts).
  ASSERT_EQ(c.sketch.size(), c.contour.size());
  EXPECT_EQ(c.sketch.size(), 3u + 4u - 1u);
  EXPECT_EQ(c.insertedContour, 1);
  EXPECT_EQ(c.insertedSketch, 2);
  ASSERT_EQ(c.anchorPoints.size(), 1u);
  EXPECT_EQ(c.anchorPoints[0], 2);
  EXPECT_EQ(c.sketch.points[2], Eigen::Vector2d(2, 0));   // anchors stay matched
  EXPECT_EQ(c.contour.points[2], Eigen::Vector3d(2, 0, 0));
  EXPECT_EQ(c.contour.points[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(c.sketch.points[3], Eigen::Vector2d(3, 0));   // midpoints of [2,6]: 4, then 3
  EXPECT_EQ(c.sketch.points[4], Eigen::Vector2d(4, 0));
  // With the even rule the anchors and ends still do not move.
  const CurveCorrespondence s = correspondCurves(sketch, contour, {{2, 1}});
  EXPECT_EQ(s.sketch.points[2], Eigen::Vector2d(2, 0));
  EXPECT_EQ(s.sketch.points.front(), Eigen::Vector2d(0, 0));
  EXPECT_EQ(s.contour.points.back(), Eigen::Vector3d(6, 0, 0));
}

TEST(Correspondence, DegenerateInputIsRefused) {
  const Polyline2 sketch = line2({{0, 0}, {1, 0}, {2, 0}});
  const Polyline3 contour = line3({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  EXPECT_THROW(correspondCurves(line2({{0, 0}}), contour, {}), Error);
  EXPECT_THROW(correspondCurves(sketch, Polyline3{}, {}), Error);
  EXPECT_THROW(correspondCurves(sketch, contour, {{1, 1}, {1, 1}}), Error); // not increasing
  EXPECT_THROW(correspondCurves(sketch, contour, {{2, 0}}), Error);         // crossed
  EXPECT_THROW(correspondCurves(sketch, contour, {{5, 1}}), Error);         // out of range
  std::vector<AnchorPair> many;
  for (int i = 0; i < 11; ++i) many.push_back({i, i});
  EXPECT_THROW(correspondCurves(sketch, contour, many), Error);
}

TEST(Correspondence, HandlesAreNearestVerticesAndSharedVerticesMerge) {
  const TriMesh g = test::grid(4); // vertices at integer (x, y, 0)
  const Camera cam = cameraForView({0, 0}, g, 1024);
  CurveCorrespondence c;
  c.contour = line3({{0.1, 0.1, 0}, {1.05, 0, 0}, {0.95, 0.02, 0}, {3, 3, 0}});
  const Eigen::Vector3d t0(0.2, 0.3, 0), t1(1.2, 0.1, 0), t2(1.4, 0.1, 0), t3(3, 4, 0);
  for (const auto& t : {t0, t1, t2, t3}) c.sketch.points.push_back(cam.project(t));
  const Handles h = handlesFromCorrespondence(g, c, cam, HandleTargets::SketchPoint);
  ASSERT_EQ(h.vertices.size(), 3u);
  EXPECT_EQ(h.mergedPoints, 1);
  EXPECT_EQ(h.vertices[0], 0);
  EXPECT_EQ(h.vertices[1], 1);
  EXPECT_EQ(h.vertices[2], 3 * 5 + 3);
  // Targets at the handle's depth (z = 0 here): the unprojected sketch points, merged ones averaged.
  EXPECT_LT((h.targets.row(0).transpose() - t0).norm(), 1e-9);
  EXPECT_LT((h.targets.row(1).transpose() - 0.5 * (t1 + t2)).norm(), 1e-9);
  EXPECT_LT((h.targets.row(2).transpose() - t3).norm(), 1e-9);
  // ContourOffset moves each vertex by (sketch - contour point): vertex 0 by (0.1, 0.2).
  const Handles o = handlesFromCorrespondence(g, c, cam);
  EXPECT_LT((o.targets.row(0).transpose() - Eigen::Vector3d(0.1, 0.2, 0)).norm(), 1e-9);
  // vertex 1 = (1,0,0): offsets (0.15, 0.1) and (0.45, 0.08) averaged.
  EXPECT_LT((o.targets.row(1).transpose() - Eigen::Vector3d(1.3, 0.09, 0)).norm(), 1e-9);
}

TEST(GuidedContour, AStrokeAlongTheSilhouetteFindsThatStretch) {
  // Sphere seen along -Z: the silhouette is the circle of radius 1/1.05 * 500 px around (500, 500).
  const TriMesh s = test::uvSphere(1, 15, 48);
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.0, 1000);
  Sketch sk;
  Stroke st;
  const double r = 500 / 1.05 + 8; // drawn 8 px outside the silhouette
  for (int k = 0; k <= 30; ++k) {
    const double a = M_PI * k / 60.0; // a quarter circle from angle 0 to 90 degrees (image y down)
    st.points.push_back({{500 + r * std::cos(a), 500 - r * std::sin(a)}, 0.01 * k, 1.0});
  }
  sk.strokes.push_back(st);
  const SessionCurve c = guidedContourForStroke(s, cam, sk, 0);
  ASSERT_GE(c.guidedContour.size(), 10u);
  // It starts near angle 0 and ends near 90 degrees, on the equator.
  const Eigen::Vector2d first = cam.project(c.guidedContour.points.front()), last = cam.project(c.guidedContour.points.back());
  EXPECT_LT((first - Eigen::Vector2d(500 + 476, 500)).norm(), 12.0);
  EXPECT_LT((last - Eigen::Vector2d(500, 500 - 476)).norm(), 12.0);
  for (const auto& p : c.guidedContour.points) EXPECT_NEAR(p.z(), 0.0, 1e-9);
  // A stroke far from the sphere matches nothing.
  Sketch far;
  far.strokes.push_back({{{{10, 10}, 0, 1}, {{20, 12}, 0.1, 1}}});
  EXPECT_THROW(guidedContourForStroke(s, cam, far, 0), Error);
  EXPECT_THROW(guidedContourForStroke(s, cam, far, 3), Error);
}

// The session a sketch makes on a template: a drawn guided contour is kept
// for its stroke, a stroke along the silhouette gets the found one, a stroke
// far from it is left out and listed; no camera or no usable stroke is a
// sketch error.
TEST(GuidedContour, ASessionForATemplateKeepsDrawnContoursAndSkipsStrokesOffTheSilhouette) {
  const TriMesh s = test::uvSphere(1, 15, 48);
  Sketch sk;
  Stroke along, far;
  const double r = 500 / 1.05 + 8;
  for (int k = 0; k <= 30; ++k) {
    const double a = M_PI * k / 60.0;
    along.points.push_back({{500 + r * std::cos(a), 500 - r * std::sin(a)}, 0.01 * k, 1.0});
  }
  far.points = {{{10, 10}, 0, 1}, {{20, 12}, 0.1, 1}};
  sk.strokes = {far, along, along};
  test::expectError(ErrorCode::InvalidSketch, [&] { sessionForTemplate(s, sk, {}, {}); }, "no sketch camera");
  sk.camera = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.0, 1000);
  SessionCurve drawn;
  drawn.sketchStroke = 2;
  drawn.guidedContour.points = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
  const std::vector<JointPair> pairs = {{"upperarm_l:tail", "hand_l"}};
  std::vector<int> skipped;
  const Session session = sessionForTemplate(s, sk, {drawn}, pairs, &skipped);
  EXPECT_EQ(skipped, std::vector<int>{0});
  ASSERT_EQ(session.curves.size(), 2u);
  EXPECT_EQ(session.curves[0].sketchStroke, 1);
  EXPECT_GE(session.curves[0].guidedContour.size(), 10u); // found on the silhouette
  EXPECT_EQ(session.curves[1].sketchStroke, 2);
  EXPECT_EQ(session.curves[1].guidedContour.size(), 2u); // the drawn one, as drawn
  EXPECT_EQ(session.jointPairs.size(), 1u);
  EXPECT_EQ((session.camera.position - sk.camera->position).norm(), 0.0);
  sk.strokes = {far};
  test::expectError(ErrorCode::InvalidSketch, [&] { sessionForTemplate(s, sk, {}, {}); }, "no stroke lies along");
}

TEST(HmmCorrespondence, FollowsTheSilhouetteOfASphere) {
  // A sketch on the silhouette circle of a sphere: every chosen vertex lies in
  // the contour band and projects close to its sketch point.
  TriMesh s = test::uvSphere(1, 21, 48);
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.0, 1000);
  Polyline2 sketch;
  const double r = 500 / 1.05;
  for (int k = 0; k <= 40; ++k) {
    const double a = M_PI * k / 80.0;
    sketch.points.emplace_back(500 + r * std::cos(a), 500 - r * std::sin(a));
  }
  const Handles h = hmmCorrespondence(s, cam, sketch);
  ASSERT_GE(h.vertices.size(), 5u);
  for (std::size_t i = 0; i < h.vertices.size(); ++i) {
    EXPECT_LT(std::abs(s.V(h.vertices[i], 2)), 0.35) << "vertex " << h.vertices[i] << " is not near the contour";
    const Eigen::Vector2d p = cam.project(s.V.row(h.vertices[i]).transpose());
    EXPECT_LT(std::abs((p - Eigen::Vector2d(500, 500)).norm() - r), 40.0);
  }
  EXPECT_EQ(static_cast<int>(h.vertices.size()) + h.mergedPoints, 41);
  EXPECT_THROW(hmmCorrespondence(s, cam, Polyline2{}), Error);
}

// Kraevoy et al. 2009 as published: the states are the whole
// contour band, for every sketch point. A stroke drawn inside the sphere's
// disk has front-facing vertices right under it and the band 0.4 r away; a
// matching that took its candidates from the nearest vertices in the image
// would pick the former. The band is computed here independently (|n.v|).
TEST(HmmCorrespondence, StatesAreTheWholeBandAndNothingOutsideIt) {
  const TriMesh s = test::uvSphere(1, 21, 48);
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.0, 1000);
  const Eigen::Vector3d view = (cam.focalPoint - cam.position).normalized();
  const Eigen::MatrixX3d n = vertexNormals(s);
  std::vector<char> inBand(static_cast<std::size_t>(s.vertexCount()), 0);
  int bandSize = 0;
  for (int v = 0; v < s.vertexCount(); ++v)
    if (std::abs(n.row(v).dot(view)) < HmmCorrespondenceParams{}.bandThreshold) inBand[static_cast<std::size_t>(v)] = 1, ++bandSize;
  const double r = 500 / 1.05;
  Polyline2 inside;
  for (int k = 0; k <= 30; ++k) {
    const double a = M_PI * k / 60.0;
    inside.points.emplace_back(500 + 0.6 * r * std::cos(a), 500 - 0.6 * r * std::sin(a));
  }
  HmmMatch match;
  const Handles h = hmmCorrespondence(s, cam, inside, {}, &match);
  EXPECT_EQ(static_cast<int>(match.band.size()), bandSize);
  for (int v : match.band) EXPECT_TRUE(inBand[static_cast<std::size_t>(v)]) << "state " << v << " is not a band vertex";
  ASSERT_EQ(match.path.size(), inside.points.size());
  for (int v : match.path) EXPECT_TRUE(inBand[static_cast<std::size_t>(v)]) << "vertex " << v << " was matched from outside the band";
  for (int v : h.vertices) EXPECT_TRUE(inBand[static_cast<std::size_t>(v)]);
}

// The transition is a distance along the mesh: consecutive states lie within
// the transition radius of each other on the surface, so a stroke along the
// big sphere's rim, past the small sphere that overlaps it in the image, is
// matched on the big sphere alone.
TEST(HmmCorrespondence, NeverJumpsBetweenPartsThatOnlyOverlapInTheImage) {
  const TriMesh m = test::sphereBeforeSphere();
  const Camera cam = test::sphereBeforeSphereCamera();
  const int bigVertices = test::uvSphere(1.0, 31, 96).vertexCount();
  Polyline2 rim;
  for (int k = 0; k <= 60; ++k) {
    const double a = -0.8 + 1.6 * k / 60.0;
    rim.points.push_back(cam.project(Eigen::Vector3d(std::cos(a), std::sin(a), 0)));
  }
  HmmMatch match;
  hmmCorrespondence(m, cam, rim, {}, &match);
  ASSERT_EQ(match.path.size(), rim.points.size());
  for (std::size_t i = 0; i < match.path.size(); ++i) {
    EXPECT_LT(match.path[i], bigVertices) << "point " << i << " jumped onto the small sphere";
    if (i > 0) {
      EXPECT_LE((m.V.row(match.path[i]) - m.V.row(match.path[i - 1])).norm(), match.transitionRadius + 1e-12) << i;
    }
  }
}

#include "algorithms/core/bspline.h"
#include "algorithms/correspondence/guided_contour.h"

TEST(BSpline, ACubicCurveIsReproducedAndTheEndsInterpolated) {
  Polyline3 pts;
  for (int i = 0; i <= 40; ++i) {
    const double s = i / 40.0;
    pts.points.emplace_back(s, s * s * s - s, 2.0 * s); // a cubic in the (chord-length ~) parameter
  }
  const CubicBSpline sp = fitCubicBSpline(pts, 8);
  EXPECT_EQ(sp.control.size(), 8u);
  EXPECT_EQ(sp.knots.size(), 12u);
  EXPECT_LT((sp.evaluate(0) - pts.points.front()).norm(), 1e-9);
  EXPECT_LT((sp.evaluate(1) - pts.points.back()).norm(), 1e-9);
  // Every sample lies on the data curve y = x^3 - x, z = 2x (to the fit's accuracy).
  for (const auto& q : sp.sample(25).points) {
    EXPECT_NEAR(q.y(), q.x() * q.x() * q.x() - q.x(), 2e-3);
    EXPECT_NEAR(q.z(), 2 * q.x(), 2e-3);
  }
  Polyline3 one;
  one.points.assign(3, Eigen::Vector3d(1, 1, 1));
  EXPECT_THROW(fitCubicBSpline(one, 4), Error);
  EXPECT_THROW(fitCubicBSpline(pts, 3), Error);
}

TEST(GuidedContour, AStrokeDrawnOnASphereIsPickedOntoItsSurfaceAndSmoothed) {
  const TriMesh sphere = sb::test::uvSphere(1.0, 40, 80);
  const Camera cam = cameraForView({0, 0}, sphere, 512);
  // An arc at 0.8 of the silhouette radius in the image, with jitter.
  const Eigen::Vector2d c = cam.project(Eigen::Vector3d::Zero());
  const double r = 0.8 * (cam.project(Eigen::Vector3d(1, 0, 0)) - c).norm();
  Polyline2 drawn;
  for (int i = 0; i <= 60; ++i) {
    const double a = M_PI * i / 60.0;
    drawn.points.push_back(c + (r + ((i % 2) ? 1.0 : -1.0)) * Eigen::Vector2d(std::cos(a), -std::sin(a)));
  }
  const Polyline3 g = guidedContourFromDrawing(sphere, cam, drawn);
  ASSERT_GE(g.size(), 10u);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const Eigen::Vector3d& p = g.points[i];
    EXPECT_NEAR(p.norm(), 1.0, 2e-3);           // on the (facetted) surface
    EXPECT_GT(p.dot(-cam.viewDirection()), 0.0); // on the side facing the camera
    if (i > 0 && i + 1 < g.size()) {
      EXPECT_NEAR((cam.project(p) - c).norm(), r, 0.8); // the jitter (+-1 px) smoothed away; the ends are kept
    }
  }
  Polyline2 off;
  off.points = {Eigen::Vector2d(2, 2), Eigen::Vector2d(10, 3)};
  EXPECT_THROW(guidedContourFromDrawing(sphere, cam, off), Error);
}

// Sub-pixel wobble of a drawn line must not pull neighbouring handles apart:
// the offsets are smoothed along the curve (CorrespondenceParams::offsetSmoothingPx).
TEST(Correspondence, OffsetSmoothingRemovesWobbleAndKeepsTheBump) {
  Polyline2 pts;
  std::vector<Eigen::Vector2d> offsets;
  for (int i = 0; i <= 100; ++i) {
    pts.points.emplace_back(3.0 * i, 0.0); // a point every 3 px
    const double bump = 12.0 * std::sin(M_PI * i / 100.0);
    offsets.emplace_back(0.0, bump + (i % 2 ? 0.3 : -0.3)); // +-0.3 px wobble, alternating
  }
  const auto smooth = smoothAlongCurve(pts.points, offsets, 6.0);
  double worstStep = 0, worstBump = 0;
  for (int i = 1; i <= 100; ++i) worstStep = std::max(worstStep, std::abs(smooth[i].y() - smooth[i - 1].y()));
  for (int i = 10; i <= 90; ++i) worstBump = std::max(worstBump, std::abs(smooth[i].y() - 12.0 * std::sin(M_PI * i / 100.0)));
  EXPECT_LT(worstStep, 0.5);  // raw: 0.6 px and more between neighbours
  EXPECT_LT(worstBump, 0.15); // the drawn shape is kept
  // Separate curves are smoothed separately.
  const auto split = smoothAlongCurve(pts.points, offsets, 6.0, {50});
  Polyline2 first;
  first.points.assign(pts.points.begin(), pts.points.begin() + 50);
  const auto alone = smoothAlongCurve(first.points, std::vector<Eigen::Vector2d>(offsets.begin(), offsets.begin() + 50), 6.0);
  EXPECT_NEAR(split[49].y(), alone[49].y(), 1e-12);
  // Sigma 0: unchanged.
  EXPECT_EQ(smoothAlongCurve(pts.points, offsets, 0.0)[7], offsets[7]);
}

// Hidden folds of the contour are never guided contours: a stroke drawn over
// the place where a hidden stretch of the back sphere's rim projects matches
// the visible outline, not the hidden rim.
TEST(GuidedContour, HiddenContourStretchesAreNeverMatched) {
  const TriMesh both = test::sphereBeforeSphere();
  const Camera cam = test::sphereBeforeSphereCamera();
  // A short stroke along the big rim where the small sphere hides it (around x = 1, y = 0, inside the small disk).
  Sketch sk;
  Stroke st;
  for (int k = -5; k <= 5; ++k) {
    const double a = 0.03 * k;
    st.points.push_back({cam.project(Eigen::Vector3d(std::cos(a), std::sin(a), 0)), 0.0, 1.0});
  }
  sk.strokes.push_back(st);
  try {
    const SessionCurve c = guidedContourForStroke(both, cam, sk, 0);
    for (const auto& p : c.guidedContour.points) EXPECT_GT(p.z(), 1.0) << "matched the hidden rim at " << p.transpose();
  } catch (const Error&) {
    SUCCEED(); // refusing is right too: what is drawn there is not visible
  }
}
