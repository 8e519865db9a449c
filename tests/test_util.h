#pragma once
// Small helpers shared by the tests: hand-made meshes whose answers are known,
// temporary folders, and skipping when optional data or a display is absent.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "algorithms/core/camera.h"
#include "algorithms/core/error.h"
#include "algorithms/core/sketch.h"
#include "algorithms/core/tri_mesh.h"

namespace sb::test {

// The call throws sb::Error of class `code` whose message contains `needle`
// (case-sensitive): a bad input is refused with the right class and a message
// that names the problem.
template <class Fn> void expectError(ErrorCode code, Fn&& fn, const std::string& needle) {
  try {
    fn();
    ADD_FAILURE() << "no error; expected " << errorCodeName(code) << " mentioning '" << needle << "'";
  } catch (const Error& e) {
    EXPECT_EQ(errorCodeName(e.code()), std::string(errorCodeName(code))) << "message: " << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << "message: " << e.what();
  }
}

// A small sketch: one stroke of two 3-4-5 segments (length 10), an anchor,
// a joint and a front camera of 1024 px.
inline Sketch sampleSketch() {
  Sketch s;
  Stroke a;
  a.points = {{{10, 20}, 0.0, 0.5}, {{13, 24}, 0.01, 0.7}, {{16, 28}, 0.02, 1.0}};
  s.strokes.push_back(a);
  s.anchors.push_back({"a0", {10, 20}});
  s.joints.push_back({"neck", {100, 50}});
  s.camera = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.0, 1024);
  return s;
}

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

// A UV sphere of radius r: `stacks` bands between the poles (odd: no vertex
// ring on the equator), `slices` around, counter-clockwise seen from outside.
inline TriMesh uvSphere(double r, int stacks, int slices) {
  TriMesh m;
  const int rings = stacks - 1;
  m.V.resize(2 + rings * slices, 3);
  m.V.row(0) << 0, 0, r;
  for (int i = 1; i <= rings; ++i) {
    const double th = M_PI * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double ph = 2 * M_PI * j / slices;
      m.V.row(1 + (i - 1) * slices + j) << r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th);
    }
  }
  const int south = 1 + rings * slices;
  m.V.row(south) << 0, 0, -r;
  std::vector<Eigen::Vector3i> f;
  auto at = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) f.emplace_back(0, at(1, j), at(1, j + 1));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < slices; ++j) {
      f.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      f.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  for (int j = 0; j < slices; ++j) f.emplace_back(south, at(rings, j + 1), at(rings, j));
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i) m.F.row(static_cast<Eigen::Index>(i)) = f[i];
  return m;
}

// A regular n x n grid of unit squares in z = 0 (each split into two triangles).
inline TriMesh grid(int n) {
  TriMesh m;
  m.V.resize((n + 1) * (n + 1), 3);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) m.V.row(y * (n + 1) + x) << x, y, 0;
  m.F.resize(2 * n * n, 3);
  int k = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.F.row(k++) << a, b, c;
      m.F.row(k++) << a, c, d;
    }
  return m;
}

// A unit sphere with a sphere of radius 0.4 in front of its rim (centre
// (0.9, 0, 1.5)): seen along -Z, the small one hides a stretch of the big
// one's outline (tests of visibility, silhouette.h).
inline TriMesh sphereBeforeSphere() {
  const TriMesh big = uvSphere(1.0, 31, 96);
  TriMesh small = uvSphere(0.4, 21, 64);
  for (int v = 0; v < small.vertexCount(); ++v) small.V.row(v) += Eigen::RowVector3d(0.9, 0, 1.5);
  TriMesh both = big;
  both.V.conservativeResize(big.vertexCount() + small.vertexCount(), 3);
  both.V.bottomRows(small.vertexCount()) = small.V;
  both.F.conservativeResize(big.faceCount() + small.faceCount(), 3);
  both.F.bottomRows(small.faceCount()) = small.F.array() + big.vertexCount();
  return both;
}
// Its camera: orthographic along -Z, 512 px, half height 1.6.
inline Camera sphereBeforeSphereCamera() {
  Camera cam;
  cam.position = Eigen::Vector3d(0, 0, 10);
  cam.focalPoint = Eigen::Vector3d::Zero();
  cam.up = Eigen::Vector3d(0, 1, 0);
  cam.parallelScale = 1.6;
  cam.width = cam.height = 512;
  return cam;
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
