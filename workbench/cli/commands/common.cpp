#include "workbench/cli/commands/common.h"

#include <csignal>
#include <cstdio>
#include <iostream>
#include <unistd.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/core/session.h"
#include "algorithms/core/sketch.h"
#include "algorithms/skeleton/skeleton.h"
#include "datasets/template_meshes.h"
#include "evaluation/report.h"
#include "workbench/filters/pipeline_runner.h"
#include "workbench/filters/mesh_io.h"

namespace sb::cli {

ojson vec(const Eigen::Vector3d& v) { return ojson::array({v.x(), v.y(), v.z()}); }

namespace {
volatile std::sig_atomic_t interruptFlag = 0;
extern "C" void onInterrupt(int) { interruptFlag = 1; }

// Armed once, by the first ProgressFn that answers it.
void installInterruptHandler() {
  static const bool armed = [] {
    struct sigaction sa {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND; // the second signal takes the default action: the process ends
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    return true;
  }();
  (void)armed;
}
} // namespace

bool interrupted() { return interruptFlag != 0; }

sb::ProgressFn interruptOnly() {
  installInterruptHandler();
  return [](double, const std::string&) { return !interrupted(); };
}

sb::ProgressFn stderrProgress() {
  installInterruptHandler();
  const bool tty = ::isatty(STDERR_FILENO);
  return [tty, last = std::string()](double f, const std::string& msg) mutable {
    if (tty) {
      std::fprintf(stderr, "\r[%3d%%] %-60.60s", static_cast<int>(100 * f), msg.c_str());
      if (f >= 1.0) std::fputc('\n', stderr);
    } else if (msg != last) {
      std::fprintf(stderr, "[%3d%%] %s\n", static_cast<int>(100 * f), msg.c_str());
    }
    last = msg;
    return !interrupted();
  };
}

sb::ProgressFn jsonProgress() {
  installInterruptHandler();
  return [](double f, const std::string& msg) {
    std::fprintf(stderr, "%s\n", ojson({{"progress", f}, {"message", msg}}).dump().c_str());
    std::fflush(stderr);
    return !interrupted();
  };
}

void emit(const ojson& j, const std::string& out) {
  const std::string text = j.dump(2) + "\n";
  if (out.empty()) std::cout << text;
  else sb::atomicWriteFile(out, text);
}

ojson meshInfo(const std::string& path) {
  sb::MeshReadInfo info;
  const sb::TriMesh mesh = sb::readMesh(path, &info);
  const sb::MeshReport r = sb::validateMesh(mesh);
  const sb::BoundingBox box = sb::boundingBox(mesh);
  ojson problems = ojson::array();
  for (const auto& p : r.problems()) problems.push_back(p);
  return {{"file", path},
          {"format", info.format},
          {"bytes", info.bytes},
          {"vertices", r.vertices},
          {"triangles", r.faces},
          {"polygons_triangulated", info.polygonsTriangulated},
          {"bounding_box", {{"min", vec(box.min)}, {"max", vec(box.max)}, {"diagonal", box.diagonal()}}},
          {"surface_area", sb::surfaceArea(mesh)},
          {"manifold", r.manifold()},
          {"closed", r.closed()},
          {"boundary_edges", r.boundaryEdges},
          {"boundary_loops", r.boundaryLoops},
          {"degenerate_faces", r.degenerateFaces},
          {"duplicate_faces", r.duplicateFaces},
          {"non_manifold_edges", r.nonManifoldEdges},
          {"non_manifold_vertices", r.nonManifoldVertices},
          {"isolated_vertices", r.isolatedVertices},
          {"components", r.components},
          {"problems", problems}};
}

std::string meshPath(const std::string& spec) { return sb::templateMeshPath(spec); }
sb::TriMesh loadTemplate(const std::string& spec, std::optional<sb::Rig>* rig) { return sb::loadTemplateMesh(spec, rig); }

std::vector<sb::Polyline2> readStrokesFile(const std::string& path) {
  const nlohmann::json sj = nlohmann::json::parse(sb::readFile(path), nullptr, false);
  if (sj.is_discarded()) throw sb::Error(sb::ErrorCode::FileFormat, path + ": not valid JSON");
  sb::Polyline2 stroke;
  if (sj.is_object() && sj.value("format", std::string()) == "sketchbench-sketch") {
    const sb::Sketch sk = sb::sketchFromJson(sj);
    if (sk.strokes.empty()) throw sb::Error(sb::ErrorCode::InvalidSketch, path + ": the sketch has no strokes");
    std::vector<sb::Polyline2> all;
    for (const auto& st : sk.strokes) all.push_back(sb::strokePolyline(st));
    return all;
  }
  if (!sj.is_object() || !sj.contains("points") || !sj["points"].is_array())
    throw sb::Error(sb::ErrorCode::FileFormat, path + ": expected a sketch or {\"points\": [[x, y], ...]}");
  for (const auto& q : sj["points"]) {
    if (!q.is_array() || q.size() < 2 || !q[0].is_number() || !q[1].is_number())
      throw sb::Error(sb::ErrorCode::FileFormat, path + ": a point is not [x, y]");
    stroke.points.emplace_back(q[0].get<double>(), q[1].get<double>());
  }
  return {stroke};
}

sb::Polyline2 readStrokeFile(const std::string& path) { return readStrokesFile(path).back(); }

ojson jointPairsJson(const std::vector<sb::JointPair>& pairs) {
  ojson out = ojson::array();
  for (const auto& p : pairs) out.push_back({{"template", p.templateJoint}, {"sketch", p.sketchJoint}});
  return out;
}

ojson polylineJson(const std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>>& pts) {
  ojson a = ojson::array();
  for (const auto& p : pts) a.push_back(vec(p));
  return a;
}

ojson sectionTablesJson(const sb::SectionResult& r) {
  ojson tables = ojson::object();
  for (const auto& t : r.tables) tables[t.name] = ojson::parse(t.toJsonText());
  return tables;
}

ojson fieldDataJson(vtkDataObject* data) {
  ojson j = ojson::object();
  vtkFieldData* fd = data->GetFieldData();
  for (int a = 0; fd && a < fd->GetNumberOfArrays(); ++a) {
    vtkDataArray* arr = fd->GetArray(a);
    if (!arr || !arr->GetName()) continue;
    ojson values = ojson::array();
    for (vtkIdType t = 0; t < arr->GetNumberOfTuples() && t < 64; ++t)
      for (int c = 0; c < arr->GetNumberOfComponents(); ++c) values.push_back(arr->GetComponent(t, c));
    j[arr->GetName()] = values.size() == 1 ? values[0] : values;
  }
  return j;
}

ojson dataObjectJson(vtkDataObject* data, const std::string& file) {
  ojson j = {{"file", file}, {"type", data->GetClassName()}};
  if (auto* pd = vtkPolyData::SafeDownCast(data)) {
    j["points"] = pd->GetNumberOfPoints();
    j["polygons"] = pd->GetNumberOfPolys();
    j["lines"] = pd->GetNumberOfLines();
  } else if (auto* im = vtkImageData::SafeDownCast(data)) {
    int dims[3];
    im->GetDimensions(dims);
    j["dimensions"] = {dims[0], dims[1], dims[2]};
  }
  j["hash"] = sb::geometryHash(data);
  j["field_data"] = fieldDataJson(data);
  return j;
}


} // namespace sb::cli
