#pragma once
// Cage deformation by 3D mean value coordinates of a closed triangle cage
// (Ju, Schaefer & Warren 2005, "Mean value coordinates for closed triangular
// meshes"; ALGORITHMS.md chapter 5 item 4: the thesis fits a retrieved muscle
// into the user's boxes by a cage deformation; it cites Floater 2003, whose
// coordinates these generalise to 3D). The coordinates reproduce linear
// functions: sum_j lambda_j(x) p_j = x, so an affine motion of the cage moves
// the enclosed mesh by the same affine map, and a box-shaped cage stretched
// into another box carries the muscle with it.
#include <Eigen/Core>

#include "algorithms/core/tri_mesh.h"

namespace sb {

// The coordinates of point x with respect to the cage's vertices (sum 1).
// Throws sb::Error (InvalidMesh) for a cage without faces.
Eigen::VectorXd meanValueCoordinates(const TriMesh& cage, const Eigen::Vector3d& x);

class CageDeformer {
public:
  // Encodes every vertex of `points` in the cage (the expensive step, once).
  // Throws sb::Error (InvalidMesh) for a cage that is not closed or not manifold.
  CageDeformer(const TriMesh& cage, const Eigen::MatrixX3d& points);
  // The points for the cage's vertices moved to `deformedCage` (same count and order).
  Eigen::MatrixX3d deform(const Eigen::MatrixX3d& deformedCage) const;
  const Eigen::MatrixXd& weights() const { return W_; } // points x cage vertices
  double encodeMilliseconds() const { return encodeMs_; }

private:
  Eigen::MatrixXd W_;
  double encodeMs_ = 0;
};

} // namespace sb
