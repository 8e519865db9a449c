#include "algorithms/sfs/shape_from_shading.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/surface_locator.h"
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

std::vector<std::string> patternHeightNames() { return {"abdominals", "emblem"}; }

void patternHeight(const std::string& name, int size, cv::Mat& height, cv::Mat& mask) {
  if (size < 16) throw Error(ErrorCode::InvalidArgument, "pattern relief: needs size >= 16");
  if (name != "abdominals" && name != "emblem") throw Error(ErrorCode::InvalidArgument, "no relief pattern '" + name + "' (there is: abdominals, emblem)");
  height = cv::Mat(size, size, CV_64F, cv::Scalar(0));
  mask = cv::Mat(size, size, CV_8U, cv::Scalar(0));
  const double s = size - 1;
  const auto dome = [](double d) { return d < 1 ? 0.5 * (1 + std::cos(M_PI * d)) : 0.0; }; // 1 at 0, flat 0 from 1 on, C1
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      const double x = 2 * j / s - 1, y = 2 * i / s - 1; // [-1, 1], y down
      double z = 0;
      bool inside = false;
      if (name == "abdominals") {
        inside = true; // the photo is skin all over; the pads reach 0.95 of the inscribed circle's radius
        // Pads centred at x = +-0.3, y = -0.5, 0, 0.5; each the larger of the pad domes (grooves where they meet).
        for (double cx : {-0.3, 0.3})
          for (double cy : {-0.5, 0.0, 0.5}) {
            const double d = std::hypot((x - cx) / 0.28, (y - cy) / 0.25);
            z = std::max(z, dome(d));
          }
        z *= 0.09 * size;
      } else {
        inside = true;
        const double r = std::hypot(x, y);
        z = 0.08 * size * (dome(std::abs(r - 0.7) / 0.18) + 0.8 * dome(r / 0.3));
      }
      if (!inside) continue;
      height.at<double>(i, j) = z;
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

void meshHeight(const TriMesh& mesh, int size, cv::Mat& height, cv::Mat& mask, double margin) {
  if (mesh.empty()) throw Error(ErrorCode::InvalidMesh, "mesh height: the mesh is empty");
  if (size < 8 || !(margin >= 0 && margin < 0.5)) throw Error(ErrorCode::InvalidArgument, "mesh height: needs size >= 8 and a margin in [0, 0.5)");
  const BoundingBox b = boundingBox(mesh);
  const double w = b.max.x() - b.min.x(), h = b.max.y() - b.min.y();
  if (!(std::max(w, h) > 0)) throw Error(ErrorCode::InvalidMesh, "mesh height: the mesh is seen edge-on from +z");
  const double s = size * (1 - 2 * margin) / std::max(w, h); // pixels per mesh unit
  const double cx = 0.5 * (b.min.x() + b.max.x()), cy = 0.5 * (b.min.y() + b.max.y()), top = b.max.z() + 1 + b.diagonal();
  const SurfaceLocator loc(mesh);
  height = cv::Mat(size, size, CV_64F, cv::Scalar(0));
  mask = cv::Mat(size, size, CV_8U, cv::Scalar(0));
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      const double x = cx + (j + 0.5 - 0.5 * size) / s, y = cy - (i + 0.5 - 0.5 * size) / s;
      const auto hit = loc.firstHit(Eigen::Vector3d(x, y, top), Eigen::Vector3d(0, 0, -1));
      if (!hit) continue;
      height.at<double>(i, j) = (hit->point.z() - b.min.z()) * s;
      mask.at<uchar>(i, j) = 255;
    }
  if (cv::countNonZero(mask) == 0) throw Error(ErrorCode::InvalidMesh, "mesh height: no ray hits the mesh");
}

SfsResult yangHan(const cv::Mat& image, const cv::Mat& mask, const Reflectance& R, const SfsParams& params, const ProgressFn& progress) {
  checkInputs(image, mask, "Yang-Han SFS");
  checkParams(params);
  Timer t;
  SfsResult out;
  const int rows = image.rows, cols = image.cols;
  // z is 0 outside the mask (the occluding boundary) and padded by its nearest
  // pixel at the image border; the residual terms r R_p, r R_q are padded by 0.
  cv::Mat z(image.size(), CV_64F, cv::Scalar(0)), zp;
  cv::Mat rp(rows + 2, cols + 2, CV_64F, cv::Scalar(0)), rq(rows + 2, cols + 2, CV_64F, cv::Scalar(0));
  std::vector<double> rowEnergy(static_cast<std::size_t>(rows));
  const auto residuals = [&] {
    cv::copyMakeBorder(z, zp, 1, 1, 1, 1, cv::BORDER_REPLICATE);
    cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
      for (int i = range.start; i < range.end; ++i) {
        const double *up = zp.ptr<double>(i), *mid = zp.ptr<double>(i + 1), *down = zp.ptr<double>(i + 2);
        const double* img = image.ptr<double>(i);
        const uchar* m = mask.ptr<uchar>(i);
        double* rpRow = rp.ptr<double>(i + 1) + 1;
        double* rqRow = rq.ptr<double>(i + 1) + 1;
        double e = 0;
        for (int j = 0; j < cols; ++j) {
          if (!m[j]) continue;
          const double p = -(mid[j + 2] - mid[j]) / 2, q = -(down[j + 1] - up[j + 1]) / 2;
          double dp = 0, dq = 0;
          const double res = img[j] - R.eval(p, q, dp, dq);
          rpRow[j] = res * dp;
          rqRow[j] = res * dq;
          e += res * res;
        }
        rowEnergy[static_cast<std::size_t>(i)] = e;
      }
    });
    double e = 0;
    for (double v : rowEnergy) e += v; // in row order: the same sum on any thread count
    return e;
  };
  for (int it = 0; it < params.iterations; ++it) {
    out.energy.push_back(residuals());
    // dE/dz_kl from the residuals of its four neighbours (eq 4.7's 13 points).
    cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
      for (int k = range.start; k < range.end; ++k) {
        const double *rpMid = rp.ptr<double>(k + 1), *rqUp = rq.ptr<double>(k), *rqDown = rq.ptr<double>(k + 2);
        const uchar* m = mask.ptr<uchar>(k);
        double* zRow = z.ptr<double>(k);
        for (int l = 0; l < cols; ++l)
          if (m[l]) zRow[l] -= params.mu * (rpMid[l] - rpMid[l + 2] + rqUp[l + 1] - rqDown[l + 1]);
      }
    });
    reportProgress(progress, (it + 1.0) / params.iterations, "Yang-Han SFS");
  }
  out.energy.push_back(residuals());
  if (!cv::checkRange(z) || !std::isfinite(out.energy.back()))
    throw Error(ErrorCode::NumericalFailure, "Yang-Han SFS diverged (non-finite heights): lower mu (now " + std::to_string(params.mu) + ")");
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
  const int rows = image.rows, cols = image.cols;
  cv::Mat z(image.size(), CV_64F, cv::Scalar(0)), zp;
  cv::Mat S(image.size(), CV_64F, cv::Scalar(params.S0));
  std::vector<double> rowEnergy(static_cast<std::size_t>(rows));
  // f = E - R at every mask pixel from the backward differences (z padded by
  // its nearest pixel, 0 outside the mask); with `step`, the Kalman update
  // written into z itself: every pixel reads the padded copy of the previous
  // iterate (Jacobi).
  const auto sweep = [&](bool step) {
    cv::copyMakeBorder(z, zp, 1, 1, 1, 1, cv::BORDER_REPLICATE);
    cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
      for (int i = range.start; i < range.end; ++i) {
        const double *up = zp.ptr<double>(i), *mid = zp.ptr<double>(i + 1);
        const double* img = image.ptr<double>(i);
        const uchar* m = mask.ptr<uchar>(i);
        double* zRow = z.ptr<double>(i);
        double* sRow = S.ptr<double>(i);
        double e = 0;
        for (int j = 0; j < cols; ++j) {
          if (!m[j]) continue;
          const double zij = mid[j + 1];
          const double p = -(zij - mid[j]), q = -(zij - up[j + 1]);
          double dp = 0, dq = 0;
          const double f = img[j] - R.eval(p, q, dp, dq);
          e += f * f;
          if (!step) continue;
          const double df = dp + dq; // d f / d z_ij, as dp/dz_ij = dq/dz_ij = -1
          double& s = sRow[j];
          const double K = s * df / (params.W + df * df * s);
          zRow[j] = zij - K * f;
          s *= 1 - K * df;
        }
        rowEnergy[static_cast<std::size_t>(i)] = e;
      }
    });
    double e = 0;
    for (double v : rowEnergy) e += v;
    return e;
  };
  for (int it = 0; it < params.iterations; ++it) {
    out.energy.push_back(sweep(true));
    reportProgress(progress, (it + 1.0) / params.iterations, "Tsai-Shah SFS");
  }
  out.energy.push_back(sweep(false));
  if (!cv::checkRange(z) || !std::isfinite(out.energy.back()))
    throw Error(ErrorCode::NumericalFailure, "Tsai-Shah SFS diverged (non-finite heights): raise W or use fewer iterations");
  out.height = z;
  out.ms = t.milliseconds();
  return out;
}

const ParamSchema<ShapeFromShadingOptions>& shapeFromShadingSchema() {
  using O = ShapeFromShadingOptions;
  static const ParamSchema<O> schema = [] {
    ParamSchema<O> s("shape from shading", "thesis 4.3.2.1; Yang & Han 2007; Tsai & Shah 1994");
    s.choice("Method", "Method", +[](O& o) -> std::string& { return o.method; }, {"yang-han", "tsai-shah", "height-lm"},
             "Yang-Han descent on the hybrid reflectance, the Tsai-Shah linear baseline, or height-lm (Levenberg-Marquardt on the "
             "heights, coarse to fine: a method that reconstructs)",
             "thesis 4.3.2.1; Szeliski 1991")
        .real("Mu", "Step mu", +[](O& o) -> double& { return o.yangHan.mu; }, 1e-6, 10, "",
              "Yang-Han gradient step (0.5 distorts the relief, Fig. 56)", "thesis 4.4, Fig. 56")
        .integer("Iterations", "Iterations (Yang-Han)", +[](O& o) -> int& { return o.yangHan.iterations; }, 0, 100000, "",
                 "gradient steps of Yang-Han", "thesis 4.4")
        .integer("TsaiShahIterations", "Iterations (Tsai-Shah)", +[](O& o) -> int& { return o.tsaiShah.iterations; }, 0, 100000,
                 "", "Newton steps of Tsai-Shah (usually 1-2 on synthetic images)", "Tsai & Shah 1994")
        .real("KalmanNoise", "Measurement noise W (Tsai-Shah)", +[](O& o) -> double& { return o.tsaiShah.W; }, 1e-12, 1, "",
              "the measurement noise of Tsai-Shah's Kalman form", "Tsai & Shah 1994")
        .real("InitialVariance", "Initial variance S0 (Tsai-Shah)", +[](O& o) -> double& { return o.tsaiShah.S0; }, 1e-12, 1e12,
              "", "the initial state variance of Tsai-Shah's Kalman form", "Tsai & Shah 1994")
        .real("Smoothness", "Smoothness lambda (height-lm)", +[](O& o) -> double& { return o.heightLm.smoothness; }, 0, 10, "",
              "weight of the squared Laplacian of the heights per pixel (tuned on the vase at 128 px)", "Szeliski 1991")
        .integer("CoarseIterations", "Coarsest-level steps (height-lm)", +[](O& o) -> int& { return o.heightLm.iterations; }, 0, 10000,
                 "", "Levenberg-Marquardt steps at the pyramid's coarsest level", "Szeliski 1991")
        .integer("RefineIterations", "Steps per finer level (height-lm)", +[](O& o) -> int& { return o.heightLm.refineIterations; }, 0,
                 10000, "", "Levenberg-Marquardt steps at each finer level", "Szeliski 1991")
        .integer("CoarsestSize", "Coarsest side (height-lm)", +[](O& o) -> int& { return o.heightLm.coarsest; }, 4, 100000, "px",
                 "the pyramid halves the image while its smaller side stays at least this", "Szeliski 1991")
        .integer("DirectLimit", "Direct-solve limit (height-lm)", +[](O& o) -> int& { return o.heightLm.directLimit; }, 0, 100000000,
                 "unknowns", "levels with up to this many inside pixels are solved by sparse Cholesky, larger ones by CG",
                 "algorithms/sfs/height_from_shading.h")
        .integer("CgIterations", "CG iterations (height-lm)", +[](O& o) -> int& { return o.heightLm.cgIterations; }, 1, 100000, "",
                 "Jacobi-preconditioned conjugate-gradient iterations per step on the larger levels (matrix-free)", "algorithms/sfs/height_from_shading.h")
        .real("Omega", "Specular share w", +[](O& o) -> double& { return o.omega; }, 0, 1, "",
              "share of the specular term in the hybrid reflectance", "thesis eq 4.6")
        .real("Exponent", "Specular exponent K", +[](O& o) -> double& { return o.exponent; }, 1, 1000, "",
              "sharpness of the specular term", "thesis eq 4.6")
        .real("LightX", "Light x", +[](O& o) -> double& { return o.light.x(); }, -1e3, 1e3, "", "light direction along the columns",
              "thesis 4.3.2.1")
        .real("LightY", "Light y", +[](O& o) -> double& { return o.light.y(); }, -1e3, 1e3, "", "light direction down the rows",
              "thesis 4.3.2.1")
        .real("LightZ", "Light z", +[](O& o) -> double& { return o.light.z(); }, 1e-6, 1e3, "",
              "light direction towards the viewer (> 0)", "thesis 4.3.2.1");
    return s;
  }();
  return schema;
}

SfsResult shapeFromShading(const cv::Mat& image, const cv::Mat& mask, const ShapeFromShadingOptions& o, const ProgressFn& progress) {
  if (o.method == "tsai-shah") return tsaiShah(image, mask, o.reflectance(), o.tsaiShah, progress);
  if (o.method == "yang-han") return yangHan(image, mask, o.reflectance(), o.yangHan, progress);
  if (o.method == "height-lm") return heightFromShading(image, mask, o.reflectance(), o.heightLm, progress);
  throw Error(ErrorCode::InvalidArgument, "shape from shading: unknown method '" + o.method + "' (yang-han, tsai-shah or height-lm)");
}

namespace {
// The gradient and normal errors of a z scaled by a (the offset changes neither) against the truth, over
// the pixels whose four neighbours are inside too (central differences): mean |(p, q) - (p, q)_gt| and
// the mean angle between the normals, in degrees.
struct SlopeErrors {
  double gradMean = 0, normalDegMean = 0;
};
SlopeErrors slopeErrors(const cv::Mat& height, const cv::Mat& truth, const cv::Mat& mask, double a) {
  double gsum = 0, asum = 0;
  int count = 0;
  for (int i = 1; i + 1 < mask.rows; ++i)
    for (int j = 1; j + 1 < mask.cols; ++j) {
      if (!mask.at<uchar>(i, j) || !mask.at<uchar>(i - 1, j) || !mask.at<uchar>(i + 1, j) || !mask.at<uchar>(i, j - 1) ||
          !mask.at<uchar>(i, j + 1))
        continue;
      const double p = -a * (height.at<double>(i, j + 1) - height.at<double>(i, j - 1)) / 2;
      const double q = -a * (height.at<double>(i + 1, j) - height.at<double>(i - 1, j)) / 2;
      const double pg = -(truth.at<double>(i, j + 1) - truth.at<double>(i, j - 1)) / 2;
      const double qg = -(truth.at<double>(i + 1, j) - truth.at<double>(i - 1, j)) / 2;
      gsum += std::hypot(p - pg, q - qg);
      const double c = (p * pg + q * qg + 1) / (std::sqrt(1 + p * p + q * q) * std::sqrt(1 + pg * pg + qg * qg));
      asum += std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
      ++count;
    }
  SlopeErrors e;
  if (count > 0) e = {gsum / count, asum / count};
  return e;
}
} // namespace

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
  e.freeScale = var > 1e-18 ? (szg / n - (sz / n) * (sg / n)) / var : 0.0;
  e.scale = std::max(0.0, e.freeScale); // the quadratic's minimum over a >= 0
  e.offset = sg / n - e.scale * sz / n;
  e.normalDegFree = slopeErrors(height, truth, mask, e.freeScale).normalDegMean;
  double s1 = 0, s2 = 0;
  for (int i = 0; i < mask.rows; ++i)
    for (int j = 0; j < mask.cols; ++j) {
      if (!mask.at<uchar>(i, j)) continue;
      const double d = std::abs(e.scale * height.at<double>(i, j) + e.offset - truth.at<double>(i, j));
      s1 += d, s2 += d * d;
    }
  e.depthMean = s1 / n;
  e.depthStd = std::sqrt(std::max(0.0, s2 / n - e.depthMean * e.depthMean));
  const SlopeErrors slope = slopeErrors(height, truth, mask, e.scale);
  e.gradMean = slope.gradMean;
  e.normalDegMean = slope.normalDegMean;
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


const ParamSchema<ReliefMeshParams>& reliefMeshSchema() {
  using P = ReliefMeshParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("relief mesh", "thesis 4.3.2.1");
    s.real("HeightScale", "Height scale", +[](P& p) -> double& { return p.heightScale; }, -1e6, 1e6, "",
           "multiplies the heights; a negative scale engraves the relief, 0 flattens it")
        .integer("TargetTriangles", "Target triangles", +[](P& p) -> int& { return p.targetTriangles; }, 0, 2147483647, "",
                 "quadric decimation target (0: the full grid)");
    return s;
  }();
  return schema;
}
} // namespace sb
