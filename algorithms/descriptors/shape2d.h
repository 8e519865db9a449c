#pragma once
// 2D shape descriptors of binary silhouettes (thesis chapter 2; ALGORITHMS.md
// chapter 2): the Fourier descriptor of the centroid distance and
// Zernike moments. Each has its parameters in a Params struct and a distance.
// Silhouettes are CV_8U images, non-zero inside the shape.
#include <opencv2/core.hpp>

#include <Eigen/Core>

#include "algorithms/core/polyline.h"

namespace sb {

// The outer boundary of the largest connected shape (OpenCV findContours, every
// boundary pixel), as a closed polyline in pixel coordinates (the first point not
// repeated). Throws sb::Error (InvalidArgument) for an empty silhouette.
Polyline2 silhouetteContour(const cv::Mat& silhouette);

// A closed polyline resampled to `count` points evenly spaced by arc length.
Polyline2 resampleClosed(const Polyline2& contour, int count);

// Fourier descriptor (Zhang & Lu 2002, the centroid-distance signature): the
// boundary resampled to `samples` points, r(t) = |p(t) - centroid|, its DFT
// magnitudes |F_k| / |F_0| for k = 1..coefficients: invariant to translation,
// scale, rotation and the starting point.
struct FourierParams {
  int samples = 128;
  int coefficients = 32;
};
Eigen::VectorXd fourierDescriptor(const cv::Mat& silhouette, const FourierParams& params = {});

// Zernike moments (Khotanzad & Hong 1990; the MPEG-7 region-shape reference):
// the silhouette mapped into the unit disk around its centroid with the
// farthest shape pixel on the rim (translation and scale invariant), sampled
// on a `grid` x `grid` lattice over the disk, and the magnitudes |A_nm| of the
// moments A_nm = (n + 1) / pi sum f V*_nm for 0 < n <= order, 0 <= m <= n,
// n - m even, divided by |A_00| (rotation invariant by the magnitude).
struct ZernikeParams {
  int order = 12;
  int grid = 96;
};
Eigen::VectorXd zernikeDescriptor(const cv::Mat& silhouette, const ZernikeParams& params = {});
// The Zernike radial polynomial R_nm(rho) (n - |m| even, |m| <= n).
double zernikeRadial(int n, int m, double rho);

// Angular radial transform (the MPEG-7 region-shape descriptor, Bober 2001):
// on the same unit-disk lattice as Zernike, F_nm = sum f V*_nm dA with
// V_nm = R_n(rho) e^{i m theta} / (2 pi), R_0 = 1, R_n = 2 cos(pi n rho), for
// n < radial, m < angular (MPEG-7: 3 x 12), and the magnitudes |F_nm| / |F_00|
// without F_00 (35 numbers). Compared with the L1 distance, as MPEG-7 does.
struct ArtParams {
  int radial = 3;
  int angular = 12;
  int grid = 96;
};
Eigen::VectorXd artDescriptor(const cv::Mat& silhouette, const ArtParams& params = {});
double descriptorDistanceL1(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

// Euclidean distance between descriptors of one kind (throws on a size mismatch).
double descriptorDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

} // namespace sb
