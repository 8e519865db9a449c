#pragma once
// Mean-value geometry encoding and deformation (Kraevoy & Sheffer 2006;
// thesis 3.3.5.2, eq 3.10-3.11). Each vertex is encoded relative to its
// one-ring: mean-value weights w_ij of its projection in the ring's plane and
// its offset from sum_j w_ij v_j in the local frame (n_i, t_i, b_i) (n_i the
// vertex normal, t_i towards the first ring neighbour). The normal component
// is Kraevoy & Sheffer's height h_i; the tangential components are zero up to
// round-off where the mean-value coordinates reproduce the point, and keep the
// encoding exact at boundary vertices (uniform weights there). So
//   F_i(V) = sum_j w_ij v_j + h_i n_i(V) + r_i t_i(V) + s_i b_i(V)
// reproduces the undeformed mesh exactly. Deformation minimises
//   G(V) = 1/2 sum_i |v_i - F_i(V)|^2
// with the handle vertices fixed at their targets, by Gauss-Newton with the
// frames lagged (recomputed from the previous iterate): every step is the
// same sparse least-squares matrix, factored once, with a new right-hand side.
#include <memory>
#include <vector>

#include "algorithms/core/tri_mesh.h"

namespace sb {

// 2D mean-value coordinates (Floater 2003) of x in the closed polygon p, the
// weights of the encoding's ring: w_j = (tan(a_{j-1}/2) + tan(a_j/2)) / |p_j - x|
// normalised to sum 1, a_j the angle p_j x p_{j+1}. They reproduce x
// (sum_j w_j p_j = x) and are barycentric on a triangle. False (w untouched
// or partial) when x lies on a vertex or an edge, where they are undefined.
bool meanValueCoordinates(const std::vector<Eigen::Vector2d>& p, const Eigen::Vector2d& x, std::vector<double>& w);

struct MeanValueParams {
  int iterations = 5;          // Gauss-Newton steps (thesis: at most 5)
  bool fixedHeight = false;    // the thesis's reading: h_i = fixedHeightValue for every vertex
  double fixedHeightValue = 0.01;
  double tolerance = 1e-9;     // stop when the largest step is below this fraction of the bbox diagonal
  // Vertices that may move; empty = the components holding handles. Others stay fixed.
  std::vector<int> regionOfInterest;
};

class MeanValueDeformer {
public:
  // Encodes the mesh and factors the system; throws sb::Error for no handles
  // or a failed factorisation. Components without handles stay fixed.
  MeanValueDeformer(const TriMesh& rest, std::vector<int> handles, const MeanValueParams& params = {});
  ~MeanValueDeformer();
  MeanValueDeformer(MeanValueDeformer&&) noexcept;
  MeanValueDeformer& operator=(MeanValueDeformer&&) noexcept;

  // F(V): every vertex rebuilt from its encoding and the frames of V.
  Eigen::MatrixX3d reconstruct(const Eigen::MatrixX3d& V) const;
  // Deforms from `initial` (e.g. the skeleton-deformed mesh; nullptr = rest)
  // with handles at `targets` (one row per handle).
  Eigen::MatrixX3d solve(const Eigen::MatrixX3d& targets, const Eigen::MatrixX3d* initial = nullptr) const;

  int iterationsRun() const; // of the last solve
  // The residual of the last solve: the largest vertex move of the lagged step
  // its last iteration proposed (before the line search), as a fraction of the
  // bounding-box diagonal; below `tolerance` when the run converged, above it
  // when it stopped at `iterations` or where no step lowered G (0 before any
  // solve or when nothing may move).
  double lastStepShare() const;
  // G(V) of eq 3.10-3.11 at the last solve's result (0 before any solve).
  double lastEnergy() const;
  int unknowns() const; // vertices the solve moves (the region's non-handle vertices)
  double setupMilliseconds() const;
  // The per-vertex heights h_i of the encoding.
  const Eigen::VectorXd& heights() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sb
