// Surface queries, skin-weight transfer, automatic weights and the
// curve-skeleton rig, on small meshes whose answers are known.
#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/core/surface_locator.h"
#include "algorithms/skeleton/skin_weights.h"
#include "tests/test_util.h"

using namespace sb;
using sb::test::grid;
using sb::test::unitCube;
using sb::test::uvSphere;

TEST(SurfaceLocator, ClosestPointOnACubeFaceAndItsBarycentricCoordinates) {
  const TriMesh cube = unitCube(); // [0,1]^3
  const SurfaceLocator loc(cube);
  const SurfacePoint sp = loc.closest({0.25, 0.5, 3.0});
  EXPECT_NEAR(sp.point.z(), 1.0, 1e-12);
  EXPECT_NEAR(sp.point.x(), 0.25, 1e-12);
  EXPECT_NEAR(sp.distance, 2.0, 1e-12);
  // The barycentric blend of the face's corners gives the point back.
  Eigen::Vector3d back = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) back += sp.barycentric(k) * cube.V.row(cube.F(sp.face, k)).transpose();
  EXPECT_LT((back - sp.point).norm(), 1e-12);
  EXPECT_NEAR(sp.barycentric.sum(), 1.0, 1e-12);
}

TEST(SurfaceLocator, FirstHitOfARayIsTheNearSideAndAMissIsNone) {
  const TriMesh sphere = uvSphere(1.0, 24, 48);
  const SurfaceLocator loc(sphere);
  const auto hit = loc.firstHit({0, 0, 5}, {0, 0, -1});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->point.z(), 1.0, 1e-2); // the facetted sphere's near pole
  EXPECT_NEAR(hit->distance, 4.0, 1e-2);
  EXPECT_FALSE(loc.firstHit({0, 0, 5}, {0, 0, 1}).has_value());
  EXPECT_FALSE(loc.firstHit({3, 0, 5}, {0, 0, -1}).has_value());
  EXPECT_THROW(SurfaceLocator(TriMesh{}), Error);
}

TEST(SkinWeights, TransferToTheSameMeshKeepsTheWeights) {
  TriMesh g = grid(4);
  g.V /= 4.0; // [0,1]^2
  SkinWeights w(g.vertexCount(), 2);
  std::vector<Eigen::Triplet<double>> t;
  for (int v = 0; v < g.vertexCount(); ++v) {
    const double x = g.V(v, 0); // grid on [0,1]^2
    t.emplace_back(v, 0, 1 - x);
    if (x > 0) t.emplace_back(v, 1, x);
  }
  w.setFromTriplets(t.begin(), t.end());
  const SkinWeights out = transferSkinWeights(g, w, g, 0.0);
  EXPECT_LT((Eigen::MatrixXd(out) - Eigen::MatrixXd(w)).norm(), 1e-12);
}

TEST(SkinWeights, TransferToNewPointsInterpolatesLinearly) {
  TriMesh g = grid(4);
  g.V /= 4.0; // [0,1]^2
  SkinWeights w(g.vertexCount(), 2);
  std::vector<Eigen::Triplet<double>> t;
  for (int v = 0; v < g.vertexCount(); ++v) {
    t.emplace_back(v, 0, 1 - g.V(v, 0));
    if (g.V(v, 0) > 0) t.emplace_back(v, 1, g.V(v, 0));
  }
  w.setFromTriplets(t.begin(), t.end());
  TriMesh fine = grid(9); // vertices between the coarse ones, same square
  fine.V /= 9.0;
  const SkinWeights out = transferSkinWeights(g, w, fine, 0.0);
  for (int v = 0; v < fine.vertexCount(); ++v) {
    EXPECT_NEAR(out.coeff(v, 1), fine.V(v, 0), 1e-9) << v; // linear weights are reproduced exactly
    EXPECT_NEAR(out.coeff(v, 0) + out.coeff(v, 1), 1.0, 1e-12);
  }
  EXPECT_THROW(transferSkinWeights(fine, w, g), Error); // rows do not match `from`
}

TEST(SkinWeights, DiffusionWithoutStepsIsTheHardAssignmentAndRowsSumToOne) {
  TriMesh g = grid(5);
  g.V /= 5.0;
  std::vector<int> bone(static_cast<std::size_t>(g.vertexCount()));
  for (int v = 0; v < g.vertexCount(); ++v) bone[static_cast<std::size_t>(v)] = g.V(v, 0) < 0.5 ? 0 : 1;
  const SkinWeights hard = diffuseSkinWeights(g, bone, 2, 0);
  for (int v = 0; v < g.vertexCount(); ++v) EXPECT_DOUBLE_EQ(hard.coeff(v, bone[static_cast<std::size_t>(v)]), 1.0);
  const SkinWeights soft = diffuseSkinWeights(g, bone, 2, 10);
  int blended = 0;
  for (int v = 0; v < g.vertexCount(); ++v) {
    EXPECT_NEAR(soft.coeff(v, 0) + soft.coeff(v, 1), 1.0, 1e-12);
    if (soft.coeff(v, 0) > 0.05 && soft.coeff(v, 1) > 0.05) ++blended;
    if (g.V(v, 0) == 0.0) {
      EXPECT_GT(soft.coeff(v, 0), 0.75); // far from the seam stays mostly with its bone
    }
  }
  EXPECT_GT(blended, 0); // the seam is smoothed
  EXPECT_THROW(diffuseSkinWeights(g, {0, 1}, 2), Error);
}

TEST(CurveSkeleton, AnElongatedEllipsoidGivesAChainAlongItsLongAxis) {
  TriMesh m = uvSphere(1.0, 24, 32);
  m.V.col(0) *= 4.0; // long axis x, half-length 4
  CurveSkeletonParams p;
  p.maxBoneLengthRatio = 0.2; // diagonal ~8.5: bones <= 1.7
  p.weightIterations = 20;    // little diffusion: the tip stays with its own bone (the default 80 blurs bones this short)
  const Rig rig = curveSkeletonRig(m, p);
  ASSERT_GE(rig.bones.size(), 2u); // the long branch is cut at least once
  double minX = 1e9, maxXAll = -1e9;
  int roots = 0;
  for (std::size_t b = 0; b < rig.bones.size(); ++b) {
    const Bone& bone = rig.bones[b];
    if (bone.parent < 0) ++roots;
    else EXPECT_LT(bone.parent, static_cast<int>(b)); // parents first
    // The medial axis of an ellipsoid of revolution lies on its long axis.
    EXPECT_LT(std::hypot(bone.head.y(), bone.head.z()), 0.2) << bone.name;
    EXPECT_LT(std::hypot(bone.tail.y(), bone.tail.z()), 0.2) << bone.name;
    EXPECT_LE((bone.tail - bone.head).norm(), 0.2 * 8.6 * 1.5) << bone.name;
    minX = std::min({minX, bone.head.x(), bone.tail.x()});
    maxXAll = std::max({maxXAll, bone.head.x(), bone.tail.x()});
  }
  EXPECT_GT(maxXAll - minX, 2.0); // the chain spans most of the medial axis (the flow shortens its ends)
  EXPECT_LE(roots, 2); // a chain rooted at a node near the centre
  ASSERT_EQ(rig.weights.rows(), m.vertexCount());
  for (int v = 0; v < m.vertexCount(); ++v) EXPECT_NEAR(rig.weights.row(v).sum(), 1.0, 1e-9) << v;
  // The vertex at the far +x tip is weighted most to the bone reaching furthest along +x.
  auto maxX = [&](int b) { return std::max(rig.bones[static_cast<std::size_t>(b)].head.x(), rig.bones[static_cast<std::size_t>(b)].tail.x()); };
  int tip = 0, endBone = 0, best = 0;
  m.V.col(0).maxCoeff(&tip);
  for (int b = 0; b < static_cast<int>(rig.bones.size()); ++b)
    if (maxX(b) > maxX(endBone)) endBone = b;
  for (SkinWeights::InnerIterator it(rig.weights, tip); it; ++it)
    if (it.value() > rig.weights.coeff(tip, best)) best = static_cast<int>(it.col());
  EXPECT_EQ(best, endBone);
  EXPECT_GT(maxX(endBone), 1.0);
}

TEST(CurveSkeleton, OpenOrSplitMeshesAreRefusedWithTheReason) {
  TriMesh open = uvSphere(1.0, 8, 12);
  open.F.conservativeResize(open.F.rows() - 1, 3);
  try {
    curveSkeletonRig(open);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("open"), std::string::npos) << e.what();
  }
  TriMesh two = uvSphere(1.0, 8, 12);
  TriMesh b = two;
  b.V.col(0).array() += 5;
  TriMesh both;
  both.V.resize(two.vertexCount() * 2, 3);
  both.V << two.V, b.V;
  both.F.resize(two.faceCount() * 2, 3);
  both.F << two.F, (b.F.array() + two.vertexCount()).matrix();
  EXPECT_THROW(curveSkeletonRig(both), Error);
}
