#pragma once
// What several subcommands share: JSON output, stderr progress, mesh and
// stroke-file reading.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "algorithms/core/polyline.h"
#include "algorithms/core/progress.h"
#include "algorithms/core/tri_mesh.h"

class vtkDataObject;

namespace sb {
struct Rig;
struct JointPair;
struct SectionResult;
} // namespace sb

namespace sb::cli {

using ojson = nlohmann::ordered_json;

ojson vec(const Eigen::Vector3d& v);
// JSON on stdout, or written atomically to `out`.
void emit(const ojson& j, const std::string& out);
// Ctrl-C (SIGINT) and SIGTERM cancel long work instead of killing the process:
// the first one sets a flag that the ProgressFns below answer with "stop", so
// the work ends with ErrorCode::Cancelled (exit status 9) and writes no
// output; a second one ends the process at once. Making one of these
// ProgressFns arms the handler, so a command without progress keeps the
// default: Ctrl-C ends it.
bool interrupted();
// A ProgressFn that only answers the interrupt (for --progress none).
sb::ProgressFn interruptOnly();

// Progress on stderr: a bar on a terminal, a line per step otherwise.
sb::ProgressFn stderrProgress();

// A mesh argument: a file, cgal:NAME or makehuman:VARIANT[@TRIANGLES] (datasets/template_meshes.h).
std::string meshPath(const std::string& spec);
sb::TriMesh loadTemplate(const std::string& spec, std::optional<sb::Rig>* rig);
// A mesh file's validation report and statistics.
ojson meshInfo(const std::string& path);

// A stroke file: a sketch JSON (all its strokes) or {"points": [[x, y], ...]} (one stroke), view pixels.
std::vector<sb::Polyline2> readStrokesFile(const std::string& path);
sb::Polyline2 readStrokeFile(const std::string& path); // its last stroke

// A pipeline output: its file, type, size (points, polygons, lines or image
// dimensions), geometry hash (pipeline_runner.h) and field data (the figures
// the filter reported: timings, residuals, counts).
ojson dataObjectJson(vtkDataObject* data, const std::string& file);
// Field data arrays by name (a single value as a number, else a list of the first 64 tuples).
ojson fieldDataJson(vtkDataObject* data);
// Progress as one JSON object per update on stderr ({"progress": f, "message": m}), for scripts and CI.
sb::ProgressFn jsonProgress();

ojson jointPairsJson(const std::vector<sb::JointPair>& pairs);
ojson polylineJson(const std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>>& pts);
ojson sectionTablesJson(const sb::SectionResult& r);

} // namespace sb::cli
