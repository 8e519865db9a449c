#include "algorithms/descriptors/css.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "algorithms/core/error.h"
#include "algorithms/descriptors/shape2d.h"

namespace sb {

namespace {

// Positions (indices i + 1/2) where the sign of the curvature changes
// between points i and i + 1 (circular), from central differences.
std::vector<double> zeroCrossings(const std::vector<double>& x, const std::vector<double>& y) {
  const int n = static_cast<int>(x.size());
  std::vector<int> sign(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int a = (i + n - 1) % n, b = (i + 1) % n;
    const double xu = 0.5 * (x[b] - x[a]), yu = 0.5 * (y[b] - y[a]);
    const double xuu = x[b] - 2 * x[i] + x[a], yuu = y[b] - 2 * y[i] + y[a];
    const double k = xu * yuu - yu * xuu;
    sign[static_cast<std::size_t>(i)] = k > 0 ? 1 : (k < 0 ? -1 : 0);
  }
  // Zero curvature takes the sign of the previous point so that flat runs cross once.
  int last = 0;
  for (int i = 0; i < 2 * n && last == 0; ++i) last = sign[static_cast<std::size_t>(i % n)];
  if (last == 0) return {};
  for (int i = 0; i < n; ++i) {
    if (sign[static_cast<std::size_t>(i)] == 0) sign[static_cast<std::size_t>(i)] = last;
    last = sign[static_cast<std::size_t>(i)];
  }
  std::vector<double> z;
  for (int i = 0; i < n; ++i)
    if (sign[static_cast<std::size_t>(i)] != sign[static_cast<std::size_t>((i + 1) % n)]) z.push_back(i + 0.5);
  return z;
}

double circularGap(double a, double b, double period) {
  const double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

} // namespace

CssDescriptor cssDescriptorOfContour(const Polyline2& polyline, const CssParams& p) {
  const auto& contour = polyline.points;
  const int n = static_cast<int>(contour.size());
  if (n < 8) throw Error(ErrorCode::InvalidArgument, "CSS: a contour of 8 or more points");
  CssDescriptor d;
  // Global parameters (MPEG-7): circularity and eccentricity of the polygon.
  double perimeter = 0, area2 = 0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = contour[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& b = contour[static_cast<std::size_t>((i + 1) % n)];
    perimeter += (b - a).norm();
    area2 += a.x() * b.y() - a.y() * b.x();
    c += a;
  }
  c /= n;
  if (!(std::abs(area2) > 0)) throw Error(ErrorCode::InvalidArgument, "CSS: the contour encloses no area");
  d.circularity = perimeter * perimeter / (0.5 * std::abs(area2));
  Eigen::Matrix2d M = Eigen::Matrix2d::Zero();
  for (const auto& q : contour) M += (q - c) * (q - c).transpose();
  const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(M).eigenvalues();
  d.eccentricity = ev[0] > 0 ? std::sqrt(ev[1] / ev[0]) : 1e3;

  std::vector<double> x(static_cast<std::size_t>(n)), y(static_cast<std::size_t>(n)), tx(x.size()), ty(y.size());
  for (int i = 0; i < n; ++i) x[static_cast<std::size_t>(i)] = contour[static_cast<std::size_t>(i)].x(), y[static_cast<std::size_t>(i)] = contour[static_cast<std::size_t>(i)].y();
  std::vector<double> prev = zeroCrossings(x, y);
  for (int t = 1; t <= p.maxPasses && !prev.empty(); ++t) {
    for (int i = 0; i < n; ++i) {
      const std::size_t a = static_cast<std::size_t>((i + n - 1) % n), b = static_cast<std::size_t>((i + 1) % n), k = static_cast<std::size_t>(i);
      tx[k] = 0.25 * x[a] + 0.5 * x[k] + 0.25 * x[b];
      ty[k] = 0.25 * y[a] + 0.5 * y[k] + 0.25 * y[b];
    }
    x.swap(tx), y.swap(ty);
    std::vector<double> cur = zeroCrossings(x, y);
    if (cur.size() < prev.size()) {
      // (prev - cur) / 2 pairs vanished: the closest neighbouring pairs of the last level.
      const int lost = static_cast<int>(prev.size() - cur.size()) / 2;
      std::vector<char> taken(prev.size(), 0);
      const double height = std::sqrt((t - 1) / 2.0) / n; // sigma in points over the samples' count (= contour length)
      for (int k = 0; k < lost; ++k) {
        double best = std::numeric_limits<double>::infinity();
        std::size_t bi = 0;
        for (std::size_t i = 0; i < prev.size(); ++i) {
          const std::size_t j = (i + 1) % prev.size();
          if (taken[i] || taken[j] || i == j) continue;
          const double g = circularGap(prev[j], prev[i], n);
          if (g < best) best = g, bi = i;
        }
        if (!std::isfinite(best)) break;
        const std::size_t bj = (bi + 1) % prev.size();
        taken[bi] = taken[bj] = 1;
        double u = prev[bi] + 0.5 * best; // the pair's midpoint, going forward from bi
        u = std::fmod(u, static_cast<double>(n)) / n;
        if (height >= p.minHeight) d.peaks.emplace_back(u, height);
      }
    }
    prev.swap(cur);
  }
  std::sort(d.peaks.begin(), d.peaks.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.y() > b.y(); });
  return d;
}

CssDescriptor cssDescriptor(const cv::Mat& silhouette, const CssParams& p) {
  if (p.samples < 8) throw Error(ErrorCode::InvalidArgument, "CSS: samples >= 8");
  const Polyline2 c = resampleClosed(silhouetteContour(silhouette), p.samples);
  return cssDescriptorOfContour(c, p);
}

namespace {
// Greedy pairing of b's peaks (shifted by `shift`, mirrored if asked) to a's.
double alignedCost(const CssDescriptor& a, const CssDescriptor& b, double shift, bool mirror, double maxShift) {
  std::vector<char> used(b.peaks.size(), 0);
  double cost = 0;
  for (const Eigen::Vector2d& pa : a.peaks) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t bj = 0;
    for (std::size_t j = 0; j < b.peaks.size(); ++j) {
      if (used[j]) continue;
      double u = mirror ? 1.0 - b.peaks[j].x() : b.peaks[j].x();
      u = u + shift;
      const double du = circularGap(u, pa.x(), 1.0);
      if (du > maxShift) continue;
      const double c = std::hypot(du, pa.y() - b.peaks[j].y());
      if (c < best) best = c, bj = j;
    }
    if (std::isfinite(best)) used[bj] = 1, cost += best;
    else cost += pa.y();
  }
  for (std::size_t j = 0; j < b.peaks.size(); ++j)
    if (!used[j]) cost += b.peaks[j].y();
  return cost;
}
} // namespace

double cssDistance(const CssDescriptor& a, const CssDescriptor& b, const CssParams& p) {
  const auto rel = [](double x, double y) { return std::abs(x - y) / std::max({x, y, 1e-12}); };
  const double global = p.globalWeight * (rel(a.circularity, b.circularity) + rel(a.eccentricity, b.eccentricity));
  double best = alignedCost(a, b, 0.0, false, p.maxShift);
  best = std::min(best, alignedCost(a, b, 0.0, true, p.maxShift));
  if (!a.peaks.empty() && !b.peaks.empty()) {
    const double ha = a.peaks.front().y(), hb = b.peaks.front().y();
    for (const Eigen::Vector2d& pa : a.peaks) {
      if (pa.y() < p.alignRatio * ha && pa.y() < p.alignRatio * hb) continue;
      for (const Eigen::Vector2d& pb : b.peaks) {
        if (pb.y() < p.alignRatio * hb && pb.y() < p.alignRatio * ha) continue;
        for (const bool mirror : {false, true}) {
          const double ub = mirror ? 1.0 - pb.x() : pb.x();
          best = std::min(best, alignedCost(a, b, pa.x() - ub, mirror, p.maxShift));
        }
      }
    }
  }
  return best + global;
}

} // namespace sb
