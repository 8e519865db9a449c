#include "datasets/rig_cache.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"

namespace fs = std::filesystem;

namespace sb {

namespace {

// FNV-1a over the mesh's coordinates and faces and the parameters.
std::uint64_t meshKey(const TriMesh& mesh, const CurveSkeletonParams& p) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ULL;
  };
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double v = mesh.V(i, k);
      mix(&v, sizeof v);
    }
  for (Eigen::Index i = 0; i < mesh.F.rows(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int f = mesh.F(i, k);
      mix(&f, sizeof f);
    }
  mix(&p.maxBoneLengthRatio, sizeof p.maxBoneLengthRatio);
  mix(&p.pruneLengthRatio, sizeof p.pruneLengthRatio);
  mix(&p.weightIterations, sizeof p.weightIterations);
  return h;
}

nlohmann::json rigToJson(const Rig& rig) {
  nlohmann::json bones = nlohmann::json::array();
  for (const Bone& b : rig.bones)
    bones.push_back({b.name, b.parent, b.head.x(), b.head.y(), b.head.z(), b.tail.x(), b.tail.y(), b.tail.z()});
  std::vector<int> rows, cols;
  std::vector<double> vals;
  for (int r = 0; r < rig.weights.outerSize(); ++r)
    for (SkinWeights::InnerIterator it(rig.weights, r); it; ++it) {
      rows.push_back(r);
      cols.push_back(static_cast<int>(it.col()));
      vals.push_back(it.value());
    }
  return {{"format", "sketchbench-rig"}, {"version", 1}, {"vertices", rig.weights.rows()}, {"bones", bones},
          {"rows", rows}, {"cols", cols}, {"weights", vals}};
}

Rig rigFromJson(const nlohmann::json& j, int vertices) {
  if (j.value("format", std::string()) != "sketchbench-rig" || j.value("version", 0) != 1 || j.at("vertices").get<int>() != vertices)
    throw Error(ErrorCode::FileFormat, "not a rig of this mesh");
  Rig rig;
  for (const auto& b : j.at("bones"))
    rig.bones.push_back({b.at(0).get<std::string>(), b.at(1).get<int>(), {b.at(2).get<double>(), b.at(3).get<double>(), b.at(4).get<double>()},
                         {b.at(5).get<double>(), b.at(6).get<double>(), b.at(7).get<double>()}});
  const auto rows = j.at("rows").get<std::vector<int>>(), cols = j.at("cols").get<std::vector<int>>();
  const auto vals = j.at("weights").get<std::vector<double>>();
  if (rows.size() != cols.size() || rows.size() != vals.size()) throw Error(ErrorCode::FileFormat, "rig weights of unequal lengths");
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i] < 0 || rows[i] >= vertices || cols[i] < 0 || cols[i] >= static_cast<int>(rig.bones.size()))
      throw Error(ErrorCode::FileFormat, "rig weight out of range");
    t.emplace_back(rows[i], cols[i], vals[i]);
  }
  rig.weights.resize(vertices, static_cast<Eigen::Index>(rig.bones.size()));
  rig.weights.setFromTriplets(t.begin(), t.end());
  return rig;
}

} // namespace

std::string rigCacheDir() {
  if (const char* env = std::getenv("SKETCHBENCH_RIG_CACHE"); env && *env) return env;
  return (fs::path(SB_SOURCE_DIR) / "datasets" / "cache" / "rigs").string();
}

Rig cachedCurveSkeletonRig(const TriMesh& mesh, const CurveSkeletonParams& params, bool* fromCache) {
  std::ostringstream name;
  name << std::hex << meshKey(mesh, params) << ".json";
  const fs::path path = fs::path(rigCacheDir()) / name.str();
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    try {
      Rig rig = rigFromJson(nlohmann::json::parse(readFile(path.string())), mesh.vertexCount());
      if (fromCache) *fromCache = true;
      return rig;
    } catch (const std::exception&) {
      // An unreadable or foreign file: rebuilt below.
    }
  }
  Rig rig = curveSkeletonRig(mesh, params);
  if (fromCache) *fromCache = false;
  // The first rig stored wins: a process that built its own at the same time
  // (tests run side by side) takes the stored one, so all of them agree.
  try {
    fs::create_directories(path.parent_path());
    const fs::path temp = path.string() + ".tmp" + std::to_string(::getpid());
    atomicWriteFile(temp.string(), rigToJson(rig).dump());
    std::error_code linkError;
    fs::create_hard_link(temp, path, linkError); // fails when another process stored one first
    fs::remove(temp, ec);
    if (linkError) {
      Rig stored = rigFromJson(nlohmann::json::parse(readFile(path.string())), mesh.vertexCount());
      if (fromCache) *fromCache = true;
      return stored;
    }
  } catch (const std::exception&) {
    // A read-only checkout: the rig is still returned, only not kept.
  }
  return rig;
}

} // namespace sb
