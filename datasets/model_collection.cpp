#include "datasets/model_collection.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <random>

#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/sketch.h"
#include "datasets/dataset_paths.h"
#include "datasets/shape_sets.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"

namespace sb {

std::map<std::string, ModelFrame> readModelFrames(const std::string& path) {
  std::map<std::string, ModelFrame> out;
  const nlohmann::json j = nlohmann::json::parse(readFile(path), nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", std::string()) != "sketchbench-frames")
    throw Error(ErrorCode::FileFormat, path + ": not a sketchbench-frames file");
  if (!j.contains("models") || !j["models"].is_object()) throw Error(ErrorCode::FileFormat, path + ": \"models\" must be an object");
  for (const auto& [name, m] : j["models"].items()) {
    try {
      if (!m.is_object() || !m.contains("up") || !m.contains("front") || !m["up"].is_string() || !m["front"].is_string())
        throw Error(ErrorCode::FileFormat, "needs \"up\" and \"front\" axes such as \"+Z\"");
      out[name] = makeModelFrame(parseAxis(m["up"].get<std::string>()), parseAxis(m["front"].get<std::string>()));
    } catch (const Error& e) {
      throw Error(ErrorCode::FileFormat, path + ": model '" + name + "': " + e.what());
    }
  }
  return out;
}

void writeModelFrames(const std::string& path, const std::map<std::string, ModelFrame>& frames, const std::string& about) {
  nlohmann::ordered_json j = {{"format", "sketchbench-frames"}, {"version", 1}, {"about", about}, {"models", nlohmann::ordered_json::object()}};
  for (const auto& [name, f] : frames) j["models"][name] = {{"up", axisName(f.up)}, {"front", axisName(f.front)}};
  atomicWriteFile(path, j.dump(2) + "\n");
}

namespace {
// The frames of a collection's models: the project's file for the CGAL set,
// then a frames.json beside the meshes (model by model, overriding).
void assignFrames(std::vector<ModelSource>& models, const std::string& spec) {
  std::map<std::string, ModelFrame> frames;
  if (spec.rfind("cgal", 0) == 0 || spec.rfind("variants:", 0) == 0)
    frames = readModelFrames((std::filesystem::path(SB_SOURCE_DIR) / "datasets" / "default" / "cgal_frames.json").string());
  std::map<std::string, bool> seenDirs;
  for (const auto& m : models) {
    if (m.file.rfind("variant:", 0) == 0) continue;
    const std::string dir = std::filesystem::path(m.file).parent_path().string();
    if (seenDirs[dir]) continue;
    seenDirs[dir] = true;
    const std::filesystem::path f = std::filesystem::path(dir) / "frames.json";
    if (std::filesystem::is_regular_file(f))
      for (const auto& [name, frame] : readModelFrames(f.string())) frames[name] = frame;
  }
  for (auto& m : models) {
    std::string stem = std::filesystem::path(m.file).stem().string();
    if (m.file.rfind("variant:", 0) == 0) stem = std::filesystem::path(m.file.substr(8, m.file.rfind('#') - 8)).stem().string();
    const auto it = frames.find(stem);
    if (it != frames.end()) m.frame = it->second;
  }
}
} // namespace

ModelFrame modelFrameOfFile(const std::string& file) {
  std::vector<ModelSource> one(1);
  one[0].file = file;
  std::error_code ec;
  const auto dir = std::filesystem::weakly_canonical(std::filesystem::path(file).parent_path(), ec);
  const auto cgalDir = std::filesystem::weakly_canonical(std::filesystem::path(cgalMesh("man.off")).parent_path(), ec);
  assignFrames(one, dir == cgalDir ? "cgal" : "");
  return one[0].frame;
}

std::vector<ModelSource> modelCollection(const std::string& spec, int maxClasses) {
  std::vector<ModelSource> out = modelCollectionUnframed(spec, maxClasses);
  assignFrames(out, spec);
  return out;
}

std::vector<ModelSource> modelCollectionUnframed(const std::string& spec, int maxClasses) {
  if (spec.rfind("variants:", 0) == 0) {
    long long n = 0;
    try {
      std::size_t used = 0;
      n = std::stoll(spec.substr(9), &used);
      if (used != spec.size() - 9) n = -1;
    } catch (const std::exception&) {
      n = -1;
    }
    if (n < 1 || n > 100000000) throw Error(ErrorCode::InvalidArgument, "'" + spec + "': variants:N needs a count N from 1 to 10^8");
    const MeshSet base = loadMeshSet("cgal", maxClasses);
    std::vector<ModelSource> out;
    out.reserve(static_cast<std::size_t>(n));
    for (long long i = 0; i < n; ++i) {
      const std::size_t b = static_cast<std::size_t>(i) % base.files.size();
      const int c = base.classes[b];
      out.push_back({"v" + std::to_string(i), "variant:" + base.files[b] + "#" + std::to_string(i), base.classNames[static_cast<std::size_t>(c)], c, {}});
    }
    return out;
  }
  const MeshSet set = loadMeshSet(spec, maxClasses);
  std::vector<ModelSource> out;
  for (std::size_t i = 0; i < set.files.size(); ++i) {
    const int c = set.classes[i];
    out.push_back({std::filesystem::path(set.files[i]).stem().string(), set.files[i], set.classNames[static_cast<std::size_t>(c)], c, {}});
  }
  return out;
}

TriMesh meshVariant(const TriMesh& base, std::uint64_t seed) {
  if (base.empty()) throw Error(ErrorCode::InvalidMesh, "variant of an empty mesh");
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d stretch(0.8 + 0.45 * u(rng), 0.8 + 0.45 * u(rng), 0.8 + 0.45 * u(rng));
  const double bend = (u(rng) - 0.5) * 2.0 * 20.0 * M_PI / 180.0, turn = (u(rng) - 0.5) * 2.0 * 30.0 * M_PI / 180.0;
  const Eigen::RowVector3d lo = base.V.colwise().minCoeff(), hi = base.V.colwise().maxCoeff();
  const double height = std::max(hi.y() - lo.y(), 1e-12);
  TriMesh m = base;
  m.N.resize(0, 3);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    Eigen::Vector3d p = m.V.row(v).transpose().cwiseProduct(stretch);
    const double a = turn + bend * (base.V(v, 1) - lo.y()) / height; // bent: the turn grows with the height
    const double c = std::cos(a), s = std::sin(a);
    m.V.row(v) = Eigen::RowVector3d(c * p.x() + s * p.z(), p.y(), -s * p.x() + c * p.z());
  }
  return m;
}

MeshLoader fileMeshLoader() {
  // Base meshes of variants are read once per loader (buildIndex calls it under a lock).
  auto bases = std::make_shared<std::map<std::string, TriMesh>>();
  return [bases](const ModelSource& s) {
    if (s.file.rfind("variant:", 0) != 0) return readMesh(s.file);
    const auto hash = s.file.rfind('#');
    if (hash == std::string::npos || hash < 9) throw Error(ErrorCode::InvalidArgument, "not a variant pseudo-path: " + s.file);
    const std::string basePath = s.file.substr(8, hash - 8);
    std::uint64_t seed = 0;
    try {
      seed = std::stoull(s.file.substr(hash + 1));
    } catch (const std::exception&) {
      throw Error(ErrorCode::InvalidArgument, "not a variant pseudo-path: " + s.file);
    }
    auto it = bases->find(basePath);
    if (it == bases->end()) it = bases->emplace(basePath, readMesh(basePath)).first;
    return meshVariant(it->second, seed);
  };
}

cv::Mat queryDrawing(const std::string& path, const IndexParams& params) {
  if (fileExtension(path) == "json") {
    Sketch sketch;
    try {
      sketch = sketchFromString(readFile(path));
    } catch (const Error& e) {
      throw Error(e.code(), path + ": " + e.what());
    }
    return sketchDrawing(sketch, params);
  }
  try {
    return normalizeDrawingImage(readImage(path, ImageReadMode::Gray8), params.views.size, params.lines.fill);
  } catch (const Error& e) {
    throw Error(e.code(), std::string(e.what()).find(path) == std::string::npos ? path + ": " + e.what() : e.what());
  }
}

} // namespace sb
