// The project file (workbench/project/project.h): round trips with relative
// paths, the pipeline graph's old and new forms, paths that may not leave the
// project folder, autosaves, corrupt and newer files refused by name, and
// every stored kind of modelling input.
#include <cmath>
#include <filesystem>
#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "algorithms/core/camera.h"
#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/progress.h"
#include "algorithms/core/sketch.h"
#include "algorithms/core/timer.h"
#include "algorithms/core/tri_mesh.h"
#include "tests/test_util.h"
#include "workbench/project/project.h"

using namespace sb;

TEST(Project, SaveLoadRoundTripWithRelativePaths) {
  test::TempDir dir;
  Project p;
  p.title = "t";
  p.meshes.push_back({"cube", dir.file("meshes/cube.obj")});
  p.sketch = test::sampleSketch();
  p.sketch.referenceImage = dir.file("ref.png");
  ProjectFilter clean;
  clean.id = "clean";
  clean.type = "vtkSbMeshClean";
  clean.enabled = false;
  clean.inputs = {{{"mesh", 0}}};
  clean.properties = {{"MergeTolerance", "0.01"}};
  ProjectFilter union_;
  union_.id = "union";
  union_.type = "vtkSbPrimitiveUnion";
  union_.visible = false;
  union_.inputs = {{{"clean", 0}, {"mesh", 0}}};
  p.filters = {clean, union_};
  p.result = "union";
  saveProject(p, dir.file("p.sbproj"));
  const std::string text = readFile(dir.file("p.sbproj"));
  EXPECT_NE(text.find("\"meshes/cube.obj\""), std::string::npos) << "paths are stored relative";
  const Project back = loadProject(dir.file("p.sbproj"));
  EXPECT_EQ(back.title, "t");
  ASSERT_EQ(back.meshes.size(), 1u);
  EXPECT_EQ(std::filesystem::path(back.meshes[0].path), std::filesystem::path(dir.file("meshes/cube.obj")));
  EXPECT_EQ(std::filesystem::path(back.sketch.referenceImage), std::filesystem::path(dir.file("ref.png")));
  ASSERT_EQ(back.filters.size(), 2u);
  EXPECT_EQ(back.filters[0].id, "clean");
  EXPECT_FALSE(back.filters[0].enabled);
  EXPECT_TRUE(back.filters[0].visible);
  EXPECT_EQ(back.filters[0].properties[0].second, "0.01");
  ASSERT_EQ(back.filters[1].inputs.size(), 1u); // one repeatable port with two links
  EXPECT_EQ(back.filters[1].inputs[0], (std::vector<PipelineLink>{{"clean", 0}, {"mesh", 0}}));
  EXPECT_FALSE(back.filters[1].visible);
  EXPECT_EQ(back.result, "union");
  EXPECT_EQ(back.sketch.strokes.size(), 1u);
}

// Project files written before the pipeline graph list their filters as a
// chain without ids or inputs: each reads the one before it, the first the
// mesh, named by type as `pipeline run` names them. Links to nothing, ids used
// twice and a result that is not a filter are refused by name.
TEST(Project, FiltersWithoutIdsAreTheOldChainAndBrokenLinksAreRefused) {
  test::TempDir dir;
  const std::string head = R"({"format": "sketchbench-project", "version": 2, "meshes": [{"name": "m", "path": "m.off"}], )";
  atomicWriteFile(dir.file("old.sbproj"), head + R"("filters": [{"type": "vtkSbMeshClean"}, {"type": "vtkSbMeshClean"}]})");
  const Project old = loadProject(dir.file("old.sbproj"));
  ASSERT_EQ(old.filters.size(), 2u);
  EXPECT_EQ(old.filters[0].id, "vtkSbMeshClean");
  EXPECT_EQ(old.filters[0].inputs, (std::vector<std::vector<PipelineLink>>{{{"mesh", 0}}}));
  EXPECT_EQ(old.filters[1].id, "vtkSbMeshClean-2");
  EXPECT_EQ(old.filters[1].inputs, (std::vector<std::vector<PipelineLink>>{{{"vtkSbMeshClean", 0}}}));
  const auto refused = [&](const std::string& filters, const std::string& needle) {
    atomicWriteFile(dir.file("bad.sbproj"), head + filters + "}");
    test::expectError(ErrorCode::FileFormat, [&] { loadProject(dir.file("bad.sbproj")); }, needle);
  };
  refused(R"("filters": [{"id": "a", "type": "vtkSbMeshClean", "inputs": ["b"]}])", "reads 'b', which is neither");
  refused(R"("filters": [{"id": "a", "type": "vtkSbMeshClean"}, {"id": "a", "type": "vtkSbMeshClean"}])", "'a' is used twice");
  refused(R"("filters": [{"id": "mesh", "type": "vtkSbMeshClean"}])", "not \"mesh\"");
  refused(R"("filters": [{"id": "a", "type": "vtkSbMeshClean", "inputs": ["mesh:x"]}])", "no port number");
  refused(R"("filters": [], "result": "z")", "result 'z' is not a filter");
}

// Security: a relative path in a project file may not leave the
// project folder; a file the user chose outside it is stored by its absolute
// path. Format 1 files (which stored outside files as "../...") are migrated.
TEST(Project, PathsCannotLeaveTheProjectFolder) {
  test::TempDir dir, elsewhere;
  namespace fs = std::filesystem;
  Project p;
  p.meshes.push_back({"outside", elsewhere.file("m.obj")});
  saveProject(p, dir.file("p.sbproj"));
  const std::string text = readFile(dir.file("p.sbproj"));
  EXPECT_NE(text.find(fs::path(elsewhere.file("m.obj")).lexically_normal().string()), std::string::npos) << text;
  EXPECT_EQ(text.find("\"../"), std::string::npos) << "no climbing relative path is written";
  EXPECT_EQ(fs::path(loadProject(dir.file("p.sbproj")).meshes.at(0).path), fs::path(elsewhere.file("m.obj")).lexically_normal());

  const auto project = [](int version, const std::string& mesh, const std::string& image) {
    return R"({"format":"sketchbench-project","version":)" + std::to_string(version) + R"(,"meshes":[{"path":")" + mesh +
           R"("}],"sketch":{"format":"sketchbench-sketch","version":1,"strokes":[],"reference_image":")" + image + R"("}})";
  };
  const auto expectRefused = [&](const std::string& text, const std::string& needle) {
    try {
      projectFromString(text, dir.path().string());
      ADD_FAILURE() << "accepted " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectRefused(project(2, "../evil.obj", ""), "mesh path '../evil.obj' leaves the project folder");
  expectRefused(project(2, "sub/../../evil.obj", ""), "leaves the project folder");
  expectRefused(project(2, "in.obj", "../../etc/ref.png"), "reference image path");
  const Project inside = projectFromString(project(2, "sub/../in.obj", "img/ref.png"), dir.path().string());
  EXPECT_EQ(fs::path(inside.meshes.at(0).path), (fs::path(dir.path()) / "in.obj").lexically_normal());
  EXPECT_EQ(fs::path(inside.sketch.referenceImage), (fs::path(dir.path()) / "img/ref.png").lexically_normal());
  // Format 1: "../" resolves as written, and is saved again as format 2 with the absolute path.
  const std::string old = dir.write("old.sbproj", project(1, "../shared/m.obj", ""));
  const Project migrated = loadProject(old);
  const fs::path expected = (fs::path(dir.path()) / "../shared/m.obj").lexically_normal();
  EXPECT_EQ(fs::path(migrated.meshes.at(0).path), expected);
  saveProject(migrated, old);
  const std::string again = readFile(old);
  EXPECT_NE(again.find("\"version\": " + std::to_string(kProjectFormatVersion)), std::string::npos) << again;
  EXPECT_NE(again.find(expected.string()), std::string::npos) << again;
  EXPECT_EQ(fs::path(loadProject(old).meshes.at(0).path), expected);
}

// An autosave names the project it was taken from (absolute), so recovery
// saves back there; plain projects do not carry the field.
TEST(Project, AutosaveNamesItsProjectByAbsolutePath) {
  test::TempDir dir;
  namespace fs = std::filesystem;
  Project p;
  saveProject(p, dir.file("plain.sbproj"));
  EXPECT_EQ(readFile(dir.file("plain.sbproj")).find("autosave_of"), std::string::npos);
  EXPECT_TRUE(loadProject(dir.file("plain.sbproj")).autosaveOf.empty());
  p.autosaveOf = dir.file("work/../work.sbproj");
  saveProject(p, dir.file("autosave.sbproj"));
  EXPECT_EQ(fs::path(loadProject(dir.file("autosave.sbproj")).autosaveOf), fs::path(dir.file("work.sbproj")).lexically_normal());
  const std::string relative = R"({"format":"sketchbench-project","version":2,"autosave_of":"work.sbproj"})";
  const std::string number = R"({"format":"sketchbench-project","version":2,"autosave_of":3})";
  for (const std::string& text : {relative, number}) {
    try {
      projectFromString(text, dir.file(""));
      ADD_FAILURE() << "accepted " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::FileFormat);
      EXPECT_NE(std::string(e.what()).find("autosave_of"), std::string::npos) << e.what();
    }
  }
}

TEST(Project, CorruptOrNewerFilesAreRefusedByName) {
  test::TempDir dir;
  const std::string bad = dir.write("bad.sbproj", "{\"format\":\"sketchbench-project\",\"version\":");
  try {
    loadProject(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.sbproj"), std::string::npos);
    EXPECT_EQ(e.code(), ErrorCode::FileFormat);
  }
  const std::string newer = dir.write("new.sbproj", R"({"format":"sketchbench-project","version":7})");
  EXPECT_THROW(loadProject(newer), Error);
}

TEST(Project, GuidedCurvesJointPairsAndBoxesRoundTrip) {
  Project p;
  Stroke s;
  s.points = {{{10, 10}, 0, 1}, {{20, 12}, 0.1, 1}, {{30, 15}, 0.2, 1}};
  p.sketch.strokes.push_back(s);
  p.sketch.joints.push_back({"j0", {15, 11}});
  SessionCurve c;
  c.sketchStroke = 0;
  c.guidedContour.points = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 1, 0)};
  c.anchors = {{1, 1}};
  p.guidedCurves.push_back(c);
  p.jointPairs.push_back({"b3:tail", "j0"});
  ProjectBox b;
  b.lengths = Eigen::Vector3d(10, 20, 30);
  b.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  b.origin = Eigen::Vector2d(5, 6);
  p.boxes.push_back(b);
  const Project q = projectFromString(projectToString(p, "/tmp"), "/tmp");
  ASSERT_EQ(q.guidedCurves.size(), 1u);
  EXPECT_EQ(q.guidedCurves[0].anchors, c.anchors);
  EXPECT_EQ(q.guidedCurves[0].guidedContour.points.size(), 3u);
  ASSERT_EQ(q.jointPairs.size(), 1u);
  EXPECT_EQ(q.jointPairs[0].templateJoint, "b3:tail");
  ASSERT_EQ(q.boxes.size(), 1u);
  EXPECT_TRUE(q.boxes[0].rotation.isApprox(b.rotation, 1e-12));
  EXPECT_EQ(q.boxes[0].lengths, b.lengths);
  {
    // A refined part: its connection, muscle and surface come back exactly; a bad one is refused.
    Project r = p;
    ProjectBox child = b;
    child.depth = -7.5;
    child.parent = 0;
    child.muscle = "biceps-2";
    child.shape.V.resize(4, 3);
    child.shape.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1.25;
    child.shape.F.resize(4, 3);
    child.shape.F << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
    r.boxes.push_back(child);
    const Project back = projectFromString(projectToString(r, "/tmp"), "/tmp");
    ASSERT_EQ(back.boxes.size(), 2u);
    EXPECT_EQ(back.boxes[1].parent, 0);
    EXPECT_EQ(back.boxes[1].depth, -7.5);
    EXPECT_EQ(back.boxes[1].muscle, "biceps-2");
    EXPECT_EQ(back.boxes[1].shape.V, child.shape.V);
    EXPECT_EQ(back.boxes[1].shape.F, child.shape.F);
    EXPECT_EQ(back.boxes[0].shape.faceCount(), 0);
    std::string t = projectToString(r, "/tmp");
    std::string badIndex = t;
    badIndex.replace(badIndex.find("\"faces\""), 9, "\"faces\": [[0, 2, 9], [0,1,3],[1,2,3],[0,3,2]], \"old\": ");
    try {
      projectFromString(badIndex, "/tmp");
      ADD_FAILURE() << "an out-of-range face index was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
    }
    Project forward = r;
    forward.boxes[0].parent = 1; // a parent must come earlier (the connections form a tree)
    EXPECT_THROW(projectFromString(projectToString(forward, "/tmp"), "/tmp"), Error);
  }
  // A box whose "rotation" is not one, or a curve naming a missing stroke, is refused.
  std::string text = projectToString(p, "/tmp");
  const auto at = text.find("\"rotation\"");
  ASSERT_NE(at, std::string::npos);
  std::string bad = text;
  bad.replace(bad.find('[', at + 12), 1, "[5.0,");
  EXPECT_THROW(projectFromString(bad, "/tmp"), Error);
  Project noStroke = p;
  noStroke.guidedCurves[0].sketchStroke = 3;
  EXPECT_THROW(projectFromString(projectToString(noStroke, "/tmp"), "/tmp"), Error);
}
