#pragma once
// Relaxing the folds of linear blend skinning (beyond the thesis).
//
// Where bones that turn differently share vertices (a groin as the legs come
// together, an armpit, a shoulder turning), linear blend skinning averages
// their transforms and the skin between them collapses: faces turn over. The
// thesis's skeleton step (3.3.5.1, eq 3.9) leaves them to the final
// deformation, which only moves the silhouette; they stay as creases in the
// model. Here the faces turned over are found against the normal their
// bones' blended transform gives them (a limb raised past 90 degrees is not
// a fold), and the skin about them is rebuilt from the template's own shape:
// over the turned faces' vertices and a few rings about them, the positions
// whose uniform Laplacian equals the rest surface's Laplacian carried by each
// vertex's blended linear part (L x = A_v delta_v), the region's border held
// where the skinning put it. The skinning's per-vertex transforms vary
// smoothly even where the positions they blend fold, so the rebuilt skin has
// the template's detail and no crease. The region grows by a ring each round
// while faces stay turned over; the round with the fewest is kept. (Plain Laplacian smoothing of the region was
// tried first: on the CGAL man's irregular triangles it turned more faces
// over than it freed, 82 -> 168 at the groin.)
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "algorithms/core/tri_mesh.h"
#include "algorithms/deformation/linear_blend_skinning.h"

namespace sb {

struct FoldRelaxParams {
  int rounds = 3; // rebuild, recount, grow; 0: no relaxation
  int rings = 2;  // rings of vertices about the turned-over faces' own, in the first round
};

struct FoldRelaxResult {
  int turnedBefore = 0, turnedAfter = 0; // faces turned over against their expected normals
  int rounds = 0;                        // rounds run
  int relaxedVertices = 0;               // vertices moved in the last round
};

// The skinning's blended linear part per vertex of `rest` (weights
// normalised as linearBlendSkinning does) and, per face, its rest normal
// carried by the mean of its corners' parts (the cofactor, so a thickening's
// scale bends it right).
struct SkinnedFrames {
  std::vector<Eigen::Matrix3d> vertexLinear;
  Eigen::MatrixX3d faceNormals;
};
// Throws sb::Error on size mismatch.
SkinnedFrames skinnedFrames(const TriMesh& rest, const SkinWeights& weights, const std::vector<Eigen::Affine3d>& boneTransforms);

// Faces of `mesh` whose normal points against `expected` (one row per face).
std::vector<int> facesTurnedAgainst(const TriMesh& mesh, const Eigen::MatrixX3d& expected);

// Rebuilds `posed` (the skinning of `rest`) in place where faces are turned
// over against frames.faceNormals. Throws sb::Error on size mismatch or bad
// parameters.
FoldRelaxResult relaxFolds(TriMesh& posed, const TriMesh& rest, const SkinnedFrames& frames, const FoldRelaxParams& params = {});

} // namespace sb
