#pragma once
// 3D shape descriptors (thesis chapter 2; issue 4). So far: the D2 shape
// distribution (Osada et al. 2002).
#include <cstdint>

#include <Eigen/Core>

#include "algorithms/core/tri_mesh.h"

namespace sb {

// D2: the histogram of distances between random point pairs on the surface
// (points area-weighted over the triangles, seeded), the distances divided by
// their mean (scale invariance), `bins` bins over [0, maxRatio], normalised
// to sum 1. Compared with the L1 distance, as Osada et al. do.
struct D2Params {
  int pairs = 200000;
  int bins = 64;
  double maxRatio = 3.0;
  std::uint64_t seed = 1;
};
// Throws sb::Error (InvalidMesh) for a mesh without area.
Eigen::VectorXd d2Descriptor(const TriMesh& mesh, const D2Params& params = {});

} // namespace sb
