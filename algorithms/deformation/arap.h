#pragma once
// As-rigid-as-possible surface deformation (Sorkine & Alexa 2007) through
// CGAL's Surface_mesh_deformation (ORIGINAL_ARAP, cotangent weights) with its
// default SparseLU solver: ALGORITHMS.md suggests LDLT, but CGAL 5.5's system
// is not symmetric (identity rows for constrained vertices), see arap.cpp.
// The comparison method for MVC and LME.
// CGAL stays inside arap.cpp (PLATFORM.md: heavy headers out of headers).
#include <memory>
#include <vector>

#include "algorithms/core/tri_mesh.h"

namespace sb {

struct ArapParams {
  int iterations = 5;       // local/global iterations per solve
  double tolerance = 1e-4;  // CGAL's relative energy tolerance
  // Vertices that may move; empty = the components holding handles. Others stay fixed.
  std::vector<int> regionOfInterest;
};

class ArapDeformer {
public:
  // Region of interest: the connected components holding the handles.
  // Throws sb::Error when CGAL's factorisation (preprocess) fails.
  ArapDeformer(const TriMesh& mesh, std::vector<int> handles, const ArapParams& params = {});
  ~ArapDeformer();
  ArapDeformer(ArapDeformer&&) noexcept;
  ArapDeformer& operator=(ArapDeformer&&) noexcept;
  Eigen::MatrixX3d solve(const Eigen::MatrixX3d& targets);
  double setupMilliseconds() const;
  int unknowns() const; // region vertices that are not handles (what the solve moves)

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sb
