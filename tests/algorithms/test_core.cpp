// Core types: errors, timers, progress, cameras, sketches, atomic files.
#include <cmath>
#include <filesystem>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "algorithms/core/camera.h"
#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/progress.h"
#include "algorithms/core/sketch.h"
#include "algorithms/core/timer.h"
#include "algorithms/core/tri_mesh.h"
#include "tests/test_util.h"

using namespace sb;

TEST(TriMesh, BoundingBoxAreaAndNormalsOfUnitCube) {
  const TriMesh cube = test::unitCube();
  const BoundingBox box = boundingBox(cube);
  EXPECT_EQ(box.min, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(box.max, Eigen::Vector3d(1, 1, 1));
  EXPECT_NEAR(box.diagonal(), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(surfaceArea(cube), 6.0, 1e-12);
  // Vertex 6 = (1,1,1): its area-weighted normal points along (1,1,1).
  const Eigen::MatrixX3d n = vertexNormals(cube);
  EXPECT_GT(n.row(6).dot(Eigen::RowVector3d(1, 1, 1).normalized()), 0.9);
  const Eigen::MatrixX3d fn = faceNormals(cube);
  EXPECT_NEAR(fn(0, 2), -1.0, 1e-12); // bottom faces look down
  EXPECT_NEAR(fn(2, 2), 1.0, 1e-12);
}

TEST(TriMesh, FieldsMustMatchVertexCount) {
  TriMesh m = test::unitSquare();
  m.setField("weight", Eigen::VectorXd::Ones(4));
  EXPECT_EQ(m.fields.at("weight").size(), 4);
  EXPECT_THROW(m.setField("bad", Eigen::VectorXd::Ones(3)), Error);
}

TEST(Progress, CancellationThrowsCancelled) {
  int calls = 0;
  ProgressFn stopAtHalf = [&](double f, const std::string&) {
    ++calls;
    return f < 0.5;
  };
  EXPECT_NO_THROW(reportProgress(stopAtHalf, 0.1, "a"));
  try {
    reportProgress(stopAtHalf, 0.6, "b");
    FAIL() << "expected cancellation";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Cancelled);
  }
  EXPECT_EQ(calls, 2);
  EXPECT_NO_THROW(reportProgress({}, 0.9, "no callback"));
}

TEST(Timer, IsMonotonic) {
  Timer t;
  const double a = t.seconds();
  const double b = t.seconds();
  EXPECT_GE(b, a);
  EXPECT_GE(a, 0.0);
}

TEST(Camera, ParseViewSpec) {
  const ViewSpec v = parseViewSpec("30,-15.5");
  EXPECT_DOUBLE_EQ(v.azimuthDeg, 30);
  EXPECT_DOUBLE_EQ(v.elevationDeg, -15.5);
  EXPECT_THROW(parseViewSpec("30"), Error);
  EXPECT_THROW(parseViewSpec("a,b"), Error);
  EXPECT_THROW(parseViewSpec("0,91"), Error);
  EXPECT_THROW(parseViewSpec("0,0,0"), Error);
}

TEST(Camera, FrontViewLooksAlongMinusZAndFillsTheImage) {
  const Camera c = cameraForView({0, 0}, Eigen::Vector3d(0, 0, 0), 1.0, 1000);
  EXPECT_NEAR((c.viewDirection() - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-12);
  // The centre projects to the image centre; a point at +radius along +X lands
  // at 500 + 500/1.05 px (5% margin); +Y goes up, i.e. to smaller row numbers.
  const Eigen::Vector2d centre = c.project({0, 0, 0});
  EXPECT_NEAR(centre.x(), 500, 1e-9);
  EXPECT_NEAR(centre.y(), 500, 1e-9);
  EXPECT_NEAR(c.project({1, 0, 0}).x(), 500 + 500 / 1.05, 1e-9);
  EXPECT_NEAR(c.project({0, 1, 0}).y(), 500 - 500 / 1.05, 1e-9);
}

TEST(Camera, AzimuthNinetyLooksAlongMinusX) {
  const Camera c = cameraForView({90, 0}, Eigen::Vector3d(0, 0, 0), 1.0, 64);
  EXPECT_NEAR((c.viewDirection() - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-12);
  const Camera top = cameraForView({0, 90}, Eigen::Vector3d(0, 0, 0), 1.0, 64);
  EXPECT_NEAR((top.viewDirection() - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(top.up.dot(top.viewDirection()), 0, 1e-12);
}

TEST(Camera, UnprojectInvertsProject) {
  for (bool ortho : {true, false}) {
    Camera c = cameraForView({35, 20}, Eigen::Vector3d(1, 2, 3), 2.0, 800);
    c.orthographic = ortho;
    const Eigen::Vector3d p(1.5, 2.2, 2.1);
    double depth = 0;
    const Eigen::Vector2d px = c.project(p, &depth);
    EXPECT_NEAR((c.unproject(px, depth) - p).norm(), 0, 1e-9) << (ortho ? "ortho" : "perspective");
  }
}

TEST(Camera, JsonRoundTripAndDegenerateRejected) {
  const Camera c = cameraForView({10, 5}, Eigen::Vector3d(0, 1, 0), 3.0, 256);
  const Camera back = cameraFromJson(toJson(c));
  EXPECT_NEAR((back.position - c.position).norm(), 0, 1e-12);
  EXPECT_EQ(back.width, 256);
  nlohmann::json bad = toJson(c);
  bad["up"] = nlohmann::json::array({0, 0, 0});
  EXPECT_THROW(cameraFromJson(bad), Error);
}

TEST(Sketch, StrokeLength) {
  EXPECT_NEAR(test::sampleSketch().strokes[0].length(), 10.0, 1e-12); // two 3-4-5 segments
}

TEST(Sketch, JsonRoundTrip) {
  const Sketch s = test::sampleSketch();
  const Sketch back = sketchFromString(sketchToString(s));
  ASSERT_EQ(back.strokes.size(), 1u);
  EXPECT_TRUE(back.strokes[0] == s.strokes[0]);
  EXPECT_EQ(back.anchors, s.anchors);
  EXPECT_EQ(back.joints, s.joints);
  ASSERT_TRUE(back.camera.has_value());
  EXPECT_EQ(back.camera->width, 1024);
}

TEST(Sketch, RejectsBadInputWithClearErrors) {
  auto expectError = [](const std::string& text, const std::string& needle) {
    try {
      sketchFromString(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError("{not json", "not valid JSON");
  expectError(R"({"format":"other"})", "not a SketchBench sketch");
  expectError(R"({"format":"sketchbench-sketch","version":99,"strokes":[]})", "newer");
  expectError(R"({"format":"sketchbench-sketch","version":1,"strokes":[{"points":[[1,2,0,2.0]]}]})", "pressure");
  expectError(R"({"format":"sketchbench-sketch","version":1,"strokes":[{"points":[[1,2,1],[2,3,0]]}]})", "back in time");
  expectError(R"({"format":"sketchbench-sketch","version":1,"strokes":[{"points":[["x",2]]}]})", "non-finite");
  expectError(R"({"format":"sketchbench-sketch","version":1})", "missing");
}

TEST(FileUtil, AtomicWriteReplacesCompletelyAndLeavesNoTemp) {
  test::TempDir dir;
  const std::string path = dir.file("a.txt");
  atomicWriteFile(path, "first");
  atomicWriteFile(path, "second version");
  EXPECT_EQ(readFile(path), "second version");
  int files = 0;
  for (auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  EXPECT_THROW(atomicWriteFile(dir.file("missing/sub/a.txt"), "x"), Error);
  EXPECT_EQ(readFile(path), "second version");
  EXPECT_THROW(readFile(dir.file("nope.txt")), Error);
  EXPECT_EQ(fileExtension("/x/Y.OFF"), "off");
}
