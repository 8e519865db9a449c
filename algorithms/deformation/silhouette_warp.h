#pragma once
// Silhouette warp: the stage of model from sketch between the skeleton step
// and the final deformation (beyond the thesis; docs/methods/model-from-sketch.md).
//
// The skeleton step poses the template and thickens whole bones. A sketch
// whose character is much wider or narrower in places than the template (a
// belly, a big round head, thin legs) is still left tens of pixels off, more
// than the final deformation can take: MVC, LME and ARAP move the silhouette
// onto the strokes, and a silhouette moved far while the surface in front of
// it stays leaves a fin. The warp moves the whole body with its outline:
//
//   1. Pairs (silhouetteWarpPairs): each outline sample of the mesh's
//      projection is paired with the sketch region's border straight along
//      its normal, when the way there crosses no other part of the body, the
//      border faces the same way and lies within maxDistanceShare of the
//      region's height. Outline that already lies on the border is paired
//      with itself and stays.
//   2. A displacement field over the projection (cells of gridPx) of least
//      bending energy with the pairs as soft constraints: a part widened on
//      both sides stretches evenly across, parts with no pair stay.
//   3. Every vertex moves in the view plane by the field at its pixel, and
//      in depth about the body's mid-depth there by the field's area ratio
//      to the power depthExponent: a part made 1.5x as wide is made about
//      1.5x as deep, so it stays round when seen from the side.
//
// The pairs are plain pixel pairs so that a session keeps them and replays
// the warp exactly (Session::warp).
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "algorithms/core/camera.h"
#include "algorithms/core/session.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct SilhouetteWarpParams {
  double sampleStepPx = 3.0;       // spacing of the outline samples
  double maxDistanceShare = 0.12;  // farther borders are not paired (share of the sketch region's height)
  double regionInsetPx = 2.0;      // the region reaches this far beyond the strokes' centre lines (sketchRegion)
  double minNormalCos = 0.5;       // the border must face the outline's way: cos of their normals at least this
 double maxStretch = 1.0;         // a pair moves the outline by at most this times the part's half width there
  double smoothPx = 12.0;          // each pair's displacement averaged over the pairs this close along the outline
  WarpField field;                 // grid and depth (kept in the session with the pairs)
  // Fold release: where the warp turns faces over (a thin foot or neck
  // pulled onto a much bigger drawn part), the pairs within foldReleasePx of
  // them (growing by as much each round) are dropped and the field solved
  // again, at most foldReleaseRounds times.
  int foldReleaseRounds = 4;
  double foldReleasePx = 20.0;
};

struct SilhouetteWarpResult {
  TriMesh mesh;
  std::vector<WarpPair> pairs; // the pairs kept (the session's)
  int releasedPairs = 0;       // dropped by the fold release
  int rounds = 0;              // fields solved again
  int flippedFaces = 0;        // turned over by the warp, after the release
};

// The outline samples of `mesh` in `camera` paired with the border of
// `region` (a CV_8U mask of the camera's size, the sketch's enclosed region).
// Throws sb::Error (InvalidArgument) when the sizes differ or the mesh does
// not show.
std::vector<WarpPair> silhouetteWarpPairs(const TriMesh& mesh, const Camera& camera, const cv::Mat& region,
                                          const SilhouetteWarpParams& params = {});

// `mesh` moved by the harmonic field the pairs define (steps 2 and 3 above);
// no pairs: the mesh unchanged. Vertices and faces keep their order.
TriMesh silhouetteWarp(const TriMesh& mesh, const Camera& camera, const std::vector<WarpPair>& pairs, const WarpField& field = {});

// The faces turned over from `before` to `after` (face normals as
// faceNormals gives them): against `before`, or, with `reference` (the
// normals of the mesh `before` was made from, e.g. the template before its
// skeleton step), faces that faced the reference's way in `before` and no
// longer do. The warp's and the final deformation's fold releases count folds
// with it.
std::vector<int> turnedOverFaces(const Eigen::MatrixX3d& before, const Eigen::MatrixX3d& after,
                                 const Eigen::MatrixX3d* reference = nullptr);

// Steps 1-3 with the fold release: the pairs, then the warp solved again
// without the pairs near the faces it turned over. With `reference` (the
// face normals of the mesh `mesh` was made from, e.g. the template before
// its skeleton step), a face also counts as turned over when it faced the
// reference's way before the warp and no longer does after it.
SilhouetteWarpResult silhouetteWarpToRegion(const TriMesh& mesh, const Camera& camera, const cv::Mat& region,
                                            const SilhouetteWarpParams& params = {}, const Eigen::MatrixX3d* reference = nullptr);

} // namespace sb
