// End-to-end tests of sketchbench deform (workbench/cli/commands/deform.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, DeformEveryShippedSessionWithEveryMethodIsPlausible) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  int sessions = 0;
  for (const auto& e : fs::directory_iterator(std::string(SB_SOURCE_DIR) + "/datasets/sessions")) {
    if (e.path().extension() != ".json") continue;
    ++sessions;
    for (const char* method : {"mvc", "lme", "arap"}) {
      const std::string out = dir.file(e.path().stem().string() + "_" + method + ".obj");
      const CliRun r = sketchbench("deform --session " + e.path().string() + " --method " + method + " --out " + out, dir);
      ASSERT_EQ(r.status, 0) << e.path() << " " << method << ": " << r.err;
      const json m = json::parse(r.out);
      // A result that looks right: a sub-pixel fit, no face turned
      // over, nothing far from the handles moved.
      EXPECT_LT(m["fit_mean_px"].get<double>(), 1.0) << e.path() << " " << method;
      EXPECT_EQ(m["flipped_faces"].get<int>(), 0) << e.path() << " " << method;
      EXPECT_EQ(m["far_moved"].get<int>(), 0) << e.path() << " " << method;
      EXPECT_GT(m["far_vertices"].get<int>(), 0) << e.path() << " " << method;
      EXPECT_TRUE(m["plausible"].get<bool>()) << e.path() << " " << method;
      EXPECT_GT(m["handles"].get<int>(), 10);
      EXPECT_TRUE(fs::exists(out));
    }
  }
  EXPECT_GE(sessions, 3);
}

TEST(Cli, AutomaticJointPairsOnACurveSkeleton) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  // The man's whole front contour as the sketch: it encloses a region, so the sketch has a skeleton.
  ASSERT_EQ(sketchbench("session synth --template cgal:man.off --view 0,-90 --longest-chain --fraction 1 --amplitude 0 --out " + dir.file("s.json"), dir).status, 0);
  const CliRun d = sketchbench("deform --session " + dir.file("s.json") + " --joints auto --method lme --out " + dir.file("d.obj"), dir);
  ASSERT_EQ(d.status, 0) << d.err;
  const json m = json::parse(d.out);
  EXPECT_NE(m["skeleton"].get<std::string>().find("curve-skeleton bones"), std::string::npos) << m["skeleton"];
  EXPECT_GE(m["joint_pairs"].size(), 3u) << m["joint_pairs"];
  for (const auto& jp : m["joint_pairs"]) EXPECT_EQ(jp["sketch"].get<std::string>()[0], 's');
  // A sketch without an enclosed region has no skeleton to pair: the reason is given.
  const std::string part = std::string(SB_SOURCE_DIR) + "/datasets/sessions/man_front_legs.json";
  const CliRun bad = sketchbench("deform --session " + part + " --joints auto --out " + dir.file("x.obj"), dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("enclose no region"), std::string::npos) << bad.err;
}

TEST(Cli, DeformOptionsAreTheStagesSchemasAndReachTheFilters) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun help = sketchbench("deform --help", dir);
  for (const char* o : {"--roi-radius", "--even-rule-passes", "--offset-smoothing-px", "--lme-handle-weight",
                        "--lme-cotangent-weights", "--mvc-iterations", "--mvc-fixed-height", "--arap-iterations"})
    EXPECT_NE(help.out.find(o), std::string::npos) << o << "\n" << help.out;
  const std::string session = std::string(SB_SOURCE_DIR) + "/datasets/sessions/man_front_legs.json";
  // A value outside the schema's range: exit 2 naming the parameter, nothing written.
  const CliRun bad = sketchbench("deform --session " + session + " --lme-handle-weight 0 --out " + dir.file("x.obj"), dir);
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_NE(bad.err.find("HandleWeight"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir.file("x.obj")));
  // Without the falloff every handle frees the whole region radius: more vertices move. The run
  // reports the parameters it used.
  const CliRun byMove = sketchbench("deform --session " + session + " --method lme --out " + dir.file("n.obj"), dir);
  const CliRun whole = sketchbench("deform --session " + session + " --method lme --roi-falloff 0 --out " + dir.file("w.obj"), dir);
  ASSERT_EQ(byMove.status, 0) << byMove.err;
  ASSERT_EQ(whole.status, 0) << whole.err;
  const json n = json::parse(byMove.out), w = json::parse(whole.out);
  EXPECT_EQ(n["parameters"]["RoiFalloff"], "6");
  EXPECT_EQ(w["parameters"]["RoiFalloff"], "0");
  EXPECT_EQ(w["parameters"]["RoiRadius"], "0.15");
  EXPECT_EQ(w["parameters"]["CotangentWeights"], "true");
  EXPECT_FALSE(w["parameters"].contains("Iterations")) << "MVC's parameters are not LME's";
  EXPECT_GT(w["region_vertices"].get<int>(), n["region_vertices"].get<int>());
}
