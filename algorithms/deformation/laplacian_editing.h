#pragma once
// Laplacian mesh editing (Sorkine et al. 2004; thesis 3.3.5.3, eq 3.12):
//   min_x ||L x - delta||^2 + sum_h w^2 ||x_h - p_h||^2,
// with delta = L x0 the Laplacian coordinates of the rest mesh. The normal
// equations are factored once per handle set and region of interest (sparse
// LDLT) and every drag is a back-substitution. The rotation-invariant variant
// re-fits a rotation per vertex to its one-ring (Procrustes, as in Sorkine
// 2004 / ARAP) and rotates delta accordingly, re-using the same factorisation.
#include <memory>
#include <utility>
#include <vector>

#include "algorithms/core/tri_mesh.h"

namespace sb {

enum class LaplacianWeights {
  Uniform,  // L_ij = -1/deg(i)
  Cotangent // (cot a + cot b) / 2, normalised by the row sum (scale-free like Uniform)
};

// The rows of eq 3.12's normalised Laplacian (unit diagonal): row v lists
// the weights w_vu of v's neighbours u, summing to 1, so that
// (L x)_v = x_v - sum_u w_vu x_u. Uniform: 1/deg(v). Cotangent: the half sum
// (cot a + cot b) / 2 of the two angles opposite each edge (Pinkall &
// Polthier), negative weights clamped at 0, divided by the row's sum; a row
// with nothing left is uniform. Neighbours in ascending order.
std::vector<std::vector<std::pair<int, double>>> laplacianWeights(const TriMesh& mesh, LaplacianWeights weights);

struct LaplacianEditParams {
  LaplacianWeights weights = LaplacianWeights::Uniform;
  double handleWeight = 10.0;  // w of eq 3.12, relative to the unit-diagonal Laplacian rows
  int rotationIterations = 0;  // 0 = plain LME; >0 = rotation-invariant variant, local/global steps
  // Vertices that may move; empty = every connected component that holds a
  // handle. Vertices outside are fixed (the boundary ring of a geodesic ROI).
  std::vector<int> regionOfInterest;
};

class LaplacianEditor {
public:
  // Builds L and factors the normal equations; throws sb::Error for no
  // handles, handles out of range or outside the region, or a failed
  // factorisation (a part of the region with neither handle nor fixed neighbour).
  LaplacianEditor(const TriMesh& mesh, std::vector<int> handles, const LaplacianEditParams& params = {});
  ~LaplacianEditor();
  LaplacianEditor(LaplacianEditor&&) noexcept;
  LaplacianEditor& operator=(LaplacianEditor&&) noexcept;

  // One row per handle (in the constructor's order); returns all vertex positions.
  Eigen::MatrixX3d solve(const Eigen::MatrixX3d& targets) const;

  int regionSize() const;
  double setupMilliseconds() const;
  const std::vector<int>& handles() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-shot convenience: factor and solve.
Eigen::MatrixX3d laplacianEdit(const TriMesh& mesh, const std::vector<int>& handles, const Eigen::MatrixX3d& targets,
                               const LaplacianEditParams& params = {});

} // namespace sb
