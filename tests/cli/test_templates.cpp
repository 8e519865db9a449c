// End-to-end tests of sketchbench templates (workbench/cli/commands/templates.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, MakeHumanTemplatesAreGeneratedAndDeformable) {
  const std::string mh = std::string(SB_SOURCE_DIR) + "/../shared/datasets/makehuman-hm08";
  if (!fs::exists(mh)) GTEST_SKIP() << "MakeHuman hm08 data absent (../shared/datasets/makehuman-hm08)";
  sb::test::TempDir dir;
  const CliRun r = sketchbench("templates --quick --dataset makehuman:" + mh + " --out " + dir.file("mh"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json list = json::parse(sb::readFile(dir.file("mh/templates.json")))["templates"];
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0]["triangles"], 26756);
  const std::string obj = list[1]["file"].get<std::string>();
  ASSERT_EQ(sketchbench("session synth --template " + obj + " --view 0,0 --out " + dir.file("s.json"), dir).status, 0);
  const CliRun d = sketchbench("deform --session " + dir.file("s.json") + " --method mvc --out " + dir.file("d.obj"), dir);
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_LT(json::parse(d.out)["fit_mean_px"].get<double>(), 2.0);

  // The skeleton step: pair the left forearm's tail with a sketch joint a little below it.
  const sb::HumanTemplate h = sb::makeHumanTemplate(sb::loadMakeHuman(mh), sb::parseHumanVariant("male-maxmuscle-averageweight-T"));
  sb::Session s = sb::loadSession(dir.file("s.json"));
  Eigen::Vector3d tail = Eigen::Vector3d::Zero();
  for (const auto& b : h.bones)
    if (b.name == "lowerarm01.L") tail = b.tail;
  s.sketch.joints.push_back({"hand", s.camera.project(tail) + Eigen::Vector2d(0, 25)});
  s.jointPairs.push_back({"lowerarm01.L:tail", "hand"});
  sb::saveSession(s, dir.file("sj.json"));
  const CliRun k = sketchbench("deform --session " + dir.file("sj.json") + " --template makehuman:male-maxmuscle-averageweight-T"
                               " --method lme --out " + dir.file("k.obj"), dir);
  ASSERT_EQ(k.status, 0) << k.err;
  const json km = json::parse(k.out);
  EXPECT_EQ(km["skeleton"].get<std::string>().rfind("applied", 0), 0u) << km["skeleton"];
  EXPECT_GT(km["skeleton_ms"].get<double>(), 0.0);
  // The OBJ has no rig: the curve skeleton is tried and refused with the reason (the body mesh is open), or
  // the MakeHuman joint name is unknown to it.
  const CliRun norig = sketchbench("deform --session " + dir.file("sj.json") + " --template " + obj + " --out " + dir.file("n.obj"), dir);
  EXPECT_NE(norig.status, 0);
  EXPECT_NE(norig.err.find("skeleton"), std::string::npos) << norig.err;
}
