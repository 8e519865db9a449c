// GALIF + bag of features (Eitz et al. 2012; thesis eq 3.1-3.5).
#include "algorithms/descriptors/galif.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"

namespace sb {

namespace {
constexpr double kPi = 3.14159265358979323846;

void checkParams(const GalifParams& p) {
  if (p.orientations < 1 || p.tiles < 1 || p.samples < 1 || p.size < 8 || !(p.featureSize > 0 && p.featureSize <= 1) ||
      !(p.peakFrequency > 0 && p.peakFrequency < 0.5) || !(p.sigmaX > 0) || !(p.sigmaY > 0) || !(p.minInk >= 0))
    throw Error(ErrorCode::InvalidArgument, "GALIF parameters out of range (orientations, tiles, samples >= 1; size >= 8; "
                                            "feature size in (0, 1]; peak frequency in (0, 0.5); bandwidths > 0)");
}

// Signed frequency (cycles per pixel) of DFT bin i of n.
double frequencyOf(int i, int n) { return (i < (n + 1) / 2 ? i : i - n) / static_cast<double>(n); }
} // namespace

int galifDimension(const GalifParams& p) { return p.orientations * p.tiles * p.tiles; }

std::vector<cv::Mat> gaborResponses(const cv::Mat& drawing, const GalifParams& p) {
  checkParams(p);
  if (drawing.type() != CV_8U || drawing.rows != p.size || drawing.cols != p.size)
    throw Error(ErrorCode::InvalidArgument, "GALIF needs an 8-bit grey " + std::to_string(p.size) + "x" + std::to_string(p.size) +
                                                " drawing, got " + std::to_string(drawing.cols) + "x" + std::to_string(drawing.rows));
  cv::Mat ink;
  drawing.convertTo(ink, CV_32F, -1.0 / 255.0, 1.0); // ink = 1 - I / 255
  cv::Mat spectrum;
  cv::dft(ink, spectrum, cv::DFT_COMPLEX_OUTPUT);
  const int S = p.size;
  std::vector<cv::Mat> out;
  out.reserve(static_cast<std::size_t>(p.orientations));
  cv::Mat filtered(S, S, CV_32FC2), response(S, S, CV_32FC2);
  for (int i = 0; i < p.orientations; ++i) {
    const double theta = kPi * i / p.orientations; // eq 3.3
    const double c = std::cos(theta), s = std::sin(theta);
    for (int y = 0; y < S; ++y) {
      const double v = frequencyOf(y, S);
      const auto* src = spectrum.ptr<cv::Vec2f>(y);
      auto* dst = filtered.ptr<cv::Vec2f>(y);
      for (int x = 0; x < S; ++x) {
        const double u = frequencyOf(x, S);
        const double ut = c * u + s * v, vt = -s * u + c * v;
        const double g = std::exp(-2.0 * kPi * kPi * ((ut - p.peakFrequency) * (ut - p.peakFrequency) * p.sigmaX * p.sigmaX +
                                                      vt * vt * p.sigmaY * p.sigmaY)); // eq 3.1
        dst[x] = src[x] * static_cast<float>(g);
      }
    }
    cv::idft(filtered, response, cv::DFT_COMPLEX_OUTPUT | cv::DFT_SCALE);
    cv::Mat planes[2];
    cv::split(response, planes);
    cv::Mat mag;
    cv::magnitude(planes[0], planes[1], mag); // eq 3.2
    out.push_back(mag);
  }
  return out;
}

Eigen::MatrixXf galifFeatures(const cv::Mat& drawing, const GalifParams& p, std::vector<Eigen::Vector2f>* points) {
  const std::vector<cv::Mat> R = gaborResponses(drawing, p);
  const int S = p.size, k = p.orientations, n = p.tiles, sub = 2 * n;
  std::vector<cv::Mat> integrals(R.size());
  for (std::size_t i = 0; i < R.size(); ++i) cv::integral(R[i], integrals[i], CV_64F);
  cv::Mat ink, inkIntegral;
  drawing.convertTo(ink, CV_32F, -1.0 / 255.0, 1.0);
  cv::integral(ink, inkIntegral, CV_64F);
  // Sum over [x0, x1) x [y0, y1) clamped to the image (outside is no ink, no response).
  auto boxSum = [S](const cv::Mat& I, double fx0, double fy0, double fx1, double fy1) {
    const int x0 = std::clamp(static_cast<int>(std::lround(fx0)), 0, S), x1 = std::clamp(static_cast<int>(std::lround(fx1)), 0, S);
    const int y0 = std::clamp(static_cast<int>(std::lround(fy0)), 0, S), y1 = std::clamp(static_cast<int>(std::lround(fy1)), 0, S);
    if (x1 <= x0 || y1 <= y0) return 0.0;
    return I.at<double>(y1, x1) - I.at<double>(y0, x1) - I.at<double>(y1, x0) + I.at<double>(y0, x0);
  };
  const double patch = std::sqrt(p.featureSize) * S, subSide = patch / sub;
  const int dim = galifDimension(p);
  std::vector<float> rows;
  if (points) points->clear();
  std::vector<float> f(static_cast<std::size_t>(dim));
  for (int sy = 0; sy < p.samples; ++sy)
    for (int sx = 0; sx < p.samples; ++sx) {
      const double cx = (sx + 0.5) * S / p.samples, cy = (sy + 0.5) * S / p.samples;
      const double px0 = cx - patch / 2, py0 = cy - patch / 2;
      if (boxSum(inkIntegral, px0, py0, px0 + patch, py0 + patch) < p.minInk * patch * patch) continue;
      std::fill(f.begin(), f.end(), 0.0f);
      for (int b = 0; b < sub; ++b) {
        // Sub-cell centre in cell units (cells centred on 0 .. n-1): bilinear weights (eq 3.4).
        const double cb = (b + 0.5) / 2.0 - 0.5;
        const int b0 = static_cast<int>(std::floor(cb));
        const double fb = cb - b0;
        for (int a = 0; a < sub; ++a) {
          const double ca = (a + 0.5) / 2.0 - 0.5;
          const int a0 = static_cast<int>(std::floor(ca));
          const double fa = ca - a0;
          const double x0 = px0 + a * subSide, y0 = py0 + b * subSide;
          for (int i = 0; i < k; ++i) {
            const double sum = boxSum(integrals[static_cast<std::size_t>(i)], x0, y0, x0 + subSide, y0 + subSide);
            if (sum == 0.0) continue;
            for (int db = 0; db < 2; ++db)
              for (int da = 0; da < 2; ++da) {
                const int s = std::clamp(b0 + db, 0, n - 1), t = std::clamp(a0 + da, 0, n - 1);
                const double w = (db ? fb : 1 - fb) * (da ? fa : 1 - fa);
                f[static_cast<std::size_t>((s * n + t) * k + i)] += static_cast<float>(w * sum);
              }
          }
        }
      }
      double norm = 0;
      for (float v : f) norm += static_cast<double>(v) * v;
      if (!(norm > 0)) continue;
      const float inv = static_cast<float>(1.0 / std::sqrt(norm));
      for (float v : f) rows.push_back(v * inv);
      if (points) points->emplace_back(static_cast<float>(cx), static_cast<float>(cy));
    }
  const Eigen::Index m = static_cast<Eigen::Index>(rows.size() / static_cast<std::size_t>(dim));
  return Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(rows.data(), m, dim);
}

Eigen::MatrixXf trainVocabulary(const Eigen::MatrixXf& features, int words, std::uint64_t seed, int iterations) {
  if (words < 1) throw Error(ErrorCode::InvalidArgument, "a vocabulary needs at least one word");
  if (features.rows() < words)
    throw Error(ErrorCode::InvalidArgument, "cannot train " + std::to_string(words) + " words from " + std::to_string(features.rows()) +
                                                " features: draw more lines, add models or lower the vocabulary size");
  if (!features.allFinite()) throw Error(ErrorCode::InvalidArgument, "the features to cluster are not finite");
  cv::Mat data(static_cast<int>(features.rows()), static_cast<int>(features.cols()), CV_32F);
  for (int r = 0; r < data.rows; ++r)
    for (int c = 0; c < data.cols; ++c) data.at<float>(r, c) = features(r, c);
  cv::Mat labels, centers;
  cv::theRNG() = cv::RNG(seed);
  cv::kmeans(data, words, labels, cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, iterations, 1e-4), 1,
             cv::KMEANS_PP_CENTERS, centers);
  Eigen::MatrixXf out(words, features.cols());
  for (int r = 0; r < words; ++r)
    for (int c = 0; c < centers.cols; ++c) out(r, c) = centers.at<float>(r, c);
  return out;
}

TermCounts quantizeFeatures(const Eigen::MatrixXf& features, const Eigen::MatrixXf& vocabulary) {
  TermCounts out;
  if (features.rows() == 0) return out;
  if (features.cols() != vocabulary.cols())
    throw Error(ErrorCode::InvalidArgument, "features of dimension " + std::to_string(features.cols()) + " against a vocabulary of dimension " +
                                                std::to_string(vocabulary.cols()));
  // argmin_w |f - w|^2 = argmin_w |w|^2 - 2 f.w
  const Eigen::VectorXf wn = vocabulary.rowwise().squaredNorm();
  const Eigen::MatrixXf dots = features * vocabulary.transpose();
  std::vector<float> counts(static_cast<std::size_t>(vocabulary.rows()), 0.0f);
  for (Eigen::Index r = 0; r < dots.rows(); ++r) {
    Eigen::Index best = 0;
    (wn.transpose() - 2.0f * dots.row(r)).minCoeff(&best);
    counts[static_cast<std::size_t>(best)] += 1.0f;
  }
  for (std::size_t w = 0; w < counts.size(); ++w)
    if (counts[w] > 0) out.emplace_back(static_cast<std::uint32_t>(w), counts[w]);
  return out;
}

Eigen::VectorXf inverseDocumentFrequency(const std::vector<const TermCounts*>& documents, int words) {
  Eigen::VectorXf df = Eigen::VectorXf::Zero(words);
  for (const TermCounts* d : documents)
    for (const auto& [w, c] : *d)
      if (c > 0 && static_cast<int>(w) < words) df[static_cast<Eigen::Index>(w)] += 1.0f;
  Eigen::VectorXf idf(words);
  const double N = static_cast<double>(documents.size());
  for (int w = 0; w < words; ++w) idf[w] = df[w] > 0 ? static_cast<float>(std::log(N / df[w])) : 0.0f;
  return idf;
}

Eigen::VectorXf tfidf(const TermCounts& counts, const Eigen::VectorXf& idf) {
  Eigen::VectorXf v = Eigen::VectorXf::Zero(idf.size());
  double total = 0;
  for (const auto& wc : counts) total += wc.second;
  if (!(total > 0)) return v;
  for (const auto& [w, c] : counts) {
    if (static_cast<Eigen::Index>(w) >= idf.size())
      throw Error(ErrorCode::InvalidArgument, "word " + std::to_string(w) + " is outside a vocabulary of " + std::to_string(idf.size()));
    v[static_cast<Eigen::Index>(w)] = static_cast<float>(c / total) * idf[static_cast<Eigen::Index>(w)];
  }
  return v;
}

double cosineSimilarity(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  if (a.size() != b.size()) throw Error(ErrorCode::InvalidArgument, "cosine of vectors of different sizes");
  const double na = a.norm(), nb = b.norm();
  if (!(na > 0) || !(nb > 0)) return 0.0;
  return static_cast<double>(a.dot(b)) / (na * nb); // eq 3.5
}

} // namespace sb
