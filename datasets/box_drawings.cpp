#include "datasets/box_drawings.h"

#include <algorithm>
#include <cmath>

#include "algorithms/boxes/box_strokes.h"

namespace sb {

namespace {

constexpr double kPi = 3.14159265358979323846;

double depthOf(const BoxSolution& b, char c) { return (b.rotation * b.lengths.cwiseProduct(boxCornerOffset(c).cast<double>())).z(); }

// A smooth 2D wobble along a stroke's arc length: two sines per axis with random wavelengths and phases.
struct Wobble {
  double amp = 0;
  double lambda[2][2] = {}, phase[2][2] = {};
  Wobble(double amplitude, std::mt19937_64& rng) : amp(amplitude) {
    std::uniform_real_distribution<double> longWave(40, 120), shortWave(15, 30), ph(0, 2 * kPi);
    for (int a = 0; a < 2; ++a) {
      lambda[a][0] = longWave(rng), lambda[a][1] = shortWave(rng);
      phase[a][0] = ph(rng), phase[a][1] = ph(rng);
    }
  }
  Eigen::Vector2d at(double s) const {
    Eigen::Vector2d d;
    for (int a = 0; a < 2; ++a)
      d(a) = 0.75 * std::sin(2 * kPi * s / lambda[a][0] + phase[a][0]) + 0.25 * std::sin(2 * kPi * s / lambda[a][1] + phase[a][1]);
    return amp / std::sqrt(2.0) * d;
  }
};

// A stroke through the corners `path`, its ends moved past (overshoot) or short of (gap) the first and last.
Polyline2 strokeThrough(std::vector<Eigen::Vector2d> path, const BoxDrawingStyle& style, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  for (int end = 0; end < 2; ++end) {
    const std::size_t i = end ? path.size() - 1 : 0, j = end ? path.size() - 2 : 1;
    const Eigen::Vector2d out = (path[i] - path[j]).normalized();
    const double by = u(rng) < style.gapShare ? -style.gapMaxPx * u(rng)
                                              : style.overshootMinPx + (style.overshootMaxPx - style.overshootMinPx) * u(rng);
    path[i] += by * out;
  }
  const Wobble wobble(style.wobblePx, rng);
  std::normal_distribution<double> jitter(0.0, style.jitterPx);
  Polyline2 line;
  double s = 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const double len = (path[k + 1] - path[k]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / style.spacingPx)));
    for (int q = (k == 0 ? 0 : 1); q <= n; ++q) {
      const double t = q / static_cast<double>(n);
      line.points.push_back(path[k] + t * (path[k + 1] - path[k]) + wobble.at(s + t * len) + Eigen::Vector2d(jitter(rng), jitter(rng)));
    }
    s += len;
  }
  return line;
}

} // namespace

char hiddenBoxCorner(const BoxSolution& box) {
  char hidden = 'F';
  double z = HUGE_VAL;
  for (char c : {'F', 'G', 'E', 'B', 'H', 'C', 'A', 'D'})
    if (depthOf(box, c) < z) z = depthOf(box, c), hidden = c;
  return hidden;
}

std::vector<Polyline2> drawBoxStrokes(const BoxSolution& box, const BoxDrawingStyle& style, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  const auto corners = projectBox(box.originPx, box.rotation, box.lengths);
  const char far = hiddenBoxCorner(box);
  char near = 'F';
  for (const auto& [c, p] : corners)
    if (depthOf(box, c) > depthOf(box, near)) near = c;
  // The outline: the six corners other than the nearest and the farthest, in order round their centre.
  std::vector<char> ring;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& [c, p] : corners)
    if (c != near && c != far) ring.push_back(c), centre += p / 6.0;
  std::sort(ring.begin(), ring.end(), [&](char a, char b) {
    const Eigen::Vector2d pa = corners.at(a) - centre, pb = corners.at(b) - centre;
    return std::atan2(pa.y(), pa.x()) < std::atan2(pb.y(), pb.x());
  });
  std::vector<std::vector<char>> paths;
  const bool outlineInOne = u(rng) < style.outlineStrokeShare;
  if (outlineInOne) {
    const int startAt = static_cast<int>(u(rng) * 6);
    const bool two = u(rng) < 0.5;
    std::vector<char> loop;
    for (int k = 0; k <= 6; ++k) loop.push_back(ring[static_cast<std::size_t>((startAt + k) % 6)]);
    if (two) {
      paths.push_back({loop.begin(), loop.begin() + 4});
      paths.push_back({loop.begin() + 3, loop.end()});
    } else {
      paths.push_back(loop);
    }
  }
  for (const auto& [a, b] : boxEdgeLabels()) {
    const bool hiddenEdge = a == far || b == far;
    if (hiddenEdge && !style.hiddenEdges) continue;
    const bool onOutline = !hiddenEdge && a != near && b != near;
    if (onOutline && outlineInOne) continue;
    paths.push_back({a, b});
    if (u(rng) < style.overSketchShare) paths.push_back({a, b});
  }
  std::vector<Polyline2> strokes;
  for (auto& path : paths) {
    if (u(rng) < 0.5) std::reverse(path.begin(), path.end());
    std::vector<Eigen::Vector2d> pts;
    for (char c : path) pts.push_back(corners.at(c));
    strokes.push_back(strokeThrough(pts, style, rng));
  }
  std::shuffle(strokes.begin(), strokes.end(), rng);
  return strokes;
}

bool boxIsDrawable(const BoxSolution& box, double minEdgePx, double minAngleDeg) {
  const char far = hiddenBoxCorner(box);
  const auto corners = projectBox(box.originPx, box.rotation, box.lengths);
  for (const auto& [a, b] : boxEdgeLabels())
    if (a != far && b != far && (corners.at(a) - corners.at(b)).norm() < minEdgePx) return false;
  double ang[3];
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = box.rotation.col(i);
    ang[i] = std::atan2(e.y(), e.x());
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      double d = std::fmod(std::abs(ang[i] - ang[j]), kPi);
      d = std::min(d, kPi - d);
      if (d < minAngleDeg * kPi / 180.0) return false;
    }
  return true;
}

} // namespace sb
