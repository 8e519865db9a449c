// End-to-end tests of sketchbench render (workbench/cli/commands/render.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, RenderWritesAPngOfTheRequestedSize) {
  SB_REQUIRE_DISPLAY();
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("render " + cgal("man.off") + " --view 0,-90 --size 200 --style lines --out " + dir.file("m.png"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string png = sb::readFile(dir.file("m.png"));
  ASSERT_GT(png.size(), 100u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(json::parse(r.out)["size"], 200);
}

TEST(Cli, RenderWithoutDisplaySaysHowToRunIt) {
  // The display is checked before the mesh is read, so no files are needed.
  const std::string cmd = std::string("env -u DISPLAY ") + SB_CLI + " render x.obj --out y.png 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof(buf), pipe.get())) out += buf;
  EXPECT_NE(out.find("xvfb-run"), std::string::npos) << out;
  EXPECT_NE(pclose(pipe.release()), 0);
}
