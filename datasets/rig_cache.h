#pragma once
// Curve-skeleton rigs computed once per mesh and kept (datasets/cache/rigs).
// CGAL's mean-curvature-flow skeletonization is not deterministic from run to
// run (it collapses edges in the order of a std::set of edge descriptors:
// CGAL issues #5726, #7511), so two runs on one mesh give bones that differ
// in number, place and name. A session whose joint pairs and bone scales name
// curve-skeleton bones replays only on the very rig it was made with: the
// cache gives every later run (CLI, workbench, benchmarks) that rig.
#include "algorithms/skeleton/skeleton.h"
#include "algorithms/skeleton/skin_weights.h"

namespace sb {

// The rig of `mesh` from the cache, or curveSkeletonRig(mesh, params) stored
// there first (atomically, the first process to store one wins; an
// unreadable cache file is rebuilt). `fromCache`
// says which. Throws what curveSkeletonRig throws.
Rig cachedCurveSkeletonRig(const TriMesh& mesh, const CurveSkeletonParams& params = {}, bool* fromCache = nullptr);

// The cache folder ($SKETCHBENCH_RIG_CACHE or <source>/datasets/cache/rigs).
std::string rigCacheDir();

} // namespace sb
