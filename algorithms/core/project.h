#pragma once
// The project file: the one model format (ARCHITECTURE.md, Data types).
// JSON, versioned; meshes and images by path relative to the project file.
// In memory every path is absolute; saveProject() writes them relative.
#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/camera.h"
#include "algorithms/core/sketch.h"

namespace sb {

struct ProjectMesh {
  std::string name; // shown in the pipeline browser
  std::string path; // absolute in memory
};

// A filter of the mesh pipeline with its property values as text (PropertyTable::setFromString).
struct ProjectFilter {
  std::string type; // e.g. "vtkSbMeshClean"
  bool enabled = true;
  std::vector<std::pair<std::string, std::string>> properties;
};

struct Project {
  std::string title = "Untitled";
  std::vector<ProjectFilter> filters;
  std::vector<ProjectMesh> meshes;
  Sketch sketch;                // its referenceImage is absolute in memory too
  std::optional<Camera> camera; // the 3D view's camera when saved
};

constexpr int kProjectFormatVersion = 1;

// Serialises with paths relative to `projectDir` (absolute when on another root).
std::string projectToString(const Project& project, const std::string& projectDir);
// Parses and resolves relative paths against `projectDir`. Newer versions are refused.
Project projectFromString(const std::string& text, const std::string& projectDir);

Project loadProject(const std::string& path);
// Atomic (temp file + fsync + rename): a crash never destroys the previous file.
void saveProject(const Project& project, const std::string& path);

} // namespace sb
