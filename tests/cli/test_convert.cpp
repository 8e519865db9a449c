// End-to-end tests of sketchbench convert (workbench/cli/commands/convert.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, ConvertWithCleanMergesASoup) {
  sb::test::TempDir dir;
  const std::string in = dir.write("soup.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 4 5 6\n");
  const CliRun r = sketchbench("convert " + in + " " + dir.file("out.ply") + " --clean", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["vertices"], 4);
  EXPECT_EQ(j["changes"].size(), 1u);
  const CliRun info = sketchbench("info " + dir.file("out.ply"), dir);
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(json::parse(info.out)["boundary_loops"], 1);
}

// --loop N: a closed tetrahedron (4 faces, 4 vertices) after two Loop steps has
// 4 * 4^2 = 64 faces and V = E - F + 2 = 96 - 64 + 2 = 34 vertices, still closed.

TEST(Cli, ConvertLoopSubdivides) {
  sb::test::TempDir dir;
  const std::string in = dir.write("tetra.off", "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const CliRun r = sketchbench("convert " + in + " " + dir.file("fine.obj") + " --loop 2", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["triangles"], 64);
  EXPECT_EQ(j["vertices"], 34);
  EXPECT_EQ(j["loop_steps"], 2);
  const CliRun info = sketchbench("info " + dir.file("fine.obj"), dir);
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(json::parse(info.out)["closed"], true);
  EXPECT_NE(sketchbench("convert " + in + " " + dir.file("x.obj") + " --loop 9", dir).status, 0); // beyond 6: refused
}
