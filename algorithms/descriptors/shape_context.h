#pragma once
// Shape context (Belongie, Malik & Puzicha 2002; thesis eq 2.2; ALGORITHMS.md
// chapter 2) with its matching: n points sampled along the outer contour;
// per point, the log-polar histogram (radialBins x angularBins) of the other
// points' positions relative to it, distances divided by the mean pairwise
// distance (scale invariance), radii from rInner to rOuter; the chi-square
// cost between histograms (eq 2.2); the optimal one-to-one correspondence by
// linear assignment (Hungarian); then `iterations` rounds of a regularised
// thin-plate spline (TPS) that warps the first shape onto its matches, its
// histograms recomputed on the warped points and matched again. The distance
// is Belongie's shape-context distance D_sc (each point's best chi-square over
// the other shape, averaged both ways) plus bendingWeight times the TPS
// bending energy; or (matchedCost) the mean chi-square cost of the final
// one-to-one assignment instead of D_sc.
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace sb {

struct ShapeContextParams {
  int points = 100;
  int radialBins = 5;
  int angularBins = 12;
  double rInner = 0.125; // of the mean pairwise distance (Belongie: 1/8)
  double rOuter = 2.0;   // (Belongie: 2)
  int iterations = 0;    // TPS warps after the first matching (Belongie: 3 for MPEG-7 with appearance)
  double regularisation = 1.0; // TPS lambda = regularisation x (mean distance)^2 (Belongie's beta; scale-free)
  double bendingWeight = 0.3;  // Belongie's 0.3 D_be
  bool matchedCost = true;     // the assignment's mean cost (true) or Belongie's D_sc (false)
  // Also match the first shape's mirror image (x flipped) and keep the smaller distance (without TPS warps;
  // twice the matchings). MPEG-7 classes hold mirrored shapes: on 14 of its classes (every fifth) bull's-eye
  // 75.9 % against 72.1 % without. Off by default, as Belongie et al. match.
  bool mirror = false;
};

// The sampled points (rows) and their histograms (rows, radialBins x angularBins, each summing to 1).
struct ShapeContext {
  Eigen::MatrixX2d points;
  Eigen::MatrixXd histograms;
  Eigen::MatrixXd mirrored; // the histograms of the points with x flipped (params.mirror; else empty)
};

// Throws sb::Error (InvalidArgument) for an empty silhouette or points < 3.
ShapeContext shapeContextDescriptor(const cv::Mat& silhouette, const ShapeContextParams& params = {});
// The histograms of arbitrary points (as shapeContextDescriptor computes them).
Eigen::MatrixXd shapeContextHistograms(const Eigen::MatrixX2d& points, const ShapeContextParams& params = {});
// Chi-square cost matrix (eq 2.2): C(i, j) = 1/2 sum_k (a_ik - b_jk)^2 / (a_ik + b_jk).
Eigen::MatrixXd shapeContextCost(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);
// The distance above; symmetric when iterations = 0. Throws for different parameters' sizes.
double shapeContextDistance(const ShapeContext& a, const ShapeContext& b, const ShapeContextParams& params = {});

// Minimum-cost perfect assignment of rows to columns of a square cost matrix
// (the Hungarian method with potentials, O(n^3)): result[i] is row i's column.
// Throws sb::Error (InvalidArgument) for a non-square or non-finite matrix.
std::vector<int> linearAssignment(const Eigen::MatrixXd& cost, double* total = nullptr);

} // namespace sb
