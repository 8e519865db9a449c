// End-to-end tests of sketchbench filters (workbench/cli/commands/filters.cpp)
// and of the command-line options generated from a method's schema.
#include <map>

#include "algorithms/sfs/shape_from_shading.h"
#include "tests/cli/cli_test_util.h"
#include "workbench/cli/commands/schema_options.h"

TEST(Cli, FiltersListsTheRegistryWithPortsAndParameters) {
  sb::test::TempDir dir;
  const CliRun r = sketchbench("filters --json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["filters"].size(), 21u);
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

// docs/methods/ holds each filter's table exactly as `sketchbench filters NAME
// --markdown` writes it, between <!-- filters:NAME --> and <!-- /filters -->;
// the methods with a schema must have theirs.
TEST(Cli, DocsMethodsParameterTablesAreTheGeneratedOnes) {
  sb::test::TempDir dir;
  const std::map<std::string, std::string> required = {
      {"vtkSbShapeFromShading", "shape-from-shading.md"}, {"vtkSbMeshClean", "mesh-validation.md"},
      {"vtkSbContourCorrespondence", "correspondence.md"}, {"vtkSbLaplacianDeform", "laplacian-editing.md"},
      {"vtkSbMeanValueDeform", "mean-value-encoding.md"}, {"vtkSbArapDeform", "arap.md"},
      {"vtkSbModelFromSketch", "model-from-sketch.md"}, {"vtkSbOccludingContours", "occluding-contours.md"},
      {"vtkSbSuggestiveContours", "occluding-contours.md"}, {"vtkSbDetailTransfer", "detail-transfer.md"},
      {"vtkSbLineOfAction", "line-of-action.md"}, {"vtkSbGeneralizedCylinder", "primitives.md"},
      {"vtkSbEllipsoid", "primitives.md"}, {"vtkSbBox", "primitives.md"}, {"vtkSbExponentialMap", "detail-transfer.md"},
      {"vtkSbReliefMesh", "shape-from-shading.md"}, {"vtkSbBoxInference", "box-inference.md"},
      {"vtkSbBoxSculpt", "sculpting.md"}, {"vtkSbSkeletonDeform", "skeleton.md"}};
  std::map<std::string, std::string> found; // filter -> page
  const std::string close = "<!-- /filters -->";
  for (const auto& e : fs::recursive_directory_iterator(std::string(SB_SOURCE_DIR) + "/docs/methods")) {
    if (e.path().extension() != ".md") continue;
    const std::string page = sb::readFile(e.path().string());
    for (auto a = page.find("<!-- filters:"); a != std::string::npos; a = page.find("<!-- filters:", a + 1)) {
      const auto nameEnd = page.find(" -->\n", a);
      ASSERT_NE(nameEnd, std::string::npos) << e.path();
      const std::string name = page.substr(a + 13, nameEnd - a - 13);
      const auto b = page.find(close, nameEnd);
      ASSERT_NE(b, std::string::npos) << e.path() << ": " << name << " has no " << close;
      found[name] = e.path().filename().string();
      const CliRun md = sketchbench("filters " + name + " --markdown", dir);
      ASSERT_EQ(md.status, 0) << e.path() << ": " << md.err;
      EXPECT_EQ(page.substr(nameEnd + 5, b - nameEnd - 5), md.out)
          << e.path() << " is out of date: paste `sketchbench filters " << name << " --markdown` between its markers";
    }
  }
  for (const auto& [filter, page] : required) EXPECT_EQ(found[filter], page) << filter << "'s table is not in docs/methods/" << page;
}
