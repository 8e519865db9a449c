#include "datasets/dataset_paths.h"

#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <map>

#include "algorithms/core/error.h"

#ifndef SB_SOURCE_DIR
#error "SB_SOURCE_DIR must be defined by the build"
#endif

namespace sb {

namespace fs = std::filesystem;

std::optional<std::string> datasetsRoot() {
  if (const char* env = std::getenv("SKETCHBENCH_DATASETS"); env && *env) return fs::absolute(env).string();
  const fs::path def = fs::path(SB_SOURCE_DIR) / ".." / "shared" / "datasets";
  std::error_code ec;
  if (fs::is_directory(def, ec)) return fs::canonical(def, ec).string();
  return std::nullopt;
}

DatasetLocation resolveDataset(const std::string& spec) {
  static const std::map<std::string, std::string> folders = {{"mpeg7", "mpeg7-ce-shape1"}, {"kimia99", "kimia99"},
                                                             {"tari", "tari1000"},         {"psb", "psb-dev"},
                                                             {"makehuman", "makehuman-hm08"}};
  DatasetLocation loc;
  const auto colon = spec.find(':');
  std::error_code ec;
  if (colon != std::string::npos) {
    loc.name = spec.substr(0, colon);
    loc.path = fs::absolute(spec.substr(colon + 1)).string();
    if (!fs::is_directory(loc.path, ec))
      throw Error(ErrorCode::FileNotFound, "data set folder not found: " + loc.path + " (from '" + spec + "')");
    return loc;
  }
  loc.name = spec;
  if (spec == "cgal") {
    loc.path = cgalDataDir();
    if (!fs::is_directory(loc.path, ec))
      throw Error(ErrorCode::FileNotFound, "CGAL demo meshes not found in " + loc.path + "; run ./run setup");
    return loc;
  }
  const auto it = folders.find(spec);
  if (it == folders.end())
    throw Error(ErrorCode::InvalidArgument, "unknown data set '" + spec +
                                                "' (short names: mpeg7, kimia99, tari, psb, makehuman, cgal; or NAME:DIR)");
  const auto root = datasetsRoot();
  if (!root)
    throw Error(ErrorCode::FileNotFound, "data set '" + spec + "' needs SKETCHBENCH_DATASETS (no ../shared/datasets here); "
                                         "see README.md, Research datasets, or pass " + spec + ":DIR");
  loc.path = (fs::path(*root) / it->second).string();
  if (!fs::is_directory(loc.path, ec))
    throw Error(ErrorCode::FileNotFound, "data set '" + spec + "' not found at " + loc.path);
  return loc;
}

std::string cgalDataDir() {
  if (const char* env = std::getenv("SKETCHBENCH_CGAL_DATA"); env && *env) return env;
  return (fs::path(SB_SOURCE_DIR) / "datasets" / "cache" / "cgal").string();
}

std::string cgalMesh(const std::string& fileName) {
  const fs::path p = fs::path(cgalDataDir()) / fileName;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw Error(ErrorCode::FileNotFound, "CGAL demo mesh " + p.string() + " not found; run ./run setup (package libcgal-demo)");
  return p.string();
}

std::vector<std::string> cgalDemoMeshes() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const char* name : {"man.off", "homer.off", "mannequin-devil.off", "elephant.off", "bunny00.off", "armadillo.off"})
    if (fs::is_regular_file(fs::path(cgalDataDir()) / name, ec)) out.push_back((fs::path(cgalDataDir()) / name).string());
  return out;
}

std::vector<std::string> listMeshFiles(const std::string& dir, std::size_t limit) {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    std::string ext = it->path().extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl" || ext == ".vtp") out.push_back(it->path().string());
  }
  if (ec) throw Error(ErrorCode::FileNotFound, "cannot list " + dir + ": " + ec.message());
  std::sort(out.begin(), out.end());
  if (out.size() > limit) out.resize(limit);
  return out;
}

std::string defaultProjectPath() { return (fs::path(SB_SOURCE_DIR) / "datasets" / "default" / "default.sbproj").string(); }

} // namespace sb
