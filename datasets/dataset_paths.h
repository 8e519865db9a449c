#pragma once
// Where data sets live (ARCHITECTURE.md, Data set specs).
// A spec is NAME:DIR (e.g. "psb:/data/psb") or a short name resolved under
// $SKETCHBENCH_DATASETS (default: ../shared/datasets next to the source tree
// when it exists): mpeg7, kimia99, tari, psb, makehuman. "cgal" is the
// embedded default: Debian's libcgal-demo meshes unpacked by ./run setup.
#include <optional>
#include <string>
#include <vector>

namespace sb {

struct DatasetLocation {
  std::string name; // short name, e.g. "psb"
  std::string path; // absolute folder
};

// The research data root, or nullopt when none is configured or present.
std::optional<std::string> datasetsRoot();

// Resolves a spec; throws sb::Error (FileNotFound) saying where it looked
// and how to point SketchBench at a copy.
DatasetLocation resolveDataset(const std::string& spec);

// The CGAL demo mesh cache ($SKETCHBENCH_CGAL_DATA or <source>/datasets/cache/cgal).
std::string cgalDataDir();
// Path of one CGAL demo mesh, e.g. "man.off"; throws with "run ./run setup" when absent.
std::string cgalMesh(const std::string& fileName);
// The character meshes used as embedded defaults and benchmarks, present ones only.
std::vector<std::string> cgalDemoMeshes();

// Mesh files (obj, off, ply, stl, vtp) under `dir`, recursively, sorted by path; at most `limit`.
std::vector<std::string> listMeshFiles(const std::string& dir, std::size_t limit);

// The embedded default project (datasets/default/default.sbproj).
std::string defaultProjectPath();

} // namespace sb
