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
