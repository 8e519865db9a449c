// Modelling from one sketch: the template's outline, the sketch's
// region, the automatic stroke-to-outline matching, limb pairing, bone
// thickening and the camera placement, on small hand-made inputs whose
// answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/session.h"
#include "algorithms/correspondence/outline_matching.h"
#include "algorithms/deformation/model_from_sketch.h"
#include "algorithms/deformation/template_deformation.h"
#include "algorithms/skeleton/limb_pairing.h"

using namespace sb;

namespace {

// A square frame in the plane z = 0: outer half-size 1, inner 0.5 (8 quads as 16 triangles).
TriMesh squareFrame(bool withHole) {
  TriMesh m;
  if (!withHole) {
    m.V.resize(4, 3);
    m.V << -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0;
    m.F.resize(2, 3);
    m.F << 0, 1, 2, 0, 2, 3;
    return m;
  }
  m.V.resize(8, 3);
  m.V << -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0, -0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0;
  m.F.resize(8, 3);
  for (int k = 0; k < 4; ++k) {
    const int a = k, b = (k + 1) % 4, c = 4 + (k + 1) % 4, d = 4 + k;
    m.F.row(2 * k) << a, b, c;
    m.F.row(2 * k + 1) << a, c, d;
  }
  return m;
}

Camera frontCamera(int size = 200) { return cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.25, size); }

Stroke line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double step = 2.0) {
  Stroke s;
  const int n = std::max(2, static_cast<int>(std::ceil((b - a).norm() / step)) + 1);
  for (int i = 0; i < n; ++i) s.points.push_back({a + (b - a) * (static_cast<double>(i) / (n - 1)), 0.01 * i, 1.0});
  return s;
}

// The closed outline of an axis-aligned box as strokes (one per side when `sides`).
std::vector<Stroke> boxStrokes(double x0, double y0, double x1, double y1) {
  return {line({x0, y0}, {x1, y0}), line({x1, y0}, {x1, y1}), line({x1, y1}, {x0, y1}), line({x0, y1}, {x0, y0})};
}

// A square outline loop of hand-made samples (every 2 px), its surface points at z = 0 in pixels.
OutlineLoop squareLoop(double x0, double y0, double x1, double y1) {
  OutlineLoop l;
  auto side = [&](Eigen::Vector2d a, Eigen::Vector2d b) {
    const int n = static_cast<int>((b - a).norm() / 2);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
      l.pixels.push_back(p);
      l.surface.emplace_back(p.x(), p.y(), 0);
    }
  };
  side({x0, y0}, {x1, y0});
  side({x1, y0}, {x1, y1});
  side({x1, y1}, {x0, y1});
  side({x0, y1}, {x0, y0});
  return l;
}

cv::Mat filledBox(int size, double x0, double y0, double x1, double y1) {
  cv::Mat r = cv::Mat::zeros(size, size, CV_8U);
  cv::rectangle(r, cv::Point(static_cast<int>(x0), static_cast<int>(y0)), cv::Point(static_cast<int>(x1), static_cast<int>(y1)), 255, cv::FILLED);
  return r;
}

} // namespace

TEST(ProjectedOutline, ASquareHasOneLoopOfItsPerimeter) {
  const Camera cam = frontCamera();
  const auto loops = projectedOutline(squareFrame(false), cam);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_FALSE(loops[0].hole);
  // Side 2 world units = 2 * (100 / 1.25 / 1.05)... measured from the projection itself.
  const double side = (cam.project({1, 0, 0}) - cam.project({-1, 0, 0})).norm();
  double len = 0;
  const auto& p = loops[0].pixels;
  for (std::size_t i = 0; i < p.size(); ++i) len += (p[(i + 1) % p.size()] - p[i]).norm();
  EXPECT_NEAR(len, 4 * side, 0.06 * 4 * side); // the pixel chain's corners are cut a little
  // Every sample lies on the square's border, and its surface point projects back to it.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d s = loops[0].surface[i];
    EXPECT_NEAR(std::max(std::abs(s.x()), std::abs(s.y())), 1.0, 0.03);
    EXPECT_NEAR(s.z(), 0.0, 1e-6);
    EXPECT_LT((cam.project(s) - p[i]).norm(), 1e-6);
  }
}

TEST(ProjectedOutline, AFrameHasAnOuterLoopAndAHole) {
  const auto loops = projectedOutline(squareFrame(true), frontCamera());
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_NE(loops[0].hole, loops[1].hole);
  for (const auto& l : loops) {
    const double want = l.hole ? 0.5 : 1.0;
    for (const auto& s : l.surface) EXPECT_NEAR(std::max(std::abs(s.x()), std::abs(s.y())), want, 0.04);
  }
}

TEST(ProjectedOutline, AMeshOutsideTheViewIsRefused) {
  TriMesh m = squareFrame(false);
  m.V.col(0).array() += 100.0;
  EXPECT_THROW(projectedOutline(m, frontCamera()), Error);
}

TEST(SketchRegion, AClosedOutlineWithGapsEnclosesItsBox) {
  Sketch sk;
  sk.canvasWidth = sk.canvasHeight = 256;
  sk.strokes = boxStrokes(60, 50, 180, 210);
  // Gaps of 8 px at two corners.
  sk.strokes[0].points.erase(sk.strokes[0].points.begin(), sk.strokes[0].points.begin() + 4);
  sk.strokes[2].points.resize(sk.strokes[2].points.size() - 4);
  const cv::Mat region = sketchRegion(sk);
  EXPECT_EQ(region.at<uchar>(130, 120), 255); // inside
  EXPECT_EQ(region.at<uchar>(20, 20), 0);     // outside
  const double area = cv::countNonZero(region);
  EXPECT_NEAR(area, 120.0 * 160.0, 0.08 * 120 * 160);
}

TEST(SketchRegion, EmptySketchesAndSingleLinesAreRefusedByName) {
  Sketch empty;
  try {
    sketchRegion(empty);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidSketch);
    EXPECT_NE(std::string(e.what()).find("no strokes"), std::string::npos);
  }
  Sketch one;
  one.canvasWidth = one.canvasHeight = 256;
  one.strokes = {line({30, 30}, {200, 220})};
  try {
    sketchRegion(one);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("enclose no region"), std::string::npos);
  }
}

TEST(OutlineMatching, AStrokeAlongOneSideGetsThatSideAsGuidedContour) {
  const OutlineLoop loop = squareLoop(50, 50, 150, 150);
  Sketch sk;
  sk.canvasWidth = sk.canvasHeight = 200;
  // The sketch's left side 4 px outside the template's, from y 60 to 140 (downwards).
  sk.strokes = {line({46, 60}, {46, 140})};
  const cv::Mat region = filledBox(200, 46, 50, 150, 150);
  const OutlineMatching m = matchStrokesToOutline(sk, region, {loop});
  ASSERT_EQ(m.curves.size(), 1u);
  const auto& c = m.curves[0].guidedContour.points;
  // The stretch runs along x = 50 from y ~ 60 to y ~ 140, in the stroke's direction.
  EXPECT_NEAR(c.front().x(), 50, 1e-9);
  EXPECT_NEAR(c.front().y(), 60, 2.5);
  EXPECT_NEAR(c.back().y(), 140, 2.5);
  for (const auto& p : c) EXPECT_NEAR(p.x(), 50, 1e-9);
  // Anchors at both ends.
  ASSERT_GE(m.curves[0].anchors.size(), 2u);
  EXPECT_EQ(m.curves[0].anchors.front(), std::make_pair(0, 0));
  EXPECT_EQ(m.curves[0].anchors.back().first, static_cast<int>(m.sketch.strokes[0].points.size()) - 1);
  EXPECT_EQ(m.curves[0].anchors.back().second, static_cast<int>(c.size()) - 1);
  EXPECT_NEAR(m.pieces[0].meanDistancePx, 4.0, 0.5);
}

TEST(OutlineMatching, ACornerBecomesAnAnchorAndInteriorLinesAreIgnored) {
  const OutlineLoop loop = squareLoop(50, 50, 150, 150);
  Sketch sk;
  sk.canvasWidth = sk.canvasHeight = 200;
  Stroke corner = line({48, 90}, {48, 152});
  const Stroke bottom = line({48, 152}, {110, 152});
  corner.points.insert(corner.points.end(), bottom.points.begin() + 1, bottom.points.end());
  sk.strokes = {corner, line({70, 100}, {130, 100})}; // the second runs across the middle: a belt
  const cv::Mat region = filledBox(200, 48, 50, 150, 152);
  const OutlineMatching m = matchStrokesToOutline(sk, region, {loop});
  ASSERT_EQ(m.curves.size(), 1u);
  ASSERT_EQ(m.interiorStrokes, std::vector<int>{1});
  EXPECT_FALSE(m.messages.empty());
  // Three anchors: the ends and the corner at (50, 150).
  const auto& a = m.curves[0].anchors;
  ASSERT_EQ(a.size(), 3u);
  const Eigen::Vector3d cornerOnContour = m.curves[0].guidedContour.points[static_cast<std::size_t>(a[1].second)];
  EXPECT_LT((cornerOnContour.head<2>() - Eigen::Vector2d(50, 150)).norm(), 4.0);
  EXPECT_LT((m.sketch.strokes[0].points[static_cast<std::size_t>(a[1].first)].position - Eigen::Vector2d(48, 152)).norm(), 4.0);
  // The curves correspond (anchors in order on both).
  EXPECT_NO_THROW(correspondCurves(strokePolyline(m.sketch.strokes[0]), m.curves[0].guidedContour,
                                   {{a[1].first, a[1].second}}));
}

TEST(OutlineMatching, AClosedStrokeAroundTheBodyMapsToTheWholeLoop) {
  const OutlineLoop loop = squareLoop(50, 50, 150, 150);
  Sketch sk;
  sk.canvasWidth = sk.canvasHeight = 200;
  Stroke all;
  for (const auto& s : boxStrokes(47, 47, 153, 153)) all.points.insert(all.points.end(), s.points.begin(), s.points.end());
  sk.strokes = {all};
  const OutlineMatching m = matchStrokesToOutline(sk, filledBox(200, 47, 47, 153, 153), {loop});
  ASSERT_EQ(m.curves.size(), 1u);
  EXPECT_NEAR(std::abs(m.pieces[0].outlineTo - m.pieces[0].outlineFrom) + 1.0, static_cast<double>(loop.pixels.size()), 4.0);
}

TEST(OutlineMatching, StrokesFarFromTheOutlineMatchNothing) {
  const OutlineLoop loop = squareLoop(50, 50, 150, 150);
  Sketch sk;
  sk.canvasWidth = sk.canvasHeight = 400;
  sk.strokes = boxStrokes(250, 250, 390, 390);
  EXPECT_THROW(matchStrokesToOutline(sk, filledBox(400, 250, 250, 390, 390), {loop}), Error);
}

namespace {

// A rig whose right arm hangs straight down in four bones after a short
// clavicle; a spine, a head and a leg give the junction. Front camera.
std::vector<Bone> hangingArmRig() {
  return {{"spine", -1, {0, 0, 0}, {0, 1, 0}},       {"clav", 0, {0, 1, 0}, {0.3, 1, 0}},
          {"up1", 1, {0.3, 1, 0}, {0.3, 0.6, 0}},    {"up2", 2, {0.3, 0.6, 0}, {0.3, 0.2, 0}},
          {"lo1", 3, {0.3, 0.2, 0}, {0.3, -0.2, 0}}, {"lo2", 4, {0.3, -0.2, 0}, {0.3, -0.6, 0}},
          {"head", 0, {0, 1, 0}, {0, 1.5, 0}},       {"leg", -1, {0, 0, 0}, {-0.3, -1, 0}}};
}
Camera hangingArmCamera() { return cameraForView({0, 0}, Eigen::Vector3d(0, 0.25, 0), 3.0, 400); }

// The joint targets a limb pairing gives alignBonesInView.
JointTargets limbTargets(const LimbPairing& p) {
  JointTargets targets;
  for (const auto& jp : p.jointPairs)
    for (const auto& s : p.sketchJoints)
      if (s.name == jp.sketchJoint) targets[jp.templateJoint] = s.position;
  return targets;
}

} // namespace

TEST(LimbPairing, RaisedArmsPairWithTheRigsArmsAndTurnThem) {
  // A T-figure rig: a spine, two arms out sideways, a head; front camera.
  const std::vector<Bone> bones = {{"spine", -1, {0, -1, 0}, {0, 1, 0}},
                                   {"arm.L", 0, {0, 1, 0}, {-1, 1, 0}},
                                   {"arm.R", 0, {0, 1, 0}, {1, 1, 0}},
                                   {"head", 0, {0, 1, 0}, {0, 1.5, 0}}};
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d(0, 0.25, 0), 2.0, 400);
  const auto limbs = rigLimbs(bones, cam);
  EXPECT_EQ(limbs.size(), 3u); // the arms and the head; the spine ends in a junction (torso)
  // The sketch: the same junction, the arms raised by 45 degrees, the head up.
  SketchSkeleton sk;
  const Eigen::Vector2d j = cam.project({0, 1, 0});
  const Eigen::Vector2d l = cam.project({-0.7071, 1.7071, 0}), r = cam.project({0.7071, 1.7071, 0}), h = cam.project({0, 1.5, 0}),
                        f = cam.project({0, -1, 0});
  sk.joints = {j, l, r, h, f};
  sk.jointDegree = {4, 1, 1, 1, 1};
  sk.jointRadius = {5, 5, 5, 5, 5};
  for (int e = 1; e <= 4; ++e) {
    sk.bones.emplace_back(0, e);
    sk.branches.push_back({j, 0.5 * (j + sk.joints[static_cast<std::size_t>(e)]), sk.joints[static_cast<std::size_t>(e)]});
  }
  const LimbPairing p = pairLimbs(sk, bones, cam);
  // Both arms turned (45 degrees > minTurnDeg); the head not (0 degrees).
  ASSERT_EQ(p.jointPairs.size(), 2u);
  const JointTargets targets = limbTargets(p);
  const auto T = alignBonesInView(bones, cam, targets);
  EXPECT_LT((T[1] * bones[1].tail - Eigen::Vector3d(-0.7071, 1.7071, 0)).norm(), 0.02);
  EXPECT_LT((T[2] * bones[2].tail - Eigen::Vector3d(0.7071, 1.7071, 0)).norm(), 0.02);
  EXPECT_EQ(p.turnDeg.size(), p.pairs.size());
}

TEST(LimbPairing, ALimbDrawnLongerIsLengthenedByTheDifferenceBeyondTheDeadBand) {
  // One arm straight out sideways from the junction, 1 unit long; the sketch's arm 1.5 units.
  const std::vector<Bone> bones = {{"spine", -1, {0, -1, 0}, {0, 1, 0}},
                                   {"arm.L", 0, {0, 1, 0}, {-1, 1, 0}},
                                   {"arm.R", 0, {0, 1, 0}, {1, 1, 0}},
                                   {"head", 0, {0, 1, 0}, {0, 1.5, 0}}};
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d(0, 0.25, 0), 2.0, 400);
  const double ppu = (cam.project({1, 0, 0}) - cam.project({0, 0, 0})).norm(); // px per unit
  SketchSkeleton sk;
  const Eigen::Vector2d j = cam.project({0, 1, 0});
  sk.joints = {j, cam.project({-1.5, 1, 0}), cam.project({1, 1, 0}), cam.project({0, 1.5, 0}), cam.project({0, -1, 0})};
  sk.jointDegree = {4, 1, 1, 1, 1};
  sk.jointRadius = {5, 5, 5, 5, 5};
  for (int e = 1; e <= 4; ++e) {
    sk.bones.emplace_back(0, e);
    sk.branches.push_back({j, 0.5 * (j + sk.joints[static_cast<std::size_t>(e)]), sk.joints[static_cast<std::size_t>(e)]});
  }
  // Both tips lie at their path's end (no half width beyond it).
  const LimbRadii radii{[](const Eigen::Vector2d&) { return 0.0; }, [](const Eigen::Vector2d&) { return 0.0; }};
  LimbPairingParams params;
  const LimbPairing p = pairLimbs(sk, bones, cam, params, &radii);
  // Asked: +0.5 of the bone's length; the first 0.1 is left to the warp: 1.4.
  ASSERT_EQ(p.boneLengths.count("arm.L"), 1u);
  EXPECT_NEAR(p.boneLengths.at("arm.L"), 1.4, 0.02);
  EXPECT_EQ(p.boneLengths.count("arm.R"), 0u); // drawn as long as the rig's
  EXPECT_EQ(p.boneLengths.count("head"), 0u);
  const auto T = alignBonesInView(bones, cam, limbTargets(p), p.boneLengths);
  EXPECT_LT((cam.project(T[1] * bones[1].tail) - cam.project({-1.4, 1, 0})).norm(), 0.02 * ppu);
  // Without radii (or with maxLengthFactor 1) limbs keep their length.
  EXPECT_TRUE(pairLimbs(sk, bones, cam, params).boneLengths.empty());
  params.maxLengthFactor = 1.0;
  EXPECT_TRUE(pairLimbs(sk, bones, cam, params, &radii).boneLengths.empty());
}

TEST(LimbPairing, TwinLegsFromOneJunctionTurnAboutTheirFirstBonesTail) {
  // A curve skeleton's legs: a spine down to the pelvis junction, each leg a hip-to-thigh bone and a shin, spread.
  const std::vector<Bone> bones = {{"spine", -1, {0, 1, 0}, {0, 0, 0}},
                                   {"thighL", 0, {0, 0, 0}, {-0.3, -0.5, 0}}, {"shinL", 1, {-0.3, -0.5, 0}, {-0.5, -1.5, 0}},
                                   {"thighR", 0, {0, 0, 0}, {0.3, -0.5, 0}},  {"shinR", 3, {0.3, -0.5, 0}, {0.5, -1.5, 0}}};
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d(0, -0.25, 0), 2.0, 400);
  // The sketch's legs closed: straight down from the junction.
  SketchSkeleton sk;
  const Eigen::Vector2d j = cam.project({0, 0, 0});
  sk.joints = {j, cam.project({-0.1, -1.5, 0}), cam.project({0.1, -1.5, 0}), cam.project({0, 1, 0})};
  sk.jointDegree = {3, 1, 1, 1};
  sk.jointRadius = {5, 5, 5, 5};
  for (int e = 1; e <= 3; ++e) {
    sk.bones.emplace_back(0, e);
    sk.branches.push_back({j, 0.5 * (j + sk.joints[static_cast<std::size_t>(e)]), sk.joints[static_cast<std::size_t>(e)]});
  }
  auto named = [](const LimbPairing& p, const std::string& joint) {
    for (const auto& jp : p.jointPairs)
      if (jp.templateJoint == joint) return true;
    return false;
  };
  const LimbPairing twins = pairLimbs(sk, bones, cam);
  EXPECT_TRUE(named(twins, "shinL:tail"));
  EXPECT_TRUE(named(twins, "shinR:tail"));
  EXPECT_FALSE(named(twins, "thighL:tail")); // the hip bone stays; the leg turns about its tail
  EXPECT_FALSE(named(twins, "thighR:tail"));
  const auto T = alignBonesInView(bones, cam, limbTargets(twins));
  EXPECT_TRUE(T[1].matrix().isApprox(Eigen::Matrix4d::Identity()));
  // The legs closed: each shin's tail lies nearer the middle than its hip.
  EXPECT_LT(std::abs((T[2] * bones[2].tail).x()), 0.3);
  // Without the twin rule the whole leg turns about the junction.
  LimbPairingParams params;
  params.twinLimbDeg = 0;
  const LimbPairing apart = pairLimbs(sk, bones, cam, params);
  EXPECT_TRUE(named(apart, "thighL:tail"));
}

TEST(LimbSegments, AClavicleStaysAndAStraightArmBendsAtItsMiddleJoint) {
  // A clavicle sideways, then four bones straight down: 10 + 4 x 20 px.
  Limb arm;
  arm.path = {{0, 0}, {10, 0}, {10, 20}, {10, 40}, {10, 60}, {10, 80}};
  arm.bones = {0, 1, 2, 3, 4};
  const std::vector<LimbSegment> s = limbSegments(arm);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].first, 1); // the upper arm: bones 1-2 (the clavicle, bone 0, keeps its place)
  EXPECT_EQ(s[0].last, 2);
  EXPECT_EQ(s[1].first, 3); // the forearm: bones 3-4
  EXPECT_EQ(s[1].last, 4);
  // A long first run across the limb (a curve skeleton's neck-to-shoulder stretch) stays too.
  Limb wide = arm;
  wide.path = {{0, 0}, {40, 0}, {40, 20}, {40, 40}, {40, 60}, {40, 80}};
  EXPECT_EQ(limbSegments(wide).front().first, 1);
  // A bent limb is posed at its bend; the bones of a tiny hand ride on the forearm.
  Limb bent;
  bent.path = {{0, 0}, {0, 50}, {50, 50}, {52, 51}};
  bent.bones = {0, 1, 2};
  const std::vector<LimbSegment> b = limbSegments(bent);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].first, 0);
  EXPECT_EQ(b[0].last, 0);
  EXPECT_EQ(b[1].first, 1);
  EXPECT_EQ(b[1].last, 2);
  Limb broken = arm;
  broken.bones.pop_back();
  EXPECT_THROW(limbSegments(broken), Error);
}

TEST(LimbPairing, AStraightRigArmFollowsASketchedElbowBendWithTwoRigidSegments) {
  // A rig arm hanging straight down from the shoulder in four bones, after a
  // short clavicle; a head and a leg give the junction. The sketch's upper
  // arm hangs as the rig's, its forearm points sideways. Upper arm and
  // forearm turn as two rigid pieces, the hand lands on the sketch's hand.
  const std::vector<Bone> bones = hangingArmRig();
  const Camera cam = hangingArmCamera();
  auto px = [&](double x, double y) { return cam.project({x, y, 0}); };
  SketchSkeleton sk;
  sk.joints = {px(0, 1), px(1.1, 0.2), px(0, 1.5), px(-0.3, -1)};
  sk.jointDegree = {3, 1, 1, 1};
  sk.jointRadius = {5, 5, 5, 5};
  sk.bones = {{0, 1}, {0, 2}, {0, 3}};
  sk.branches = {{px(0, 1), px(0.3, 1), px(0.3, 0.6), px(0.3, 0.2), px(0.7, 0.2), px(1.1, 0.2)},
                 {px(0, 1), px(0, 1.5)},
                 {px(0, 1), px(0, 0), px(-0.3, -1)}};
  LimbPairingParams params;
  params.maxCost = 2.0; // pairing is not what this test is about
  const LimbPairing p = pairLimbs(sk, bones, cam, params);
  const JointTargets targets = limbTargets(p);
  // One target on the arm: the forearm's first bone (the upper arm already hangs as drawn, the clavicle stays).
  EXPECT_EQ(targets.count("lo1:tail"), 1u);
  EXPECT_EQ(targets.count("clav:tail") + targets.count("up1:tail") + targets.count("up2:tail") + targets.count("lo2:tail"), 0u);
  const auto T = alignBonesInView(bones, cam, targets);
  EXPECT_LT((T[3] * bones[3].tail - Eigen::Vector3d(0.3, 0.2, 0)).norm(), 0.02); // the elbow stays
  EXPECT_LT((T[5] * bones[5].tail - Eigen::Vector3d(1.1, 0.2, 0)).norm(), 0.02); // the hand on the sketch's
  EXPECT_LT((T[4] * bones[4].tail - Eigen::Vector3d(0.7, 0.2, 0)).norm(), 0.02); // the forearm straight
}

TEST(LimbPairing, AnArmRaisedFarLiftsItsClavicleByAThirdOfTheTurnBeyondThirtyDegrees) {
  // The arm of the elbow test hangs straight down from a clavicle; the sketch
  // raises it 90 degrees, straight out sideways from the shoulder. The
  // clavicle follows by (90 - 30) / 3 = 20 degrees, the arm does the rest.
  const std::vector<Bone> bones = hangingArmRig();
  const Camera cam = hangingArmCamera();
  auto px = [&](double x, double y) { return cam.project({x, y, 0}); };
  SketchSkeleton sk;
  sk.joints = {px(0, 1), px(1.9, 1), px(0, 1.5), px(-0.3, -1)};
  sk.jointDegree = {3, 1, 1, 1};
  sk.jointRadius = {5, 5, 5, 5};
  sk.bones = {{0, 1}, {0, 2}, {0, 3}};
  sk.branches = {{px(0, 1), px(0.3, 1), px(1.1, 1), px(1.9, 1)}, {px(0, 1), px(0, 1.5)}, {px(0, 1), px(0, 0), px(-0.3, -1)}};
  LimbPairingParams params;
  params.maxCost = 2.0;
  const LimbPairing p = pairLimbs(sk, bones, cam, params);
  const JointTargets targets = limbTargets(p);
  ASSERT_EQ(targets.count("clav:tail"), 1u);
  const auto T = alignBonesInView(bones, cam, targets);
  const Eigen::Vector3d c = T[1] * bones[1].tail - bones[1].head;
  EXPECT_NEAR(std::atan2(c.y(), c.x()) * 180.0 / 3.14159265358979323846, 20.0, 1.0);
  // The shoulder rose by 0.3 sin 20; the arm still aims along the sketch's line: the hand lands on it.
  const Eigen::Vector3d hand = T[5] * bones[5].tail, shoulder = T[2] * bones[2].head;
  EXPECT_NEAR(shoulder.y(), 1.0 + 0.3 * std::sin(20.0 * 3.14159265358979323846 / 180.0), 0.01);
  EXPECT_NEAR(hand.y(), 1.0, 0.03);
  EXPECT_GT(hand.x(), 1.4);
  // Without the rhythm the clavicle keeps its place.
  params.baseFollowShare = 0;
  for (const auto& jp : pairLimbs(sk, bones, cam, params).jointPairs) EXPECT_NE(jp.templateJoint, "clav:tail");
}

TEST(LimbPairing, ASketchWithoutEndsIsRefused) {
  const std::vector<Bone> bones = {{"a", -1, {0, 0, 0}, {0, 1, 0}}, {"b", 0, {0, 1, 0}, {1, 1, 0}}, {"c", 0, {0, 1, 0}, {-1, 1, 0}}};
  SketchSkeleton ring;
  ring.joints = {{0, 0}, {10, 0}};
  ring.jointDegree = {2, 2};
  ring.bones = {{0, 1}, {1, 0}};
  ring.branches = {{{0, 0}, {10, 0}}, {{10, 0}, {0, 0}}};
  EXPECT_THROW(pairLimbs(ring, bones, cameraForView({0, 0}, Eigen::Vector3d::Zero(), 2.0, 200)), Error);
}

TEST(BoneThickening, ScalesAcrossTheAxisAndKeepsTheAxis) {
  const Bone b{"x", -1, {1, 0, 0}, {3, 0, 0}};
  const Eigen::Affine3d t = boneThickening(b, 2.0);
  EXPECT_LT((t * Eigen::Vector3d(2, 0, 0) - Eigen::Vector3d(2, 0, 0)).norm(), 1e-12);
  EXPECT_LT((t * Eigen::Vector3d(2, 1, 0.5) - Eigen::Vector3d(2, 2, 1)).norm(), 1e-12);
  EXPECT_LT((t * Eigen::Vector3d(5, 0, -1) - Eigen::Vector3d(5, 0, -2)).norm(), 1e-12);
}

namespace {
// A square tube around the y axis (half width 0.1, from y = -1 to 1), one bone along it weighing 1 on every vertex.
TriMesh boneTube(double x, Rig& rig, const std::string& name) {
  TriMesh m;
  const int rings = 41;
  m.V.resize(4 * rings, 3);
  for (int r = 0; r < rings; ++r) {
    const double y = -1.0 + 2.0 * r / (rings - 1);
    m.V.row(4 * r) << x - 0.1, y, -0.1;
    m.V.row(4 * r + 1) << x + 0.1, y, -0.1;
    m.V.row(4 * r + 2) << x + 0.1, y, 0.1;
    m.V.row(4 * r + 3) << x - 0.1, y, 0.1;
  }
  m.F.resize(8 * (rings - 1), 3);
  for (int r = 0; r + 1 < rings; ++r)
    for (int k = 0; k < 4; ++k) {
      const int a = 4 * r + k, b = 4 * r + (k + 1) % 4, c = b + 4, d = a + 4;
      m.F.row(8 * r + 2 * k) << a, b, c;
      m.F.row(8 * r + 2 * k + 1) << a, c, d;
    }
  rig.bones.push_back({name, -1, {x, -1, 0}, {x, 1, 0}});
  return m;
}
} // namespace

TEST(BoneThickening, TheRegionsWidthAcrossTheBoneOverItsSkinsWidth) {
  Rig rig;
  const TriMesh tube = boneTube(0.0, rig, "shin");
  std::vector<Eigen::Triplet<double>> w;
  for (int v = 0; v < tube.vertexCount(); ++v) w.emplace_back(v, 0, 1.0);
  rig.weights.resize(tube.vertexCount(), 1);
  rig.weights.setFromTriplets(w.begin(), w.end());
  Session session;
  session.camera = frontCamera(200);
  const double skin = 0.2 * (session.camera.project({1, 0, 0}) - session.camera.project({0, 0, 0})).norm(); // about 15 px
  const double cx = session.camera.project({0, 0, 0}).x();
  // Drawn 1.5 times as wide, 3 px to one side of the bone (the run through the skin's middle counts).
  const cv::Mat wide = filledBox(200, std::round(cx + 3 - 0.75 * skin), 0, std::round(cx + 3 + 0.75 * skin) - 1, 199);
  auto scales = boneThicknessFromSketch(tube, rig, session, wide);
  ASSERT_EQ(scales.count("shin"), 1u);
  EXPECT_NEAR(scales.at("shin"), 1.5, 0.1);
  // Drawn as one with a neighbouring part (a run five times the skin): the largest thickening.
  const cv::Mat merged = filledBox(200, std::round(cx - 2.5 * skin), 0, std::round(cx + 2.5 * skin), 199);
  EXPECT_NEAR(boneThicknessFromSketch(tube, rig, session, merged).at("shin"), ModelFromSketchParams{}.maxThickening, 1e-9);
  // Drawn as thin: 0.75 at least.
  const cv::Mat thin = filledBox(200, cx - 3, 0, cx + 3 - 1, 199);
  EXPECT_NEAR(boneThicknessFromSketch(tube, rig, session, thin).at("shin"), 0.75, 1e-9);
}

TEST(BoneThickening, SessionsKeepTheirBoneScalesAndRefuseBadOnes) {
  Session s;
  s.sketch.strokes = {line({0, 0}, {10, 10})};
  SessionCurve c;
  c.guidedContour.points = {{0, 0, 0}, {1, 1, 0}};
  s.curves = {c};
  s.boneScales = {{"upperarm.L", 1.3}, {"spine", 0.8}};
  const Session back = sessionFromJson(toJson(s));
  EXPECT_EQ(back.boneScales, s.boneScales);
  nlohmann::json j = toJson(s);
  j["bone_scales"]["spine"] = -1.0;
  EXPECT_THROW(sessionFromJson(j), Error);
  s.boneLengths = {{"upperarm.L", 1.25}};
  EXPECT_EQ(sessionFromJson(toJson(s)).boneLengths, s.boneLengths);
  j = toJson(s);
  j["bone_lengths"]["upperarm.L"] = "long";
  EXPECT_THROW(sessionFromJson(j), Error);
  j["bone_lengths"]["upperarm.L"] = 30.0;
  EXPECT_THROW(sessionFromJson(j), Error);
}

// The skeleton step's fold relaxation is kept in the session (written only
// when it differs from the default, so older sessions read as they were made).
TEST(FoldRelaxation, SessionsKeepTheRelaxationTheyWereMadeWithAndRefuseBadOnes) {
  Session s;
  s.sketch.strokes = {line({0, 0}, {10, 10})};
  SessionCurve c;
  c.guidedContour.points = {{0, 0, 0}, {1, 1, 0}};
  s.curves = {c};
  EXPECT_FALSE(toJson(s).contains("fold_relax")); // the default: 3 rounds, 2 rings
  EXPECT_EQ(sessionFromJson(toJson(s)).foldRelaxRounds, 3);
  s.foldRelaxRounds = 0;
  s.foldRelaxRings = 4;
  const Session back = sessionFromJson(toJson(s));
  EXPECT_EQ(back.foldRelaxRounds, 0);
  EXPECT_EQ(back.foldRelaxRings, 4);
  nlohmann::json j = toJson(s);
  j["fold_relax"]["rounds"] = 21;
  try {
    sessionFromJson(j);
    ADD_FAILURE() << "21 rounds accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fold_relax.rounds is 21 (expected 0 to 20)"), std::string::npos) << e.what();
  }
  j["fold_relax"]["rounds"] = 1.5;
  EXPECT_THROW(sessionFromJson(j), Error);
  j["fold_relax"] = "none";
  EXPECT_THROW(sessionFromJson(j), Error);
}

TEST(FitCameraToRegion, TheMeshLandsOnTheRegionsHeightAndCentre) {
  const TriMesh m = squareFrame(false);
  const Camera view = frontCamera(100);
  const cv::Mat region = filledBox(400, 150, 100, 250, 300); // 100 x 200 px, centre (200, 200)
  const Camera fit = fitCameraToRegion(m, view, region);
  EXPECT_EQ(fit.width, 400);
  EXPECT_TRUE(fit.orthographic);
  const Eigen::Vector2d top = fit.project({0, 1, 0}), bottom = fit.project({0, -1, 0});
  EXPECT_NEAR((bottom - top).norm(), 200.0, 3.0);
  EXPECT_NEAR(0.5 * (top + bottom).y(), 200.5, 2.0);
  EXPECT_NEAR(fit.project({0, 0, 0}).x(), 200.5, 2.0);
}

TEST(ModelFromSketch, BadSketchesNameTheStageAndChangeNothing) {
  const TriMesh m = squareFrame(false);
  const Sketch empty;
  try {
    modelFromSketch(m, nullptr, frontCamera(), empty);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("model from sketch: sketch region"), std::string::npos) << e.what();
  }
  Sketch one;
  one.canvasWidth = one.canvasHeight = 200;
  one.strokes = {line({30, 30}, {170, 170})};
  try {
    modelFromSketch(m, nullptr, frontCamera(), one);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("enclose no region"), std::string::npos) << e.what();
  }
}
