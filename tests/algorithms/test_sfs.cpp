// Shape from shading (thesis 4.3.2.1): the reflectance and its derivatives,
// the synthetic ground truth, both solvers on the sphere, the error measures.
#include <random>

#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/sfs/shape_from_shading.h"

using namespace sb;

TEST(Sfs, ReflectanceHasTheConventionsValuesAndAnalyticDerivatives) {
  EXPECT_NEAR(Reflectance(0, 0)(0, 0), 1.0, 1e-15);               // frontal light on a frontal plane
  EXPECT_NEAR(Reflectance(1, 0)(0, 0), 1.0 / std::sqrt(2.0), 1e-15); // 45 degrees
  EXPECT_NEAR(Reflectance(0.4, -0.3)(0.4, -0.3), 1.0, 1e-15);      // the normal along the light
  EXPECT_EQ(Reflectance(1, 0)(-5, 0), 0.0);                        // facing away: clamped
  const Reflectance fromDir = Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 0.9));
  EXPECT_NEAR(fromDir.p0, 1.0 / 3, 1e-15);
  EXPECT_NEAR((fromDir.lightDirection() - Eigen::Vector3d(0.3, 0.2, 0.9).normalized()).norm(), 0.0, 1e-15);
  // Specular: the highlight where the normal is the half vector.
  const Reflectance spec(0.5, 0.2, 0.4, 30);
  EXPECT_NEAR(spec(spec.ph, spec.qh), 0.6 * Reflectance(0.5, 0.2)(spec.ph, spec.qh) + 0.4, 1e-12);
  // Derivatives against central finite differences.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (const Reflectance& R : {Reflectance(0.3, -0.2), Reflectance(-0.6, 0.4, 0.3, 10)}) {
    for (int k = 0; k < 200; ++k) {
      const double p = u(rng), q = u(rng), h = 1e-6;
      double dp = 0, dq = 0;
      const double v = R.eval(p, q, dp, dq);
      if (v < 1e-3) continue; // the clamp's kink
      EXPECT_NEAR(dp, (R(p + h, q) - R(p - h, q)) / (2 * h), 1e-6);
      EXPECT_NEAR(dq, (R(p, q + h) - R(p, q - h)) / (2 * h), 1e-6);
    }
  }
  EXPECT_THROW(Reflectance(0, 0, 1.5), Error);
  EXPECT_THROW(Reflectance::fromLight(Eigen::Vector3d(0, 0, -1)), Error);
}

TEST(Sfs, RenderingAPlaneGivesItsConstantShading) {
  cv::Mat z(16, 16, CV_64F);
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) z.at<double>(i, j) = 0.5 * j; // dz/dx = 0.5: p = -0.5
  const Reflectance R(0.2, 0.1);
  const cv::Mat img = renderShading(z, R);
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) EXPECT_NEAR(img.at<double>(i, j), R(-0.5, 0.0), 1e-12);
}

TEST(Sfs, SyntheticSurfacesHaveTheirShapes) {
  cv::Mat z, m;
  sphereHeight(64, 28, z, m);
  EXPECT_NEAR(z.at<double>(32, 32), std::sqrt(28.0 * 28 - 0.5), 1e-9); // (0.5, 0.5) px from the centre at 31.5
  EXPECT_NEAR(double(cv::countNonZero(m)), M_PI * 28 * 28, 0.02 * M_PI * 28 * 28);
  cv::Mat vz, vm;
  vaseHeight(64, vz, vm);
  EXPECT_GT(cv::countNonZero(vm), 200);
  for (int i = 0; i < 64; ++i) // symmetric about the middle column
    for (int j = 0; j < 64; ++j) EXPECT_NEAR(vz.at<double>(i, j), vz.at<double>(i, 63 - j), 1e-9);
  EXPECT_THROW(sphereHeight(64, 40, z, m), Error);
}

// The scenarios' relief patterns: six pads in two columns of three, a ring with a boss.
TEST(Sfs, PatternReliefsHaveTheirShapes) {
  cv::Mat z, m;
  patternHeight("abdominals", 97, z, m);
  const double top = 0.09 * 97;
  // Pad centres at x = +-0.3, y = -0.5, 0, 0.5 of the [-1, 1] square (pixel (1 + x) 48).
  for (double cx : {-0.3, 0.3})
    for (double cy : {-0.5, 0.0, 0.5}) {
      const int j = static_cast<int>(std::lround((1 + cx) * 48)), i = static_cast<int>(std::lround((1 + cy) * 48));
      EXPECT_GT(z.at<double>(i, j), 0.95 * top) << cx << "," << cy;
      EXPECT_NE(m.at<uchar>(i, j), 0);
    }
  EXPECT_LT(z.at<double>(48, 48), 0.6 * top);                  // the groove down the middle
  EXPECT_LT(z.at<double>(static_cast<int>(std::lround(0.75 * 48)), static_cast<int>(std::lround(0.7 * 48))), 0.6 * top); // and across between the rows
  EXPECT_EQ(cv::countNonZero(m), 97 * 97);                     // the photo is the whole square
  EXPECT_EQ(z.at<double>(0, 0), 0.0);                          // flat ground outside the pads
  for (int i = 0; i < 97; ++i)                                 // symmetric about the middle column
    for (int j = 0; j < 97; ++j) EXPECT_NEAR(z.at<double>(i, j), z.at<double>(i, 96 - j), 1e-9);
  patternHeight("emblem", 97, z, m);
  EXPECT_NEAR(z.at<double>(48, 48), 0.8 * 0.08 * 97, 1e-9);    // the boss
  EXPECT_NEAR(z.at<double>(48, static_cast<int>(std::lround(1.7 * 48))), 0.08 * 97, 0.02 * 97); // the ring at r = 0.7
  EXPECT_LT(z.at<double>(48, static_cast<int>(std::lround(1.45 * 48))), 0.02 * 97); // flat between them
  EXPECT_THROW(patternHeight("dragon", 97, z, m), Error);
  EXPECT_THROW(patternHeight("emblem", 8, z, m), Error);
}

TEST(Sfs, ErrorsVanishForTheTruthUpToScaleAndOffset) {
  cv::Mat z, m;
  sphereHeight(48, 20, z, m);
  cv::Mat scaled = 3.0 * z + 7.0;
  scaled.setTo(0, m == 0);
  const SfsErrors e = sfsErrors(scaled, z, m);
  EXPECT_NEAR(e.scale, 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(e.depthMean, 0.0, 1e-9);
  EXPECT_NEAR(e.gradMean, 0.0, 1e-9);
  EXPECT_NEAR(e.normalDegMean, 0.0, 1e-5);
  const SfsErrors flat = sfsErrors(cv::Mat(48, 48, CV_64F, cv::Scalar(0)), z, m);
  EXPECT_GT(flat.normalDegMean, 20.0); // a flat answer is far from a sphere
}

// The alignment never flips an answer: the sphere upside down (a bowl) is
// aligned with a = 0, so it scores as a flat answer does; the free scale (-1)
// and the error it would give (0) stand beside.
TEST(Sfs, ErrorsDoNotFlipABowlIntoADome) {
  cv::Mat z, m;
  sphereHeight(48, 20, z, m);
  const cv::Mat bowl = -z;
  const SfsErrors e = sfsErrors(bowl, z, m);
  const SfsErrors flat = sfsErrors(cv::Mat(48, 48, CV_64F, cv::Scalar(0)), z, m);
  EXPECT_EQ(e.scale, 0.0);
  EXPECT_NEAR(e.freeScale, -1.0, 1e-9);
  EXPECT_NEAR(e.normalDegFree, 0.0, 1e-5);
  EXPECT_NEAR(e.normalDegMean, flat.normalDegMean, 1e-9);
}

// height-lm (Szeliski 1991's height formulation by Levenberg-Marquardt,
// coarse to fine) reconstructs under the report's light (0.3, 0.2, 1): the
// 64 px sphere within 5 degrees (measured 2.7) and an elliptic dome, whose
// outline is not a disk so the convex start is not the answer, within 8
// (measured 3.2; Yang-Han 41, Tsai-Shah 42); both the right way up.
TEST(Sfs, HeightLmReconstructsDomesTheRightWayUp) {
  const Reflectance R = Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 1.0));
  cv::Mat z, m;
  sphereHeight(64, 28.8, z, m);
  cv::Mat image = renderShading(z, R);
  image.setTo(0, m == 0);
  const SfsResult r = heightFromShading(image, m, R);
  const SfsErrors e = sfsErrors(r.height, z, m);
  EXPECT_LT(e.normalDegMean, 5.0);
  EXPECT_GT(e.freeScale, 0.5);
  EXPECT_LT(r.energy.back(), r.energy.front());
  // z = 20 sqrt(1 - (x/28)^2 - (y/16)^2): a shallower dome over an ellipse.
  cv::Mat ez(64, 64, CV_64F, cv::Scalar(0)), em(64, 64, CV_8U, cv::Scalar(0));
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const double x = (j - 31.5) / 28, y = (i - 31.5) / 16, d = 1 - x * x - y * y;
      if (d > 0) ez.at<double>(i, j) = 20 * std::sqrt(d), em.at<uchar>(i, j) = 255;
    }
  cv::Mat eimg = renderShading(ez, R);
  eimg.setTo(0, em == 0);
  const SfsErrors ee = sfsErrors(heightFromShading(eimg, em, R).height, ez, em);
  EXPECT_LT(ee.normalDegMean, 8.0);
  EXPECT_GT(ee.freeScale, 0.5);
  // The flat answer and Yang-Han's for comparison: far worse.
  EXPECT_GT(sfsErrors(yangHan(eimg, em, R).height, ez, em).normalDegMean, 2 * ee.normalDegMean);
}

// A half-cylinder lying across the whole image: its mask runs into the left
// and right image borders, where the surface goes on beyond the picture. The
// smoothness term leaves the image border free (the missing neighbour read as
// the pixel itself), so the answer is the cylinder: 1.0 degrees measured,
// where reading the border as ground (z = 0, as at the mask's own outline)
// bent both ends down and left 9.2.
TEST(Sfs, HeightLmLeavesTheImageBorderFree) {
  const Reflectance R = Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 1.0));
  cv::Mat z(64, 64, CV_64F, cv::Scalar(0)), m(64, 64, CV_8U, cv::Scalar(0));
  for (int i = 0; i < 64; ++i) {
    const double d = 400 - (i - 31.5) * (i - 31.5);
    if (d > 0) z.row(i).setTo(std::sqrt(d)), m.row(i).setTo(255);
  }
  cv::Mat image = renderShading(z, R);
  image.setTo(0, m == 0);
  const SfsErrors e = sfsErrors(heightFromShading(image, m, R).height, z, m);
  EXPECT_LT(e.normalDegMean, 3.0);
  EXPECT_GT(e.freeScale, 0.5);
}

// The matrix-free conjugate gradients of the larger levels solve the same
// Levenberg-Marquardt steps as the sparse Cholesky of the small ones: run to
// convergence on every level, they give the all-Cholesky answer to rounding
// (measured 2e-13 px), on a dome cut by the image's right border (so the
// border's one-sided differences are in the operator too).
TEST(Sfs, HeightLmConjugateGradientsSolveTheStepsCholeskySolves) {
  const Reflectance R = Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 1.0));
  cv::Mat z(64, 64, CV_64F, cv::Scalar(0)), m(64, 64, CV_8U, cv::Scalar(0));
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const double x = (j - 40.0) / 28, y = (i - 31.5) / 16, d = 1 - x * x - y * y;
      if (d > 0) z.at<double>(i, j) = 20 * std::sqrt(d), m.at<uchar>(i, j) = 255;
    }
  ASSERT_GT(cv::countNonZero(m.col(63)), 0);
  cv::Mat image = renderShading(z, R);
  image.setTo(0, m == 0);
  HeightFromShadingParams direct, iterative;
  direct.directLimit = 100000000;
  iterative.directLimit = 0;
  iterative.cgIterations = 5000;
  const cv::Mat a = heightFromShading(image, m, R, direct).height, b = heightFromShading(image, m, R, iterative).height;
  double range = 0;
  cv::minMaxLoc(a, nullptr, &range);
  EXPECT_GT(range, 15.0);
  EXPECT_LT(cv::norm(a, b, cv::NORM_INF), 1e-6);
}

TEST(Sfs, HeightLmRefusesBadInputAndCancels) {
  const Reflectance R = Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 1.0));
  cv::Mat z, m;
  sphereHeight(64, 28.8, z, m);
  const cv::Mat image = renderShading(z, R);
  EXPECT_THROW(heightFromShading(image, cv::Mat(64, 64, CV_8U, cv::Scalar(0)), R), Error); // empty mask
  EXPECT_THROW(heightFromShading(image, cv::Mat(32, 32, CV_8U, cv::Scalar(255)), R), Error); // sizes differ
  HeightFromShadingParams bad;
  bad.smoothness = -1;
  EXPECT_THROW(heightFromShading(image, m, R, bad), Error);
  int calls = 0;
  try {
    heightFromShading(image, m, R, {}, [&](double, const std::string&) { return ++calls < 3; });
    ADD_FAILURE() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Cancelled);
  }
  EXPECT_EQ(calls, 3);
  // Through the method list: the schema offers it and the dispatcher runs it.
  ShapeFromShadingOptions o;
  shapeFromShadingSchema().set(o, "Method", ParamValue(std::string("height-lm")));
  o.light = Eigen::Vector3d(0.3, 0.2, 1.0);
  EXPECT_LT(sfsErrors(shapeFromShading(image, m, o).height, z, m).normalDegMean, 5.0);
}

// Yang-Han from a flat start with the thesis's mu = 0.02 and 10 iterations is
// a detail generator (EVALUATION.md): its energy goes down at every step, and
// a longer run fits the image (bound: a fifth of the flat start's energy after
// 400 steps of mu = 0.2; measured 0.03 at 64 px) - though not with the
// sphere's shape (the central differences' odd-even null space, see the header).
TEST(Sfs, YangHanDescendsMonotonicallyAndFitsTheImage) {
  cv::Mat z, m;
  sphereHeight(48, 20, z, m);
  const Reflectance R = Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 1.0));
  const cv::Mat img = renderShading(z, R);
  const SfsResult r = yangHan(img, m, R);
  ASSERT_EQ(r.energy.size(), 11u);
  for (std::size_t k = 1; k < r.energy.size(); ++k) EXPECT_LE(r.energy[k], r.energy[k - 1] + 1e-12) << k;
  EXPECT_LT(r.energy.back(), r.energy.front());
  SfsParams longer;
  longer.iterations = 400;
  longer.mu = 0.2;
  const SfsResult l = yangHan(img, m, R, longer);
  EXPECT_LT(l.energy.back(), 0.2 * l.energy.front());
}

TEST(Sfs, BadInputsAreRefusedWithTheReason) {
  cv::Mat z, m;
  sphereHeight(32, 12, z, m);
  const Reflectance R(0.2, 0.1);
  const cv::Mat img = renderShading(z, R);
  EXPECT_THROW(yangHan(cv::Mat(), m, R), Error);
  EXPECT_THROW(yangHan(img, cv::Mat(32, 32, CV_8U, cv::Scalar(0)), R), Error); // empty mask
  cv::Mat bright = img * 2.0;
  EXPECT_THROW(yangHan(bright, m, R), Error); // intensities out of [0, 1]
  SfsParams bad;
  bad.mu = 0;
  EXPECT_THROW(yangHan(img, m, R, bad), Error);
  cv::Mat f32;
  img.convertTo(f32, CV_32F);
  EXPECT_THROW(yangHan(f32, m, R), Error);
}

TEST(Sfs, TheReliefMeshIsAGridOfTheMaskFacingTheViewer) {
  cv::Mat z(4, 5, CV_64F, cv::Scalar(2.0)), m(4, 5, CV_8U, cv::Scalar(255));
  m.at<uchar>(0, 0) = 0;
  const TriMesh r = reliefMesh(z, m, 0.5);
  EXPECT_EQ(r.vertexCount(), 19);
  EXPECT_EQ(r.faceCount(), 2 * (3 * 4) - 2); // the 2 x 2 block with the hole is left out
  EXPECT_NEAR(r.V.col(2).maxCoeff(), 1.0, 1e-12);
  const Eigen::MatrixX3d n = faceNormals(r);
  for (int f = 0; f < r.faceCount(); ++f) EXPECT_GT(n(f, 2), 0.99);
  EXPECT_THROW(reliefMesh(z, cv::Mat(4, 5, CV_8U, cv::Scalar(0))), Error);
}

// One Tsai-Shah iteration from a flat start is, at every pixel, one Kalman
// step of its own linearisation (neighbours at 0): z = -K f with
// K = S0 f' / (W + f'^2 S0), f = E - R(0, 0), f' = R_p(0, 0) + R_q(0, 0).
TEST(Sfs, TsaiShahFirstIterationIsTheKalmanStepOfEachPixel) {
  cv::Mat z, m;
  sphereHeight(32, 12, z, m);
  const Reflectance R(0.4, 0.25);
  const cv::Mat img = renderShading(z, R);
  TsaiShahParams p;
  p.iterations = 1;
  const SfsResult r = tsaiShah(img, m, R, p);
  double dp = 0, dq = 0;
  const double r0 = R.eval(0, 0, dp, dq), df = dp + dq;
  const double K = p.S0 * df / (p.W + df * df * p.S0);
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j) {
      const double want = m.at<uchar>(i, j) ? -K * (img.at<double>(i, j) - r0) : 0.0;
      EXPECT_NEAR(r.height.at<double>(i, j), want, 1e-12) << i << "," << j;
    }
}

// Bounds from the measured behaviour (see the header): at 64 px under light
// (0.3, 0.2, 1), 2 iterations lower the energy by a quarter (bound 15 %) and
// reach 18 degrees of normal error after alignment (bound 25; flat: 43).
// Under frontal light f' = 0 at a flat start: the answer stays flat and finite.
TEST(Sfs, TsaiShahOnTheSphere) {
  cv::Mat z, m;
  sphereHeight(64, 28.8, z, m);
  const Reflectance R = Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 1.0));
  const SfsResult r = tsaiShah(renderShading(z, R), m, R);
  ASSERT_EQ(r.energy.size(), 3u);
  EXPECT_LT(r.energy.back(), 0.85 * r.energy.front());
  const SfsErrors e = sfsErrors(r.height, z, m);
  const SfsErrors flat = sfsErrors(cv::Mat(64, 64, CV_64F, cv::Scalar(0)), z, m);
  // Its answer is upside down (a local ramp, not the dome): aligned without flipping it scores as flat;
  // only a free (negative) scale brings it to 18 degrees.
  EXPECT_LT(e.freeScale, 0.0);
  EXPECT_LT(e.normalDegFree, 25.0);
  EXPECT_NEAR(e.normalDegMean, flat.normalDegMean, 1e-9);
  EXPECT_GT(flat.normalDegMean, 40.0);
  const Reflectance frontal(0, 0);
  const SfsResult still = tsaiShah(renderShading(z, frontal), m, frontal);
  EXPECT_EQ(cv::countNonZero(still.height != 0), 0);
  EXPECT_TRUE(cv::checkRange(still.height));
  TsaiShahParams bad;
  bad.W = 0;
  EXPECT_THROW(tsaiShah(renderShading(z, R), m, R, bad), Error);
  EXPECT_THROW(tsaiShah(renderShading(z, R), cv::Mat(64, 64, CV_8U, cv::Scalar(0)), R), Error);
}

// A mesh's height map seen from +z: a unit sphere fills the grid (less the
// margin) and its heights are the hemisphere's, in pixels.
TEST(Sfs, MeshHeightOfASphereIsTheHemisphere) {
  const TriMesh s = ellipsoidMesh(Eigen::Vector3d(1, 1, 1), 64, 128);
  cv::Mat h, m;
  meshHeight(s, 64, h, m, 0.0);
  const double px = 32.0; // pixels per unit
  int checked = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const double x = (j + 0.5 - 32) / px, y = (32 - i - 0.5) / px, r2 = x * x + y * y;
      if (r2 > 0.8) continue; // away from the rim, where the facets meet the ray steeply
      ASSERT_TRUE(m.at<uchar>(i, j));
      EXPECT_NEAR(h.at<double>(i, j), (1 + std::sqrt(1 - r2)) * px, 0.02 * px) << i << "," << j; // above the lowest point z = -1
      ++checked;
    }
  EXPECT_GT(checked, 2000);
  EXPECT_EQ(m.at<uchar>(0, 0), 0); // the corner is off the sphere
  const cv::Mat g = heightPreview(h, m);
  EXPECT_EQ(g.at<uchar>(0, 0), 0);
  double lo = 0, hi = 0;
  cv::minMaxLoc(g, &lo, &hi, nullptr, nullptr, m);
  EXPECT_EQ(hi, 255);
  EXPECT_EQ(lo, 1);
  EXPECT_THROW(meshHeight(TriMesh{}, 64, h, m), Error);
}
