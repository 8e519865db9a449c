// End-to-end tests of sketchbench detail (workbench/cli/commands/detail.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, DetailTransfersAReliefOntoAMesh) {
  sb::test::TempDir dir;
  cv::Mat z, m;
  sb::sphereHeight(24, 8, z, m);
  m.setTo(255);
  sb::writeMesh(sb::reliefMesh(z, m), dir.file("relief.obj"));
  const sb::TriMesh target = sb::ellipsoidMesh(Eigen::Vector3d(1, 1, 1), 24, 48);
  sb::writeMesh(target, dir.file("target.obj"));
  const CliRun r = sketchbench("detail --target " + dir.file("target.obj") + " --relief " + dir.file("relief.obj") +
                                   " --seed 300 --radius 0.6 --out " + dir.file("out.obj"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_GT(j["added_vertices"].get<int>(), 100);
  EXPECT_GT(j["displaced"].get<int>(), 50);
  const sb::TriMesh out = sb::readMesh(dir.file("out.obj"));
  EXPECT_EQ(out.vertexCount(), j["vertices"].get<int>());
  EXPECT_NEAR(out.V.row(300).norm(), 1.0 + j["max_displacement"].get<double>(), 0.05); // the seed rises most, outwards
  EXPECT_GT(j["max_displacement"].get<double>(), 0.2);
  const CliRun bad = sketchbench("detail --target " + dir.file("target.obj") + " --relief " + dir.file("relief.obj") +
                                     " --seed 99999 --radius 0.6 --out " + dir.file("no.obj"), dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("out of range"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir.file("no.obj")));
  // The options are the method's schema: a radius out of its range and a missing seed are refused by name.
  const std::string base = "detail --target " + dir.file("target.obj") + " --relief " + dir.file("relief.obj") + " --out " + dir.file("no.obj");
  const CliRun zero = sketchbench(base + " --seed 300 --radius 0", dir);
  EXPECT_EQ(zero.status, 2);
  EXPECT_NE(zero.err.find("property Radius: 0 is outside"), std::string::npos) << zero.err;
  const CliRun noSeed = sketchbench(base + " --radius 0.6", dir);
  EXPECT_EQ(noSeed.status, 2);
  EXPECT_NE(noSeed.err.find("give --seed"), std::string::npos) << noSeed.err;
  const CliRun tiled = sketchbench(base + " --seed 300 --radius 0.6 --tile true --tile-size 0.3", dir);
  EXPECT_EQ(tiled.status, 0) << tiled.err;
}
