#pragma once
// Skin weights that follow a mesh through remeshing, and automatic rigs for
// meshes without one (thesis 3.3.5.1; ALGORITHMS.md chapter 3 item 9).
#include <string>
#include <vector>

#include "algorithms/core/tri_mesh.h"
#include "algorithms/deformation/linear_blend_skinning.h"
#include "algorithms/skeleton/skeleton.h"

namespace sb {

// Weights of `from`'s vertices carried to `to`'s: each vertex of `to` takes the
// barycentric blend of the weights at its closest point on `from` (so a Loop
// step or a decimation of `from` keeps its rig), rows renormalised and entries
// below `dropBelow` dropped. Throws sb::Error on size mismatch.
SkinWeights transferSkinWeights(const TriMesh& from, const SkinWeights& weights, const TriMesh& to,
                                double dropBelow = 1e-4);

// Smooth automatic weights from a hard assignment (vertex -> bone, -1 = none):
// the one-hot rows diffused over the mesh by `iterations` steps of uniform
// Laplacian smoothing (heat diffusion with an explicit step), then normalised;
// entries below `dropBelow` dropped. Used with the curve-skeleton's
// vertex-to-skeleton correspondence.
SkinWeights diffuseSkinWeights(const TriMesh& mesh, const std::vector<int>& boneOfVertex, int bones, int iterations = 20,
                               double dropBelow = 1e-3);

struct CurveSkeletonParams {
  double maxBoneLengthRatio = 0.15; // a skeleton branch is split into bones no longer than this x the mesh's bounding diagonal
  double pruneLengthRatio = 0.05;   // end branches shorter than this x the diagonal are pruned (spurs of the flow)
  // Diffusion steps of the automatic weights: with 20 a crease stays where a
  // shoulder meets its arm when the whole limb turns.
  int weightIterations = 80;
};

// A rig for a mesh without one: CGAL's mean-curvature-flow skeleton
// (Tagliasacchi et al. 2012, CGAL::Mean_curvature_flow_skeletonization) cut
// into bones at its junctions and ends (and along long branches), short end
// spurs pruned, rooted at
// the junction nearest the mesh's centre; bones named "b0", "b1", ... with
// parents first; weights from the skeleton's vertex correspondence diffused
// over the mesh. The mesh must be closed, manifold and connected (sb::Error
// otherwise, naming which).
Rig curveSkeletonRig(const TriMesh& mesh, const CurveSkeletonParams& params = {});

} // namespace sb
