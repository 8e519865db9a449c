// Box inference (thesis 5.3.1): exact on noise-free projections, both Necker
// solutions, hidden corners, the degenerate and underdetermined cases, the
// axis-angle by LM against the log map, the least-squares fit.
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"

using namespace sb;

namespace {
double rotationErrorDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(Eigen::Matrix3d(a.transpose() * b)).angle() * 180.0 / M_PI;
}
Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}
} // namespace

TEST(BoxInference, NoiseFreeBoxesAreRecoveredExactlyWithTheirNeckerAlternative) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> len(20, 120);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    const Eigen::Vector3d L(len(rng), len(rng), len(rng));
    const auto corners = projectBox({256, 256}, R, L);
    const BoxInference b = inferBox(corners);
    EXPECT_EQ(b.status, BoxStatus::Ok);
    EXPECT_LT(rotationErrorDeg(b.answer.rotation, R), 1e-6) << k;
    EXPECT_LT((b.answer.lengths - L).norm(), 1e-9 * L.norm()) << k;
    EXPECT_LT(b.answer.residualPx, 1e-9);
    EXPECT_NEAR(b.answer.rotation.determinant(), 1.0, 1e-12);
    // The Necker reversal: a proper rotation too, projecting onto the mirrored labels exactly.
    EXPECT_NEAR(b.alternative.rotation.determinant(), 1.0, 1e-12);
    EXPECT_LT(b.alternative.residualPx, 1e-9);
    EXPECT_GT(rotationErrorDeg(b.alternative.rotation, R), 1e-3);
    EXPECT_NEAR(b.alternative.lengths.x(), L.y(), 1e-9 * L.norm()); // x and y edges swapped
  }
}

TEST(BoxInference, AHiddenOriginIsRootedAtAnotherCorner) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 0.5).normalized())).toRotationMatrix();
  const Eigen::Vector3d L(60, 40, 90);
  auto corners = projectBox({300, 200}, R, L);
  corners.erase('F');
  const BoxInference b = inferBox(corners);
  EXPECT_NE(b.root, 'F');
  EXPECT_LT(rotationErrorDeg(b.answer.rotation, R), 1e-6);
  EXPECT_LT((b.answer.originPx - Eigen::Vector2d(300, 200)).norm(), 1e-9);
  // Too few corners, or none with its three neighbours: refused with the reason.
  std::map<char, Eigen::Vector2d> three = {{'F', {0, 0}}, {'G', {10, 0}}, {'E', {0, 10}}};
  EXPECT_THROW(inferBox(three), Error);
  std::map<char, Eigen::Vector2d> noRoot = {{'F', {0, 0}}, {'G', {10, 0}}, {'D', {5, 5}}, {'A', {0, 9}}, {'C', {9, 9}}};
  try {
    inferBox(noRoot);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rooted"), std::string::npos) << e.what();
  }
}

TEST(BoxInference, DegenerateUnderdeterminedAndImpossibleSketchesAreReported) {
  // Axis-aligned: the z edge points at the viewer, two faces project to lines.
  try {
    inferBox(projectBox({100, 100}, Eigen::Matrix3d::Identity(), {30, 40, 50}));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("degenerate"), std::string::npos) << e.what();
  }
  // The x edge parallel to the image plane (a turn about x, then about the view axis): underdetermined.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const auto corners = projectBox({200, 200}, R, {50, 30, 40});
  const BoxInference u = inferBox(corners);
  EXPECT_EQ(u.status, BoxStatus::Underdetermined);
  EXPECT_LT(u.answer.residualPx, 1e-9); // the whole family projects onto the sketch
  EXPECT_TRUE((u.answer.rotation.transpose() * u.answer.rotation).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_NEAR(u.answer.rotation.determinant(), 1.0, 1e-12);
  // A "box" whose edges cannot be orthogonal in 3D: three edges 120 degrees apart, stretched.
  std::map<char, Eigen::Vector2d> bad = {{'F', {0, 0}}, {'G', {100, 0}}, {'E', {10, -100}}, {'B', {80, -20}}};
  try {
    inferBox(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not an orthographic box"), std::string::npos) << e.what();
  }
  EXPECT_THROW(inferBox({{'F', {0, 0}}, {'G', {1, 0}}, {'E', {0, 1}}, {'X', {1, 1}}}), Error);
}

TEST(BoxInference, AxisAngleByLevenbergMarquardtMatchesTheLogMap) {
  std::mt19937 rng(3);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    Eigen::Vector3d axis;
    double angle = 0;
    rotationAxisAngle(R, axis, angle);
    EXPECT_TRUE(Eigen::AngleAxisd(angle, axis).toRotationMatrix().isApprox(R, 1e-12));
    const Eigen::Vector3d w = rotationAxisAngleLM(R);
    EXPECT_TRUE(Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix().isApprox(R, 1e-9)) << k;
  }
  // A half turn (the identity start is a saddle there) and the identity.
  const Eigen::Matrix3d half = Eigen::AngleAxisd(M_PI, Eigen::Vector3d(0, 0.6, 0.8)).toRotationMatrix();
  const Eigen::Vector3d w = rotationAxisAngleLM(half);
  EXPECT_NEAR(w.norm(), M_PI, 1e-6);
  Eigen::Vector3d axis;
  double angle = 0;
  rotationAxisAngle(half, axis, angle);
  EXPECT_NEAR(angle, M_PI, 1e-9);
  EXPECT_NEAR(std::abs(axis.dot(Eigen::Vector3d(0, 0.6, 0.8))), 1.0, 1e-9);
  EXPECT_THROW(rotationAxisAngleLM(2.0 * Eigen::Matrix3d::Identity()), Error);
}

TEST(BoxInference, TheLeastSquaresFitUsesEveryVisibleCorner) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.3, 1, 0.2).normalized())).toRotationMatrix();
  const Eigen::Vector3d L(80, 50, 100);
  auto corners = projectBox({256, 256}, R, L);
  corners.erase('D'); // seven visible corners, as sketched
  double closedErr = 0, fitErr = 0;
  for (int t = 0; t < 20; ++t) {
    auto noisy = corners;
    for (auto& [c, p] : noisy) p += Eigen::Vector2d(noise(rng), noise(rng));
    const BoxInference b = inferBox(noisy);
    const BoxSolution f = fitBox(noisy, b.answer);
    closedErr += rotationErrorDeg(b.answer.rotation, R) / 20;
    fitErr += rotationErrorDeg(f.rotation, R) / 20;
    EXPECT_LE(f.residualPx, b.answer.residualPx + 1e-9);
  }
  EXPECT_LT(fitErr, closedErr); // all seven corners beat the four of the closed form
  EXPECT_LT(fitErr, 2.0);
  // Noise-free, the fit stays at the exact box.
  const BoxSolution exact = fitBox(corners, inferBox(corners).answer);
  EXPECT_LT(rotationErrorDeg(exact.rotation, R), 1e-6);
  EXPECT_THROW(fitBox({{'F', {0, 0}}, {'G', {1, 0}}}, BoxSolution{}), Error);
}

TEST(BoxInference, TheBoxMeshIsClosedOutwardAndHasTheBoxVolume) {
  BoxSolution b;
  b.rotation = Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
  b.lengths = Eigen::Vector3d(30, 20, 10);
  b.originPx = Eigen::Vector2d(100, 50);
  const TriMesh m = boxMesh(b);
  const MeshReport r = validateMesh(m);
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
  double volume = 0; // divergence theorem: positive for outward faces
  for (int f = 0; f < m.faceCount(); ++f)
    volume += m.V.row(m.F(f, 0)).dot(m.V.row(m.F(f, 1)).cross(m.V.row(m.F(f, 2)))) / 6.0;
  EXPECT_NEAR(volume, 6000.0, 1e-8);
  // Its corners project onto the box's corners.
  const auto px = projectBox(b.originPx, b.rotation, b.lengths);
  EXPECT_LT((Eigen::Vector2d(m.V(7, 0), -m.V(7, 1)) - px.at('D')).norm(), 1e-9);
}
