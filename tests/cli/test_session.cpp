// End-to-end tests of sketchbench session (workbench/cli/commands/session.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, SessionSynthThenDeformAndBadSessions) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun s = sketchbench("session synth --template cgal:homer.off --view 0,0 --out " + dir.file("s.json"), dir);
  ASSERT_EQ(s.status, 0) << s.err;
  const CliRun d = sketchbench("deform --session " + dir.file("s.json") + " --method lme --out " + dir.file("d.ply") +
                                   " --metrics " + dir.file("m.json"),
                               dir);
  ASSERT_EQ(d.status, 0) << d.err;
  const json m = json::parse(sb::readFile(dir.file("m.json")));
  EXPECT_GT(m["setup_ms"].get<double>(), 0.0);
  EXPECT_EQ(m["skeleton"], "not applied (no joint pairs)");
  const CliRun bad = sketchbench("deform --session " + dir.write("b.json", "{\"format\":\"sketchbench-session\",\"version\":1}") +
                                     " --template cgal:homer.off --out " + dir.file("x.obj"),
                                 dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("b.json"), std::string::npos) << bad.err;
  EXPECT_NE(sketchbench("deform --session " + dir.file("s.json") + " --method xyz --out " + dir.file("x.obj"), dir).status, 0);
}

// The session kinds of the deformation bench: --edit crossing and
// stretch give sessions that deform; a stretch outside the generator's range
// is refused by name.
TEST(Cli, SessionSynthDrawsEachKindOfEdit) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  for (const char* edit : {"crossing", "stretch --stretch 1.2", "bump --amplitude 40"}) {
    const std::string out = dir.file(std::string("s-") + std::string(edit).substr(0, 4) + ".json");
    const CliRun s = sketchbench("session synth --template cgal:man.off --view 0,-90 --edit " + std::string(edit) + " --out " + out, dir);
    ASSERT_EQ(s.status, 0) << edit << ": " << s.err;
    const CliRun d = sketchbench("deform --session " + out + " --method arap --out " + dir.file("d.ply") + " --metrics " + dir.file("m.json"), dir);
    ASSERT_EQ(d.status, 0) << edit << ": " << d.err;
    EXPECT_LT(json::parse(sb::readFile(dir.file("m.json")))["fit_mean_px"].get<double>(), 2.0) << edit;
  }
  const CliRun bad = sketchbench("session synth --template cgal:man.off --edit stretch --stretch 20 --out " + dir.file("x.json"), dir);
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_NE(bad.err.find("stretch must lie between"), std::string::npos) << bad.err;
  EXPECT_NE(sketchbench("session synth --template cgal:man.off --edit twist --out " + dir.file("y.json"), dir).status, 0);
}
