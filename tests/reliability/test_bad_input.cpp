// The bad-input catalogue (docs/bad-input.md): one test per
// row, each feeding the class of bad input to the public entry point and
// checking the clear error it must give (or the report that names the defect).
// No row may crash, hang or return NaN silently.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "algorithms/boxes/box_io.h"
#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "workbench/project/project.h"
#include "algorithms/core/session.h"
#include "algorithms/core/sketch.h"
#include "algorithms/deformation/laplacian_editing.h"
#include "algorithms/detail/detail_transfer.h"
#include "algorithms/primitives/primitive_editing.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "tests/test_util.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"

using namespace sb;
using sb::test::expectError;
namespace fs = std::filesystem;

namespace {


std::string write(const test::TempDir& d, const std::string& name, const std::string& bytes) {
  std::ofstream(d.file(name), std::ios::binary) << bytes;
  return d.file(name);
}

TriMesh tetra() {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  m.F.resize(4, 3);
  m.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return m;
}

} // namespace

// --- file level ------------------------------------------------------------

TEST(BadInput, EmptyFilesNameTheFile) {
  test::TempDir d;
  for (const char* name : {"e.obj", "e.ply", "e.off", "e.stl", "e.vtp"}) expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, name, "")); }, name);
  expectError(ErrorCode::FileFormat, [&] { readImage(write(d, "e.png", "")); }, "e.png");
  expectError(ErrorCode::FileFormat, [&] { loadProject(write(d, "e.sbproj", "")); }, "e.sbproj");
  expectError(ErrorCode::FileFormat, [&] { loadBoxCorners(write(d, "e.json", "")); }, "e.json");
}

TEST(BadInput, TruncatedFilesAreCaught) {
  test::TempDir d;
  expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, "t.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n")); }, "t.off");
  expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, "t.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\n"
                                                "property float y\nproperty float z\nend_header\n\x01\x02")); }, "t.ply");
  expectError(ErrorCode::FileFormat, [&] { loadProject(write(d, "t.sbproj", R"({"format": "sketchbench-project", "version": 1, "title": "x)")); }, "t.sbproj");
  // A PNG cut after its signature.
  expectError(ErrorCode::FileFormat, [&] { readImage(write(d, "t.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16))); }, "t.png");
}

TEST(BadInput, BinaryGarbageWithAMeshExtension) {
  test::TempDir d;
  std::string junk(4096, '\0');
  for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>((i * 2654435761u) >> 13);
  for (const char* name : {"g.obj", "g.ply", "g.off", "g.stl"}) {
    try {
      const TriMesh m = readMesh(write(d, name, junk));
      EXPECT_TRUE(m.V.allFinite()) << name; // if a format accepts it, what it returns is still valid
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST(BadInput, WrongExtension) {
  test::TempDir d;
  // A PNG named .obj, an OBJ named .png, an unknown extension.
  expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, "img.obj", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(100, 'x'))); }, "img.obj");
  expectError(ErrorCode::FileFormat, [&] { readImage(write(d, "mesh.png", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")); }, "mesh.png");
  expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, "m.xyz", "v 0 0 0\n")); }, "m.xyz");
}

TEST(BadInput, HugeCountsAreCheckedAgainstTheFileLength) {
  test::TempDir d;
  expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, "h.off", "OFF\n2000000000 2000000000 0\n0 0 0\n")); }, "h.off");
  expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, "h.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                                                "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n")); }, "h.ply");
  std::string stl(80, ' ');
  const std::uint32_t count = 0xFFFFFFF0u; // binary STL claiming 4 billion triangles in a 84-byte file
  stl.append(reinterpret_cast<const char*>(&count), 4);
  expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, "h.stl", stl)); }, "h.stl");
}

// --- mesh level --------------------------------------------------------------

TEST(BadInput, NonFiniteCoordinatesAreRefusedAtLoad) {
  test::TempDir d;
  expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, "n.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")); }, "n.obj");
  expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, "i.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n")); }, "i.obj");
  TriMesh m = tetra();
  m.V(1, 0) = std::nan("");
  EXPECT_EQ(validateMesh(m).nonFiniteVertices, 1);
}

TEST(BadInput, OutOfRangeIndicesAreRefused) {
  test::TempDir d;
  expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, "o.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")); }, "o.obj");
  expectError(ErrorCode::FileFormat, [&] { readMesh(write(d, "z.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")); }, "z.obj"); // OBJ is 1-based
  TriMesh m = tetra();
  m.F(0, 2) = 7;
  EXPECT_EQ(validateMesh(m).outOfRangeFaces, 1);
}

TEST(BadInput, DegenerateDuplicateAndZeroAreaFacesAreReportedAndCleaned) {
  TriMesh m = tetra();
  m.F.conservativeResize(7, 3);
  m.F.row(4) << 0, 2, 1;  // a duplicate
  m.F.row(5) << 0, 0, 1;  // a repeated index
  m.V.conservativeResize(5, 3);
  m.V.row(4) << 0.5, 0, 0; // on the edge 0-1: zero area
  m.F.row(6) << 0, 4, 1;
  const MeshReport r = validateMesh(m);
  EXPECT_EQ(r.duplicateFaces, 1);
  EXPECT_EQ(r.degenerateFaces, 2);
  const CleanResult c = cleanMesh(m);
  EXPECT_TRUE(validateMesh(c.mesh).clean());
  EXPECT_EQ(c.mesh.faceCount(), 4);
}

TEST(BadInput, NonManifoldOpenAndDisconnectedMeshesAreReported) {
  TriMesh m = tetra();
  // A fin: a third face on the edge 0-1, a second component, an open boundary.
  m.V.conservativeResize(8, 3);
  m.V.row(4) << 0.5, -1, 0.3;
  m.V.row(5) << 5, 5, 5;
  m.V.row(6) << 6, 5, 5;
  m.V.row(7) << 5, 6, 5;
  m.F.conservativeResize(6, 3);
  m.F.row(4) << 0, 1, 4;
  m.F.row(5) << 5, 6, 7;
  const MeshReport r = validateMesh(m);
  EXPECT_EQ(r.nonManifoldEdges, 1); // 0-1, in three faces
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.boundaryLoops, 2); // the fin's free edges 1-4-0, and the lone triangle's rim
  EXPECT_FALSE(r.problems().empty());
  // Algorithms that need a closed solid say so.
  TriMesh open = tetra();
  open.F.conservativeResize(3, 3);
  expectError(ErrorCode::InvalidMesh, [&] { joinMeshes(open, tetra()); }, "closed");
}

// --- sketch level --------------------------------------------------------------

TEST(BadInput, EmptyAndOnePointSketches) {
  Polyline2 none, one;
  one.points = {Eigen::Vector2d(3, 4)};
  for (const char* type : {"cylinder", "ellipsoid", "box"}) {
    expectError(ErrorCode::InvalidSketch, [&] { primitiveFromStroke(type, none); }, "at least 2 points");
    expectError(ErrorCode::InvalidSketch, [&] { primitiveFromStroke(type, one); }, "at least 2 points");
  }
  Polyline2 still;
  still.points = {Eigen::Vector2d(3, 4), Eigen::Vector2d(3, 4)};
  expectError(ErrorCode::InvalidSketch, [&] { primitiveFromStroke("cylinder", still); }, "no length");
  expectError(ErrorCode::FileFormat, [&] { sketchFromString(R"({"canvas": [0, 0], "strokes": []})"); }, "sketchbench-sketch"); // not a sketch file
  expectError(ErrorCode::FileFormat, [&] { sketchFromString(R"({"format": "sketchbench-sketch", "version": 1, "canvas": [0, 0], "strokes": []})"); }, "canvas");
  expectError(ErrorCode::FileFormat, [&] { sketchFromString(R"({"format": "sketchbench-sketch", "version": 1, "strokes": [{"points": [[1, 2, 0, 0.5], [1, "x", 1, 0.5]]}]})"); },
              "");
}

TEST(BadInput, SelfIntersectingStrokeGivesANamedRefusalNotABrokenMesh) {
  // A stroke that loops over itself tighter than the cylinder's radius.
  Polyline2 loop;
  for (int k = 0; k <= 60; ++k) {
    const double t = 2.2 * M_PI * k / 60;
    loop.points.emplace_back(100 + 12 * std::cos(t) + 2 * t, 100 + 12 * std::sin(t));
  }
  PrimitiveSpec p = primitiveFromStroke("cylinder", loop, 15, 10);
  expectError(ErrorCode::InvalidMesh, [&] { baseMesh({p}); }, "intersects itself");
}

TEST(BadInput, StrokeOutsideTheViewHitsNothing) {
  // A cut stroke far outside the box's view leaves nothing to cut: refused, not a silent no-op.
  const TriMesh box = boxPrimitive(Eigen::Vector3d(50, -50, 0), Eigen::Vector3d(40, 40, 40));
  Polyline2 away;
  away.points = {Eigen::Vector2d(5000, 5000), Eigen::Vector2d(5000, 5100)};
  expectError(ErrorCode::InvalidSketch, [&] { cutPlaneFromStroke(box, away); }, "");
}

// --- solver level ------------------------------------------------------------------

TEST(BadInput, SolversWithoutHandlesOrWithSingularSystems) {
  expectError(ErrorCode::InvalidArgument, [&] { LaplacianEditor(tetra(), {}); }, "handle");
  // Every vertex in one plane, one point twice: a degenerate solid. One
  // handle at rest pins the system, which solves and gives the mesh back.
  TriMesh flat = tetra();
  flat.V.col(2).setZero();
  flat.V.row(3) = flat.V.row(0);
  LaplacianEditor e(flat, {0});
  const Eigen::MatrixX3d out = e.solve(flat.V.topRows(1));
  ASSERT_TRUE(out.allFinite());
  EXPECT_LT((out - flat.V).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(BadInput, DivergentShapeFromShadingIsNotSilentNaN) {
  cv::Mat z, m;
  sphereHeight(32, 12, z, m);
  const Reflectance R = Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 1));
  SfsParams wild;
  wild.mu = 1e12;
  wild.iterations = 50;
  // A step of 1e12: the descent keeps its heights finite (it never hands back NaN).
  const SfsResult yh = yangHan(renderShading(z, R), m, R, wild);
  EXPECT_TRUE(cv::checkRange(yh.height)) << "a non-finite height came back without an error";
  // A grazing light with a huge Kalman gain: Tsai-Shah stays finite too.
  TsaiShahParams ts;
  ts.W = 1e-300;
  ts.iterations = 30;
  const SfsResult tsr = tsaiShah(renderShading(z, R), m, R, ts);
  EXPECT_TRUE(cv::checkRange(tsr.height));
}

TEST(BadInput, RankDeficientBoxAndDetailInputs) {
  // Corners on one line: no box (the file reads; inference refuses it, see BoxInference tests).
  test::TempDir d;
  const std::string path = write(d, "line.json", R"({"corners": {"F": [0, 0], "G": [10, 0], "E": [20, 0], "B": [30, 0]}})");
  EXPECT_NO_THROW(loadBoxCorners(path));
  // A relief seen edge-on has no heights to sample.
  TriMesh edgeOn = tetra();
  edgeOn.V.col(1).setZero();
  expectError(ErrorCode::InvalidMesh, [&] { ReliefSampler s(edgeOn); }, "edge-on");
}
