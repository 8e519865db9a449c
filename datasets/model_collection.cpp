#include "datasets/model_collection.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <random>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/sketch.h"
#include "datasets/shape_sets.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"

namespace sb {

std::vector<ModelSource> modelCollection(const std::string& spec, int maxClasses) {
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
      out.push_back({"v" + std::to_string(i), "variant:" + base.files[b] + "#" + std::to_string(i), base.classNames[static_cast<std::size_t>(c)], c});
    }
    return out;
  }
  const MeshSet set = loadMeshSet(spec, maxClasses);
  std::vector<ModelSource> out;
  for (std::size_t i = 0; i < set.files.size(); ++i) {
    const int c = set.classes[i];
    out.push_back({std::filesystem::path(set.files[i]).stem().string(), set.files[i], set.classNames[static_cast<std::size_t>(c)], c});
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
