#include "algorithms/descriptors/shape3d.h"

#include <algorithm>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "algorithms/core/error.h"

namespace sb {

Eigen::VectorXd d2Descriptor(const TriMesh& mesh, const D2Params& p) {
  if (p.pairs < 100 || p.bins < 2 || !(p.maxRatio > 0)) throw Error(ErrorCode::InvalidArgument, "D2: pairs >= 100, bins >= 2, maxRatio > 0");
  if (mesh.empty()) throw Error(ErrorCode::InvalidMesh, "D2: the mesh is empty");
  std::vector<double> cumArea(static_cast<std::size_t>(mesh.faceCount()));
  double total = 0;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    total += 0.5 * (b - a).cross(c - a).norm();
    cumArea[static_cast<std::size_t>(f)] = total;
  }
  if (!(total > 0) || !std::isfinite(total)) throw Error(ErrorCode::InvalidMesh, "D2: the mesh has no surface area");
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto sample = [&]() -> Eigen::Vector3d {
    const double r = u(rng) * total;
    const int f = static_cast<int>(std::min<std::size_t>(std::lower_bound(cumArea.begin(), cumArea.end(), r) - cumArea.begin(), cumArea.size() - 1));
    double s = u(rng), t = u(rng);
    if (s + t > 1) s = 1 - s, t = 1 - t;
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    return a + s * (b - a) + t * (c - a);
  };
  std::vector<double> d(static_cast<std::size_t>(p.pairs));
  double mean = 0;
  for (double& x : d) {
    x = (sample() - sample()).norm();
    mean += x;
  }
  mean /= p.pairs;
  if (!(mean > 0)) throw Error(ErrorCode::InvalidMesh, "D2: every sampled pair coincides (a degenerate surface)");
  Eigen::VectorXd h = Eigen::VectorXd::Zero(p.bins);
  for (double x : d) {
    const int b = std::min(p.bins - 1, static_cast<int>(x / mean / p.maxRatio * p.bins));
    h[b] += 1;
  }
  return h / static_cast<double>(p.pairs);
}

} // namespace sb
