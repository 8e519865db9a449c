#pragma once
// The project file: the one model format (ARCHITECTURE.md, Data types). Its
// types are the workbench's, not the methods': a project holds the methods'
// inputs (sketch, camera, guided curves, joint pairs, boxes, primitives) and
// the pipeline graph, and reads and writes them atomically.
// JSON, versioned; meshes and images by path relative to the project file.
// In memory every path is absolute; saveProject() writes them relative.
#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/camera.h"
#include "workbench/project/pipeline_graph.h"
#include "algorithms/core/session.h"
#include "algorithms/core/sketch.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/primitives/primitive_spec.h"

namespace sb {

struct BoxPart; // algorithms/boxes/box_parts.h

struct ProjectMesh {
  std::string name; // shown in the pipeline browser
  std::string path; // absolute in memory
};

// A filter node of the project's pipeline graph, with its property values as
// text (PropertyTable::setFromString). Its inputs name "mesh" (the project's
// first mesh) or another filter's id, one entry per input port (pipeline_graph.h's
// "NODE" / "NODE:PORT" links); a filter without inputs is a source (e.g. a box).
// Files written before the graph had neither id nor inputs: such a filter reads
// the filter before it in the list (the first one reads "mesh") and is named by
// its type, as pipelineOfProject names it.
struct ProjectFilter {
  std::string id;   // unique in the project; may not be "mesh"
  std::string type; // e.g. "vtkSbMeshClean"
  bool enabled = true; // false: bypassed (its input 0 goes on in its place)
  bool visible = true; // shown in the 3D view
  std::vector<std::vector<PipelineLink>> inputs;
  std::vector<std::pair<std::string, std::string>> properties;
};

// A Sketch-to-Box box (thesis 5.3.1) as stored: view-frame pixels, see algorithms/boxes.
// A part of the boxy character: its box, its connection (parent index, -1
// for none) and, once refined, its muscle's name and surface (embedded in the
// project file, so a save holds everything and stays atomic).
struct ProjectBox {
  Eigen::Vector3d lengths = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double depth = 0;
  int parent = -1;
  std::string muscle;
  TriMesh shape; // empty: the box itself
};


struct Project {
  std::string title = "Untitled";
  std::vector<ProjectFilter> filters;
  // The filter whose output the modelling workflows take as "the mesh" (and
  // File > Export writes); "" = the last enabled filter reading the mesh.
  std::string result;
  std::vector<ProjectMesh> meshes;
  Sketch sketch;                // its referenceImage is absolute in memory too
  std::optional<Camera> camera; // the 3D view's camera when saved
  // Template modelling inputs drawn in the workbench (thesis 3.3.3-3.3.5):
  // guided contours with their anchors, and joint pairs (sketch.joints holds the sketch side).
  std::vector<SessionCurve> guidedCurves;
  std::vector<JointPair> jointPairs;
  std::vector<ProjectBox> boxes; // Sketch-to-Box
  std::vector<PrimitiveSpec> primitives; // the hybrid modeller's base mesh
  // Set in an autosave only: the project file it was taken from (absolute;
  // "" for an untitled project), so that a recovered session saves back there.
  std::string autosaveOf;
};

// 2: paths outside the project folder stored absolute, relative ones may not leave it;
// 1: outside paths stored as "../..." (read and migrated: saved again as 2).
constexpr int kProjectFormatVersion = 2;

// Serialises with paths inside `projectDir` relative to it, others absolute.
std::string projectToString(const Project& project, const std::string& projectDir);
// Parses and resolves relative paths against `projectDir`. Newer versions are
// refused, and (format 2) relative paths that leave `projectDir`.
Project projectFromString(const std::string& text, const std::string& projectDir);

Project loadProject(const std::string& path);
// Atomic (temp file + fsync + rename): a crash never destroys the previous file.
void saveProject(const Project& project, const std::string& path);

// Project file boxes <-> Sketch-to-Box parts (algorithms/boxes/box_parts.h).
std::vector<BoxPart> partsFromProject(const std::vector<ProjectBox>& boxes);
std::vector<ProjectBox> partsToProject(const std::vector<BoxPart>& parts);

} // namespace sb
