#include "algorithms/descriptors/shape2d.h"

#include <cmath>
#include <complex>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"

namespace sb {

namespace {

void checkSilhouette(const cv::Mat& s, const char* what) {
  if (s.empty() || s.type() != CV_8U) throw Error(ErrorCode::InvalidArgument, std::string(what) + ": the silhouette must be a non-empty CV_8U image");
  if (cv::countNonZero(s) == 0) throw Error(ErrorCode::InvalidArgument, std::string(what) + ": the silhouette is empty (no shape pixels)");
}

// The silhouette in the unit disk around its centroid, the farthest shape pixel
// on the rim: the (rho, theta) of the lattice points over the disk that fall on the shape.
struct DiskSample {
  double rho, theta;
};

std::vector<DiskSample> diskSamples(const cv::Mat& silhouette, int grid) {
  const cv::Moments mo = cv::moments(silhouette > 0, true);
  const double cx = mo.m10 / mo.m00, cy = mo.m01 / mo.m00;
  std::vector<cv::Point> pts;
  cv::findNonZero(silhouette, pts);
  double R = 0;
  for (const auto& q : pts) R = std::max(R, std::hypot(q.x - cx, q.y - cy));
  R += 0.5; // the pixel's extent
  std::vector<DiskSample> inside;
  const double h = 2.0 / grid;
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      const double u = -1 + (j + 0.5) * h, v = -1 + (i + 0.5) * h, rho = std::hypot(u, v);
      if (rho > 1) continue;
      const int x = static_cast<int>(std::lround(cx + u * R)), y = static_cast<int>(std::lround(cy + v * R));
      if (x < 0 || y < 0 || x >= silhouette.cols || y >= silhouette.rows || !silhouette.at<uchar>(y, x)) continue;
      inside.push_back({rho, std::atan2(v, u)});
    }
  return inside;
}

double factorial(int k) {
  double f = 1;
  for (int i = 2; i <= k; ++i) f *= i;
  return f;
}

} // namespace

Polyline2 silhouetteContour(const cv::Mat& silhouette) {
  checkSilhouette(silhouette, "contour");
  cv::Mat bin = silhouette > 0;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(bin, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::size_t best = 0;
  double area = -1;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    const double a = std::abs(cv::contourArea(contours[i])) + static_cast<double>(contours[i].size()) * 1e-9;
    if (a > area) area = a, best = i;
  }
  if (contours.empty() || contours[best].size() < 3) throw Error(ErrorCode::InvalidArgument, "contour: the shape has no boundary of 3 or more pixels");
  Polyline2 out;
  for (const auto& p : contours[best]) out.points.emplace_back(p.x, p.y);
  return out;
}

Polyline2 resampleClosed(const Polyline2& c, int count) {
  if (c.points.size() < 2 || count < 3) throw Error(ErrorCode::InvalidArgument, "resample: a closed curve of 2 or more points into 3 or more");
  const std::size_t n = c.points.size();
  std::vector<double> cum(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) cum[i + 1] = cum[i] + (c.points[(i + 1) % n] - c.points[i]).norm();
  const double total = cum[n];
  if (!(total > 0)) throw Error(ErrorCode::InvalidArgument, "resample: the curve has no length");
  Polyline2 out;
  std::size_t seg = 0;
  for (int k = 0; k < count; ++k) {
    const double s = total * k / count;
    while (seg + 1 < n && cum[seg + 1] < s) ++seg;
    const double len = cum[seg + 1] - cum[seg];
    const double t = len > 0 ? (s - cum[seg]) / len : 0.0;
    out.points.push_back(c.points[seg] + t * (c.points[(seg + 1) % n] - c.points[seg]));
  }
  return out;
}

Eigen::VectorXd fourierDescriptor(const cv::Mat& silhouette, const FourierParams& p) {
  if (p.samples < 8 || p.coefficients < 1 || p.coefficients >= p.samples / 2)
    throw Error(ErrorCode::InvalidArgument, "Fourier descriptor: samples >= 8 and 1 <= coefficients < samples / 2");
  const Polyline2 c = resampleClosed(silhouetteContour(silhouette), p.samples);
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& q : c.points) centroid += q;
  centroid /= static_cast<double>(c.points.size());
  cv::Mat r(1, p.samples, CV_64F);
  for (int k = 0; k < p.samples; ++k) r.at<double>(0, k) = (c.points[static_cast<std::size_t>(k)] - centroid).norm();
  cv::Mat F;
  cv::dft(r, F, cv::DFT_COMPLEX_OUTPUT);
  const auto mag = [&](int k) { return std::hypot(F.at<cv::Vec2d>(0, k)[0], F.at<cv::Vec2d>(0, k)[1]); };
  const double f0 = mag(0);
  if (!(f0 > 0)) throw Error(ErrorCode::InvalidArgument, "Fourier descriptor: a degenerate shape (zero centroid distance)");
  Eigen::VectorXd d(p.coefficients);
  for (int k = 1; k <= p.coefficients; ++k) d[k - 1] = mag(k) / f0;
  return d;
}

double zernikeRadial(int n, int m, double rho) {
  m = std::abs(m);
  if (m > n || (n - m) % 2) throw Error(ErrorCode::InvalidArgument, "Zernike: needs |m| <= n and n - |m| even");
  double r = 0;
  for (int s = 0; s <= (n - m) / 2; ++s)
    r += (s % 2 ? -1.0 : 1.0) * factorial(n - s) / (factorial(s) * factorial((n + m) / 2 - s) * factorial((n - m) / 2 - s)) *
         std::pow(rho, n - 2 * s);
  return r;
}

Eigen::VectorXd zernikeDescriptor(const cv::Mat& silhouette, const ZernikeParams& p) {
  checkSilhouette(silhouette, "Zernike");
  if (p.order < 1 || p.order > 30 || p.grid < 8 || p.grid > 2048) throw Error(ErrorCode::InvalidArgument, "Zernike: order 1..30, grid 8..2048");
  const std::vector<DiskSample> inside = diskSamples(silhouette, p.grid);
  const double h = 2.0 / p.grid;
  const double dA = h * h;
  // Per sample: the powers of rho and e^{-i m theta} (m = 0..order); per (n, m): the radial coefficients.
  const int N = p.order;
  std::vector<double> rhoPow(inside.size() * (N + 1));
  std::vector<std::complex<double>> phase(inside.size() * (N + 1));
  for (std::size_t k = 0; k < inside.size(); ++k) {
    double rp = 1;
    const std::complex<double> step = std::polar(1.0, -inside[k].theta);
    std::complex<double> ph = 1;
    for (int i = 0; i <= N; ++i) {
      rhoPow[k * (N + 1) + i] = rp;
      phase[k * (N + 1) + i] = ph;
      rp *= inside[k].rho;
      ph *= step;
    }
  }
  const auto moment = [&](int n, int m) {
    std::vector<std::pair<int, double>> terms; // (power, coefficient) of R_nm
    for (int s = 0; s <= (n - m) / 2; ++s)
      terms.emplace_back(n - 2 * s, (s % 2 ? -1.0 : 1.0) * factorial(n - s) /
                                        (factorial(s) * factorial((n + m) / 2 - s) * factorial((n - m) / 2 - s)));
    std::complex<double> a = 0;
    for (std::size_t k = 0; k < inside.size(); ++k) {
      double r = 0;
      for (const auto& [pw, coef] : terms) r += coef * rhoPow[k * (N + 1) + pw];
      a += r * phase[k * (N + 1) + m];
    }
    return (n + 1) / M_PI * a * dA;
  };
  const double a00 = std::abs(moment(0, 0));
  if (!(a00 > 0)) throw Error(ErrorCode::InvalidArgument, "Zernike: the silhouette covers no lattice sample");
  std::vector<double> out;
  for (int n = 1; n <= p.order; ++n)
    for (int m = n % 2; m <= n; m += 2) out.push_back(std::abs(moment(n, m)) / a00);
  return Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size()));
}

Eigen::VectorXd artDescriptor(const cv::Mat& silhouette, const ArtParams& p) {
  checkSilhouette(silhouette, "ART");
  if (p.radial < 1 || p.angular < 1 || p.grid < 8 || p.grid > 2048) throw Error(ErrorCode::InvalidArgument, "ART: radial >= 1, angular >= 1, grid 8..2048");
  const std::vector<DiskSample> inside = diskSamples(silhouette, p.grid);
  const double h = 2.0 / p.grid, dA = h * h;
  std::vector<std::complex<double>> F(static_cast<std::size_t>(p.radial * p.angular), 0.0);
  for (const DiskSample& s : inside)
    for (int n = 0; n < p.radial; ++n) {
      const double R = n == 0 ? 1.0 : 2.0 * std::cos(M_PI * n * s.rho);
      for (int m = 0; m < p.angular; ++m) F[static_cast<std::size_t>(n * p.angular + m)] += R * std::polar(1.0 / (2 * M_PI), -m * s.theta) * dA;
    }
  const double f00 = std::abs(F[0]);
  if (!(f00 > 0)) throw Error(ErrorCode::InvalidArgument, "ART: the silhouette covers no lattice sample");
  Eigen::VectorXd d(static_cast<Eigen::Index>(F.size() - 1));
  for (std::size_t k = 1; k < F.size(); ++k) d[static_cast<Eigen::Index>(k - 1)] = std::abs(F[k]) / f00;
  return d;
}

double descriptorDistanceL1(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) throw Error(ErrorCode::InvalidArgument, "descriptor distance: descriptors of different sizes");
  return (a - b).lpNorm<1>();
}

double descriptorDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) throw Error(ErrorCode::InvalidArgument, "descriptor distance: descriptors of different sizes");
  return (a - b).norm();
}

} // namespace sb
