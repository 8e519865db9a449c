// The silhouette warp of model from sketch (algorithms/deformation/silhouette_warp.h)
// on spheres whose answers are known: a sphere drawn wider becomes as wide
// and as deep, a sphere drawn as it is stays, a part is never paired across
// another part, sessions keep the pairs and deformTemplate replays them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/session.h"
#include "algorithms/deformation/silhouette_warp.h"
#include "algorithms/deformation/template_deformation.h"
#include "datasets/synthetic_session.h"
#include "tests/test_util.h"

using namespace sb;

namespace {

// Orthographic along -Z, 512 px, 160 px per unit, centred on the origin.
Camera frontCamera() { return test::sphereBeforeSphereCamera(); }

// A filled ellipse (semi-axes in px) about the image centre, grown by the
// 2 px the sketch region reaches beyond the strokes (sketchRegion).
cv::Mat ellipseRegion(double ax, double ay, double cx = 256) {
  cv::Mat m(512, 512, CV_8U, cv::Scalar(0));
  cv::ellipse(m, cv::Point2d(cx, 256), cv::Size2d(ax + 2, ay + 2), 0, 0, 360, cv::Scalar(255), cv::FILLED);
  return m;
}

Eigen::Vector3d extent(const TriMesh& m) { return m.V.colwise().maxCoeff() - m.V.colwise().minCoeff(); }

TriMesh twoSpheres(double r, double x) {
  const TriMesh a = test::uvSphere(r, 31, 96);
  TriMesh both = a;
  both.V.conservativeResize(2 * a.vertexCount(), 3);
  both.F.conservativeResize(2 * a.faceCount(), 3);
  for (Eigen::Index v = 0; v < a.vertexCount(); ++v) {
    both.V.row(v) = a.V.row(v) + Eigen::RowVector3d(-x, 0, 0);
    both.V.row(a.vertexCount() + v) = a.V.row(v) + Eigen::RowVector3d(x, 0, 0);
  }
  both.F.bottomRows(a.faceCount()) = a.F.array() + static_cast<int>(a.vertexCount());
  return both;
}

} // namespace

TEST(SilhouetteWarp, ASphereDrawnWiderBecomesAsWideAndAsDeep) {
  // The unit sphere (radius 160 px) drawn as an ellipse 1.25 times as wide:
  // the pairs push its sides out by 40 px, the field between them is close to
  // the linear stretch (0.25 x, 0), its area ratio near 1.25.
  const TriMesh sphere = test::uvSphere(1.0, 31, 96);
  SilhouetteWarpParams p;
  p.maxDistanceShare = 0.3;
  const std::vector<WarpPair> pairs = silhouetteWarpPairs(sphere, frontCamera(), ellipseRegion(1.25 * 160, 160), p);
  ASSERT_GT(pairs.size(), 200u); // about 2 pi 160 / 3 samples
  double side = 0;
  int sides = 0;
  for (const WarpPair& w : pairs)
    if (std::abs(w.from.y() - 256) < 20) side += std::abs(w.to.x() - w.from.x()), ++sides;
  ASSERT_GT(sides, 4);
  EXPECT_NEAR(side / sides, 40.0, 2.5);
  const TriMesh warped = silhouetteWarp(sphere, frontCamera(), pairs, p.field);
  ASSERT_EQ(warped.vertexCount(), sphere.vertexCount());
  const Eigen::Vector3d e = extent(warped);
  EXPECT_NEAR(e.x(), 2.5, 0.06);
  EXPECT_NEAR(e.y(), 2.0, 0.04);
  // About as deep as it became wide (depth exponent 1); the one-sided rows of
  // the border make the field stretch a little more inside than at the
  // border: 2.77 deep where exactly linear would give 2.5.
  EXPECT_GT(e.z(), 2.35);
  EXPECT_LT(e.z(), 2.9);
  // Depth exponent 0 keeps the depth.
  WarpField flat = p.field;
  flat.depthExponent = 0;
  EXPECT_NEAR(extent(silhouetteWarp(sphere, frontCamera(), pairs, flat)).z(), 2.0, 1e-6);
}

TEST(SilhouetteWarp, ASphereDrawnAsItIsStays) {
  const TriMesh sphere = test::uvSphere(1.0, 31, 96);
  const std::vector<WarpPair> pairs = silhouetteWarpPairs(sphere, frontCamera(), ellipseRegion(160, 160));
  ASSERT_GT(pairs.size(), 200u);
  // Both borders are rasterised: a pair may move by the 1-2 px of their pixels.
  double mean = 0;
  for (const WarpPair& w : pairs) EXPECT_LT((w.to - w.from).norm(), 2.5), mean += (w.to - w.from).norm() / pairs.size();
  EXPECT_LT(mean, 2.0);
  const TriMesh warped = silhouetteWarp(sphere, frontCamera(), pairs);
  EXPECT_LT((warped.V - sphere.V).rowwise().norm().maxCoeff(), 0.025); // 4 px, 2.5% of the radius
  // No pairs: the mesh as it was.
  EXPECT_EQ((silhouetteWarp(sphere, frontCamera(), {}).V - sphere.V).norm(), 0.0);
}

TEST(SilhouetteWarp, APartIsNeverPairedAcrossAnotherPart) {
  // Two spheres of radius 0.6 (96 px) 32 px apart, drawn as one wide blob:
  // their outer sides reach out to the blob's border, the facing sides would
  // have to cross the other sphere and get no pair.
  const TriMesh both = twoSpheres(0.6, 0.7);
  SilhouetteWarpParams p;
  p.maxDistanceShare = 0.5;
  const std::vector<WarpPair> pairs = silhouetteWarpPairs(both, frontCamera(), ellipseRegion(230, 110), p);
  int outer = 0;
  for (const WarpPair& w : pairs) {
    const bool facing = std::abs(w.from.x() - 256) < 40 && std::abs(w.from.y() - 256) < 40;
    EXPECT_FALSE(facing) << "pair from (" << w.from.transpose() << ") to (" << w.to.transpose() << ")";
    if (std::abs(w.from.y() - 256) < 20 && std::abs(w.from.x() - 256) > 150) {
      ++outer;
      EXPECT_GT((w.to - w.from).norm(), 8.0); // the outer sides move out to the border
    }
  }
  EXPECT_GT(outer, 4);
}

TEST(SilhouetteWarp, BadSizesAreRefusedAndSessionsKeepThePairs) {
  const TriMesh sphere = test::uvSphere(1.0, 15, 32);
  test::expectError(ErrorCode::InvalidArgument,
                    [&] { silhouetteWarpPairs(sphere, frontCamera(), cv::Mat(100, 100, CV_8U, cv::Scalar(255))); }, "sketch region");
  Session s;
  s.camera = frontCamera();
  s.sketch.strokes.push_back({});
  s.sketch.strokes.back().points = {{Eigen::Vector2d(1, 2), 0, 1}, {Eigen::Vector2d(3, 4), 0.1, 1}};
  SessionCurve c;
  c.guidedContour.points = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)};
  s.curves = {c};
  s.warp.pairs = {{{10.5, 20.5}, {14.5, 20.5}}, {{30, 40}, {30, 44}}};
  s.warp.field.gridPx = 6;
  s.warp.field.depthExponent = 0.5;
  const Session back = sessionFromJson(toJson(s));
  ASSERT_EQ(back.warp.pairs.size(), 2u);
  EXPECT_EQ(back.warp.pairs[1].to, Eigen::Vector2d(30, 44));
  EXPECT_EQ(back.warp.field.gridPx, 6);
  EXPECT_EQ(back.warp.field.depthExponent, 0.5);
  nlohmann::json j = toJson(s);
  j["silhouette_warp"]["grid_px"] = 0;
  test::expectError(ErrorCode::FileFormat, [&] { sessionFromJson(j); }, "grid_px");
  j = toJson(s);
  j["silhouette_warp"]["pairs"][0] = {1, 2, 3};
  test::expectError(ErrorCode::FileFormat, [&] { sessionFromJson(j); }, "silhouette_warp.pairs");
}

TEST(SilhouetteWarp, DeformTemplateReplaysASessionsWarpBeforeItsCurves) {
  // A synthetic session on the sphere (a stroke redrawing a stretch of its
  // outline) with two warp pairs pushing its sides out by 20 px: replayed
  // from the template, it is the warp followed by the curves alone.
  const TriMesh sphere = test::uvSphere(1.0, 31, 96);
  Session plain = syntheticSession(sphere, {});
  const Camera& cam = plain.camera;
  const Eigen::Vector2d c = cam.project(Eigen::Vector3d::Zero());
  const double radius = (cam.project(Eigen::Vector3d(1, 0, 0)) - c).norm(); // seen along -Z: +X is image right
  ASSERT_GT(radius, 50.0);
  Session warped = plain;
  warped.warp.pairs = {{c + Eigen::Vector2d(radius - 1, 0), c + Eigen::Vector2d(radius + 19, 0)},
                       {c - Eigen::Vector2d(radius - 1, 0), c - Eigen::Vector2d(radius + 19, 0)}};
  const TemplateDeformationResult replay = deformTemplate(sphere, warped, {});
  EXPECT_TRUE(replay.skeletonApplied);
  const TriMesh first = silhouetteWarp(sphere, cam, warped.warp.pairs, warped.warp.field);
  const TemplateDeformationResult twoSteps = deformTemplate(first, plain, {});
  ASSERT_EQ(replay.mesh.vertexCount(), twoSteps.mesh.vertexCount());
  EXPECT_LT((replay.mesh.V - twoSteps.mesh.V).cwiseAbs().maxCoeff(), 1e-9);
  // The warp is not a no-op: without it the model differs.
  EXPECT_GT((deformTemplate(sphere, plain, {}).mesh.V - replay.mesh.V).rowwise().norm().maxCoeff(), 0.02);
}

TEST(SilhouetteWarp, TurnedOverFacesCountAgainstTheStartAndTheReference) {
  Eigen::MatrixX3d reference(3, 3), before(3, 3), after(3, 3);
  reference << 0, 0, 1, 0, 0, 1, 0, 0, 1;
  before << 0, 0, 1, 0, 0.9, 0.1, 0, 0, -1;   // face 2 already turned against the reference
  after << 0, 0, -1, 0, 0.9, -0.1, 0, 0, -1;  // face 0 turned against before; face 1 against the reference only
  EXPECT_EQ(turnedOverFaces(before, after), std::vector<int>({0}));
  EXPECT_EQ(turnedOverFaces(before, after, &reference), std::vector<int>({0, 1}));
  test::expectError(ErrorCode::InvalidArgument, [&] { turnedOverFaces(before, Eigen::MatrixX3d(2, 3)); }, "different faces");
}
