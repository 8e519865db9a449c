#include "workbench/project/project.h"

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/json_util.h"

namespace sb {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Inside the project folder: the path relative to it; outside: the absolute
// path (format 2: a file the user chose outside the folder is stored as such,
// so that a relative path never needs to climb out of it).
std::string relativeTo(const std::string& path, const std::string& dir) {
  if (path.empty()) return path;
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(path), fs::absolute(dir), ec);
  if (ec || rel.empty() || *rel.begin() == "..") return fs::absolute(path).lexically_normal().string();
  return rel.generic_string();
}

// A stored path made absolute. Format 2 refuses a relative path that leaves
// the project folder ("../../x", "a/../../x"): only an absolute path, which
// the user chose and can read in the file, may point elsewhere (a
// security rule). Format 1 files, whose writer stored outside files as "../...",
// are migrated: their paths resolve as written.
std::string resolve(const std::string& path, const std::string& dir, int version, const std::string& what) {
  if (path.empty()) return path;
  const fs::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  const fs::path base = fs::absolute(dir).lexically_normal();
  const fs::path full = (base / p).lexically_normal();
  if (version >= 2) {
    const fs::path rel = full.lexically_relative(base);
    if (rel.empty() || *rel.begin() == "..")
      throw Error(ErrorCode::FileFormat, what + " '" + path + "' leaves the project folder (a file outside it is stored by its absolute path)");
  }
  return full.string();
}

json meshToJson(const TriMesh& m) {
  json v = json::array(), f = json::array();
  for (int i = 0; i < m.vertexCount(); ++i) v.push_back({m.V(i, 0), m.V(i, 1), m.V(i, 2)});
  for (int i = 0; i < m.faceCount(); ++i) f.push_back({m.F(i, 0), m.F(i, 1), m.F(i, 2)});
  return {{"vertices", v}, {"faces", f}};
}

// Checked before anything is trusted: counts, finiteness, index ranges.
TriMesh meshFromJson(const json& j, const std::string& what) {
  const json& v = j.at("vertices");
  const json& f = j.at("faces");
  if (!v.is_array() || !f.is_array() || v.size() < 4 || f.size() < 4)
    throw Error(ErrorCode::FileFormat, what + ": needs a vertex and a face array (4 or more each)");
  TriMesh m;
  m.V.resize(static_cast<Eigen::Index>(v.size()), 3);
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double x = v.at(i).at(static_cast<std::size_t>(k)).get<double>();
      if (!std::isfinite(x)) throw Error(ErrorCode::FileFormat, what + ": vertex " + std::to_string(i) + " is not finite");
      m.V(static_cast<Eigen::Index>(i), k) = x;
    }
  for (std::size_t i = 0; i < f.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const long long id = f.at(i).at(static_cast<std::size_t>(k)).get<long long>();
      if (id < 0 || id >= static_cast<long long>(v.size()))
        throw Error(ErrorCode::FileFormat, what + ": face " + std::to_string(i) + " has vertex index " + std::to_string(id) +
                                               " out of range");
      m.F(static_cast<Eigen::Index>(i), k) = static_cast<int>(id);
    }
  return m;
}

} // namespace

std::string projectToString(const Project& project, const std::string& projectDir) {
  json meshes = json::array();
  for (const auto& m : project.meshes) meshes.push_back({{"name", m.name}, {"path", relativeTo(m.path, projectDir)}});
  Sketch sketch = project.sketch;
  sketch.referenceImage = relativeTo(sketch.referenceImage, projectDir);
  json j = {{"format", "sketchbench-project"},
            {"version", kProjectFormatVersion},
            {"title", project.title},
            {"meshes", meshes},
            {"sketch", toJson(sketch)}};
  json filters = json::array();
  for (const auto& f : project.filters) {
    json props = json::object();
    for (const auto& [k, v] : f.properties) props[k] = v;
    json inputs = json::array();
    for (const auto& port : f.inputs) {
      if (port.size() == 1) {
        inputs.push_back(linkText(port[0]));
        continue;
      }
      json many = json::array();
      for (const auto& l : port) many.push_back(linkText(l));
      inputs.push_back(many);
    }
    filters.push_back({{"id", f.id}, {"type", f.type}, {"enabled", f.enabled}, {"visible", f.visible},
                       {"inputs", inputs}, {"properties", props}});
  }
  j["filters"] = filters;
  if (!project.result.empty()) j["result"] = project.result;
  if (!project.autosaveOf.empty()) j["autosave_of"] = fs::absolute(project.autosaveOf).lexically_normal().string();
  if (project.camera) j["camera"] = toJson(*project.camera);
  if (!project.guidedCurves.empty()) j["guided_curves"] = curvesToJson(project.guidedCurves);
  if (!project.jointPairs.empty()) j["joint_pairs"] = jointPairsToJson(project.jointPairs);
  if (!project.boxes.empty()) {
    json boxes = json::array();
    for (const auto& b : project.boxes) {
      json rot = json::array();
      for (int r = 0; r < 3; ++r) rot.push_back({b.rotation(r, 0), b.rotation(r, 1), b.rotation(r, 2)});
      json jb = {{"lengths", {b.lengths.x(), b.lengths.y(), b.lengths.z()}}, {"rotation", rot}, {"origin", {b.origin.x(), b.origin.y()}}};
      if (b.depth != 0) jb["depth"] = b.depth;
      if (b.parent >= 0) jb["parent"] = b.parent;
      if (!b.muscle.empty()) jb["muscle"] = b.muscle;
      if (b.shape.faceCount() > 0) jb["shape"] = meshToJson(b.shape);
      boxes.push_back(jb);
    }
    j["boxes"] = boxes;
  }
  if (!project.primitives.empty()) {
    json prims = json::array();
    const auto vec = [](const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); };
    for (const auto& pr : project.primitives) {
      json jp = {{"type", pr.type}};
      if (pr.type == "cylinder") {
        json c = json::array(), sec = json::array();
        for (const auto& v : pr.controls) c.push_back(vec(v));
        for (const auto& v : pr.sections) sec.push_back(vec(v));
        jp["controls"] = c;
        jp["sections"] = sec;
        jp["subdivisions"] = pr.subdivisions;
      } else {
        jp["centre"] = vec(pr.centre);
        jp["size"] = vec(pr.size);
      }
      prims.push_back(jp);
    }
    j["primitives"] = prims;
  }
  return j.dump(1) + "\n";
}

namespace {
Project projectFromJsonUnchecked(const json& j, const std::string& projectDir) {
  if (!j.is_object() || j.value("format", std::string()) != "sketchbench-project")
    throw Error(ErrorCode::FileFormat, "not a SketchBench project (missing \"format\": \"sketchbench-project\")");
  const int version = j.value("version", 0);
  if (version > kProjectFormatVersion)
    throw Error(ErrorCode::FileFormat, "project format version " + std::to_string(version) +
                                           " is newer than this SketchBench supports (" +
                                           std::to_string(kProjectFormatVersion) + "); update SketchBench to open it");
  if (version < 1) throw Error(ErrorCode::FileFormat, "project format version " + std::to_string(version) + " is unknown");
  try {
    Project p;
    p.title = j.value("title", std::string("Untitled"));
    if (j.contains("autosave_of") && !j["autosave_of"].is_string())
      throw Error(ErrorCode::FileFormat, "autosave_of must be a path (text)");
    p.autosaveOf = j.value("autosave_of", std::string());
    if (!p.autosaveOf.empty() && !fs::path(p.autosaveOf).is_absolute())
      throw Error(ErrorCode::FileFormat, "autosave_of must be an absolute path (got '" + p.autosaveOf + "')");
    for (const auto& m : j.value("meshes", json::array())) {
      ProjectMesh pm;
      pm.path = resolve(m.at("path").get<std::string>(), projectDir, version, "mesh path");
      pm.name = m.value("name", fs::path(pm.path).filename().string());
      p.meshes.push_back(pm);
    }
    for (const auto& f : j.value("filters", json::array())) {
      ProjectFilter pf;
      pf.type = f.at("type").get<std::string>();
      pf.enabled = f.value("enabled", true);
      pf.visible = f.value("visible", true);
      const json props = f.value("properties", json::object());
      for (const auto& [k, v] : props.items()) {
        if (!v.is_string()) throw Error(ErrorCode::FileFormat, "filter " + pf.type + ": property " + k + " must be text");
        pf.properties.emplace_back(k, v.get<std::string>());
      }
      if (f.contains("id")) {
        if (!f["id"].is_string()) throw Error(ErrorCode::FileFormat, "filter " + pf.type + ": id must be text");
        pf.id = f["id"].get<std::string>();
        const std::string where = "filter '" + pf.id + "'";
        if (pf.id.empty() || pf.id == "mesh" || pf.id.find_first_of(":/\\ ") != std::string::npos)
          throw Error(ErrorCode::FileFormat, where + ": an id is not empty, not \"mesh\" and holds no ':', '/', '\\' or spaces");
        for (const json& port : f.value("inputs", json::array())) {
          std::vector<PipelineLink> links;
          if (port.is_array()) {
            for (const json& l : port) {
              if (!l.is_string()) throw Error(ErrorCode::FileFormat, where + ": an input must be \"NODE\" or \"NODE:PORT\"");
              links.push_back(parseLinkText(l.get<std::string>(), where));
            }
          } else if (port.is_string()) {
            links.push_back(parseLinkText(port.get<std::string>(), where));
          } else {
            throw Error(ErrorCode::FileFormat, where + ": an input must be \"NODE\" or \"NODE:PORT\"");
          }
          pf.inputs.push_back(links);
        }
      } else {
        // Written before the graph: the chain, named by type as pipelineOfProject names it.
        pf.id = pf.type;
        for (int k = 2;; ++k) {
          bool taken = false;
          for (const auto& e : p.filters) taken = taken || e.id == pf.id;
          if (!taken) break;
          pf.id = pf.type + "-" + std::to_string(k);
        }
        pf.inputs = {{{p.filters.empty() ? std::string("mesh") : p.filters.back().id, 0}}};
      }
      for (const auto& e : p.filters)
        if (e.id == pf.id) throw Error(ErrorCode::FileFormat, "filter id '" + pf.id + "' is used twice");
      p.filters.push_back(pf);
    }
    // Every link names the mesh or a filter of the project.
    for (const auto& pf : p.filters)
      for (const auto& port : pf.inputs)
        for (const auto& l : port) {
          bool known = l.node == "mesh";
          for (const auto& e : p.filters) known = known || e.id == l.node;
          if (!known) throw Error(ErrorCode::FileFormat, "filter '" + pf.id + "' reads '" + l.node + "', which is neither \"mesh\" nor a filter of the project");
        }
    p.result = j.value("result", std::string());
    if (!p.result.empty()) {
      bool known = false;
      for (const auto& e : p.filters) known = known || e.id == p.result;
      if (!known) throw Error(ErrorCode::FileFormat, "result '" + p.result + "' is not a filter of the project");
    }
    if (j.contains("sketch")) p.sketch = sketchFromJson(j["sketch"]);
    p.sketch.referenceImage = resolve(p.sketch.referenceImage, projectDir, version, "reference image path");
    if (j.contains("camera")) p.camera = cameraFromJson(j["camera"]);
    if (j.contains("guided_curves")) p.guidedCurves = curvesFromJson(j["guided_curves"], p.sketch, "guided_curves");
    if (j.contains("joint_pairs")) p.jointPairs = jointPairsFromJson(j["joint_pairs"]);
    for (const auto& b : j.value("boxes", json::array())) {
      ProjectBox pb;
      for (int k = 0; k < 3; ++k) pb.lengths(k) = b.at("lengths").at(k).get<double>();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) pb.rotation(r, c) = b.at("rotation").at(r).at(c).get<double>();
      for (int k = 0; k < 2; ++k) pb.origin(k) = b.at("origin").at(k).get<double>();
      if (!pb.lengths.allFinite() || !pb.rotation.allFinite() || !pb.origin.allFinite() || !(pb.lengths.minCoeff() > 0))
        throw Error(ErrorCode::FileFormat, "a box has non-finite or non-positive values");
      if (!(pb.rotation.transpose() * pb.rotation).isApprox(Eigen::Matrix3d::Identity(), 1e-6))
        throw Error(ErrorCode::FileFormat, "a box's rotation is not a rotation");
      pb.depth = b.value("depth", 0.0);
      pb.parent = b.value("parent", -1);
      pb.muscle = b.value("muscle", std::string());
      const int index = static_cast<int>(p.boxes.size());
      if (!std::isfinite(pb.depth)) throw Error(ErrorCode::FileFormat, "box " + std::to_string(index) + ": non-finite depth");
      if (pb.parent < -1 || pb.parent >= index)
        throw Error(ErrorCode::FileFormat, "box " + std::to_string(index) + ": parent " + std::to_string(pb.parent) +
                                               " is not an earlier box");
      if (b.contains("shape")) pb.shape = meshFromJson(b["shape"], "box " + std::to_string(index) + " shape");
      p.boxes.push_back(pb);
    }
    const auto vec = [](const json& a, const std::string& what) {
      Eigen::Vector3d v;
      for (int k = 0; k < 3; ++k) v(k) = a.at(static_cast<std::size_t>(k)).get<double>();
      if (!v.allFinite()) throw Error(ErrorCode::FileFormat, what + " is not finite");
      return v;
    };
    for (const auto& jp : j.value("primitives", json::array())) {
      PrimitiveSpec pr;
      const std::string what = "primitive " + std::to_string(p.primitives.size());
      pr.type = jp.at("type").get<std::string>();
      if (pr.type == "cylinder") {
        for (const auto& c : jp.at("controls")) pr.controls.push_back(vec(c, what + " control point"));
        for (const auto& c : jp.at("sections")) pr.sections.push_back(vec(c, what + " section"));
        pr.subdivisions = jp.value("subdivisions", 3);
      } else if (pr.type == "ellipsoid" || pr.type == "box") {
        pr.centre = vec(jp.at("centre"), what + " centre");
        pr.size = vec(jp.at("size"), what + " size");
      } else {
        throw Error(ErrorCode::FileFormat, what + ": unknown type '" + pr.type + "' (cylinder, ellipsoid or box)");
      }
      p.primitives.push_back(pr);
    }
    return p;
  } catch (const json::exception& e) {
    throw Error(ErrorCode::FileFormat, std::string("project file has a missing or mistyped field: ") + e.what());
  }
}
} // namespace

Project projectFromString(const std::string& text, const std::string& projectDir) {
  const json j = parseJson(text, "project file");
  try {
    return projectFromJsonUnchecked(j, projectDir);
  } catch (const json::exception& e) { // a field of the wrong type (found by fuzzing: project)
    throw Error(ErrorCode::FileFormat, std::string("project file: unexpected layout: ") + e.what());
  }
}

Project loadProject(const std::string& path) {
  const std::string text = readFile(path);
  try {
    return projectFromString(text, fs::absolute(path).parent_path().string());
  } catch (const Error& e) {
    throw Error(e.code(), path + ": " + e.what());
  }
}

void saveProject(const Project& project, const std::string& path) {
  const std::string dir = fs::absolute(path).parent_path().string();
  atomicWriteFile(path, projectToString(project, dir));
}

} // namespace sb
