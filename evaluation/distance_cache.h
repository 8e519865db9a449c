#pragma once
// A disk cache of retrieval distance matrices ("distance matrices are
// cached per data set and parameters"), so a long run (shape context on
// MPEG-7: about a million matchings) is paid once. The key names the
// descriptor, its parameters, the cache format and every input file with its
// size and modification time; the file stores the key and is only used when
// the key matches exactly (a changed data set or parameter misses the cache).
// Files are written atomically; an unreadable or foreign file is a miss.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sb {

struct CachedDistances {
  Eigen::MatrixXd D;
  double msDescriptor = 0, msQuery = 0; // the timings of the run that filled the cache
};

// $SKETCHBENCH_CACHE_DIR, else <source>/datasets/cache/retrieval.
std::string distanceCacheDir();

// The key of a descriptor's distances over `files` ("name|params|format|file:size:mtime|...").
std::string distanceCacheKey(const std::string& descriptor, const std::string& params, const std::vector<std::string>& files);

std::optional<CachedDistances> loadCachedDistances(const std::string& key, const std::string& dir = distanceCacheDir());
// Best effort: a cache that cannot be written is not an error of the benchmark (returns false).
bool storeCachedDistances(const std::string& key, const CachedDistances& d, const std::string& dir = distanceCacheDir());

} // namespace sb
