#include "algorithms/skeleton/skin_weights.h"

#include <map>
#include <vector>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"
#include "algorithms/core/surface_locator.h"

namespace sb {

namespace {
// Rows normalised to sum 1, small entries dropped (and the rest renormalised).
SkinWeights normalisedRows(const std::vector<std::vector<std::pair<int, double>>>& rows, int cols, double dropBelow) {
  std::vector<Eigen::Triplet<double>> trip;
  for (std::size_t v = 0; v < rows.size(); ++v) {
    double sum = 0;
    for (const auto& [b, w] : rows[v]) sum += w;
    if (!(sum > 0)) continue;
    double kept = 0;
    for (const auto& [b, w] : rows[v])
      if (w / sum >= dropBelow) kept += w;
    if (!(kept > 0)) continue;
    for (const auto& [b, w] : rows[v])
      if (w / sum >= dropBelow) trip.emplace_back(static_cast<int>(v), b, w / kept);
  }
  SkinWeights out(static_cast<Eigen::Index>(rows.size()), cols);
  out.setFromTriplets(trip.begin(), trip.end());
  return out;
}
} // namespace

SkinWeights transferSkinWeights(const TriMesh& from, const SkinWeights& weights, const TriMesh& to, double dropBelow) {
  if (weights.rows() != from.vertexCount())
    throw Error(ErrorCode::InvalidArgument, "weight transfer: " + std::to_string(weights.rows()) + " weight rows for " +
                                                std::to_string(from.vertexCount()) + " vertices");
  const SurfaceLocator locator(from);
  std::vector<std::vector<std::pair<int, double>>> rows(static_cast<std::size_t>(to.vertexCount()));
  for (int v = 0; v < to.vertexCount(); ++v) {
    const SurfacePoint sp = locator.closest(to.V.row(v).transpose());
    std::map<int, double> acc;
    for (int k = 0; k < 3; ++k) {
      const double b = sp.barycentric(k);
      if (b <= 0) continue;
      for (SkinWeights::InnerIterator it(weights, from.F(sp.face, k)); it; ++it) acc[static_cast<int>(it.col())] += b * it.value();
    }
    rows[static_cast<std::size_t>(v)].assign(acc.begin(), acc.end());
  }
  return normalisedRows(rows, static_cast<int>(weights.cols()), dropBelow);
}

SkinWeights diffuseSkinWeights(const TriMesh& mesh, const std::vector<int>& boneOfVertex, int bones, int iterations,
                               double dropBelow) {
  const int n = mesh.vertexCount();
  if (static_cast<int>(boneOfVertex.size()) != n)
    throw Error(ErrorCode::InvalidArgument, "automatic weights: one bone per vertex expected");
  if (bones <= 0) throw Error(ErrorCode::InvalidArgument, "automatic weights need at least one bone");
  const auto neighbours = vertexNeighbours(mesh);
  // Dense per-bone columns would be vertices x bones; curve skeletons have tens of bones, so this is small.
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(n, bones);
  for (int v = 0; v < n; ++v) {
    const int b = boneOfVertex[static_cast<std::size_t>(v)];
    if (b >= bones) throw Error(ErrorCode::InvalidArgument, "automatic weights: bone index out of range");
    if (b >= 0) W(v, b) = 1;
  }
  Eigen::MatrixXd next(n, bones);
  for (int it = 0; it < iterations; ++it) {
    for (int v = 0; v < n; ++v) {
      const auto& nb = neighbours[static_cast<std::size_t>(v)];
      if (nb.empty()) {
        next.row(v) = W.row(v);
        continue;
      }
      Eigen::RowVectorXd mean = Eigen::RowVectorXd::Zero(bones);
      for (int u : nb) mean += W.row(u);
      next.row(v) = 0.5 * W.row(v) + 0.5 * mean / static_cast<double>(nb.size());
    }
    W.swap(next);
  }
  std::vector<std::vector<std::pair<int, double>>> rows(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v)
    for (int b = 0; b < bones; ++b)
      if (W(v, b) > 0) rows[static_cast<std::size_t>(v)].emplace_back(b, W(v, b));
  return normalisedRows(rows, bones, dropBelow);
}

} // namespace sb
