#pragma once
// GALIF, the Gabor local line-based feature, with a bag of features (Eitz et
// al. 2012, "Sketch-Based Shape Retrieval"; thesis 3.2.2.3, eq 3.1-3.5).
//
//  1. A bank of k Gabor filters in the frequency domain (eq 3.1),
//     g(u, v) = exp(-2 pi^2 ((u_t - w0)^2 sx^2 + v_t^2 sy^2)), orientations
//     theta = 0, pi/k, ..., (k-1) pi/k (eq 3.3), responses
//     R_i = |idft(g_i * dft(I))| (eq 3.2) of the drawing's ink I.
//  2. Local features at a regular grid of sample points: a square patch
//     (featureSize of the image area) in n x n cells, per cell and
//     orientation the summed response (eq 3.4), bilinearly interpolated
//     between cells; patches without lines are skipped; each feature is
//     L2-normalised (k n n numbers).
//  3. A visual vocabulary by k-means over features of the collection's views;
//     a drawing becomes the histogram of its features' nearest words,
//     weighted by tf-idf and compared by the cosine (eq 3.5).
//
// The thesis gives no values. Eitz et al. report k = 4 orientations, n = 4
// cells, peak frequency 0.13, a 32 x 32 grid of sample points, patches of
// 7.5% of the image area and 2500 words (docs/methods/galif.md); the
// bandwidths sx, sy (spatial units, pixels of a 256 image) are ours, chosen so
// that neighbouring filters of the k overlap. Our default vocabulary is 1000
// words (a collection of ~150 models gives too few features for 2500).
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace sb {

struct GalifParams {
  int orientations = 4;      // k
  int tiles = 4;             // n (n x n cells per patch)
  double peakFrequency = 0.13; // w0, cycles per pixel at `size`
  double sigmaX = 4.0;       // frequency bandwidth (eq 3.1; pixels)
  double sigmaY = 4.0;       // angular bandwidth (eq 3.1; pixels)
  double featureSize = 0.075; // patch area as a fraction of the image area
  int samples = 32;          // sample points per side (samples^2 in all)
  double minInk = 0.02;      // a patch needs this fraction of ink (summed) to give a feature
  int size = 256;            // drawings are size x size
};

int galifDimension(const GalifParams& params);

// The k response images R_i (CV_32F, size x size) of a drawing (CV_8U, dark
// lines on white, size x size). Throws sb::Error for another size or type.
std::vector<cv::Mat> gaborResponses(const cv::Mat& drawing, const GalifParams& params = {});

// The local features (rows; galifDimension columns) of a drawing, and the
// sample points (pixels) that gave them.
Eigen::MatrixXf galifFeatures(const cv::Mat& drawing, const GalifParams& params = {},
                              std::vector<Eigen::Vector2f>* points = nullptr);

// A visual vocabulary: k-means (k-means++ seeding, OpenCV) over feature rows.
// Throws sb::Error (InvalidArgument) with fewer features than words.
Eigen::MatrixXf trainVocabulary(const Eigen::MatrixXf& features, int words, std::uint64_t seed = 1, int iterations = 20);

// Sparse word counts (word id, count) of the features' nearest words, sorted by id.
using TermCounts = std::vector<std::pair<std::uint32_t, float>>;
TermCounts quantizeFeatures(const Eigen::MatrixXf& features, const Eigen::MatrixXf& vocabulary);

// Inverse document frequencies log(N / N_w) over documents (0 for words in no
// document: they never score), the tf-idf vector of counts (tf = count / total),
// and the cosine similarity of eq 3.5 (0 when either vector is zero).
Eigen::VectorXf inverseDocumentFrequency(const std::vector<const TermCounts*>& documents, int words);
Eigen::VectorXf tfidf(const TermCounts& counts, const Eigen::VectorXf& idf);
double cosineSimilarity(const Eigen::VectorXf& a, const Eigen::VectorXf& b);

} // namespace sb
