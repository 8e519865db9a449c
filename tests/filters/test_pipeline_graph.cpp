// Pipeline graphs (workbench/project/pipeline_graph.h) and their runner
// (workbench/filters/pipeline_runner.h) on small hand-made graphs.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <vtkAlgorithm.h>
#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkTrivialProducer.h>

#include "algorithms/core/file_util.h"
#include "workbench/project/pipeline_graph.h"
#include "workbench/project/project.h"
#include "tests/test_util.h"
#include "workbench/filters/data_io.h"
#include "workbench/filters/filter_registry.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/pipeline_runner.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

using namespace sb;
using sb::test::expectError;

namespace {
std::string graphText(const std::string& nodes) { return R"({"format": "sketchbench-pipeline", "version": 1, "nodes": [)" + nodes + "]}"; }

// A cube with one vertex duplicated at 1e-3 from its twin: a merge tolerance
// of 0.01 (of the diagonal) merges it, 0 keeps it.
std::string nearDuplicateCube(const sb::test::TempDir& dir) {
  TriMesh m = sb::test::unitCube();
  m.V.conservativeResize(9, 3);
  m.V.row(8) = m.V.row(0) + Eigen::RowVector3d(1e-3, 0, 0);
  for (int f = 0; f < m.faceCount(); ++f)
    if (m.F(f, 0) == 0) {
      m.F(f, 0) = 8;
      break;
    }
  writeMesh(m, dir.file("cube.obj"));
  return dir.file("cube.obj");
}
} // namespace

TEST(PipelineGraph, ParsesBranchesPortsAndRepeatableInputsAndRoundTrips) {
  sb::test::TempDir dir;
  const PipelineGraph g = pipelineFromString(graphText(R"(
    {"id": "m", "file": "sub/m.off"},
    {"id": "a", "filter": "vtkSbMeshClean", "inputs": ["m"], "properties": {"MergeTolerance": 0.5, "RemoveNonManifoldFaces": false}},
    {"id": "u", "filter": "vtkSbPrimitiveUnion", "inputs": [["a", "m:0"]]},
    {"id": "c", "filter": "vtkSbOccludingContours", "inputs": ["a"]},
    {"id": "z", "filter": "vtkSbMeshClean", "inputs": ["c:1"], "session": "s.json"})"),
                                             dir.file(""));
  ASSERT_EQ(g.nodes.size(), 5u);
  EXPECT_EQ(g.nodes[0].file, dir.file("sub/m.off"));
  EXPECT_TRUE(g.nodes[0].isSource());
  ASSERT_EQ(g.nodes[2].inputs.size(), 1u);
  ASSERT_EQ(g.nodes[2].inputs[0].size(), 2u);
  EXPECT_EQ(g.nodes[2].inputs[0][1].node, "m");
  EXPECT_EQ(g.nodes[4].inputs[0][0].port, 1);
  EXPECT_EQ(g.node("a").properties.size(), 2u);
  EXPECT_EQ(g.node("a").properties[0].second, "0.5");
  EXPECT_EQ(g.node("a").properties[1].second, "false");
  // Every node after what it reads.
  const std::vector<int> order = g.order();
  std::vector<int> at(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) at[order[i]] = static_cast<int>(i);
  EXPECT_LT(at[0], at[1]);
  EXPECT_LT(at[1], at[2]);
  EXPECT_LT(at[3], at[4]);
  // Saved and read again: the same graph, paths relative to the file.
  const std::string text = pipelineToString(g, dir.file(""));
  EXPECT_NE(text.find("\"sub/m.off\""), std::string::npos) << text;
  const PipelineGraph back = pipelineFromString(text, dir.file(""));
  EXPECT_EQ(pipelineToString(back, dir.file("")), text);
  EXPECT_EQ(back.node("z").session, dir.file("s.json"));
}

TEST(PipelineGraph, RefusesCyclesUnknownNodesAndMalformedNodesByName) {
  expectError(ErrorCode::FileFormat, [] {
    pipelineFromString(graphText(R"({"id": "a", "filter": "vtkSbMeshClean", "inputs": ["b"]},
                                    {"id": "b", "filter": "vtkSbMeshClean", "inputs": ["a"]})"), "/tmp");
  }, "cycle: a -> b -> a");
  expectError(ErrorCode::FileFormat, [] { pipelineFromString(graphText(R"({"id": "a", "filter": "vtkSbMeshClean", "inputs": ["x"]})"), "/tmp"); },
              "reads 'x', which is no node");
  expectError(ErrorCode::FileFormat, [] { pipelineFromString(graphText(R"({"id": "a", "file": "m.off"}, {"id": "a", "file": "n.off"})"), "/tmp"); },
              "node 'a': the id is used twice");
  expectError(ErrorCode::FileFormat, [] { pipelineFromString(graphText(R"({"id": "a", "file": "m.off", "filter": "vtkSbMeshClean"})"), "/tmp"); },
              "either a \"file\" or a \"filter\"");
  expectError(ErrorCode::FileFormat, [] { pipelineFromString(graphText(R"({"id": "a", "filter": "vtkSbMeshClean", "inputs": ["m:x"]})"), "/tmp"); },
              "no port number");
  expectError(ErrorCode::FileFormat, [] { pipelineFromString(R"({"format": "sketchbench-pipeline", "version": 9, "nodes": []})", "/tmp"); },
              "newer SketchBench");
  expectError(ErrorCode::FileFormat, [] { pipelineFromString("{\"nodes\": [", "/tmp", "p.json"); }, "p.json is not valid JSON");
}

TEST(PipelineRunner, RunsABranchedGraphAndChecksEverythingFirst) {
  sb::test::TempDir dir;
  const std::string cube = nearDuplicateCube(dir);
  const std::string nodes = R"({"id": "m", "file": ")" + cube + R"("},
    {"id": "keep", "filter": "vtkSbMeshClean", "inputs": ["m"], "properties": {"MergeTolerance": 0}},
    {"id": "merge", "filter": "vtkSbMeshClean", "inputs": ["m"], "properties": {"MergeTolerance": 0.01}},
    {"id": "again", "filter": "vtkSbMeshClean", "inputs": ["merge"]})";
  PipelineRunner runner(pipelineFromString(graphText(nodes), dir.file("")));
  int reports = 0;
  runner.run([&](double, const std::string&) { return ++reports, true; });
  EXPECT_EQ(reports, 5); // before each of the 4 nodes, and done
  EXPECT_EQ(vtkPolyData::SafeDownCast(runner.output("keep"))->GetNumberOfPoints(), 9);
  EXPECT_EQ(vtkPolyData::SafeDownCast(runner.output("merge"))->GetNumberOfPoints(), 8);
  EXPECT_EQ(geometryHash(runner.output("again")), geometryHash(runner.output("merge")));
  EXPECT_NE(geometryHash(runner.output("keep")), geometryHash(runner.output("merge")));
  expectError(ErrorCode::InvalidArgument, [&] { runner.output("nope"); }, "no node 'nope' (nodes: m, keep, merge, again)");

  // A cancel between nodes stops the run.
  PipelineRunner second(pipelineFromString(graphText(nodes), dir.file("")));
  int calls = 0;
  expectError(ErrorCode::Cancelled, [&] { second.run([&](double, const std::string&) { return ++calls < 3; }); }, "cancelled");
  EXPECT_EQ(calls, 3);

  // Built and checked before anything runs, each error naming its node.
  const auto build = [&](const std::string& extra) { PipelineRunner r(pipelineFromString(graphText(nodes + "," + extra), dir.file(""))); };
  expectError(ErrorCode::InvalidArgument, [&] { build(R"({"id": "x", "filter": "vtkSbNope", "inputs": ["m"]})"); }, "node 'x': no filter 'vtkSbNope'");
  expectError(ErrorCode::InvalidArgument, [&] { build(R"({"id": "x", "filter": "vtkSbMeshClean", "inputs": ["m"], "properties": {"MergeTolerance": -1}})"); },
              "node 'x'");
  expectError(ErrorCode::InvalidArgument, [&] { build(R"({"id": "x", "filter": "vtkSbLaplacianDeform", "inputs": ["m"]})"); },
              "input port 1 (vtkPolyData) is not connected");
  expectError(ErrorCode::InvalidArgument, [&] { build(R"({"id": "x", "filter": "vtkSbMeshClean", "inputs": ["keep:1"]})"); },
              "'keep' has no output port 1");
  expectError(ErrorCode::InvalidArgument, [&] { build(R"({"id": "x", "filter": "vtkSbMeshClean", "inputs": [["m", "keep"]]})"); },
              "takes one connection, 2 are given");
  expectError(ErrorCode::InvalidArgument, [&] { build(R"({"id": "x", "filter": "vtkSbContourCorrespondence", "inputs": ["m"]})"); },
              "give the node a \"session\" file");
  expectError(ErrorCode::FileNotFound, [&] { build(R"({"id": "x", "file": ")" + dir.file("absent.obj") + R"("})"); }, "node 'x'");
}

// A project's graph: its filters under their ids, a disabled filter bypassed
// (what reads it reads its input 0), branches kept, and the mesh node only
// where a filter reads it.
TEST(PipelineRunner, AProjectIsItsMeshThroughItsEnabledFilters) {
  const auto filter = [](std::string id, std::string input, bool enabled = true) {
    ProjectFilter f;
    f.id = std::move(id);
    f.type = "vtkSbMeshClean";
    f.enabled = enabled;
    if (!input.empty()) f.inputs = {{{input, 0}}};
    return f;
  };
  Project p;
  p.filters = {filter("a", "mesh")};
  expectError(ErrorCode::InvalidArgument, [&] { pipelineOfProject(p); }, "no mesh");
  p.meshes.push_back({"man", "/data/man.off"});
  p.filters = {filter("a", "mesh"), filter("b", "a", false), filter("c", "b"), filter("d", "a")};
  p.filters[0].properties = {{"MergeTolerance", "0.01"}};
  const PipelineGraph g = pipelineOfProject(p);
  ASSERT_EQ(g.nodes.size(), 4u);
  EXPECT_EQ(g.nodes[0].file, "/data/man.off");
  EXPECT_EQ(g.nodes[1].id, "a");
  EXPECT_EQ(g.nodes[1].properties[0].second, "0.01");
  EXPECT_EQ(g.nodes[2].id, "c");
  EXPECT_EQ(g.nodes[2].inputs[0][0].node, "a"); // through the disabled b
  EXPECT_EQ(g.nodes[3].inputs[0][0].node, "a"); // a branch
  // A source filter alone needs no mesh.
  Project sources;
  ProjectFilter box;
  box.id = "box";
  box.type = "vtkSbBox";
  sources.filters = {box};
  const PipelineGraph s = pipelineOfProject(sources);
  ASSERT_EQ(s.nodes.size(), 1u);
  EXPECT_EQ(s.nodes[0].filter, "vtkSbBox");
}

// A long filter reports from inside (filterProgress) and stops within one of
// its steps when the run is cancelled; the same runner then runs again.
TEST(PipelineRunner, ACancelReachesInsideALongFilterAndTheRunnerRecovers) {
  sb::test::TempDir dir;
  cv::Mat shaded(48, 48, CV_8U, cv::Scalar(0));
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const double u = (x - 23.5) / 20, v = (y - 23.5) / 20, r2 = u * u + v * v;
      if (r2 < 1) shaded.at<unsigned char>(y, x) = static_cast<unsigned char>(255 * std::sqrt(1 - r2)); // a sphere lit from the front
    }
  writeImage(dir.file("sphere.png"), shaded);
  const std::string nodes = R"({"id": "img", "file": ")" + dir.file("sphere.png") + R"("},
    {"id": "sfs", "filter": "vtkSbShapeFromShading", "inputs": ["img"], "properties": {"Iterations": 100000}})";
  PipelineRunner runner(pipelineFromString(graphText(nodes), dir.file("")));
  int inside = 0, afterCancel = 0;
  double last = -1;
  bool monotone = true, cancelled = false;
  expectError(ErrorCode::Cancelled, [&] {
    runner.run([&](double f, const std::string& m) {
      if (cancelled) ++afterCancel;
      monotone = monotone && f >= last;
      last = f;
      if (m.find("sfs: Yang-Han") != std::string::npos && ++inside == 3) cancelled = true;
      return !cancelled;
    });
  }, "cancelled by the user during 'sfs'");
  EXPECT_EQ(inside, 3) << "the filter stopped at the step that saw the cancel";
  EXPECT_EQ(afterCancel, 0);
  EXPECT_TRUE(monotone);
  EXPECT_GE(last, 0.5); // the second of two nodes
  EXPECT_LT(last, 0.51);

  propertiesOf(runner.algorithm("sfs")).properties().set("Iterations", 4);
  int steps = 0;
  runner.run([&](double, const std::string& m) { return steps += m.find("Yang-Han") != std::string::npos, true; });
  EXPECT_EQ(steps, 3); // the filter's steps before its last: its 1.0 is the node's end, which run() reports as the next step
  EXPECT_EQ(vtkImageData::SafeDownCast(runner.output("sfs"))->GetNumberOfPoints(), 48 * 48);
}

// One filter updated with a ProgressFn (how the workbench runs a node): the
// filter's own steps reach it with their text, a "stop" aborts the filter
// within a step and is a Cancelled error, and the filter runs again after.
TEST(UpdateWithProgress, ForwardsAFiltersStepsAndCancelsInsideIt) {
  cv::Mat shaded(32, 32, CV_8U, cv::Scalar(0));
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const double u = (x - 15.5) / 14, v = (y - 15.5) / 14, r2 = u * u + v * v;
      if (r2 < 1) shaded.at<unsigned char>(y, x) = static_cast<unsigned char>(255 * std::sqrt(1 - r2));
    }
  sb::test::TempDir dir;
  writeImage(dir.file("s.png"), shaded);
  vtkSmartPointer<vtkAlgorithm> sfs = findFilter("vtkSbShapeFromShading").create();
  vtkNew<vtkTrivialProducer> image;
  image->SetOutput(readDataFile(dir.file("s.png"), "vtkImageData"));
  sfs->SetInputConnection(image->GetOutputPort());
  propertiesOf(sfs).properties().set("Iterations", 100000LL);
  int calls = 0, afterStop = 0;
  bool stopped = false, named = true;
  expectError(ErrorCode::Cancelled, [&] {
    updateWithProgress(sfs, [&](double f, const std::string& m) {
      if (stopped) ++afterStop;
      named = named && m.find("Yang-Han") != std::string::npos && f > 0 && f < 1;
      stopped = ++calls == 5;
      return !stopped;
    }, "sfs");
  }, "cancelled by the user");
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(afterStop, 0); // it stopped within the step that saw the stop
  EXPECT_TRUE(named);
  propertiesOf(sfs).properties().set("Iterations", 3LL);
  int steps = 0;
  updateWithProgress(sfs, [&](double, const std::string&) { return ++steps, true; }, "sfs");
  EXPECT_EQ(steps, 2); // the steps before its last (1.0 is the update's end)
  EXPECT_EQ(vtkImageData::SafeDownCast(sfs->GetOutputDataObject(0))->GetNumberOfPoints(), 32 * 32);
}
