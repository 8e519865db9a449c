#include "algorithms/core/project.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/json_util.h"

namespace sb {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string relativeTo(const std::string& path, const std::string& dir) {
  if (path.empty()) return path;
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(path), fs::absolute(dir), ec);
  return ec || rel.empty() ? fs::absolute(path).string() : rel.generic_string();
}

std::string resolve(const std::string& path, const std::string& dir) {
  if (path.empty()) return path;
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::absolute(fs::path(dir) / p)).lexically_normal().string();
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
    filters.push_back({{"type", f.type}, {"enabled", f.enabled}, {"properties", props}});
  }
  j["filters"] = filters;
  if (project.camera) j["camera"] = toJson(*project.camera);
  return j.dump(1) + "\n";
}

Project projectFromString(const std::string& text, const std::string& projectDir) {
  const json j = parseJson(text, "project file");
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
    for (const auto& m : j.value("meshes", json::array())) {
      ProjectMesh pm;
      pm.path = resolve(m.at("path").get<std::string>(), projectDir);
      pm.name = m.value("name", fs::path(pm.path).filename().string());
      p.meshes.push_back(pm);
    }
    for (const auto& f : j.value("filters", json::array())) {
      ProjectFilter pf;
      pf.type = f.at("type").get<std::string>();
      pf.enabled = f.value("enabled", true);
      const json props = f.value("properties", json::object());
      for (const auto& [k, v] : props.items()) {
        if (!v.is_string()) throw Error(ErrorCode::FileFormat, "filter " + pf.type + ": property " + k + " must be text");
        pf.properties.emplace_back(k, v.get<std::string>());
      }
      p.filters.push_back(pf);
    }
    if (j.contains("sketch")) p.sketch = sketchFromJson(j["sketch"]);
    p.sketch.referenceImage = resolve(p.sketch.referenceImage, projectDir);
    if (j.contains("camera")) p.camera = cameraFromJson(j["camera"]);
    return p;
  } catch (const json::exception& e) {
    throw Error(ErrorCode::FileFormat, std::string("project file has a missing or mistyped field: ") + e.what());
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
