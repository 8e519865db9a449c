#pragma once
// Small helpers shared by the tests: hand-made meshes whose answers are known,
// temporary folders, and skipping when optional data or a display is absent.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "algorithms/core/tri_mesh.h"

namespace sb::test {

// A unit cube [0,1]^3: 8 vertices, 12 outward-facing triangles.
inline TriMesh unitCube() {
  TriMesh m;
  m.V.resize(8, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  m.F.resize(12, 3);
  m.F << 0, 2, 1, 0, 3, 2, // z = 0 (normal -z)
      4, 5, 6, 4, 6, 7,    // z = 1
      0, 1, 5, 0, 5, 4,    // y = 0
      3, 6, 2, 3, 7, 6,    // y = 1
      0, 4, 7, 0, 7, 3,    // x = 0
      1, 2, 6, 1, 6, 5;    // x = 1
  return m;
}

// Two triangles sharing an edge: an open square in z = 0 (one boundary loop).
inline TriMesh unitSquare() {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  return m;
}

class TempDir {
public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("sbtest-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
             std::to_string(reinterpret_cast<std::uintptr_t>(this)) + "-" + std::to_string(counter()++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(file(name), std::ios::binary) << content;
    return file(name);
  }
  const std::filesystem::path& path() const { return path_; }

private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  std::filesystem::path path_;
};

} // namespace sb::test

#define SB_REQUIRE_DISPLAY()                                                                 \
  do {                                                                                       \
    const char* d = std::getenv("DISPLAY");                                                  \
    if (!d || !*d) GTEST_SKIP() << "no X display: run under xvfb-run -a (./run test does)"; \
  } while (0)
