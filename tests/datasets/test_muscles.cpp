// The muscle database: closed meshes, OBBs, retrieval by box, fitting into a box by cage deformation.
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "datasets/muscles.h"

using namespace sb;

TEST(Muscles, ThirteenGroupsOfThreeClosedMeshesWithTheirObbs) {
  const auto db = muscleDatabase();
  ASSERT_EQ(db.size(), 39u);
  for (const auto& e : db) {
    const MeshReport r = validateMesh(e.mesh);
    EXPECT_TRUE(r.closed() && r.manifold()) << e.name;
    EXPECT_EQ(r.components, 1) << e.name;
    EXPECT_GE(e.obb.lengths(0), e.obb.lengths(1));
    EXPECT_GE(e.obb.lengths(1), e.obb.lengths(2));
    EXPECT_NEAR(e.obb.axes.determinant(), 1.0, 1e-9);
    ASSERT_NE(e.tree, nullptr);
    // Every vertex inside its OBB.
    for (int v = 0; v < e.mesh.vertexCount(); ++v) {
      const Eigen::Vector3d local = e.obb.axes.transpose() * (e.mesh.V.row(v).transpose() - e.obb.corner);
      EXPECT_TRUE((local.array() >= -1e-6).all() && (local.array() <= e.obb.lengths.array() + 1e-6).all()) << e.name;
    }
  }
}

TEST(Muscles, ABoxOfAnEntrysProportionsRetrievesIt) {
  const auto db = muscleDatabase();
  for (int i : {0, 5, 17, 38}) {
    const Eigen::Vector3d l = 3.0 * db[static_cast<std::size_t>(i)].obb.lengths; // any scale
    const auto m = retrieveMuscles(db, Eigen::Vector3d(l.z(), l.x(), l.y()), "", 3);
    ASSERT_FALSE(m.empty());
    EXPECT_EQ(m.front().entry, i) << db[static_cast<std::size_t>(i)].name;
    EXPECT_NEAR(m.front().distance, 0.0, 1e-9);
  }
  const auto biceps = retrieveMuscles(db, {10, 3, 2}, "biceps", 10);
  EXPECT_EQ(biceps.size(), 3u);
  for (const auto& m : biceps) EXPECT_EQ(db[static_cast<std::size_t>(m.entry)].group, "biceps");
  EXPECT_THROW(retrieveMuscles(db, {1, 1, 1}, "wings"), Error);
  EXPECT_THROW(retrieveMuscles(db, {1, 0, 1}), Error);
}

TEST(Muscles, TheFittedMuscleFillsTheUsersBox) {
  const auto db = muscleDatabase();
  const MuscleEntry& e = db[4]; // biceps-2
  BoxSolution box;
  box.lengths = Eigen::Vector3d(20, 60, 15); // the long edge along the box's y
  box.rotation = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  box.originPx = Eigen::Vector2d(300, 200);
  const TriMesh fitted = fitMuscleIntoBox(e, box);
  ASSERT_EQ(fitted.vertexCount(), e.mesh.vertexCount());
  // The fitted muscle's OBB has the box's extents (the cage maps box to box, an affine map: reproduced exactly).
  const OrientedBox o = orientedBox(fitted);
  EXPECT_NEAR(o.lengths(0), 60, 0.6);
  EXPECT_NEAR(o.lengths(1), 20, 0.6);
  EXPECT_NEAR(o.lengths(2), 15, 0.6);
  // And lies inside the box.
  const Eigen::Vector3d origin(box.originPx.x(), -box.originPx.y(), 0);
  for (int v = 0; v < fitted.vertexCount(); ++v) {
    const Eigen::Vector3d local = box.rotation.transpose() * (fitted.V.row(v).transpose() - origin);
    EXPECT_TRUE((local.array() >= -1e-6).all() && (local.array() <= box.lengths.array() + 1e-6).all());
  }
  EXPECT_TRUE(validateMesh(fitted).closed());
}

#include <filesystem>

#include "datasets/dataset_paths.h"
#include "datasets/makehuman.h"

TEST(Muscles, FittedToMakeHumanRegionsWithTheRegionsProportions) {
  const auto root = datasetsRoot();
  const std::string dir = root ? *root + "/makehuman-hm08" : "";
  if (dir.empty() || !std::filesystem::exists(dir + "/base/hm08/base.obj")) GTEST_SKIP() << "MakeHuman hm08 data absent (../shared/datasets)";
  const auto db = muscleDatabase(loadMakeHuman(dir));
  ASSERT_EQ(db.size(), 39u);
  for (const auto& e : db) {
    const MeshReport r = validateMesh(e.mesh);
    EXPECT_TRUE(r.closed() && r.manifold()) << e.name;
    EXPECT_EQ(e.source.rfind("makehuman:", 0), 0u) << e.name;
    EXPECT_GT(e.obb.lengths(2), 0.0) << e.name;
  }
  const auto find = [&](const std::string& name) {
    return *std::find_if(db.begin(), db.end(), [&](const MuscleEntry& e) { return e.name == name; });
  };
  // Limb muscles are long: the quadriceps' length is several times its thickness, longer than the biceps'.
  EXPECT_GT(find("quadriceps-2").obb.lengths(0), 3.0 * find("quadriceps-2").obb.lengths(2));
  EXPECT_GT(find("quadriceps-2").obb.lengths(0), find("biceps-2").obb.lengths(0));
  // Sheets are flat: the abdominals' thickness is a small share of their width.
  EXPECT_LT(find("abdominals-2").obb.lengths(2), 0.3 * find("abdominals-2").obb.lengths(1));
  // The variants come from three bodies (min, average, max muscle): most groups differ between 1 and 3.
  int differ = 0;
  for (const auto& g : muscleGroups())
    differ += (find(g + "-1").obb.lengths - find(g + "-3").obb.lengths).norm() > 0.01 * find(g + "-1").obb.lengths.norm();
  EXPECT_GE(differ, 10);
}
