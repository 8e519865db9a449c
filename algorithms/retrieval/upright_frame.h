#pragma once
// Estimating a model's upright frame where its data set has no convention.
// The retrieval index turns its views about each model's up axis
// (ModelFrame, camera.h); a character lying on its back gives views no
// sketch resembles. Characters and animals are modelled axis-aligned, so the
// estimate picks signed world axes:
//
//  1. Right (the mirror axis): the axis whose mirror plane through the
//     centroid maps the surface onto itself best (mean distance from the
//     mirrored samples to the nearest of four times as many samples, over
//     the bounding diagonal). People and animals are left-right symmetric;
//     a clear mirror axis (clearMirrorRatio) is not their up axis.
//  2. Up: of the other two axes (all three without a clear mirror axis) and
//     both signs, the one the model stands on best (the ground contact): the
//     samples within `contactSlab` of the model's extent above its lowest
//     point span a support polygon (their convex hull on the ground plane).
//     Its area over the model's footprint (the two ground extents' product),
//     times the share of the polygon the contact does not occupy (a 32 x 32
//     grid), scores the direction; a polygon that does not hold the
//     centroid's projection is unstable (the score is quartered). Separate
//     feet or four hooves span large, mostly empty polygons; a back, a scalp,
//     the end of a body or a flat cut fill theirs.
//  3. Front: the remaining axis, signed towards the side where the model's
//     top part leans (a head on a neck, a face in front of the skull): a
//     heuristic; the 32 views go all round, so the sign only names azimuth 0.
//
// The scores are returned so that a caller can show how clear the choice was.
#include "algorithms/core/camera.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct UprightParams {
  int samples = 1500;        // surface samples (area-weighted, seeded)
  double contactSlab = 0.08; // of the extent along the candidate up axis
  double clearMirrorRatio = 0.7; // a mirror axis is clear when its residual is below this times the next one's
  double topSlab = 0.3;      // the top part whose lean gives the front's sign
  unsigned seed = 5;
};

struct UprightEstimate {
  ModelFrame frame;
  int rightAxis = 0;            // 0, 1, 2 = X, Y, Z
  double mirrorResidual[3] = {0, 0, 0}; // per axis, over the bounding diagonal (lower = more symmetric)
  double upScore = 0;           // support score of the chosen up
  double runnerUpScore = 0;     // the best other candidate's
};

// Throws sb::Error (InvalidMesh) for a mesh without area.
UprightEstimate estimateUprightFrame(const TriMesh& mesh, const UprightParams& params = {});

} // namespace sb
