// The shape context with linear assignment and TPS, curvature scale space,
// SIFT + bag of features (2D), the shape spectrum and PCL's ESF and VFH (3D)
//, on inputs whose answers are known: hand-computed log-polar bins,
// assignments against exhaustive search, a convex shape without CSS peaks and
// a star with one peak per arm, a sphere's caps and a saddle's saddles.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <Eigen/Geometry>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/descriptors/css.h"
#include "algorithms/descriptors/galif.h"
#include "algorithms/descriptors/shape3d.h"
#include "algorithms/descriptors/shape_context.h"
#include "algorithms/descriptors/sift_bof.h"
#include "algorithms/primitives/primitives.h"

using namespace sb;

namespace {
cv::Mat disk(int size, double r) {
  cv::Mat m(size, size, CV_8U, cv::Scalar(0));
  cv::circle(m, cv::Point(size / 2, size / 2), static_cast<int>(r), cv::Scalar(255), cv::FILLED);
  return m;
}
// A star with `arms` arms (outer radius R, inner r), turned by `angle`, at `centre`.
cv::Mat star(int size, int arms, double R, double r, double angle, cv::Point2d centre, bool mirror = false) {
  std::vector<cv::Point> poly;
  for (int k = 0; k < 2 * arms; ++k) {
    const double a = angle + M_PI * k / arms;
    const double rad = k % 2 ? r : R * (k == 0 ? 1.0 : (k == 2 ? 0.8 : 1.0)); // two arms of different lengths: not symmetric
    double x = rad * std::cos(a), y = rad * std::sin(a);
    if (mirror) x = -x;
    poly.emplace_back(static_cast<int>(std::lround(centre.x + x)), static_cast<int>(std::lround(centre.y + y)));
  }
  cv::Mat m(size, size, CV_8U, cv::Scalar(0));
  cv::fillPoly(m, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255), cv::LINE_8);
  return m;
}
cv::Mat rectangle(int size, int w, int h) {
  cv::Mat m(size, size, CV_8U, cv::Scalar(0));
  cv::rectangle(m, cv::Rect((size - w) / 2, (size - h) / 2, w, h), cv::Scalar(255), cv::FILLED);
  return m;
}
} // namespace

// Three collinear points 0, 1, 2: mean pairwise distance 4/3, so the first
// sees the others at 0.75 and 1.5 mean distances, angle 0; with radii from
// 1/8 to 2 in 5 log bins of log(16)/5, those fall in radial bins 3 and 4.
TEST(ShapeContext, LogPolarBinsByHand) {
  Eigen::MatrixX2d P(3, 2);
  P << 0, 0, 1, 0, 2, 0;
  ShapeContextParams absolute;
  absolute.rotationInvariant = false;
  const Eigen::MatrixXd H = shapeContextHistograms(P, absolute);
  ASSERT_EQ(H.cols(), 60);
  EXPECT_DOUBLE_EQ(H(0, 3 * 12 + 0), 0.5);
  EXPECT_DOUBLE_EQ(H(0, 4 * 12 + 0), 0.5);
  EXPECT_DOUBLE_EQ(H(2, 3 * 12 + 6), 0.5); // the last point looks back: angle pi, bin 6 of 12
  EXPECT_DOUBLE_EQ(H(2, 4 * 12 + 6), 0.5);
  EXPECT_DOUBLE_EQ(H(1, 3 * 12 + 0), 0.5); // the middle one: both at 0.75, one each way
  EXPECT_DOUBLE_EQ(H(1, 3 * 12 + 6), 0.5);
  // Chi-square by hand: identical rows cost 0; disjoint ones cost 1.
  const Eigen::MatrixXd C = shapeContextCost(H, H);
  EXPECT_DOUBLE_EQ(C(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(C(0, 2), 1.0);
  EXPECT_NEAR(C(0, 1), 0.5, 1e-12); // bin (3, 0) shared; (4, 0) and (3, 6) each 0.25 / 0.5; halved
  EXPECT_THROW(shapeContextHistograms(Eigen::MatrixX2d::Zero(3, 2)), Error);
  // In the tangent frame (the default), read as the closed contour 0 -> 1 -> 2 -> 0: the tangent at 0 is
  // P1 - P2 = (-1, 0) (frame angle pi), so the others, at angle 0, fall in bin 6; at 2 the tangent P0 - P1
  // is (-1, 0) too and the others, at angle pi, fall in bin 0; at 1 the tangent P2 - P0 is the x axis.
  const Eigen::MatrixXd T = shapeContextHistograms(P);
  EXPECT_DOUBLE_EQ(T(0, 3 * 12 + 6), 0.5);
  EXPECT_DOUBLE_EQ(T(0, 4 * 12 + 6), 0.5);
  EXPECT_DOUBLE_EQ(T(2, 3 * 12 + 0), 0.5);
  EXPECT_DOUBLE_EQ(T(2, 4 * 12 + 0), 0.5);
  EXPECT_DOUBLE_EQ(T(1, 3 * 12 + 0), 0.5);
  EXPECT_DOUBLE_EQ(T(1, 3 * 12 + 6), 0.5);
}

// The ordered alignment by hand, then against every monotone alignment of

// The chi-square costs skip the bins that neither histogram fills; that must
// give the dense sum over every bin to the last bit (the cached distance
// matrices were computed densely), with 130 bins so the masks take three words.
TEST(ShapeContext, SparseChiSquareEqualsTheDenseSumExactly) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> value(0, 1);
  std::bernoulli_distribution filled(0.3);
  const auto histograms = [&](int rows) {
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(rows, 130);
    for (int i = 0; i < rows; ++i) {
      for (int k = 0; k < 130; ++k)
        if (filled(rng)) H(i, k) = value(rng);
      if (i == 0) H.row(i).setZero(); // an empty histogram too
      else H.row(i) /= H.row(i).sum();
    }
    return H;
  };
  const Eigen::MatrixXd A = histograms(7), B = histograms(9);
  const Eigen::MatrixXd C = shapeContextCost(A, B);
  ASSERT_EQ(C.rows(), 7);
  ASSERT_EQ(C.cols(), 9);
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 9; ++j) {
      double dense = 0;
      for (int k = 0; k < 130; ++k) {
        const double d = A(i, k) - B(j, k);
        dense += d * d / (A(i, k) + B(j, k) + 1e-300);
      }
      EXPECT_EQ(C(i, j), 0.5 * dense) << i << ", " << j;
    }
  EXPECT_EQ(shapeContextCost(B, B).diagonal().cwiseAbs().maxCoeff(), 0.0);
  Eigen::MatrixXd negative = A;
  negative(2, 5) = -0.1;
  EXPECT_THROW(shapeContextCost(negative, B), Error);
}
// small random matrices (choose k rows and k columns, match them in order, pay
// skipCost for each of the others).
TEST(ShapeContext, OrderedMatchingIsTheBestMonotoneAlignment) {
  Eigen::MatrixXd C(3, 3);
  C << 0, 1, 1, 1, 0, 1, 1, 1, 0;
  EXPECT_DOUBLE_EQ(orderedMatchingCost(C, 0, 0.3), 0.0);
  // Columns read from 1: (1, 2, 0). Best: rows 1, 2 with columns 1, 2 (cost 0), row 0 and column 0 skipped (0.6).
  EXPECT_NEAR(orderedMatchingCost(C, 1, 0.3), 0.6, 1e-12);
  EXPECT_NEAR(orderedMatchingCost(C, 1, 1.0), 2.0, 1e-12); // two skips (2.0) still beat the shifted diagonal (3.0)
  EXPECT_NEAR(orderedMatchingCost(C, 4, 0.3), 0.6, 1e-12); // shifts are modulo the columns
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 4; ++trial) {
    const int n = 4, m = 5;
    Eigen::MatrixXd R(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) R(i, j) = u(rng);
    const int shift = trial;
    double best = 1e300;
    for (int rows = 0; rows < (1 << n); ++rows)
      for (int cols = 0; cols < (1 << m); ++cols) {
        if (__builtin_popcount(rows) != __builtin_popcount(cols)) continue;
        std::vector<int> ri, ci;
        for (int i = 0; i < n; ++i) if (rows >> i & 1) ri.push_back(i);
        for (int j = 0; j < m; ++j) if (cols >> j & 1) ci.push_back(j);
        double s = 0.25 * (n + m - 2 * static_cast<int>(ri.size()));
        for (std::size_t k = 0; k < ri.size(); ++k) s += R(ri[k], (ci[k] + shift) % m);
        best = std::min(best, s);
      }
    EXPECT_NEAR(orderedMatchingCost(R, shift, 0.25), best, 1e-12);
  }
  EXPECT_THROW(orderedMatchingCost(Eigen::MatrixXd(0, 3), 0, 0.3), Error);
  EXPECT_THROW(orderedMatchingCost(C, 0, -1.0), Error);
}

// The tangent frame makes the histograms, and so the distance, blind to rotation;
// the image frame is not. A rotated star then matches itself with either matching.
TEST(ShapeContext, TangentFrameIsRotationInvariant) {
  const cv::Mat a = star(240, 5, 80, 35, 0.0, {120, 120}), turned = star(240, 5, 80, 35, 0.7, {120, 120});
  const cv::Mat r = rectangle(240, 160, 40);
  ShapeContextParams absolute;
  absolute.rotationInvariant = false;
  for (const ShapeContextMatching matching : {ShapeContextMatching::Assignment, ShapeContextMatching::Ordered}) {
    ShapeContextParams p;
    p.matching = matching;
    absolute.matching = matching;
    const ShapeContext sa = shapeContextDescriptor(a, p), st = shapeContextDescriptor(turned, p), sr = shapeContextDescriptor(r, p);
    const double same = shapeContextDistance(sa, st, p), other = shapeContextDistance(sa, sr, p);
    EXPECT_LT(same, 0.25 * other) << same << " vs " << other;
    const double sameAbsolute = shapeContextDistance(shapeContextDescriptor(a, absolute), shapeContextDescriptor(turned, absolute), absolute);
    EXPECT_GT(sameAbsolute, 2.0 * same) << sameAbsolute << " vs " << same;
    // The assignment is symmetric; the ordered alignment up to where each circular contour is cut open.
    const double ab = shapeContextDistance(sa, sr, p), ba = shapeContextDistance(sr, sa, p);
    EXPECT_NEAR(ab, ba, matching == ShapeContextMatching::Assignment ? 1e-9 : 0.01 * ab);
  }
}

TEST(ShapeContext, LinearAssignmentIsOptimal) {
  Eigen::MatrixXd C(3, 3);
  C << 4, 1, 3, 2, 0, 5, 3, 2, 2;
  double total = 0;
  EXPECT_EQ(linearAssignment(C, &total), (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(total, 5.0);
  // Against every permutation of random 7 x 7 costs.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 10);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::MatrixXd R(7, 7);
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) R(i, j) = u(rng);
    std::vector<int> perm(7);
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e300;
    do {
      double s = 0;
      for (int i = 0; i < 7; ++i) s += R(i, perm[static_cast<std::size_t>(i)]);
      best = std::min(best, s);
    } while (std::next_permutation(perm.begin(), perm.end()));
    double got = 0;
    const auto a = linearAssignment(R, &got);
    std::vector<int> sorted = a;
    std::sort(sorted.begin(), sorted.end());
    for (int i = 0; i < 7; ++i) EXPECT_EQ(sorted[static_cast<std::size_t>(i)], i);
    EXPECT_NEAR(got, best, 1e-9);
  }
  EXPECT_THROW(linearAssignment(Eigen::MatrixXd::Zero(2, 3)), Error);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(2, 2);
  bad(0, 1) = std::nan("");
  EXPECT_THROW(linearAssignment(bad), Error);
}

TEST(ShapeContext, InvariantToTranslationAndScaleAndSeparatesShapes) {
  const ShapeContext a = shapeContextDescriptor(star(200, 5, 80, 35, 0.0, {100, 100}));
  const ShapeContext b = shapeContextDescriptor(star(300, 5, 40, 17.5, 0.0, {120, 170})); // half size, moved
  const ShapeContext d = shapeContextDescriptor(disk(200, 70));
  const ShapeContext r = shapeContextDescriptor(rectangle(200, 160, 40));
  EXPECT_NEAR(a.histograms.rowwise().sum().minCoeff(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(shapeContextDistance(a, a), 0.0);
  const double same = shapeContextDistance(a, b), other = std::min(shapeContextDistance(a, d), shapeContextDistance(a, r));
  EXPECT_LT(same, 0.3 * other) << same << " vs " << other;
  EXPECT_NEAR(shapeContextDistance(a, d), shapeContextDistance(d, a), 1e-9); // the assignment is symmetric
  // TPS warps: the identical shape warps by the identity (no bending, bin-edge flips only); other shapes still rank as before.
  ShapeContextParams tps;
  tps.iterations = 2;
  EXPECT_LT(shapeContextDistance(a, a, tps), 0.05 * shapeContextDistance(a, r, tps)); // bin-edge flips of the re-binned warp only
  EXPECT_GT(shapeContextDistance(a, r, tps), shapeContextDistance(a, b, tps));
  EXPECT_THROW(shapeContextDescriptor(cv::Mat::zeros(50, 50, CV_8U)), Error);
  // A mirrored star (its arms differ, so it is not its own mirror image): matched as it is when mirror is on.
  const cv::Mat m = star(200, 5, 80, 35, 0.0, {100, 100}, true);
  ShapeContextParams plain, mirror;
  mirror.mirror = true;
  const ShapeContext sm = shapeContextDescriptor(star(200, 5, 80, 35, 0.0, {100, 100}), mirror);
  const ShapeContext am = shapeContextDescriptor(m, mirror), ap = shapeContextDescriptor(m, plain);
  EXPECT_LT(shapeContextDistance(sm, am, mirror), 0.5 * shapeContextDistance(a, ap, plain));
  // The mirror image runs the contour the other way round: ordered matching finds it too.
  mirror.matching = plain.matching = ShapeContextMatching::Ordered;
  EXPECT_LT(shapeContextDistance(sm, am, mirror), 0.5 * shapeContextDistance(shapeContextDescriptor(star(200, 5, 80, 35, 0.0, {100, 100}), plain), ap, plain));
}

// A disk is convex: its curvature never changes sign, so its CSS image is
// empty. A 5-armed star has 5 concavities, 10 zero crossings: 5 pairs vanish,
// 5 peaks; turned, moved or mirrored, it matches itself far better than a disk.
TEST(Css, ConvexShapesHaveNoPeaksAndStarsOnePerArm) {
  const CssDescriptor d = cssDescriptor(disk(200, 70));
  EXPECT_TRUE(d.peaks.empty());
  EXPECT_NEAR(d.circularity, 4 * M_PI, 0.6); // perimeter^2 / area of a circle
  EXPECT_NEAR(d.eccentricity, 1.0, 0.05);
  const CssDescriptor s = cssDescriptor(star(200, 5, 80, 35, 0.0, {100, 100}));
  EXPECT_EQ(s.peaks.size(), 5u);
  for (std::size_t i = 1; i < s.peaks.size(); ++i) EXPECT_GE(s.peaks[i - 1].y(), s.peaks[i].y()); // highest first
  const CssDescriptor t = cssDescriptor(star(260, 5, 80, 35, 0.9, {130, 120}));
  const CssDescriptor m = cssDescriptor(star(200, 5, 80, 35, 0.3, {100, 100}, true));
  const double self = cssDistance(s, s), turned = cssDistance(s, t), mirrored = cssDistance(s, m), convex = cssDistance(s, d);
  EXPECT_LT(self, 1e-12);
  EXPECT_LT(turned, 0.25 * convex) << turned << " vs " << convex;
  EXPECT_LT(mirrored, 0.25 * convex) << mirrored << " vs " << convex;
  // A rectangle is convex too, but longer: the global parameters tell it from the disk.
  EXPECT_GT(cssDistance(d, cssDescriptor(rectangle(200, 160, 40))), cssDistance(d, cssDescriptor(disk(300, 40))));
  Polyline2 tiny;
  tiny.points = {{0, 0}, {1, 0}, {1, 1}};
  EXPECT_THROW(cssDescriptorOfContour(tiny), Error);
}

TEST(SiftBof, FeaturesAndTfIdfCosines) {
  const Eigen::MatrixXf f = siftFeatures(star(200, 5, 80, 35, 0.0, {100, 100}));
  EXPECT_GT(f.rows(), 3);
  EXPECT_EQ(f.cols(), 128);
  EXPECT_THROW(siftFeatures(cv::Mat::zeros(40, 40, CV_8U)), Error);
  // Three documents over two well-separated feature clusters: 0 and 1 use only the first, 2 only the second.
  Eigen::MatrixXf a(4, 2), b(2, 2), c(3, 2);
  a << 0, 0, 0.1f, 0, 0, 0.1f, 0.1f, 0.1f;
  b << 0.05f, 0.05f, 0, 0.05f;
  c << 10, 10, 10.1f, 10, 10, 10.1f;
  SiftBofParams p;
  p.words = 2;
  const auto w = bagOfFeatures({a, b, c}, p);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NEAR(cosineSimilarity(w[0], w[1]), 1.0, 1e-6);
  EXPECT_NEAR(cosineSimilarity(w[0], w[2]), 0.0, 1e-6);
  p.words = 50;
  EXPECT_THROW(bagOfFeatures({a, b, c}, p), Error); // 9 features cannot train 50 words
}

namespace {
// z = (x^2 - y^2) / 2 on a grid: a saddle, both curvatures of opposite sign (shape index 1/2).
TriMesh saddle(int n) {
  TriMesh m;
  m.V.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;
      m.V.row(j * (n + 1) + i) << x, y, 0.5 * (x * x - y * y);
    }
  m.F.resize(2 * n * n, 3);
  int f = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.F.row(f++) << a, b, d;
      m.F.row(f++) << a, d, c;
    }
  return m;
}
} // namespace

TEST(ShapeSpectrum, SpheresAreCapsAndSaddlesAreSaddles) {
  const Eigen::VectorXd s = shapeSpectrumDescriptor(ellipsoidMesh({1, 1, 1}, 24, 48));
  ASSERT_EQ(s.size(), 102);
  EXPECT_NEAR(s.sum(), 1.0, 1e-12);
  EXPECT_GT(s.segment(95, 5).sum(), 0.95); // SI near 1 everywhere: caps
  const Eigen::VectorXd q = shapeSpectrumDescriptor(saddle(30));
  EXPECT_GT(q.segment(40, 20).sum(), 0.6); // SI near 1/2 (the rim's one-sided estimates aside)
  SpectrumParams flat;
  flat.planarCurvedness = 100; // everything counts as planar
  EXPECT_DOUBLE_EQ(shapeSpectrumDescriptor(saddle(10), flat)[100], 1.0);
  EXPECT_THROW(shapeSpectrumDescriptor(TriMesh{}), Error);
}

TEST(PclDescriptors, EsfAndVfhRepeatAndSeparateShapes) {
  const TriMesh sphere = ellipsoidMesh({1, 1, 1}, 24, 48);
  TriMesh big = sphere;
  big.V *= 4.0;
  const TriMesh bar = boxPrimitive(Eigen::Vector3d::Zero(), Eigen::Vector3d(6, 1, 1));
  // ESF: 10 histograms of 64 bins; VFH: 308 bins (PCL's VFHSignature308).
  using Describe = Eigen::VectorXd (*)(const TriMesh&, const PclGlobalParams&);
  for (const auto& [describe, bins] : std::vector<std::pair<Describe, int>>{{esfDescriptor, 640}, {vfhDescriptor, 308}}) {
    const Eigen::VectorXd a = describe(sphere, {}), b = describe(big, {}), c = describe(bar, {});
    EXPECT_NEAR(a.sum(), 1.0, 1e-9);
    EXPECT_EQ(a.size(), bins);
    EXPECT_DOUBLE_EQ((a - describe(sphere, {})).lpNorm<1>(), 0.0); // seeded samples (and ESF's triples): it repeats
    EXPECT_LT((a - b).lpNorm<1>(), 0.5 * (a - c).lpNorm<1>()) << a.size(); // scale barely matters; shape does
  }
  EXPECT_THROW(esfDescriptor(TriMesh{}), Error);
  // ESF's triples follow the seed: another seed draws other triples (and samples), whose histogram
  // differs by sampling noise only, far less than another shape's.
  PclGlobalParams other;
  other.seed = 2;
  const Eigen::VectorXd e1 = esfDescriptor(sphere, {}), e2 = esfDescriptor(sphere, other), e3 = esfDescriptor(bar, {});
  EXPECT_GT((e1 - e2).lpNorm<1>(), 0.0);
  EXPECT_LT((e1 - e2).lpNorm<1>(), 0.5 * (e1 - e3).lpNorm<1>());
  PclGlobalParams few;
  few.points = 3;
  EXPECT_THROW(vfhDescriptor(sphere, few), Error);
}

// The 3D distance transform behind SHD's Gaussian EDT, against brute force
// over a few random sites; a grid without sites is "far" everywhere.
TEST(Descriptors, SquaredDistanceTransformIsExact) {
  const int G = 9;
  std::vector<float> grid(static_cast<std::size_t>(G * G * G), 0.0f);
  const std::vector<Eigen::Vector3i> sites = {{1, 2, 3}, {7, 7, 0}, {4, 4, 8}};
  const auto at = [G](int x, int y, int z) { return static_cast<std::size_t>((z * G + y) * G + x); };
  for (const auto& s : sites) grid[at(s.x(), s.y(), s.z())] = 1.0f;
  squaredDistanceTransform3d(grid, G);
  for (int z = 0; z < G; ++z)
    for (int y = 0; y < G; ++y)
      for (int x = 0; x < G; ++x) {
        int best = 1 << 30;
        for (const auto& s : sites) best = std::min(best, (Eigen::Vector3i(x, y, z) - s).squaredNorm());
        ASSERT_FLOAT_EQ(grid[at(x, y, z)], static_cast<float>(best)) << x << ' ' << y << ' ' << z;
      }
  std::vector<float> empty(static_cast<std::size_t>(G * G * G), 0.0f);
  squaredDistanceTransform3d(empty, G);
  EXPECT_GT(empty[0], 1e29f);
  EXPECT_THROW(squaredDistanceTransform3d(empty, G + 1), Error);
}
