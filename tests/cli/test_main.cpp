// End-to-end tests of the command line as a whole: help, errors, option checks before any work: real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, HelpListsTheSubcommands) {
  sb::test::TempDir dir;
  const CliRun r = sketchbench("--help", dir);
  EXPECT_EQ(r.status, 0);
  for (const char* sub : {"gui", "info", "convert", "render", "report", "bench"})
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
  EXPECT_EQ(sketchbench("render --help", dir).status, 0);
}

TEST(Cli, GuiRefusesAnUnknownWorkspaceBeforeOpeningAWindow) {
  sb::test::TempDir dir;
  const CliRun r = sketchbench("gui --workspace Sculpting", dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--workspace"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Sculpting"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Retrieval"), std::string::npos) << r.err; // the valid choices are named
}

TEST(Cli, ErrorsAreOneLineOnStderrWithNonZeroExit) {
  sb::test::TempDir dir;
  const CliRun missing = sketchbench("info " + dir.file("missing.obj"), dir);
  EXPECT_NE(missing.status, 0);
  EXPECT_TRUE(missing.out.empty());
  EXPECT_NE(missing.err.find("sketchbench: error: file not found"), std::string::npos) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1);
  const CliRun broken = sketchbench("info " + dir.write("b.off", "OFF\n3 1 0\n0 0 0\n"), dir);
  EXPECT_NE(broken.status, 0);
  EXPECT_NE(broken.err.find("b.off"), std::string::npos);
  const CliRun usage = sketchbench("render", dir);
  EXPECT_NE(usage.status, 0);
  const CliRun badView = sketchbench("render " + dir.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n") +
                                      " --view 10 --out " + dir.file("x.png"),
                                  dir);
  EXPECT_NE(badView.status, 0);
}
