// End-to-end tests of sketchbench filters (workbench/cli/commands/filters.cpp)
// and of the command-line options generated from a method's schema.
#include "algorithms/sfs/shape_from_shading.h"
#include "tests/cli/cli_test_util.h"
#include "workbench/cli/commands/schema_options.h"

TEST(Cli, FiltersListsTheRegistryWithPortsAndParameters) {
  sb::test::TempDir dir;
  const CliRun r = sketchbench("filters --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["filters"].size(), 20u);
  const json* sfs = nullptr;
  for (const auto& f : j["filters"])
    if (f["name"] == "vtkSbShapeFromShading") sfs = &f;
  ASSERT_TRUE(sfs);
  EXPECT_EQ((*sfs)["inputs"][0]["type"], "vtkImageData");
  EXPECT_EQ((*sfs)["properties"].size(), sb::shapeFromShadingSchema().fields().size());
  EXPECT_EQ((*sfs)["properties"][2]["name"], "Iterations");
  EXPECT_EQ((*sfs)["properties"][2]["default"], "10");
  EXPECT_EQ((*sfs)["properties"][1]["reference"], "thesis 4.4, Fig. 56");

  const CliRun md = sketchbench("filters vtkSbShapeFromShading --markdown", dir);
  ASSERT_EQ(md.status, 0) << md.err;
  EXPECT_NE(md.out.find("| TsaiShahIterations | 2 | 0 to 100000 |"), std::string::npos) << md.out;
  // docs/methods/ holds exactly this table between its markers.
  const std::string page = sb::readFile(std::string(SB_SOURCE_DIR) + "/docs/methods/shape-from-shading.md");
  const std::string open = "<!-- filters:vtkSbShapeFromShading -->\n", close = "<!-- /filters -->";
  const auto a = page.find(open), b = page.find(close);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(page.substr(a + open.size(), b - a - open.size()), md.out)
      << "docs/methods/shape-from-shading.md is out of date: paste `sketchbench filters vtkSbShapeFromShading --markdown`";

  const CliRun bad = sketchbench("filters vtkSbNope", dir);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("no filter 'vtkSbNope'"), std::string::npos) << bad.err;
}

TEST(Cli, SfsOptionsAreTheSchemasAndItsChecksNameTheParameter) {
  sb::test::TempDir dir;
  const CliRun help = sketchbench("sfs --help", dir);
  for (const auto& f : sb::shapeFromShadingSchema().fields())
    EXPECT_NE(help.out.find("--" + sb::cli::optionName(f.spec.name)), std::string::npos) << f.spec.name;
  EXPECT_EQ(sb::cli::optionName("TsaiShahIterations"), "tsai-shah-iterations");
  EXPECT_EQ(sb::cli::optionName("LightX"), "light-x");
  // A value outside the schema's range: exit 2, the parameter and its doc named, nothing written.
  const CliRun r = sketchbench("sfs " + dir.write("x.png", "unused") + " --mu 20 --out " + dir.file("h.tiff"), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("property Mu: 20 is outside [1e-06, 10]"), std::string::npos) << r.err;
}
