// Height from shading by Levenberg-Marquardt, coarse to fine (height_from_shading.h).
#include "algorithms/sfs/height_from_shading.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/sparse_spd_solver.h"
#include "algorithms/core/timer.h"
#include "algorithms/sfs/shape_from_shading.h"

namespace sb {

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;

// One pyramid level: the inside pixels numbered row by row, and, per inside
// pixel, the four neighbours of renderShading's differences (one-sided at
// the image border) with the divisors.
struct Grid {
  cv::Mat image, mask;
  std::vector<int> index;           // pixel -> unknown, -1 outside
  std::vector<int> pixel;           // unknown -> pixel
  std::vector<int> west, east, north, south; // pixel indices (may be the pixel itself at the border)
  std::vector<double> dx, dy;       // the divisors (2, or 1 at the border)

  explicit Grid(const cv::Mat& img, const cv::Mat& m) : image(img), mask(m) {
    const int rows = m.rows, cols = m.cols;
    index.assign(static_cast<std::size_t>(rows) * cols, -1);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j)
        if (m.at<uchar>(i, j)) {
          index[static_cast<std::size_t>(i) * cols + j] = static_cast<int>(pixel.size());
          pixel.push_back(i * cols + j);
          const int jl = std::max(j - 1, 0), jr = std::min(j + 1, cols - 1), iu = std::max(i - 1, 0), id = std::min(i + 1, rows - 1);
          west.push_back(i * cols + jl);
          east.push_back(i * cols + jr);
          north.push_back(iu * cols + j);
          south.push_back(id * cols + j);
          dx.push_back(std::max(1, jr - jl));
          dy.push_back(std::max(1, id - iu));
        }
  }
  int unknowns() const { return static_cast<int>(pixel.size()); }
  int cols() const { return mask.cols; }
};

// Heights of every pixel from the unknowns (0 outside).
double heightAt(const Grid& g, const Eigen::VectorXd& z, int px) {
  const int k = g.index[static_cast<std::size_t>(px)];
  return k >= 0 ? z[k] : 0.0;
}

struct Terms {
  Eigen::VectorXd r;   // R(p, q) - I per unknown
  Eigen::VectorXd rp, rq; // dR/dp, dR/dq
  Eigen::VectorXd lap; // Laplacian of z per unknown (4-neighbourhood, 0 outside)
  double image = 0, smooth = 0;
};

Terms evaluate(const Grid& g, const Reflectance& R, const Eigen::VectorXd& z, double lambda) {
  const int n = g.unknowns(), cols = g.cols();
  Terms t;
  t.r.resize(n);
  t.rp.resize(n);
  t.rq.resize(n);
  t.lap.resize(n);
  for (int k = 0; k < n; ++k) {
    const double p = -(heightAt(g, z, g.east[k]) - heightAt(g, z, g.west[k])) / g.dx[k];
    const double q = -(heightAt(g, z, g.south[k]) - heightAt(g, z, g.north[k])) / g.dy[k];
    double dp = 0, dq = 0;
    t.r[k] = R.eval(p, q, dp, dq) - g.image.at<double>(g.pixel[k] / cols, g.pixel[k] % cols);
    t.rp[k] = dp;
    t.rq[k] = dq;
    const int px = g.pixel[k], i = px / cols, j = px % cols;
    double sum = 0;
    if (j > 0) sum += heightAt(g, z, px - 1);
    if (j + 1 < cols) sum += heightAt(g, z, px + 1);
    if (i > 0) sum += heightAt(g, z, px - cols);
    if (i + 1 < g.mask.rows) sum += heightAt(g, z, px + cols);
    t.lap[k] = sum - 4 * z[k];
  }
  t.image = t.r.squaredNorm();
  t.smooth = lambda * t.lap.squaredNorm();
  return t;
}

// J (d r / d z) and L (the Laplacian) over the unknowns.
void jacobians(const Grid& g, const Terms& t, SpMat& J, SpMat& L) {
  const int n = g.unknowns(), cols = g.cols();
  std::vector<Triplet> jt, lt;
  jt.reserve(static_cast<std::size_t>(n) * 4);
  lt.reserve(static_cast<std::size_t>(n) * 5);
  const auto add = [&](std::vector<Triplet>& v, int row, int px, double value) {
    const int c = g.index[static_cast<std::size_t>(px)];
    if (c >= 0 && value != 0) v.emplace_back(row, c, value);
  };
  for (int k = 0; k < n; ++k) {
    // p = -(z_E - z_W) / dx, q = -(z_S - z_N) / dy
    add(jt, k, g.east[k], -t.rp[k] / g.dx[k]);
    add(jt, k, g.west[k], t.rp[k] / g.dx[k]);
    add(jt, k, g.south[k], -t.rq[k] / g.dy[k]);
    add(jt, k, g.north[k], t.rq[k] / g.dy[k]);
    const int px = g.pixel[k], i = px / cols, j = px % cols;
    lt.emplace_back(k, k, -4.0);
    if (j > 0) add(lt, k, px - 1, 1.0);
    if (j + 1 < cols) add(lt, k, px + 1, 1.0);
    if (i > 0) add(lt, k, px - cols, 1.0);
    if (i + 1 < g.mask.rows) add(lt, k, px + cols, 1.0);
  }
  J.resize(n, n);
  J.setFromTriplets(jt.begin(), jt.end()); // duplicates (a border pixel's own column) are summed
  L.resize(n, n);
  L.setFromTriplets(lt.begin(), lt.end());
}

// Levenberg-Marquardt on one level; returns the energies (before the first step and after each).
std::vector<double> solveLevel(const Grid& g, const Reflectance& R, Eigen::VectorXd& z, const HeightFromShadingParams& params,
                               int steps, const ProgressFn& progress, double progressFrom, double progressTo) {
  // The same lambda per pixel at every level. (Scaling it with the square of the side, so that each
  // level smooths the same shape alike, was tried: it under-smooths the coarse levels and every figure
  // got worse, e.g. the 128 px head 13.1 -> 16.6 degrees.)
  const double lambda = params.smoothness;
  Terms t = evaluate(g, R, z, lambda);
  std::vector<double> energies{t.image};
  double mu = 1e-3;
  const bool direct = g.unknowns() <= params.directLimit;
  SpMat J, L, LtL;
  for (int step = 0; step < steps; ++step) {
    jacobians(g, t, J, L);
    if (step == 0) LtL = lambda * (L.transpose() * L); // L does not change with z
    const SpMat A0 = SpMat(J.transpose() * J) + LtL;
    const Eigen::VectorXd grad = J.transpose() * t.r + lambda * (L.transpose() * t.lap);
    const Eigen::VectorXd diag = A0.diagonal().cwiseMax(1e-12);
    bool accepted = false;
    for (int tries = 0; tries < 8 && !accepted; ++tries) {
      const SpMat A = A0 + SpMat((mu * diag).asDiagonal());
      Eigen::VectorXd dz;
      if (direct) {
        SparseSpdSolver solver;
        solver.compute(A);
        if (solver.info() != Eigen::Success) {
          mu *= 10;
          continue;
        }
        dz = solver.solve(-grad);
      } else {
        Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> cg;
        cg.setMaxIterations(params.cgIterations);
        cg.compute(A);
        dz = cg.solve(-grad);
      }
      const Eigen::VectorXd trial = z + dz;
      Terms tt = evaluate(g, R, trial, lambda);
      if (std::isfinite(tt.image) && tt.image + tt.smooth < t.image + t.smooth) {
        z = trial;
        t = std::move(tt);
        mu = std::max(mu / 3, 1e-9);
        accepted = true;
      } else {
        mu *= 4;
      }
    }
    energies.push_back(t.image);
    reportProgress(progress, progressFrom + (progressTo - progressFrom) * (step + 1.0) / steps, "height from shading");
    if (!accepted) break; // no step lowers E: a minimum (to the solver's precision)
  }
  return energies;
}

cv::Mat toImage(const Grid& g, const Eigen::VectorXd& z) {
  cv::Mat h(g.mask.size(), CV_64F, cv::Scalar(0));
  for (int k = 0; k < g.unknowns(); ++k) h.at<double>(g.pixel[k] / g.cols(), g.pixel[k] % g.cols()) = z[k];
  return h;
}

Eigen::VectorXd fromImage(const Grid& g, const cv::Mat& h) {
  Eigen::VectorXd z(g.unknowns());
  for (int k = 0; k < g.unknowns(); ++k) z[k] = h.at<double>(g.pixel[k] / g.cols(), g.pixel[k] % g.cols());
  return z;
}

} // namespace

SfsResult heightFromShading(const cv::Mat& image, const cv::Mat& mask, const Reflectance& R, const HeightFromShadingParams& params,
                            const ProgressFn& progress) {
  if (image.empty() || image.type() != CV_64F || mask.type() != CV_8U || image.size() != mask.size())
    throw Error(ErrorCode::InvalidArgument, "height from shading: the image (CV_64F) and the mask (CV_8U) must have one size");
  if (cv::countNonZero(mask) == 0) throw Error(ErrorCode::InvalidArgument, "height from shading: the mask is empty");
  if (!(params.smoothness >= 0) || params.iterations < 0 || params.refineIterations < 0 || params.coarsest < 4 ||
      params.cgIterations < 1 || params.directLimit < 0)
    throw Error(ErrorCode::InvalidArgument, "height from shading: smoothness >= 0, iterations >= 0, coarsest >= 4 and cg iterations >= 1");
  Timer timer;
  // The pyramid, fine to coarse: the image averaged over the inside pixels of each 2x2 block.
  std::vector<cv::Mat> images{image}, masks{mask};
  while (std::min(images.back().rows, images.back().cols) / 2 >= params.coarsest) {
    cv::Mat m, inside, weighted, sumI, sumM;
    masks.back().convertTo(inside, CV_64F, 1.0 / 255.0);
    cv::threshold(inside, inside, 0, 1, cv::THRESH_BINARY);
    weighted = images.back().mul(inside);
    const cv::Size half(images.back().cols / 2, images.back().rows / 2);
    cv::resize(weighted, sumI, half, 0, 0, cv::INTER_AREA);
    cv::resize(inside, sumM, half, 0, 0, cv::INTER_AREA);
    cv::Mat img = sumI / cv::max(sumM, 1e-12);
    m = sumM >= 0.5;
    if (cv::countNonZero(m) < 16) break;
    images.push_back(img);
    masks.push_back(m);
  }
  // The coarsest level starts convex: the inflation of the mask's distance transform.
  const int levels = static_cast<int>(images.size());
  cv::Mat d32, d;
  cv::distanceTransform(masks.back(), d32, cv::DIST_L2, cv::DIST_MASK_PRECISE); // CV_32F (the only float type it makes)
  d32.convertTo(d, CV_64F);
  double dmax = 0;
  cv::minMaxLoc(d, nullptr, &dmax);
  cv::Mat h(d.size(), CV_64F);
  for (int i = 0; i < d.rows; ++i)
    for (int j = 0; j < d.cols; ++j) {
      const double v = d.at<double>(i, j);
      h.at<double>(i, j) = v > 0 ? std::sqrt(std::max(0.0, v * (2 * dmax - v))) : 0.0;
    }
  SfsResult out;
  for (int level = levels - 1; level >= 0; --level) {
    const Grid g(images[static_cast<std::size_t>(level)], masks[static_cast<std::size_t>(level)]);
    if (level != levels - 1) {
      cv::Mat up;
      cv::resize(h * 2.0, up, g.mask.size(), 0, 0, cv::INTER_LINEAR); // heights double with the grid
      h = up;
    }
    Eigen::VectorXd z = fromImage(g, h);
    const int steps = level == levels - 1 ? params.iterations : params.refineIterations;
    const double from = static_cast<double>(levels - 1 - level) / levels, to = static_cast<double>(levels - level) / levels;
    out.energy = solveLevel(g, R, z, params, steps, progress, from, to);
    h = toImage(g, z);
  }
  if (!cv::checkRange(h) || !std::isfinite(out.energy.back()))
    throw Error(ErrorCode::NumericalFailure, "height from shading diverged (non-finite heights): raise the smoothness");
  out.height = h;
  out.ms = timer.milliseconds();
  return out;
}

} // namespace sb
