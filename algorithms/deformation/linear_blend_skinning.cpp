#include "algorithms/deformation/linear_blend_skinning.h"

#include <cmath>

#include "algorithms/core/error.h"

namespace sb {

Eigen::MatrixX3d linearBlendSkinning(const Eigen::MatrixX3d& rest, const SkinWeights& weights,
                                     const std::vector<Eigen::Affine3d>& bones, int* unweightedVertices) {
  if (weights.rows() != rest.rows())
    throw Error(ErrorCode::InvalidArgument, "skinning: " + std::to_string(weights.rows()) + " weight rows for " +
                                                std::to_string(rest.rows()) + " vertices");
  if (weights.cols() != static_cast<Eigen::Index>(bones.size()))
    throw Error(ErrorCode::InvalidArgument, "skinning: " + std::to_string(weights.cols()) + " weight columns for " +
                                                std::to_string(bones.size()) + " bones");
  Eigen::MatrixX3d out = rest;
  int unweighted = 0;
  for (Eigen::Index v = 0; v < rest.rows(); ++v) {
    double sum = 0;
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    const Eigen::Vector3d p = rest.row(v);
    for (SkinWeights::InnerIterator it(weights, v); it; ++it) {
      const double w = it.value();
      if (!(w >= 0) || !std::isfinite(w))
        throw Error(ErrorCode::InvalidArgument, "skinning: vertex " + std::to_string(v) + " has a negative or non-finite weight");
      sum += w;
      acc += w * (bones[static_cast<std::size_t>(it.col())] * p);
    }
    if (sum > 0) out.row(v) = acc / sum;
    else ++unweighted;
  }
  if (unweightedVertices) *unweightedVertices = unweighted;
  return out;
}

} // namespace sb
