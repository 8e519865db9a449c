// Skeleton alignment in the view plane (thesis 3.3.5.1).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numeric>

#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/deformation/model_from_sketch.h"
#include "algorithms/skeleton/skeleton.h"
#include "algorithms/skeleton/sketch_skeleton.h"

using namespace sb;

namespace {
// Components and ends of a skeleton's graph.
struct GraphShape {
  int components = 0, ends = 0;
};
GraphShape graphShape(const SketchSkeleton& s) {
  std::vector<int> parent(s.joints.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) x = parent[static_cast<std::size_t>(x)];
    return x;
  };
  for (const auto& [a, b] : s.bones) parent[static_cast<std::size_t>(root(a))] = root(b);
  GraphShape g;
  for (int j = 0; j < static_cast<int>(s.joints.size()); ++j) {
    g.components += root(j) == j ? 1 : 0;
    g.ends += s.jointDegree[static_cast<std::size_t>(j)] == 1 ? 1 : 0;
  }
  return g;
}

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

TEST(Skeleton, AStretchedBoneCarriesItsChildrenAndKeepsItsAim) {
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d(1, 0, 0), 2.0, 512);
  const auto bones = arm();
  // The upper arm 1.5 times as long: the forearm's head rides to x = 1.5, the forearm keeps its length.
  auto T = alignBonesInView(bones, cam, {}, {{"upper", 1.5}});
  EXPECT_LT((T[0] * bones[0].tail - Eigen::Vector3d(1.5, 0, 0)).norm(), 1e-9);
  EXPECT_LT((T[0] * Eigen::Vector3d(0.5, 0.2, 0) - Eigen::Vector3d(0.75, 0.2, 0)).norm(), 1e-9); // across the axis: unchanged
  EXPECT_LT((T[1] * bones[1].head - Eigen::Vector3d(1.5, 0, 0)).norm(), 1e-9);
  EXPECT_LT((T[1] * bones[1].tail - Eigen::Vector3d(2.5, 0, 0)).norm(), 1e-9);
  // Stretched and turned down: the tail lies 1.5 below the shoulder, the forearm hangs on from there.
  T = alignBonesInView(bones, cam, {{"upper:tail", cam.project({0, -1, 0})}}, {{"upper", 1.5}});
  EXPECT_LT((T[0] * bones[0].tail - Eigen::Vector3d(0, -1.5, 0)).norm(), 1e-9);
  EXPECT_LT((T[1] * bones[1].tail - Eigen::Vector3d(0, -2.5, 0)).norm(), 1e-9);
  // Unknown bones and absurd factors are refused.
  EXPECT_THROW(alignBonesInView(bones, cam, {}, {{"elbow", 1.2}}), Error);
  EXPECT_THROW(alignBonesInView(bones, cam, {}, {{"upper", 0.0}}), Error);
}

TEST(Skeleton, UnknownJointsAndCyclesAreRefused) {
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 2.0, 512);
  EXPECT_THROW(alignBonesInView(arm(), cam, {{"elbow", {1, 1}}}), Error);
  EXPECT_THROW(alignBonesInView(arm(), cam, {{"upper:middle", {1, 1}}}), Error);
  auto cyclic = arm();
  cyclic[0].parent = 1;
  EXPECT_THROW(alignBonesInView(cyclic, cam, {}), Error);
}

namespace {
Stroke polyStroke(std::initializer_list<std::pair<double, double>> corners, int perSide = 40) {
  std::vector<Eigen::Vector2d> c;
  for (auto [x, y] : corners) c.emplace_back(x, y);
  Stroke s;
  double t = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector2d a = c[i], b = c[(i + 1) % c.size()];
    for (int k = 0; k < perSide; ++k) s.points.push_back({a + (b - a) * (double(k) / perSide), t += 0.01, 1.0});
  }
  s.points.push_back({c.front(), t + 0.01, 1.0});
  return s;
}
} // namespace

TEST(SketchSkeleton, ARectangleGivesOneHorizontalBone) {
  Sketch sk;
  sk.strokes.push_back(polyStroke({{100, 400}, {700, 400}, {700, 500}, {100, 500}}));
  const SketchSkeleton s = sketchSkeleton(sk);
  ASSERT_GE(s.bones.size(), 1u);
  // The longest branch runs along the middle (y = 450) over most of the length.
  std::size_t longest = 0;
  for (std::size_t i = 1; i < s.branches.size(); ++i)
    if (s.branches[i].size() > s.branches[longest].size()) longest = i;
  double minX = 1e9, maxX = -1e9;
  for (const auto& p : s.branches[longest]) {
    minX = std::min(minX, p.x());
    maxX = std::max(maxX, p.x());
    if (p.x() > 200 && p.x() < 600) {
      EXPECT_NEAR(p.y(), 450, 3);
    }
  }
  EXPECT_GT(maxX - minX, 400);
  // Joint radius in the middle of the bar: half its height.
  for (std::size_t j = 0; j < s.joints.size(); ++j)
    if (s.joints[j].x() > 300 && s.joints[j].x() < 500) {
      EXPECT_NEAR(s.jointRadius[j], 50, 5);
    }
}

TEST(SketchSkeleton, APlusShapeHasFourEndsAndAJunction) {
  Sketch sk;
  sk.strokes.push_back(polyStroke({{450, 100}, {550, 100}, {550, 450}, {900, 450}, {900, 550}, {550, 550}, {550, 900},
                                   {450, 900}, {450, 550}, {100, 550}, {100, 450}, {450, 450}}, 30));
  const SketchSkeleton s = sketchSkeleton(sk);
  int ends = 0, junctions = 0;
  for (int d : s.jointDegree) {
    ends += d == 1 ? 1 : 0;
    junctions += d >= 3 ? 1 : 0;
  }
  EXPECT_EQ(ends, 4);
  EXPECT_GE(junctions, 1);
  // One tree: every bone joins the rest, no loop.
  EXPECT_EQ(graphShape(s).components, 1);
  EXPECT_EQ(s.bones.size() + 1, s.joints.size());
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    int degree = 0;
    for (const auto& [a, b] : s.bones) degree += (a == static_cast<int>(j)) + (b == static_cast<int>(j));
    EXPECT_EQ(degree, s.jointDegree[j]) << "joint " << j;
  }
}

TEST(SketchSkeleton, EveryFullBodySketchOfTheSetIsOneTreeWithAHeadHandsAndFeet) {
  // The modelling sketch set's MakeHuman outlines (wobbly, over-sketched, with
  // gaps; datasets/sketch_set, kept in the project): thinning leaves
  // junctions two pixels wide and node pixels beside branches, which once
  // split these skeletons into pieces (an arm's branch running on up the
  // neck, the other arm and a leg loose), so that no limb paired.
  const std::filesystem::path dir = std::filesystem::path(SB_SOURCE_DIR) / "datasets/sketch_set";
  int sketches = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("mh", 0) != 0 || entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    const Sketch sketch = sketchFromJson(nlohmann::json::parse(in));
    const SketchSkeleton s = sketchSkeleton(sketch, modelSketchSkeleton());
    const GraphShape g = graphShape(s);
    EXPECT_EQ(g.components, 1) << name;
    EXPECT_EQ(s.bones.size() + 1, s.joints.size()) << name;
    EXPECT_GE(g.ends, 5) << name;
    ++sketches;
  }
  EXPECT_GE(sketches, 20);
}

TEST(SketchSkeleton, OpenStrokesEncloseNothing) {
  Sketch sk;
  Stroke line;
  for (int k = 0; k < 50; ++k) line.points.push_back({{100.0 + 10 * k, 300}, 0.01 * k, 1});
  sk.strokes.push_back(line);
  EXPECT_THROW(sketchSkeleton(sk), Error);
  EXPECT_THROW(sketchSkeleton(Sketch{}), Error);
}

#include "algorithms/skeleton/joint_pairing.h"

namespace {
// A "Y": a trunk and two arms meeting at a junction.
std::vector<Bone> yShape() {
  return {{"trunk", -1, {0, -1, 0}, {0, 0, 0}}, {"left", 0, {0, 0, 0}, {-1, 1, 0}}, {"right", 0, {0, 0, 0}, {1, 1, 0}}};
}
} // namespace

TEST(JointPairing, ProjectedJointsAreDistinctWithTheirDegrees) {
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d(0, 0, 0), 2.0, 512);
  const auto joints = projectedJoints(yShape(), cam);
  ASSERT_EQ(joints.size(), 4u); // trunk head, junction, two arm ends
  std::map<std::string, int> degree;
  for (const auto& j : joints) degree[j.key] = j.degree;
  EXPECT_EQ(degree.at("trunk:head"), 1);
  EXPECT_EQ(degree.at("trunk:tail"), 3); // the junction, shared with the arms' heads
  EXPECT_EQ(degree.at("left:tail"), 1);
  EXPECT_EQ(degree.at("right:tail"), 1);
}

TEST(JointPairing, SketchJointsNearTheTemplatesArePairedOneToOne) {
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d(0, 0, 0), 2.0, 512);
  const auto bones = yShape();
  SketchSkeleton sk;
  // The sketch's arm ends a few pixels off the template's, listed in another order; a degree-2 bend is ignored.
  sk.joints = {cam.project({1, 1, 0}) + Eigen::Vector2d(3, -2), cam.project({0, 0, 0}) + Eigen::Vector2d(1, 1),
               cam.project({-1, 1, 0}) + Eigen::Vector2d(-4, 0), cam.project({0.5, 0.5, 0})};
  sk.jointDegree = {1, 3, 1, 2};
  const JointPairing p = pairJoints(sk, bones, cam);
  std::map<std::string, std::string> pairs;
  for (const auto& jp : p.pairs) pairs[jp.sketchJoint] = jp.templateJoint;
  EXPECT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs.at("s0"), "right:tail");
  EXPECT_EQ(pairs.at("s1"), "trunk:tail");
  EXPECT_EQ(pairs.at("s2"), "left:tail");
  EXPECT_EQ(p.sketchJoints.size(), 4u);
  // Far joints are left unpaired; an empty sketch skeleton is an error.
  SketchSkeleton far;
  far.joints = {Eigen::Vector2d(5000, 5000)};
  far.jointDegree = {1};
  EXPECT_TRUE(pairJoints(far, bones, cam).pairs.empty());
  EXPECT_THROW(pairJoints(SketchSkeleton{}, bones, cam), Error);
}
