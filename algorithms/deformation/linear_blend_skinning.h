#pragma once
// Linear blend skinning (thesis 3.3.5.1, eq 3.9):
//   V_c = sum_i w_i M_{i,c} M_{i,d}^{-1} V_d,
// where M_{i,d} is bone i's rest (default) frame and M_{i,c} its current one.
// The caller passes the combined transform T_i = M_{i,c} M_{i,d}^{-1} per bone.
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SparseCore>

namespace sb {

using SkinWeights = Eigen::SparseMatrix<double, Eigen::RowMajor>; // vertices x bones

// Rows are normalised to sum 1 (MakeHuman's weights are not, PLATFORM.md);
// vertices without any weight stay at rest. Throws sb::Error on size mismatch
// or negative / non-finite weights.
Eigen::MatrixX3d linearBlendSkinning(const Eigen::MatrixX3d& rest, const SkinWeights& weights,
                                     const std::vector<Eigen::Affine3d>& boneTransforms,
                                     int* unweightedVertices = nullptr);

} // namespace sb
