// End-to-end tests of sketchbench skeleton (workbench/cli/commands/skeleton.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

TEST(Cli, SkeletonOfTheSampleSketch) {
  sb::test::TempDir dir;
  const std::string sketch = std::string(SB_SOURCE_DIR) + "/datasets/default/sample_sketch.json";
  const CliRun r = sketchbench("skeleton " + sketch + " --out " + dir.file("k.json"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(sb::readFile(dir.file("k.json")));
  int ends = 0;
  for (const auto& jt : j["joints"]) ends += jt["degree"] == 1 ? 1 : 0;
  EXPECT_GE(ends, 4) << "head, hands and feet are skeleton ends";
  ASSERT_EQ(sketchbench("skeleton " + sketch + " --out " + dir.file("k.png"), dir).status, 0);
  const CliRun bad = sketchbench("skeleton " + dir.write("s.json", R"({"format":"sketchbench-sketch","version":1,"strokes":[]})") +
                                     " --out " + dir.file("x.json"), dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("no strokes"), std::string::npos) << bad.err;
}
