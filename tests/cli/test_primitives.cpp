// End-to-end tests of sketchbench primitives (workbench/cli/commands/primitives.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, PrimitivesBuildsTheWatertightBaseMeshOfAProject) {
  sb::test::TempDir dir;
  const std::string p = dir.write("p.sbproj", R"({"format": "sketchbench-project", "version": 1, "primitives": [
    {"type": "cylinder", "controls": [[0, 0, 0], [0, 10, 0], [0, 20, 0], [0, 30, 0]], "sections": [[6, 4, 0]], "subdivisions": 2},
    {"type": "ellipsoid", "centre": [0, 37, 0], "size": [4, 5, 4]},
    {"type": "box", "centre": [0.2, -8, 1.1], "size": [5, 8, 6]}]})");
  const CliRun r = sketchbench("primitives --project " + p + " --out " + dir.file("base.obj"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["closed"].get<bool>());
  EXPECT_EQ(j["primitives"].get<int>(), 3);
  EXPECT_TRUE(fs::exists(dir.file("base.obj")));
  const CliRun none = sketchbench("primitives --project " + dir.write("e.sbproj", R"({"format": "sketchbench-project", "version": 1})") +
                                      " --out " + dir.file("x.obj"), dir);
  EXPECT_NE(none.status, 0);
  EXPECT_NE(none.err.find("no primitives"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(dir.file("x.obj")));
}

// sfs --mesh then detail: the relief of a shaded sphere pressed onto CGAL's
// sphere around a vertex; the region is refined and pushed outwards.

// scenario run bodybuilder: the hybrid modeller's whole figure (thesis Fig. 39)
// from its strokes, sections, mirror, union and relief, as files and renders.
TEST(Cli, ScenarioRunBuildsTheBodybuilderFromPrimitivesWatertightWithItsRelief) {
  sb::test::TempDir dir;
  const CliRun r = sketchbench("scenario run bodybuilder --out " + dir.file("out"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["system"], "hybrid");
  EXPECT_EQ(j["parts"], 11); // torso, neck, head, and arm, hand, leg and shoe twice
  EXPECT_TRUE(j["unioned"].get<bool>());
  EXPECT_EQ(j["closed_parts"], 1);
  EXPECT_EQ(j["roots"], 1);
  EXPECT_GT(j["detailed_vertices"].get<int>(), 1000);
  EXPECT_LT(j["relief_normal_deg"].get<double>(), 25.0);
  EXPECT_EQ(j["flipped_faces"], 0); // the relief turned no face over
  for (const char* f : {"character.obj", "character.gltf", "front.png", "side.png", "scenario.json"})
    EXPECT_TRUE(fs::exists(dir.file("out/" + std::string(f)))) << f;
  const sb::TriMesh m = sb::readMesh(dir.file("out/character.obj"));
  EXPECT_EQ(m.faceCount(), j["triangles"].get<int>());
  // The front render: a figure taller than wide, its halves mirror images (the limbs mirrored across the torso).
  const cv::Mat front = sb::readImage(dir.file("out/front.png"), sb::ImageReadMode::Gray8);
  const cv::Mat ink = front < 200;
  std::vector<cv::Point> pts;
  cv::findNonZero(ink, pts);
  ASSERT_FALSE(pts.empty());
  const cv::Rect box = cv::boundingRect(pts);
  EXPECT_GT(box.height, 1.5 * box.width) << box;
  const int mid = box.x + box.width / 2;
  const double left = cv::countNonZero(ink(cv::Rect(box.x, box.y, mid - box.x, box.height)));
  const double right = cv::countNonZero(ink(cv::Rect(mid, box.y, box.x + box.width - mid, box.height)));
  EXPECT_NEAR(left / right, 1.0, 0.05);
  // Before the union (the first 20 steps): eleven separate primitives, no watertight character yet.
  const CliRun part = sketchbench("scenario run bodybuilder --steps 20 --no-renders --out " + dir.file("parts"), dir);
  ASSERT_EQ(part.status, 0) << part.err;
  const json p = json::parse(part.out);
  EXPECT_FALSE(p["unioned"].get<bool>());
  EXPECT_EQ(p["roots"], 11);
  EXPECT_EQ(p["closed_parts"], 0);
}
