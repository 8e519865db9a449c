// End-to-end tests of `sketchbench filter` (workbench/cli/commands/filter.cpp):
// registered filters run headless on files, chained through the files they
// write, and the exit status of each class of failure (workbench/cli/exit_status.h).
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkImageData.h>

#include <chrono>
#include <csignal>
#include <map>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "workbench/project/project.h"
#include "algorithms/core/session.h"
#include "tests/cli/cli_test_util.h"
#include "workbench/filters/data_io.h"
#include "workbench/filters/vtk_conversions.h"

namespace {

// A Lambertian sphere lit from (0.3, 0.2, 1), as tests/cli/test_sfs.cpp draws it.
std::string shadedSphere(const sb::test::TempDir& dir) {
  cv::Mat z, m, img8;
  sb::sphereHeight(48, 20, z, m);
  cv::Mat shaded = sb::renderShading(z, sb::Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 1.0)));
  shaded.setTo(0, m == 0);
  shaded.convertTo(img8, CV_8U, 255.0);
  img8.setTo(1, (img8 == 0) & (m != 0)); // the object's pixels stay non-zero: the default mask
  const std::string path = dir.file("sphere.png");
  sb::writeImage(path, img8);
  return path;
}

} // namespace

TEST(CliFilter, MeshCleanThenOccludingContoursChainThroughFiles) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun clean = sketchbench("filter vtkSbMeshClean -i " + cgal("man.off") + " -o " + dir.file("clean.vtp"), dir);
  ASSERT_EQ(clean.status, 0) << clean.err;
  const json cj = json::parse(clean.out);
  EXPECT_EQ(cj["outputs"][0]["points"], 17495);
  EXPECT_EQ(cj["outputs"][0]["field_data"]["validate.components"], 1.0);

  // Both output ports written; the band mesh keeps its point arrays through the VTP file.
  const CliRun oc = sketchbench("filter vtkSbOccludingContours -i " + dir.file("clean.vtp") + " --set Azimuth=90 --set BandThreshold=0.2 -o " +
                                    dir.file("lines.vtp") + " -o " + dir.file("band.vtp"),
                                dir);
  ASSERT_EQ(oc.status, 0) << oc.err;
  const json oj = json::parse(oc.out);
  EXPECT_EQ(oj["properties"]["Azimuth"], "90");
  EXPECT_EQ(oj["properties"]["BandThreshold"], "0.2");
  vtkSmartPointer<vtkPolyData> lines = sb::readPolyDataFile(dir.file("lines.vtp"));
  vtkSmartPointer<vtkPolyData> band = sb::readPolyDataFile(dir.file("band.vtp"));
  EXPECT_GT(lines->GetNumberOfLines(), 0);
  EXPECT_EQ(lines->GetNumberOfLines(), oj["outputs"][0]["lines"].get<vtkIdType>());
  ASSERT_TRUE(band->GetPointData()->GetArray("contour_band"));
  ASSERT_TRUE(band->GetPointData()->GetArray("ndotv"));
  EXPECT_EQ(band->GetNumberOfPoints(), 17495);

  // Another view gives other contours: the property reached the filter.
  const CliRun front = sketchbench("filter vtkSbOccludingContours -i " + dir.file("clean.vtp") + " -o " + dir.file("front.vtp"), dir);
  ASSERT_EQ(front.status, 0) << front.err;
  EXPECT_NE(json::parse(front.out)["outputs"][0]["points"], oj["outputs"][0]["points"]);
}

TEST(CliFilter, ShapeFromShadingThenReliefMeshKeepTheMaskInTheVti) {
  sb::test::TempDir dir;
  const std::string image = shadedSphere(dir);
  const std::string light = " --set LightX=0.3 --set LightY=0.2 --set LightZ=1";
  const CliRun sfs = sketchbench("filter vtkSbShapeFromShading -i " + image + light + " --set Iterations=30 -o " + dir.file("h.vti"), dir);
  ASSERT_EQ(sfs.status, 0) << sfs.err;
  EXPECT_EQ(json::parse(sfs.out)["outputs"][0]["dimensions"], json::array({48, 48, 1}));
  vtkSmartPointer<vtkImageData> h = sb::readImageDataFile(dir.file("h.vti"));
  ASSERT_TRUE(h->GetPointData()->GetArray("mask"));
  const json field = json::parse(sfs.out)["outputs"][0]["field_data"];
  EXPECT_LT(field["energy_last"].get<double>(), field["energy_first"].get<double>());
  // The same filter and schema as `sketchbench sfs`: the same heights.
  const CliRun cmd = sketchbench("sfs " + image + " --light 0.3,0.2,1 --iterations 30 --out " + dir.file("h.tiff"), dir);
  ASSERT_EQ(cmd.status, 0) << cmd.err;
  const cv::Mat viaCommand = sb::readImage(dir.file("h.tiff"));
  const cv::Mat viaFilter = sb::toMat(h);
  ASSERT_EQ(viaCommand.size(), viaFilter.size());
  EXPECT_LT(cv::norm(viaCommand, viaFilter, cv::NORM_INF), 1e-5);

  const CliRun relief = sketchbench("filter vtkSbReliefMesh -i " + dir.file("h.vti") + " -o " + dir.file("relief.obj"), dir);
  ASSERT_EQ(relief.status, 0) << relief.err;
  const sb::TriMesh m = sb::readMesh(dir.file("relief.obj"));
  // Only the masked disc is meshed: fewer vertices than the 48 x 48 grid.
  EXPECT_GT(m.vertexCount(), 100);
  EXPECT_LT(m.vertexCount(), 48 * 48);

  // A float height map cannot be a PNG: refused before the run, nothing written.
  const CliRun png = sketchbench("filter vtkSbShapeFromShading -i " + image + " -o " + dir.file("h.obj"), dir);
  EXPECT_EQ(png.status, 2);
  EXPECT_NE(png.err.find("vtkImageData is written as vti, png, tif"), std::string::npos) << png.err;
  EXPECT_FALSE(fs::exists(dir.file("h.obj")));
}

TEST(CliFilter, CorrespondenceThenLaplacianEditingFromASession) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  ASSERT_EQ(sketchbench("session synth --template " + cgal("man.off") + " --view 0,0 --out " + dir.file("s.json"), dir).status, 0);
  const CliRun none = sketchbench("filter vtkSbContourCorrespondence -i " + cgal("man.off") + " -o " + dir.file("h.vtp"), dir);
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("give --session FILE"), std::string::npos) << none.err;

  const CliRun corr = sketchbench("filter vtkSbContourCorrespondence -i " + cgal("man.off") + " --session " + dir.file("s.json") +
                                      " -o " + dir.file("h.vtp"),
                                  dir);
  ASSERT_EQ(corr.status, 0) << corr.err;
  EXPECT_GT(json::parse(corr.out)["outputs"][0]["points"].get<int>(), 0);
  const CliRun lme = sketchbench("filter vtkSbLaplacianDeform -i " + cgal("man.off") + " -i " + dir.file("h.vtp") + " -o " +
                                     dir.file("lme.obj"),
                                 dir);
  ASSERT_EQ(lme.status, 0) << lme.err;
  const sb::TriMesh before = sb::readMesh(cgal("man.off")), after = sb::readMesh(dir.file("lme.obj"));
  ASSERT_EQ(after.vertexCount(), before.vertexCount());
  ASSERT_EQ(after.faceCount(), before.faceCount());
  const double moved = (after.V - before.V).rowwise().norm().maxCoeff();
  EXPECT_GT(moved, 1e-4) << "the handles moved nothing";
  EXPECT_GT(json::parse(lme.out)["outputs"][0]["field_data"]["region_vertices"].get<double>(), 0);

  const CliRun extra = sketchbench("filter vtkSbMeshClean -i " + cgal("man.off") + " --session " + dir.file("s.json") + " -o " +
                                       dir.file("c.vtp"),
                                   dir);
  EXPECT_EQ(extra.status, 2);
  EXPECT_NE(extra.err.find("reads no session"), std::string::npos) << extra.err;
}

TEST(CliFilter, PortsAndPropertiesAreCheckedBeforeAnyWork) {
  sb::test::TempDir dir;
  const std::string obj = dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const CliRun twoIn = sketchbench("filter vtkSbMeshClean -i " + obj + " -i " + obj + " -o " + dir.file("c.vtp"), dir);
  EXPECT_EQ(twoIn.status, 2);
  EXPECT_NE(twoIn.err.find("takes 1 --input file(s), 2 were given"), std::string::npos) << twoIn.err;
  const CliRun noIn = sketchbench("filter vtkSbLaplacianDeform -i " + obj + " -o " + dir.file("d.obj"), dir);
  EXPECT_EQ(noIn.status, 2);
  EXPECT_NE(noIn.err.find("needs an --input for port 1 (vtkPolyData)"), std::string::npos) << noIn.err;
  const CliRun badName = sketchbench("filter vtkSbMeshClean -i " + obj + " --set Tolerance=1 -o " + dir.file("c.vtp"), dir);
  EXPECT_EQ(badName.status, 2);
  EXPECT_NE(badName.err.find("unknown property 'Tolerance' (known: MergeTolerance"), std::string::npos) << badName.err;
  const CliRun badValue = sketchbench("filter vtkSbOccludingContours -i " + obj + " --set BandThreshold=2 -o " + dir.file("l.vtp"), dir);
  EXPECT_EQ(badValue.status, 2);
  EXPECT_NE(badValue.err.find("BandThreshold"), std::string::npos) << badValue.err;
  const CliRun noEq = sketchbench("filter vtkSbMeshClean -i " + obj + " --set MergeTolerance -o " + dir.file("c.vtp"), dir);
  EXPECT_EQ(noEq.status, 2);
  const CliRun outs = sketchbench("filter vtkSbMeshClean -i " + obj + " -o " + dir.file("a.vtp") + " -o " + dir.file("b.vtp"), dir);
  EXPECT_EQ(outs.status, 2);
  EXPECT_NE(outs.err.find("has 1 output port(s)"), std::string::npos) << outs.err;
  const CliRun unknown = sketchbench("filter vtkSbNope -o " + dir.file("a.vtp"), dir);
  EXPECT_EQ(unknown.status, 2);
  // A source filter (no input ports) takes only properties.
  const CliRun ell = sketchbench("filter vtkSbEllipsoid --set A=2 -o " + dir.file("e.off"), dir);
  ASSERT_EQ(ell.status, 0) << ell.err;
  EXPECT_GT(sb::readMesh(dir.file("e.off")).vertexCount(), 10);
}

// One command per class of failure, each failing for its own reason: the
// status names the class (docs/cli.md), through the filters too.
TEST(CliFilter, ExitStatusNamesTheClassOfTheFailure) {
  sb::test::TempDir dir;
  const std::string obj = dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(sketchbench("filter vtkSbMeshClean -i " + obj + " --set MergeTolerance=-1 -o " + dir.file("c.vtp"), dir).status, 2);
  EXPECT_EQ(sketchbench("filter vtkSbMeshClean -i " + dir.file("absent.obj") + " -o " + dir.file("c.vtp"), dir).status, 3);
  EXPECT_EQ(sketchbench("filter vtkSbMeshClean -i " + dir.write("bad.obj", "v 0 0\nf 1 2 3\n") + " -o " + dir.file("c.vtp"), dir).status, 4);
  EXPECT_EQ(sketchbench("filter vtkSbReliefMesh -i " + dir.write("bad.vti", "<VTKFile type=\"PolyData\">") + " -o " + dir.file("r.obj"), dir)
                .status,
            4);

  // Lines are no surface: the filter's InvalidMesh comes through updateOrThrow as 5.
  vtkNew<vtkPolyData> lines;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(1, 0, 0);
  lines->SetPoints(pts);
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[2] = {0, 1};
  cells->InsertNextCell(2, ids);
  lines->SetLines(cells);
  sb::writePolyDataFile(lines, dir.file("lines.vtp"));
  const CliRun mesh = sketchbench("filter vtkSbMeshClean -i " + dir.file("lines.vtp") + " -o " + dir.file("c.vtp"), dir);
  EXPECT_EQ(mesh.status, 5) << mesh.err;
  EXPECT_NE(mesh.err.find("no faces"), std::string::npos) << mesh.err;

  // A box corner given twice is an invalid sketch (box inference, through the filter): 6.
  vtkNew<vtkPolyData> corners;
  vtkNew<vtkPoints> cp;
  vtkNew<vtkIntArray> label;
  label->SetName("corner");
  for (char c : std::string("ABCA")) {
    cp->InsertNextPoint(10.0 * cp->GetNumberOfPoints(), 5, 0);
    label->InsertNextValue(c);
  }
  corners->SetPoints(cp);
  corners->GetPointData()->AddArray(label);
  sb::writePolyDataFile(corners, dir.file("corners.vtp"));
  const CliRun sketch = sketchbench("filter vtkSbBoxInference -i " + dir.file("corners.vtp") + " -o " + dir.file("box.vtp"), dir);
  EXPECT_EQ(sketch.status, 6) << sketch.err;
  EXPECT_NE(sketch.err.find("box corner A is given twice"), std::string::npos) << sketch.err;

  // Rendering without an X display: 8.
  const CliRun display = sketchbench("render " + obj + " --out " + dir.file("r.png"), dir, /*withoutDisplay=*/true);
  EXPECT_EQ(display.status, 8) << display.err;
  // A write into a folder that does not exist: 10, and nothing half-written.
  EXPECT_EQ(sketchbench("filter vtkSbEllipsoid -o " + dir.file("no/such/dir/e.obj"), dir).status, 10);
  // The table is in --help.
  EXPECT_NE(sketchbench("--help", dir).out.find("6 invalid sketch, 7 numerical failure"), std::string::npos);
}

// `sketchbench pipeline run` executes a saved graph headless: every filter
// node's every output written, the same geometry as the same filters run one
// by one with `sketchbench filter`.
TEST(CliPipeline, RunsASavedGraphToTheSameOutputsAsItsFiltersOneByOne) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  ASSERT_EQ(sketchbench("session synth --template " + cgal("man.off") + " --view 0,0 --out " + dir.file("s.json"), dir).status, 0);
  const std::string pipeline = dir.write("p.json", R"({"format": "sketchbench-pipeline", "version": 1, "nodes": [
    {"id": "man", "file": ")" + cgal("man.off") + R"("},
    {"id": "clean", "filter": "vtkSbMeshClean", "inputs": ["man"]},
    {"id": "side", "filter": "vtkSbOccludingContours", "inputs": ["clean"], "properties": {"Azimuth": 90}},
    {"id": "handles", "filter": "vtkSbContourCorrespondence", "inputs": ["clean"], "session": "s.json"},
    {"id": "lme", "filter": "vtkSbLaplacianDeform", "inputs": ["clean", "handles"], "properties": {"RoiRadius": 0.05}}]})");
  const CliRun r = sketchbench("pipeline run " + pipeline + " --out " + dir.file("out") + " --progress json", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["nodes"].size(), 4u);
  std::map<std::string, json> byId;
  for (const auto& n : j["nodes"]) byId[n["id"]] = n;
  EXPECT_EQ(byId["side"]["outputs"].size(), 2u);
  for (const char* f : {"clean.vtp", "side.vtp", "side.1.vtp", "handles.vtp", "lme.vtp"})
    EXPECT_TRUE(fs::exists(dir.file(std::string("out/") + f))) << f;
  // One JSON object per progress update on stderr, ending at 1.
  std::istringstream lines(r.err);
  std::string line, last;
  int updates = 0;
  while (std::getline(lines, line))
    if (!line.empty() && line[0] == '{') {
      const json p = json::parse(line);
      EXPECT_TRUE(p.contains("progress") && p.contains("message")) << line;
      last = line, ++updates;
    }
  EXPECT_EQ(updates, 6);
  EXPECT_EQ(json::parse(last)["progress"], 1.0);

  // The same filters, one by one through files: the same geometry.
  ASSERT_EQ(sketchbench("filter vtkSbMeshClean -i " + cgal("man.off") + " -o " + dir.file("c.vtp"), dir).status, 0);
  ASSERT_EQ(sketchbench("filter vtkSbContourCorrespondence -i " + dir.file("c.vtp") + " --session " + dir.file("s.json") + " -o " +
                            dir.file("h.vtp"),
                        dir)
                .status,
            0);
  const CliRun lme = sketchbench("filter vtkSbLaplacianDeform -i " + dir.file("c.vtp") + " -i " + dir.file("h.vtp") +
                                     " --set RoiRadius=0.05 -o " + dir.file("lme.vtp"),
                                 dir);
  ASSERT_EQ(lme.status, 0) << lme.err;
  EXPECT_EQ(json::parse(lme.out)["outputs"][0]["hash"], byId["lme"]["outputs"][0]["hash"]);
  // The default radius deforms differently: the hash sees properties.
  const CliRun other = sketchbench("filter vtkSbLaplacianDeform -i " + dir.file("c.vtp") + " -i " + dir.file("h.vtp") + " -o " +
                                       dir.file("lme2.vtp"),
                                   dir);
  EXPECT_NE(json::parse(other.out)["outputs"][0]["hash"], byId["lme"]["outputs"][0]["hash"]);

  // `pipeline show` lists the nodes in execution order.
  const CliRun show = sketchbench("pipeline show " + pipeline, dir);
  ASSERT_EQ(show.status, 0) << show.err;
  EXPECT_EQ(json::parse(show.out)["nodes"][0]["id"], "man");
}

TEST(CliPipeline, RunsAProjectsPipelineAndRefusesBrokenGraphsByName) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  sb::Project p;
  p.meshes.push_back({"man", cgal("man.off")});
  sb::ProjectFilter clean;
  clean.id = "clean";
  clean.type = "vtkSbMeshClean";
  clean.inputs = {{{"mesh", 0}}};
  clean.properties = {{"MergeTolerance", "0.01"}};
  p.filters.push_back(clean);
  sb::saveProject(p, dir.file("p.sbproj"));
  const CliRun r = sketchbench("pipeline run " + dir.file("p.sbproj"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["nodes"].size(), 1u);
  EXPECT_LT(j["nodes"][0]["outputs"][0]["points"].get<int>(), 17495); // a 1% merge tolerance merges vertices

  const std::string head = R"({"format": "sketchbench-pipeline", "version": 1, "nodes": [)";
  const CliRun cycle = sketchbench("pipeline run " + dir.write("c.json", head + R"({"id": "a", "filter": "vtkSbMeshClean", "inputs": ["a"]}]})"), dir);
  EXPECT_EQ(cycle.status, 4);
  EXPECT_NE(cycle.err.find("cycle: a -> a"), std::string::npos) << cycle.err;
  const CliRun unknown = sketchbench(
      "pipeline run " + dir.write("u.json", head + R"({"id": "m", "file": ")" + cgal("man.off") + R"("}, {"id": "x", "filter": "vtkSbNope", "inputs": ["m"]}]})"),
      dir);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("node 'x': no filter 'vtkSbNope'"), std::string::npos) << unknown.err;
  EXPECT_EQ(sketchbench("pipeline run " + dir.file("absent.json"), dir).status, 3);
}

// A project's pipeline is a graph, as the workbench's pipeline browser builds
// it: branches from one stage, a source filter, a repeatable input, and a
// bypassed stage that passes its input on. `pipeline run` runs every node.
TEST(CliPipeline, RunsAProjectsGraphWithBranchesSourcesAndABypass) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  sb::Project p;
  p.meshes.push_back({"man", cgal("man.off")});
  const auto node = [](std::string id, std::string type, std::vector<std::vector<sb::PipelineLink>> inputs) {
    sb::ProjectFilter f;
    f.id = std::move(id);
    f.type = std::move(type);
    f.inputs = std::move(inputs);
    return f;
  };
  p.filters = {node("clean", "vtkSbMeshClean", {{{"mesh", 0}}}),
               node("off", "vtkSbMeshClean", {{{"clean", 0}}}),
               node("lines", "vtkSbOccludingContours", {{{"off", 0}}}),
               node("box", "vtkSbBox", {}),
               node("ball", "vtkSbEllipsoid", {}),
               node("both", "vtkSbPrimitiveUnion", {{{"box", 0}, {"ball", 0}}})};
  p.filters[4].properties = {{"CentreX", "0.8"}, {"A", "0.5"}, {"B", "0.5"}, {"C", "0.5"}};
  p.filters[1].enabled = false;
  p.filters[1].properties = {{"MergeTolerance", "0.05"}};
  sb::saveProject(p, dir.file("g.sbproj"));
  const CliRun r = sketchbench("pipeline run " + dir.file("g.sbproj") + " --out " + dir.file("out"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  std::map<std::string, json> byId;
  for (const json& n : j["nodes"]) byId[n["id"].get<std::string>()] = n;
  ASSERT_EQ(byId.size(), 5u) << r.out; // the bypassed "off" does not run
  EXPECT_FALSE(byId.count("off"));
  EXPECT_EQ(byId["clean"]["outputs"][0]["points"].get<int>(), 17495);
  EXPECT_GT(byId["lines"]["outputs"][0]["points"].get<int>(), 0);
  const int box = byId["box"]["outputs"][0]["polygons"].get<int>();
  EXPECT_GT(box, 0);
  // The union of the box and the ball it overlaps holds more faces than the box alone.
  EXPECT_GT(byId["both"]["outputs"][0]["polygons"].get<int>(), box);
  EXPECT_NE(byId["both"]["outputs"][0]["hash"], byId["ball"]["outputs"][0]["hash"]);
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/both.vtp"))) << r.out;
}

// A project's session nodes read the project's own session (its sketch,
// camera and guided contours): the same handles and LME as a pipeline file
// naming the session file; without a sketch camera the node is refused as a
// sketch error naming it.
TEST(CliPipeline, SessionNodesOfAProjectReadTheProjectsSession) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const std::string sessionFile = std::string(SB_SOURCE_DIR) + "/datasets/sessions/man_front_legs.json";
  const sb::Session session = sb::loadSession(sessionFile);
  sb::Project p;
  p.meshes.push_back({"man", cgal("man.off")});
  p.sketch = session.sketch;
  p.sketch.camera = session.camera;
  p.guidedCurves = session.curves;
  sb::ProjectFilter corr, lme;
  corr.id = "handles";
  corr.type = "vtkSbContourCorrespondence";
  corr.inputs = {{{"mesh", 0}}};
  lme.id = "lme";
  lme.type = "vtkSbLaplacianDeform";
  lme.inputs = {{{"mesh", 0}}, {{"handles", 0}}};
  p.filters = {corr, lme};
  sb::saveProject(p, dir.file("t.sbproj"));
  const CliRun fromProject = sketchbench("pipeline run " + dir.file("t.sbproj"), dir);
  ASSERT_EQ(fromProject.status, 0) << fromProject.err;
  const std::string graph = R"({"format": "sketchbench-pipeline", "version": 1, "nodes": [{"id": "mesh", "file": ")" + cgal("man.off") +
                            R"("}, {"id": "handles", "filter": "vtkSbContourCorrespondence", "inputs": ["mesh"], "session": ")" + sessionFile +
                            R"("}, {"id": "lme", "filter": "vtkSbLaplacianDeform", "inputs": ["mesh", "handles"]}]})";
  const CliRun fromFile = sketchbench("pipeline run " + dir.write("g.json", graph), dir);
  ASSERT_EQ(fromFile.status, 0) << fromFile.err;
  const json a = json::parse(fromProject.out), b = json::parse(fromFile.out);
  ASSERT_EQ(a["nodes"].size(), 2u);
  EXPECT_GT(a["nodes"][0]["outputs"][0]["points"].get<int>(), 0); // handles
  EXPECT_EQ(a["nodes"][0]["outputs"][0]["hash"], b["nodes"][0]["outputs"][0]["hash"]);
  EXPECT_EQ(a["nodes"][1]["outputs"][0]["hash"], b["nodes"][1]["outputs"][0]["hash"]);

  p.sketch.camera.reset();
  sb::saveProject(p, dir.file("nocam.sbproj"));
  const CliRun refused = sketchbench("pipeline run " + dir.file("nocam.sbproj"), dir);
  EXPECT_EQ(refused.status, 6) << refused.err;
  EXPECT_NE(refused.err.find("node 'handles': no sketch camera"), std::string::npos) << refused.err;
}

namespace {
// sketchbench started in the background (stdout and stderr to files), so a
// test can signal it while it works.
struct Background {
  pid_t pid = -1;
  std::string errFile;
};

Background startSketchbench(const std::vector<std::string>& args, const sb::test::TempDir& dir) {
  Background b;
  b.errFile = dir.file("bg-stderr.txt");
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, dir.file("bg-stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, b.errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all = {SB_CLI};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (posix_spawn(&b.pid, SB_CLI, &fa, nullptr, argv.data(), environ) != 0) b.pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return b;
}
} // namespace

// Ctrl-C during a long filter: the filter stops (it listens through
// filterProgress), the run exits with status 9 (cancelled) and writes no output.
TEST(CliPipeline, AnInterruptCancelsALongFilterAndWritesNothing) {
  sb::test::TempDir dir;
  const std::string image = shadedSphere(dir);
  const std::string graph = dir.write("g.json", R"({"format": "sketchbench-pipeline", "version": 1, "nodes": [
    {"id": "img", "file": ")" + image + R"("},
    {"id": "sfs", "filter": "vtkSbShapeFromShading", "inputs": ["img"], "properties": {"Iterations": 100000}}]})");
  const std::string out = dir.file("out");
  Background bg = startSketchbench({"pipeline", "run", graph, "--out", out, "--progress", "json"}, dir);
  ASSERT_GT(bg.pid, 0);
  // Wait until the filter reports from inside (at most 60 s: the build may be busy).
  bool working = false;
  for (int i = 0; i < 600 && !working; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    working = sb::readFile(bg.errFile).find("sfs: Yang-Han") != std::string::npos;
  }
  ASSERT_TRUE(working) << sb::readFile(bg.errFile);
  ASSERT_EQ(kill(bg.pid, SIGINT), 0);
  int st = 0;
  ASSERT_EQ(waitpid(bg.pid, &st, 0), bg.pid);
  ASSERT_TRUE(WIFEXITED(st)) << "the interrupt cancels, it does not kill";
  EXPECT_EQ(WEXITSTATUS(st), 9);
  const std::string err = sb::readFile(bg.errFile);
  EXPECT_NE(err.find("cancelled by the user during 'sfs'"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out + "/sfs.vti")) << "a cancelled run writes no output";
}
