#include "algorithms/descriptors/sift_bof.h"

#include <algorithm>
#include <numeric>
#include <random>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/descriptors/galif.h"

namespace sb {

Eigen::MatrixXf siftFeatures(const cv::Mat& silhouette, const SiftBofParams& p) {
  if (silhouette.empty() || silhouette.type() != CV_8U) throw Error(ErrorCode::InvalidArgument, "SIFT: the silhouette must be a non-empty 8-bit image");
  if (p.size < 32 || !(p.fill > 0 && p.fill <= 1)) throw Error(ErrorCode::InvalidArgument, "SIFT: size >= 32 and 0 < fill <= 1");
  const cv::Rect box = cv::boundingRect(silhouette > 0);
  if (box.area() == 0) throw Error(ErrorCode::InvalidArgument, "SIFT: the silhouette is empty");
  const double s = p.fill * p.size / std::max(box.width, box.height);
  cv::Mat A = (cv::Mat_<double>(2, 3) << s, 0, p.size / 2.0 - s * (box.x + box.width / 2.0), 0, s, p.size / 2.0 - s * (box.y + box.height / 2.0));
  cv::Mat img;
  cv::warpAffine(silhouette > 0, img, A, cv::Size(p.size, p.size), cv::INTER_AREA, cv::BORDER_CONSTANT, cv::Scalar(0));
  if (p.blurSigma > 0) cv::GaussianBlur(img, img, cv::Size(), p.blurSigma);
  std::vector<cv::KeyPoint> keys;
  cv::Mat desc;
  cv::SIFT::create()->detectAndCompute(img, cv::noArray(), keys, desc);
  Eigen::MatrixXf out(desc.rows, 128);
  for (int r = 0; r < desc.rows; ++r)
    for (int c = 0; c < 128; ++c) out(r, c) = desc.at<float>(r, c);
  return out;
}

std::vector<Eigen::VectorXf> bagOfFeatures(const std::vector<Eigen::MatrixXf>& docs, const SiftBofParams& p) {
  Eigen::Index total = 0, dim = 0;
  for (const auto& d : docs) {
    if (d.rows() == 0) continue;
    if (dim && d.cols() != dim) throw Error(ErrorCode::InvalidArgument, "bag of features: features of different lengths");
    dim = d.cols(), total += d.rows();
  }
  // A seeded subset of every feature trains the vocabulary.
  std::vector<std::pair<std::size_t, Eigen::Index>> all;
  all.reserve(static_cast<std::size_t>(total));
  for (std::size_t i = 0; i < docs.size(); ++i)
    for (Eigen::Index r = 0; r < docs[i].rows(); ++r) all.emplace_back(i, r);
  std::mt19937_64 rng(p.seed);
  std::shuffle(all.begin(), all.end(), rng);
  const std::size_t n = std::min(all.size(), static_cast<std::size_t>(std::max(1, p.trainingFeatures)));
  Eigen::MatrixXf train(static_cast<Eigen::Index>(n), dim);
  for (std::size_t k = 0; k < n; ++k) train.row(static_cast<Eigen::Index>(k)) = docs[all[k].first].row(all[k].second);
  const Eigen::MatrixXf vocabulary = trainVocabulary(train, p.words, p.seed);
  std::vector<TermCounts> counts(docs.size());
  for (std::size_t i = 0; i < docs.size(); ++i) counts[i] = quantizeFeatures(docs[i], vocabulary);
  std::vector<const TermCounts*> ptrs;
  for (const auto& c : counts) ptrs.push_back(&c);
  const Eigen::VectorXf idf = inverseDocumentFrequency(ptrs, p.words);
  std::vector<Eigen::VectorXf> out;
  out.reserve(docs.size());
  for (const auto& c : counts) out.push_back(tfidf(c, idf));
  return out;
}

} // namespace sb
