// Replays fuzz inputs through a target without libFuzzer (the normal gcc
// build; ctest fuzz.replay.NAME): sb_fuzz_replay NAME DIR_OR_FILE...
// Every file is run once; a finding aborts (uncaught exception, sanitizer).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_targets.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: sb_fuzz_replay TARGET [DIR|FILE]...\ntargets:");
    for (const auto& n : sb::fuzz::targetNames()) std::fprintf(stderr, " %s", n.c_str());
    std::fprintf(stderr, "\n");
    return 2;
  }
  std::vector<fs::path> files;
  for (int i = 2; i < argc; ++i) {
    const fs::path p(argv[i]);
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else if (fs::is_regular_file(p)) {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  std::size_t accepted = 0;
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const bool ok = sb::fuzz::runTarget(argv[1], reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    accepted += ok;
    std::printf("  %s %s\n", ok ? "accepted" : "refused ", f.filename().c_str());
  }
  std::printf("%s: %zu inputs replayed (%zu accepted, %zu refused cleanly), no finding\n", argv[1], files.size(), accepted, files.size() - accepted);
  return 0;
}
