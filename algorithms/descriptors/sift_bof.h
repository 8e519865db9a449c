#pragma once
// SIFT + bag of features for silhouettes (ALGORITHMS.md chapter 2; Lowe 2004
// through OpenCV's cv::SIFT): the shape scaled and centred so the longer side
// of its bounding box fills `fill` of a size x size image, blurred a little
// (a binary image has no gradient away from its boundary), SIFT keypoints
// detected with their orientations (rotation invariant) and described
// (128 numbers, rows). A collection becomes a bag of features: a k-means
// vocabulary of `words` over (at most `trainingFeatures` of) the features,
// word counts, tf-idf weights and the cosine (galif.h's pieces, eq 3.5).
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace sb {

struct SiftBofParams {
  int size = 160;
  double fill = 0.8;
  double blurSigma = 1.5;
  int words = 200;
  int trainingFeatures = 40000;
  std::uint64_t seed = 1;
};

// Throws sb::Error (InvalidArgument) for an empty silhouette.
Eigen::MatrixXf siftFeatures(const cv::Mat& silhouette, const SiftBofParams& params = {});
// The tf-idf vectors of every document's features over a vocabulary trained on them all.
// Throws sb::Error (InvalidArgument) when there are fewer features than words.
std::vector<Eigen::VectorXf> bagOfFeatures(const std::vector<Eigen::MatrixXf>& documents, const SiftBofParams& params = {});

} // namespace sb
