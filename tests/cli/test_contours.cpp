// End-to-end tests of sketchbench contours (workbench/cli/commands/contours.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, ContoursOfTheManAsJsonAndPng) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("contours cgal:man.off --view 0,-90 --out " + dir.file("c.json"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(sb::readFile(dir.file("c.json")));
  ASSERT_GT(j["curves"].size(), 5u);
  EXPECT_GT(j["band_vertices"].get<int>(), 1000);
  for (const auto& c : j["curves"]) EXPECT_EQ(c["points"].size(), c["pixels"].size());
  const CliRun png = sketchbench("contours cgal:man.off --view 0,-90 --size 256 --out " + dir.file("c.png"), dir);
  ASSERT_EQ(png.status, 0) << png.err;
  EXPECT_EQ(sb::readFile(dir.file("c.png")).substr(1, 3), "PNG");
  EXPECT_NE(sketchbench("contours cgal:man.off --out " + dir.file("c.txt"), dir).status, 0);
  const CliRun sug = sketchbench("contours cgal:man.off --view 0,-90 --suggestive --out " + dir.file("s.json"), dir);
  ASSERT_EQ(sug.status, 0) << sug.err;
  EXPECT_GT(json::parse(sb::readFile(dir.file("s.json")))["suggestive"].size(), 10u);
}
