#pragma once
// The sparse symmetric positive-definite solver of the deformation methods:
// CHOLMOD's simplicial LDLT (SuiteSparse) when the build has it, Eigen's
// SimplicialLDLT otherwise. Factor once, solve many. Measured on the CGAL man
// at 39K triangles: set-up about the same as Eigen's, solves 1.4x faster;
// CHOLMOD's supernodal LLT was 1.8x slower to set up at these sizes.
#include <Eigen/SparseCore>

#ifdef SB_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

namespace sb {

#ifdef SB_HAVE_CHOLMOD
using SparseSpdSolver = Eigen::CholmodSimplicialLDLT<Eigen::SparseMatrix<double>>;
#else
using SparseSpdSolver = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;
#endif

// Which solver this build uses, for reports.
inline const char* sparseSpdSolverName() {
#ifdef SB_HAVE_CHOLMOD
  return "CHOLMOD simplicial LDLT";
#else
  return "Eigen SimplicialLDLT";
#endif
}

} // namespace sb
