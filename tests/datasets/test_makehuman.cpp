// MakeHuman hm08 templates, on ../shared/datasets/makehuman-hm08 (skipped when absent).
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "datasets/dataset_paths.h"
#include "algorithms/primitives/primitives.h"
#include "datasets/makehuman.h"
#include "datasets/model_collection.h"
#include "datasets/shape_sets.h"
#include "tests/test_util.h"
#include "workbench/filters/mesh_io.h"

using namespace sb;

namespace {
std::string makehumanDir() {
  const auto root = datasetsRoot();
  const std::string d = root ? *root + "/makehuman-hm08" : "";
  return !d.empty() && std::filesystem::exists(d + "/base/hm08/base.obj") ? d : "";
}
#define SB_REQUIRE_MAKEHUMAN()                                                      \
  const std::string mhDir = makehumanDir();                                         \
  if (mhDir.empty()) GTEST_SKIP() << "MakeHuman hm08 data absent (../shared/datasets)"
} // namespace

TEST(MakeHuman, LoadsBaseRigAndNormalisedWeights) {
  SB_REQUIRE_MAKEHUMAN();
  const MakeHumanData d = loadMakeHuman(mhDir);
  EXPECT_EQ(d.fullV.rows(), 19158);
  EXPECT_EQ(d.bodyFaces.size(), 13378u);
  EXPECT_EQ(d.boneNames.size(), 163u);
  int weighted = 0;
  for (Eigen::Index v = 0; v < d.weights.rows(); ++v) {
    double s = 0;
    for (SkinWeights::InnerIterator it(d.weights, v); it; ++it) s += it.value();
    if (s > 0) {
      EXPECT_NEAR(s, 1.0, 1e-12);
      ++weighted;
    }
  }
  EXPECT_GT(weighted, 13000);
}

TEST(MakeHuman, TemplatesHaveTheBodyTopologyAndThePose) {
  SB_REQUIRE_MAKEHUMAN();
  const MakeHumanData d = loadMakeHuman(mhDir);
  HumanVariant avg; // gender 0.5, average muscle and weight: the base body itself blended 50/50
  const HumanTemplate rest = makeHumanTemplate(d, avg);
  EXPECT_EQ(rest.mesh.faceCount(), 26756); // PLATFORM.md
  EXPECT_EQ(rest.weights.rows(), rest.mesh.vertexCount());
  const MeshReport r = validateMesh(rest.mesh);
  EXPECT_EQ(r.outOfRangeFaces, 0);
  EXPECT_EQ(r.nonFiniteVertices, 0);
  // Skeleton: the head above the pelvis/root.
  double headY = 0, rootY = 0;
  for (const auto& b : rest.bones) {
    if (b.name == "head") headY = b.head.y();
    if (b.name == "root") rootY = b.head.y();
  }
  EXPECT_GT(headY, rootY + 0.5 * (boundingBox(rest.mesh).max.y() - boundingBox(rest.mesh).min.y()) * 0.5);
  // Male and max muscle differ from the average; T lifts the hands above A.
  HumanVariant male = avg;
  male.gender = 1;
  male.muscle = 1;
  const HumanTemplate m = makeHumanTemplate(d, male);
  EXPECT_GT((m.mesh.V - rest.mesh.V).rowwise().norm().maxCoeff(), 0.1);
  HumanVariant a = avg, t = avg;
  a.pose = HumanPose::A;
  t.pose = HumanPose::T;
  const HumanTemplate ta = makeHumanTemplate(d, a), tt = makeHumanTemplate(d, t);
  Eigen::Index hand = 0;
  rest.mesh.V.col(0).maxCoeff(&hand); // the outermost vertex on +x: a hand
  EXPECT_GT(tt.mesh.V(hand, 1), ta.mesh.V(hand, 1));
  EXPECT_EQ(a.name(), "male-averagemuscle-averageweight-A");
  HumanVariant bad = avg;
  bad.muscle = 2;
  EXPECT_THROW(makeHumanTemplate(d, bad), Error);
}

TEST(MakeHuman, BadTargetFilesAreNamed) {
  test::TempDir dir;
  EXPECT_THROW(readTarget(dir.write("a.target", "# c\n12 0 0\n"), 100), Error);
  EXPECT_THROW(readTarget(dir.write("b.target", "500 0 0 0\n"), 100), Error);
  EXPECT_EQ(readTarget(dir.write("c.target", "# c\n3 0.1 0.2 0.3\n"), 100).size(), 1u);
  EXPECT_THROW(loadMakeHuman(dir.file("nowhere")), Error);
}

TEST(MakeHuman, TemplatesOfTheThesisSizesCarryTheirSkinWeights) {
  SB_REQUIRE_MAKEHUMAN();
  const MakeHumanData d = loadMakeHuman(mhDir);
  const HumanTemplate base = makeHumanTemplate(d, "female-averagemuscle-averageweight-rest");
  const HumanTemplate t39 = makeHumanTemplate(d, "female-averagemuscle-averageweight-rest@39000");
  EXPECT_NEAR(t39.mesh.faceCount(), 39000, 390); // within 1%
  ASSERT_EQ(t39.weights.rows(), t39.mesh.vertexCount());
  ASSERT_EQ(t39.weights.cols(), base.weights.cols());
  for (int v = 0; v < t39.mesh.vertexCount(); ++v) ASSERT_NEAR(t39.weights.row(v).sum(), 1.0, 1e-9) << v;
  // The weights vary smoothly, so a vertex's weighted mean of bone heads is close to that of the nearest base vertex.
  auto boneCentroid = [](const HumanTemplate& t, int v) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (SkinWeights::InnerIterator it(t.weights, v); it; ++it) c += it.value() * t.bones[static_cast<std::size_t>(it.col())].head;
    return c;
  };
  const double diag = boundingBox(base.mesh).diagonal();
  std::vector<double> diffs;
  for (int v = 0; v < t39.mesh.vertexCount(); v += 97) {
    Eigen::Index nearest = 0;
    (base.mesh.V.rowwise() - t39.mesh.V.row(v)).rowwise().squaredNorm().minCoeff(&nearest);
    diffs.push_back((boneCentroid(t39, v) - boneCentroid(base, static_cast<int>(nearest))).norm());
  }
  std::sort(diffs.begin(), diffs.end());
  EXPECT_LT(diffs[diffs.size() / 2], 0.002 * diag);
  EXPECT_LT(diffs[diffs.size() * 9 / 10], 0.01 * diag);
  EXPECT_THROW(makeHumanTemplate(d, "male-averagemuscle-averageweight-rest@lots"), Error);
}

// makehuman:DIR as a retrieval collection: the variant names and their
// classes; a folder of Class/<mesh> folders read as classes; a MakeHuman data
// folder generating its templates once into the cache, then reusing them.
TEST(MakeHumanSet, VariantsClassesAndFolders) {
  const auto variants = makeHumanTemplateSet();
  ASSERT_EQ(variants.size(), 36u);
  EXPECT_EQ(variants.front(), "female-minmuscle-minweight-A");
  EXPECT_EQ(makeHumanSetClass("male-maxmuscle-averageweight-T"), "male-T");
  EXPECT_THROW(makeHumanSetClass("male"), Error);
  for (const auto& v : variants) EXPECT_NO_THROW(parseHumanVariant(v)) << v;

  // Exported characters: two class folders, one empty folder ignored.
  sb::test::TempDir dir;
  namespace fs = std::filesystem;
  for (const char* cls : {"giants", "dwarves", "empty"}) fs::create_directories(dir.path().string() + "/" + cls);
  writeMesh(boxPrimitive({0, 0, 0}, {1, 3, 1}), dir.path().string() + "/giants/g1.obj");
  writeMesh(boxPrimitive({0, 0, 0}, {1, 3.2, 1}), dir.path().string() + "/giants/g2.off");
  writeMesh(boxPrimitive({0, 0, 0}, {1, 1, 1}), dir.path().string() + "/dwarves/d1.obj");
  const MeshSet s = loadMeshSet("makehuman:" + dir.path().string());
  EXPECT_EQ(s.classNames, (std::vector<std::string>{"dwarves", "giants"}));
  EXPECT_EQ(s.files.size(), 3u);
  EXPECT_EQ(s.classes, (std::vector<int>{0, 1, 1}));
  EXPECT_THROW(loadMeshSet("makehuman:" + dir.path().string() + "/empty"), Error); // neither kind of folder
}

TEST(MakeHumanSet, GeneratedOnceIntoTheCache) {
  SB_REQUIRE_MAKEHUMAN();
  sb::test::TempDir cache;
  const char* before = std::getenv("SKETCHBENCH_CACHE_DIR");
  const std::string saved = before ? before : "";
  setenv("SKETCHBENCH_CACHE_DIR", cache.path().c_str(), 1);
  const MeshSet s = loadMeshSet("makehuman:" + mhDir, 1); // the first class only: female-A, 9 templates
  ASSERT_EQ(s.files.size(), 9u);
  EXPECT_EQ(s.classNames, (std::vector<std::string>{"female-A"}));
  for (const auto& f : s.files) EXPECT_TRUE(std::filesystem::exists(f)) << f;
  EXPECT_EQ(s.folder.rfind(cache.path().string(), 0), 0u); // inside the cache
  const TriMesh m = readMesh(s.files[4]);
  EXPECT_EQ(m.faceCount(), 26756);
  const auto stamp = std::filesystem::last_write_time(s.files[0]);
  const MeshSet again = loadMeshSet("makehuman:" + mhDir, 1);
  EXPECT_EQ(again.files, s.files);
  EXPECT_EQ(std::filesystem::last_write_time(again.files[0]), stamp); // reused, not generated again
  if (before) setenv("SKETCHBENCH_CACHE_DIR", saved.c_str(), 1);
  else unsetenv("SKETCHBENCH_CACHE_DIR");
}

// variants:N (the scale run): N labelled pseudo-models over the CGAL set,
// generated deterministically (the same seed gives the same mesh), stretched
// within 0.8-1.25 per axis, the topology of the base kept; bad counts refused.
TEST(Variants, SeededVariantsOfTheCgalSet) {
  if (!std::filesystem::exists(cgalDataDir())) GTEST_SKIP() << "CGAL demo meshes absent (./run setup)";
  const std::vector<ModelSource> v = modelCollection("variants:7", 1); // the first class: humans
  ASSERT_EQ(v.size(), 7u);
  EXPECT_EQ(v[0].className, "humans");
  EXPECT_EQ(v[6].name, "v6");
  EXPECT_NE(v[0].file.find("variant:"), std::string::npos);
  const MeshLoader load = fileMeshLoader();
  const TriMesh a = load(v[0]), again = load(v[0]), b = load(v[4]); // v4 shares v0's base (4 humans)
  const TriMesh base = readMesh(v[0].file.substr(8, v[0].file.rfind('#') - 8));
  EXPECT_EQ(a.F, base.F);
  EXPECT_TRUE(a.V == again.V);
  EXPECT_FALSE(a.V == b.V);
  const Eigen::RowVector3d ext = a.V.colwise().maxCoeff() - a.V.colwise().minCoeff(), ext0 = base.V.colwise().maxCoeff() - base.V.colwise().minCoeff();
  EXPECT_GT(ext.y() / ext0.y(), 0.79);
  EXPECT_LT(ext.y() / ext0.y(), 1.26); // y is stretched only (the bend turns about it)
  EXPECT_THROW(modelCollection("variants:0"), Error);
  EXPECT_THROW(modelCollection("variants:12x"), Error);
  EXPECT_THROW(meshVariant(TriMesh{}, 1), Error);
}
