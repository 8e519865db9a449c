// Skeleton alignment in the view plane (thesis 3.3.5.1).
#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/skeleton/skeleton.h"

using namespace sb;

namespace {
std::vector<Bone> arm() {
  return {{"upper", -1, {0, 0, 0}, {1, 0, 0}}, {"lower", 0, {1, 0, 0}, {2, 0, 0}}};
}
} // namespace

TEST(Skeleton, NoTargetsIsTheIdentity) {
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d(1, 0, 0), 2.0, 512);
  for (const auto& T : alignBonesInView(arm(), cam, {})) EXPECT_TRUE(T.matrix().isApprox(Eigen::Matrix4d::Identity()));
}

TEST(Skeleton, AChildTurnsAboutItsHeadAndChildrenFollowTheirParents) {
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d(1, 0, 0), 2.0, 512); // looking along -Z
  const auto bones = arm();
  // The forearm pointed up: its tail goes to (1, 1, 0).
  auto T = alignBonesInView(bones, cam, {{"lower:tail", cam.project({1, 1, 0})}});
  EXPECT_LT((T[1] * bones[1].tail - Eigen::Vector3d(1, 1, 0)).norm(), 1e-9);
  EXPECT_TRUE(T[0].matrix().isApprox(Eigen::Matrix4d::Identity()));
  // The upper arm pointed down: the forearm follows it rigidly.
  T = alignBonesInView(bones, cam, {{"upper:tail", cam.project({0, -1, 0})}});
  EXPECT_LT((T[0] * bones[0].tail - Eigen::Vector3d(0, -1, 0)).norm(), 1e-9);
  EXPECT_LT((T[1] * bones[1].tail - Eigen::Vector3d(0, -2, 0)).norm(), 1e-9);
  // A root head target translates everything in the view plane.
  T = alignBonesInView(bones, cam, {{"upper:head", cam.project({0.5, 0.25, 0})}});
  EXPECT_LT((T[1] * bones[1].tail - Eigen::Vector3d(2.5, 0.25, 0)).norm(), 1e-9);
}

TEST(Skeleton, UnknownJointsAndCyclesAreRefused) {
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 2.0, 512);
  EXPECT_THROW(alignBonesInView(arm(), cam, {{"elbow", {1, 1}}}), Error);
  EXPECT_THROW(alignBonesInView(arm(), cam, {{"upper:middle", {1, 1}}}), Error);
  auto cyclic = arm();
  cyclic[0].parent = 1;
  EXPECT_THROW(alignBonesInView(cyclic, cam, {}), Error);
}
