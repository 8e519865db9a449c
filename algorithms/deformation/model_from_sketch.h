#pragma once
// The thesis's online phase in one action (section 3.2, Fig. 16):
// a whole-character sketch and a template (retrieved, with the view it was
// found in) become a model whose silhouette follows the sketch.
//
//   1. Placement: the camera of the template's view is fitted to the sketch
//      (orthographic; the template's projected height onto the sketch
//      region's, centres matched), so the sketch may lie anywhere in its
//      canvas at any size.
//   2. Skeleton step (3.3.5.1, eq 3.9): the sketch's 2D skeleton paired limb
//      by limb (limb_pairing.h) with the template's rig (its own, or the curve skeleton), the rig aligned in
//      the view plane and the mesh skinned: the pose (arms raised, legs apart)
//      and the limbs' lengths follow the sketch.
//   3. Silhouette warp (silhouette_warp.h, beyond the thesis): the skinned
//      body moved, with its depth, so that its outline lands on the sketch's
//      border where that lies within reach; the final deformation is left the
//      last few pixels.
//   4. Automatic guided contours (outline_matching.h): each silhouette piece
//      of a stroke matched to the stretch of the skinned template's outline it
//      redraws, anchors at its ends and corners; interior strokes ignored.
//   5. The final deformation (MVC, LME or ARAP, template_deformation.h) for
//      the remaining differences.
//
// Everything is kept as a Session (camera, the silhouette pieces as strokes,
// guided contours, anchors, joint pairs) that `sketchbench deform` and the
// workbench replay and the user corrects.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/core/progress.h"
#include "algorithms/core/session.h"
#include "algorithms/correspondence/outline_matching.h"
#include "algorithms/deformation/silhouette_warp.h"
#include "algorithms/deformation/template_deformation.h"
#include "algorithms/skeleton/limb_pairing.h"
#include "algorithms/skeleton/skin_weights.h"
#include "algorithms/skeleton/sketch_skeleton.h"

namespace sb {

// A person's outline has gaps of up to about 12 px between strokes: close up to 20.
inline SketchSkeletonParams modelSketchSkeleton() {
  SketchSkeletonParams p;
  p.closeRadiusPx = 10;
  return p;
}

struct ModelFromSketchParams {
  TemplateDeformationParams deformation; // method, region, solvers (its automaticJoints is not used)
  bool skeletonStep = true;              // false: straight from the placement to the contours
  LimbPairingParams pairing;
  CurveSkeletonParams curveSkeleton; // the rig of a template without one
  SketchSkeletonParams sketchSkeleton = modelSketchSkeleton();
  // Each bone thickened about its axis by the ratio of the sketch region's
  // inscribed radius to the posed template's along the bone (median of five
  // samples, clamped): a thin template takes a chunky sketch's limbs in the
  // skeleton step, and the final deformation is left the small differences.
  bool thickenBones = true;
  double minThickening = 0.75, maxThickening = 1.6;
  double minThickenedBoneShare = 0.05; // shorter bones (share of the posed rig's image height) keep their size
  int thickeningReleaseRounds = 4;      // bones under skin the thickening turned over go halfway back, at most this often
  int foldRelaxRounds = 3, foldRelaxRings = 2; // the skinning's fold relaxation (fold_relaxation.h), stored in the session
  // (each scale is then averaged twice with its parent's and children's, so neighbours blend without a fold)
  bool silhouetteWarp = true; // false: straight from the skeleton step to the contours
  SilhouetteWarpParams warp;
  OutlineParams outline;
  OutlineMatchParams matching;
  // Fold release: where the final deformation turns faces over (thin
  // fingers, a sole seen edge-on pulled onto a wobbly line), the outline
  // near them (foldReleaseRadius of the bounding-box diagonal, growing by as
  // much each round) is taken out of the matching and the deformation run
  // again, at most foldReleaseRounds times. 0 rounds: no release.
  int foldReleaseRounds = 3;
  double foldReleaseRadius = 0.02;
};

// The parameters of model from sketch as `sketchbench model` and
// docs/methods/model-from-sketch.md publish them (the deformation's own are
// its stages' schemas, over `deformation`: template_deformation.h).
const ParamSchema<ModelFromSketchParams>& modelFromSketchSchema();

struct ModelFromSketchResult {
  Session session;         // replayable (deformTemplate on the template with the same rig gives `mesh`)
  Camera viewCamera;       // the template view the placement started from
  TriMesh skinned;         // after the skeleton step (the template itself when it did not apply)
  TriMesh warped;          // after the silhouette warp (`skinned` when it did not apply)
  TriMesh mesh;            // the model
  Handles handles;
  Rig rig;                 // the rig the skeleton step used (the template's or the curve skeleton)
  bool skeletonApplied = false;
  OutlineMatching matching;
  LimbPairing limbs;       // the skeleton step's limb pairs (empty when it did not apply)
  cv::Mat region;          // the sketch's enclosed region (canvas)
  std::vector<std::string> messages; // what was ignored or could not be used
  int thickeningReleases = 0;        // times the thickening release re-skinned the mesh
  int warpReleasedPairs = 0;         // silhouette-warp pairs dropped near folds
  int foldRounds = 0;                // final deformations run again by the fold release
  int releasedSamples = 0;           // outline samples the fold release took out of the matching
  // Stage times, ms.
  double regionMs = 0, placementMs = 0, rigMs = 0, skeletonMs = 0, warpMs = 0, contoursMs = 0, correspondenceMs = 0, setupMs = 0, solveMs = 0,
         totalMs = 0;
  int regionVertices = 0;
};

// The skeleton step's bone_scales (ModelFromSketchParams::thickenBones) for
// a session whose joint pairs (and bone lengths) are set; `region` is the
// sketch's (canvas size). Per bone, at five stations along its posed image:
// the sketch region's run across the bone through the middle of the bone's
// own skin (the vertices it weighs most on), over that skin's width across
// it; the median, clamped, then averaged with the parent's and children's.
std::map<std::string, double> boneThicknessFromSketch(const TriMesh& mesh, const Rig& rig, const Session& session, const cv::Mat& region,
                                                      const ModelFromSketchParams& params = {});

// The orthographic camera that shows `mesh` over the sketch region as `view`
// shows it, scaled and shifted so that the projection's height and centre
// match the region's (canvas-sized image). Throws sb::Error (InvalidArgument)
// when the mesh does not show in `view` or the region is empty.
Camera fitCameraToRegion(const TriMesh& mesh, const Camera& view, const cv::Mat& region);

// `rig` is the template's rig or null (the curve-skeleton rig of `mesh` is
// then built; the mesh must be closed and manifold). Throws sb::Error naming
// the stage that could not run ("model from sketch: <stage>: ..."); the
// inputs are never changed.
ModelFromSketchResult modelFromSketch(const TriMesh& mesh, const Rig* rig, const Camera& view, const Sketch& sketch,
                                      const ModelFromSketchParams& params = {}, const ProgressFn& progress = {});

} // namespace sb
