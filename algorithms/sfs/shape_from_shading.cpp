#include "algorithms/sfs/shape_from_shading.h"

#include <algorithm>
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"

namespace sb {

namespace {

// The cosine between (p, q, 1) and (a, b, 1), with its partial derivatives in p and q; clamped at 0.
double cosine(double p, double q, double a, double b, double& dp, double& dq) {
  const double np2 = 1 + p * p + q * q;
  const double den = std::sqrt(np2) * std::sqrt(1 + a * a + b * b);
  const double num = p * a + q * b + 1;
  if (num <= 0) {
    dp = dq = 0;
    return 0;
  }
  dp = (a - num * p / np2) / den;
  dq = (b - num * q / np2) / den;
  return num / den;
}

void checkInputs(const cv::Mat& image, const cv::Mat& mask, const char* what) {
  if (image.empty() || image.type() != CV_64F)
    throw Error(ErrorCode::InvalidArgument, std::string(what) + ": the image must be a non-empty one-channel CV_64F matrix");
  if (mask.size() != image.size() || mask.type() != CV_8U)
    throw Error(ErrorCode::InvalidArgument, std::string(what) + ": the mask must be CV_8U of the image's size");
  if (cv::countNonZero(mask) == 0) throw Error(ErrorCode::InvalidArgument, std::string(what) + ": the mask is empty");
  double lo = 0, hi = 0;
  cv::minMaxLoc(image, &lo, &hi);
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo < -1e-9 || hi > 1 + 1e-9)
    throw Error(ErrorCode::InvalidArgument, std::string(what) + ": intensities must be finite and in [0, 1]");
}

// z outside the mask reads as 0 (the occluding boundary), outside the image as its nearest pixel.
struct Grid {
  const cv::Mat& z;
  const cv::Mat& mask;
  double at(int i, int j) const {
    i = std::clamp(i, 0, z.rows - 1);
    j = std::clamp(j, 0, z.cols - 1);
    return mask.at<uchar>(i, j) ? z.at<double>(i, j) : 0.0;
  }
};

void checkParams(const SfsParams& p) {
  if (!(p.mu > 0) || !std::isfinite(p.mu)) throw Error(ErrorCode::InvalidArgument, "SFS: mu must be positive");
  if (p.iterations < 0 || p.iterations > 100000) throw Error(ErrorCode::InvalidArgument, "SFS: iterations out of range (0..100000)");
}

} // namespace

Reflectance::Reflectance(double p0_, double q0_, double w_, double K_) : p0(p0_), q0(q0_), w(w_), K(K_) {
  if (!std::isfinite(p0) || !std::isfinite(q0)) throw Error(ErrorCode::InvalidArgument, "reflectance: the light is not finite");
  if (!(w >= 0 && w <= 1)) throw Error(ErrorCode::InvalidArgument, "reflectance: the specular share w must be in [0, 1]");
  if (!(K >= 1)) throw Error(ErrorCode::InvalidArgument, "reflectance: the specular exponent K must be >= 1");
  const Eigen::Vector3d h = lightDirection() + Eigen::Vector3d::UnitZ(); // half vector of light and viewer
  ph = h.x() / h.z();
  qh = h.y() / h.z();
}

Reflectance Reflectance::fromLight(const Eigen::Vector3d& d, double w, double K) {
  if (!(d.z() > 0) || !d.allFinite()) throw Error(ErrorCode::InvalidArgument, "the light must come from the viewer's side (z > 0)");
  return Reflectance(d.x() / d.z(), d.y() / d.z(), w, K);
}

Eigen::Vector3d Reflectance::lightDirection() const { return Eigen::Vector3d(p0, q0, 1).normalized(); }

double Reflectance::eval(double p, double q, double& dRdp, double& dRdq) const {
  double dp = 0, dq = 0;
  const double rd = cosine(p, q, p0, q0, dp, dq);
  dRdp = (1 - w) * dp;
  dRdq = (1 - w) * dq;
  double value = (1 - w) * rd;
  if (w > 0) {
    double hp = 0, hq = 0;
    const double rh = cosine(p, q, ph, qh, hp, hq);
    if (rh > 0) {
      const double rs = std::pow(rh, K), drs = K * std::pow(rh, K - 1);
      value += w * rs;
      dRdp += w * drs * hp;
      dRdq += w * drs * hq;
    }
  }
  return value;
}

double Reflectance::operator()(double p, double q) const {
  double a = 0, b = 0;
  return eval(p, q, a, b);
}

cv::Mat renderShading(const cv::Mat& height, const Reflectance& R) {
  if (height.empty() || height.type() != CV_64F) throw Error(ErrorCode::InvalidArgument, "render: the height must be CV_64F");
  cv::Mat img(height.size(), CV_64F, cv::Scalar(0));
  for (int i = 0; i < height.rows; ++i)
    for (int j = 0; j < height.cols; ++j) {
      const int jl = std::max(j - 1, 0), jr = std::min(j + 1, height.cols - 1);
      const int iu = std::max(i - 1, 0), id = std::min(i + 1, height.rows - 1);
      const double p = jr > jl ? -(height.at<double>(i, jr) - height.at<double>(i, jl)) / (jr - jl) : 0.0;
      const double q = id > iu ? -(height.at<double>(id, j) - height.at<double>(iu, j)) / (id - iu) : 0.0;
      img.at<double>(i, j) = R(p, q);
    }
  return img;
}

void sphereHeight(int size, double r, cv::Mat& height, cv::Mat& mask) {
  if (size < 8 || !(r > 2) || r > 0.5 * size) throw Error(ErrorCode::InvalidArgument, "sphere: needs size >= 8 and 2 < radius <= size / 2");
  height = cv::Mat(size, size, CV_64F, cv::Scalar(0));
  mask = cv::Mat(size, size, CV_8U, cv::Scalar(0));
  const double c = 0.5 * (size - 1);
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      const double x = j - c, y = i - c, d2 = r * r - x * x - y * y;
      if (d2 <= 0) continue;
      height.at<double>(i, j) = std::sqrt(d2);
      mask.at<uchar>(i, j) = 255;
    }
}

void vaseHeight(int size, cv::Mat& height, cv::Mat& mask) {
  if (size < 8) throw Error(ErrorCode::InvalidArgument, "vase: needs size >= 8");
  height = cv::Mat(size, size, CV_64F, cv::Scalar(0));
  mask = cv::Mat(size, size, CV_8U, cv::Scalar(0));
  const double s = size - 1; // x in [-0.5, 0.5] across the columns, y in [0, 1] down the rows
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      const double x = j / s - 0.5, y = i / s;
      const double f = 0.15 - 0.1 * y * std::pow(6 * y + 1, 2) * std::pow(y - 1, 2) * (3 * y - 2);
      const double d2 = f * f - x * x;
      if (d2 <= 0) continue;
      height.at<double>(i, j) = std::sqrt(d2) * s; // in pixels
      mask.at<uchar>(i, j) = 255;
    }
}

SfsResult yangHan(const cv::Mat& image, const cv::Mat& mask, const Reflectance& R, const SfsParams& params, const ProgressFn& progress) {
  checkInputs(image, mask, "Yang-Han SFS");
  checkParams(params);
  Timer t;
  SfsResult out;
  cv::Mat z(image.size(), CV_64F, cv::Scalar(0));
  cv::Mat r(image.size(), CV_64F, cv::Scalar(0)), rp(image.size(), CV_64F, cv::Scalar(0)), rq(image.size(), CV_64F, cv::Scalar(0));
  const Grid g{z, mask};
  const int rows = image.rows, cols = image.cols;
  const auto residuals = [&] {
    double e = 0;
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) {
        if (!mask.at<uchar>(i, j)) continue;
        const double p = -(g.at(i, j + 1) - g.at(i, j - 1)) / 2, q = -(g.at(i + 1, j) - g.at(i - 1, j)) / 2;
        double dp = 0, dq = 0;
        const double res = image.at<double>(i, j) - R.eval(p, q, dp, dq);
        r.at<double>(i, j) = res;
        rp.at<double>(i, j) = res * dp;
        rq.at<double>(i, j) = res * dq;
        e += res * res;
      }
    return e;
  };
  const auto term = [&](const cv::Mat& m, int i, int j) {
    return i >= 0 && j >= 0 && i < rows && j < cols && mask.at<uchar>(i, j) ? m.at<double>(i, j) : 0.0;
  };
  cv::Mat grad(image.size(), CV_64F, cv::Scalar(0));
  for (int it = 0; it < params.iterations; ++it) {
    out.energy.push_back(residuals());
    // dE/dz_kl from the residuals of its four neighbours (eq 4.7's 13 points).
    for (int k = 0; k < rows; ++k)
      for (int l = 0; l < cols; ++l)
        if (mask.at<uchar>(k, l))
          grad.at<double>(k, l) = term(rp, k, l - 1) - term(rp, k, l + 1) + term(rq, k - 1, l) - term(rq, k + 1, l);
    z -= params.mu * grad;
    z.setTo(0, mask == 0);
    reportProgress(progress, (it + 1.0) / params.iterations, "Yang-Han SFS");
  }
  out.energy.push_back(residuals());
  out.height = z;
  out.ms = t.milliseconds();
  return out;
}

SfsResult tsaiShah(const cv::Mat& image, const cv::Mat& mask, const Reflectance& R, const TsaiShahParams& params,
                   const ProgressFn& progress) {
  checkInputs(image, mask, "Tsai-Shah SFS");
  if (params.iterations < 0 || params.iterations > 100000)
    throw Error(ErrorCode::InvalidArgument, "Tsai-Shah SFS: iterations out of range (0..100000)");
  if (!(params.W > 0) || !std::isfinite(params.W) || !(params.S0 > 0) || !std::isfinite(params.S0))
    throw Error(ErrorCode::InvalidArgument, "Tsai-Shah SFS: W and S0 must be positive");
  Timer t;
  SfsResult out;
  cv::Mat z(image.size(), CV_64F, cv::Scalar(0)), next(image.size(), CV_64F, cv::Scalar(0));
  cv::Mat S(image.size(), CV_64F, cv::Scalar(params.S0));
  const Grid g{z, mask};
  const int rows = image.rows, cols = image.cols;
  // f = E - R at every mask pixel from the backward differences; optionally the Kalman step.
  const auto sweep = [&](bool step) {
    double e = 0;
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) {
        if (!mask.at<uchar>(i, j)) continue;
        const double zij = z.at<double>(i, j);
        const double p = -(zij - g.at(i, j - 1)), q = -(zij - g.at(i - 1, j));
        double dp = 0, dq = 0;
        const double f = image.at<double>(i, j) - R.eval(p, q, dp, dq);
        e += f * f;
        if (!step) continue;
        const double df = dp + dq; // d f / d z_ij, as dp/dz_ij = dq/dz_ij = -1
        double& s = S.at<double>(i, j);
        const double K = s * df / (params.W + df * df * s);
        next.at<double>(i, j) = zij - K * f;
        s *= 1 - K * df;
      }
    return e;
  };
  for (int it = 0; it < params.iterations; ++it) {
    out.energy.push_back(sweep(true));
    next.copyTo(z);
    reportProgress(progress, (it + 1.0) / params.iterations, "Tsai-Shah SFS");
  }
  out.energy.push_back(sweep(false));
  out.height = z;
  out.ms = t.milliseconds();
  return out;
}

SfsErrors sfsErrors(const cv::Mat& height, const cv::Mat& truth, const cv::Mat& mask) {
  if (height.size() != truth.size() || height.size() != mask.size() || height.type() != CV_64F || truth.type() != CV_64F ||
      mask.type() != CV_8U)
    throw Error(ErrorCode::InvalidArgument, "SFS errors: height, truth (CV_64F) and mask (CV_8U) must have one size");
  SfsErrors e;
  double sz = 0, sg = 0, szz = 0, szg = 0;
  for (int i = 0; i < mask.rows; ++i)
    for (int j = 0; j < mask.cols; ++j) {
      if (!mask.at<uchar>(i, j)) continue;
      const double z = height.at<double>(i, j), g = truth.at<double>(i, j);
      sz += z, sg += g, szz += z * z, szg += z * g;
      ++e.pixels;
    }
  if (e.pixels == 0) throw Error(ErrorCode::InvalidArgument, "SFS errors: the mask is empty");
  const double n = e.pixels, var = szz / n - (sz / n) * (sz / n);
  e.scale = var > 1e-18 ? (szg / n - (sz / n) * (sg / n)) / var : 0.0;
  e.offset = sg / n - e.scale * sz / n;
  const auto aligned = [&](int i, int j) { return e.scale * height.at<double>(i, j) + e.offset; };
  double s1 = 0, s2 = 0;
  for (int i = 0; i < mask.rows; ++i)
    for (int j = 0; j < mask.cols; ++j) {
      if (!mask.at<uchar>(i, j)) continue;
      const double d = std::abs(aligned(i, j) - truth.at<double>(i, j));
      s1 += d, s2 += d * d;
    }
  e.depthMean = s1 / n;
  e.depthStd = std::sqrt(std::max(0.0, s2 / n - e.depthMean * e.depthMean));
  double gsum = 0, asum = 0;
  int inner = 0;
  for (int i = 1; i + 1 < mask.rows; ++i)
    for (int j = 1; j + 1 < mask.cols; ++j) {
      if (!mask.at<uchar>(i, j) || !mask.at<uchar>(i - 1, j) || !mask.at<uchar>(i + 1, j) || !mask.at<uchar>(i, j - 1) ||
          !mask.at<uchar>(i, j + 1))
        continue;
      const double p = -(aligned(i, j + 1) - aligned(i, j - 1)) / 2, q = -(aligned(i + 1, j) - aligned(i - 1, j)) / 2;
      const double pg = -(truth.at<double>(i, j + 1) - truth.at<double>(i, j - 1)) / 2;
      const double qg = -(truth.at<double>(i + 1, j) - truth.at<double>(i - 1, j)) / 2;
      gsum += std::hypot(p - pg, q - qg);
      const double c = (p * pg + q * qg + 1) / (std::sqrt(1 + p * p + q * q) * std::sqrt(1 + pg * pg + qg * qg));
      asum += std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
      ++inner;
    }
  if (inner > 0) {
    e.gradMean = gsum / inner;
    e.normalDegMean = asum / inner;
  }
  return e;
}

} // namespace sb

namespace sb {

TriMesh reliefMesh(const cv::Mat& height, const cv::Mat& mask, double heightScale) {
  if (height.empty() || height.type() != CV_64F || mask.size() != height.size() || mask.type() != CV_8U)
    throw Error(ErrorCode::InvalidArgument, "relief mesh: a CV_64F height and a CV_8U mask of one size");
  cv::Mat id(height.size(), CV_32S, cv::Scalar(-1));
  std::vector<Eigen::Vector3d> V;
  for (int i = 0; i < height.rows; ++i)
    for (int j = 0; j < height.cols; ++j)
      if (mask.at<uchar>(i, j)) {
        id.at<int>(i, j) = static_cast<int>(V.size());
        V.emplace_back(j, -i, heightScale * height.at<double>(i, j));
      }
  std::vector<Eigen::Vector3i> F;
  for (int i = 0; i + 1 < height.rows; ++i)
    for (int j = 0; j + 1 < height.cols; ++j) {
      const int a = id.at<int>(i, j), b = id.at<int>(i, j + 1), c = id.at<int>(i + 1, j), d = id.at<int>(i + 1, j + 1);
      if (a < 0 || b < 0 || c < 0 || d < 0) continue;
      F.emplace_back(a, c, d); // counter-clockwise seen from +z (y up)
      F.emplace_back(a, d, b);
    }
  if (F.empty()) throw Error(ErrorCode::InvalidArgument, "relief mesh: the mask holds no 2 x 2 block of pixels");
  TriMesh m;
  m.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (std::size_t k = 0; k < V.size(); ++k) m.V.row(static_cast<Eigen::Index>(k)) = V[k].transpose();
  m.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (std::size_t k = 0; k < F.size(); ++k) m.F.row(static_cast<Eigen::Index>(k)) = F[k].transpose();
  return m;
}

cv::Mat heightPreview(const cv::Mat& height, const cv::Mat& mask) {
  if (height.empty() || height.type() != CV_64F || mask.size() != height.size() || mask.type() != CV_8U)
    throw Error(ErrorCode::InvalidArgument, "height preview: a CV_64F height and a CV_8U mask of one size");
  double lo = 0, hi = 0;
  if (cv::countNonZero(mask) > 0) cv::minMaxLoc(height, &lo, &hi, nullptr, nullptr, mask);
  cv::Mat preview;
  const double a = hi > lo ? 254.0 / (hi - lo) : 0.0;
  height.convertTo(preview, CV_8U, a, 1.0 - a * lo + (hi > lo ? 0.0 : 127.0));
  preview.setTo(0, mask == 0);
  return preview;
}

} // namespace sb
