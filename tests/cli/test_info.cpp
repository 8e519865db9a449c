// End-to-end tests of sketchbench info (workbench/cli/commands/info.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, InfoOnTheCgalMan) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("info " + cgal("man.off"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["vertices"], 17495);
  EXPECT_EQ(j["triangles"], 34986);
  EXPECT_EQ(j["manifold"], true);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["components"], 1);
  EXPECT_NEAR(j["bounding_box"]["max"][2].get<double>(), 0.5, 1e-6);
}

TEST(Cli, InfoReportsTheOpenMannequin) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("info " + cgal("mannequin-devil.off"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["boundary_edges"], 64); // PLATFORM.md, Data facts
  EXPECT_EQ(j["closed"], false);
  EXPECT_GE(j["boundary_loops"].get<int>(), 1);
}
