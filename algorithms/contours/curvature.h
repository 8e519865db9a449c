#pragma once
// Per-vertex principal curvatures, directions and the curvature-derivative
// tensor (Rusinkiewicz 2004, "Estimating curvatures and their derivatives on
// triangle meshes"). Per face, the second fundamental form is fitted by least
// squares to the normal differences along its three edges; per vertex, the
// face tensors are rotated into the vertex's tangent frame and averaged
// (weights: a third of each face's area), then diagonalised. The derivative
// tensor C (a symmetric 2x2x2 tensor, 4 coefficients) is fitted the same way
// to the differences of the vertex curvature tensors along the edges.
#include <Eigen/Core>

#include "algorithms/core/tri_mesh.h"

namespace sb {

struct Curvatures {
  Eigen::VectorXd k1, k2;   // principal curvatures, k1 >= k2 (1/length; positive = convex)
  Eigen::MatrixX3d d1, d2;  // unit principal directions (tangent, d1 x d2 = n)
  Eigen::MatrixX3d normals; // the vertex normals used
  // Curvature derivative C in the (d1, d2) frame: C(d1,d1,d1), C(d1,d1,d2), C(d1,d2,d2), C(d2,d2,d2).
  Eigen::MatrixX4d dcurv;
};

// Throws sb::Error (InvalidMesh) for an empty mesh.
Curvatures principalCurvatures(const TriMesh& mesh);

// C(x, y, z) for tangent vectors given by their (d1, d2) components.
double curvatureDerivative(const Eigen::Vector4d& c, const Eigen::Vector2d& x, const Eigen::Vector2d& y,
                           const Eigen::Vector2d& z);

} // namespace sb
