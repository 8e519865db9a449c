#include "evaluation/distance_cache.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"

namespace fs = std::filesystem;

namespace sb {

namespace {
constexpr char kMagic[8] = {'S', 'B', 'D', 'M', 'A', 'T', '1', '\n'};
constexpr int kFormat = 1; // bump when a descriptor's code changes its distances

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string cachePath(const std::string& key, const std::string& dir) {
  std::ostringstream name;
  name << std::hex << fnv1a(key) << ".sbdist";
  return (fs::path(dir) / name.str()).string();
}

template <typename T> void put(std::string& out, const T& v) { out.append(reinterpret_cast<const char*>(&v), sizeof(T)); }
template <typename T> bool get(const std::string& in, std::size_t& at, T& v) {
  if (in.size() - at < sizeof(T) || at > in.size()) return false;
  std::memcpy(&v, in.data() + at, sizeof(T));
  at += sizeof(T);
  return true;
}
} // namespace

std::string distanceCacheDir() {
  if (const char* env = std::getenv("SKETCHBENCH_CACHE_DIR"); env && *env) return env;
  return (fs::path(SB_SOURCE_DIR) / "datasets" / "cache" / "retrieval").string();
}

std::string distanceCacheKey(const std::string& descriptor, const std::string& params, const std::vector<std::string>& files) {
  std::ostringstream k;
  k << descriptor << '|' << params << "|format " << kFormat;
  for (const std::string& f : files) {
    std::error_code ec;
    const auto size = fs::file_size(f, ec);
    const auto time = fs::last_write_time(f, ec).time_since_epoch().count();
    k << '|' << f << ':' << (ec ? 0 : size) << ':' << (ec ? 0 : time);
  }
  return k.str();
}

std::optional<CachedDistances> loadCachedDistances(const std::string& key, const std::string& dir) {
  const std::string path = cachePath(key, dir);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  std::string in;
  try {
    in = readFile(path);
  } catch (const Error&) {
    return std::nullopt;
  }
  std::size_t at = 0;
  if (in.size() < sizeof(kMagic) || std::memcmp(in.data(), kMagic, sizeof(kMagic)) != 0) return std::nullopt;
  at = sizeof(kMagic);
  std::uint64_t keyLen = 0;
  if (!get(in, at, keyLen) || keyLen > in.size() - at || in.compare(at, keyLen, key) != 0) return std::nullopt;
  at += keyLen;
  std::int64_t rows = 0, cols = 0;
  CachedDistances d;
  if (!get(in, at, rows) || !get(in, at, cols) || !get(in, at, d.msDescriptor) || !get(in, at, d.msQuery)) return std::nullopt;
  if (rows < 0 || cols < 0 || static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) * sizeof(double) != in.size() - at)
    return std::nullopt;
  d.D.resize(rows, cols);
  std::memcpy(d.D.data(), in.data() + at, in.size() - at);
  return d;
}

bool storeCachedDistances(const std::string& key, const CachedDistances& d, const std::string& dir) {
  std::string out(kMagic, sizeof(kMagic));
  put(out, static_cast<std::uint64_t>(key.size()));
  out += key;
  put(out, static_cast<std::int64_t>(d.D.rows()));
  put(out, static_cast<std::int64_t>(d.D.cols()));
  put(out, d.msDescriptor);
  put(out, d.msQuery);
  out.append(reinterpret_cast<const char*>(d.D.data()), static_cast<std::size_t>(d.D.size()) * sizeof(double));
  try {
    fs::create_directories(dir);
    atomicWriteFile(cachePath(key, dir), out);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

} // namespace sb
