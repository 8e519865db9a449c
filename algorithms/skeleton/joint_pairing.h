#pragma once
// Pairing the sketch skeleton's joints with the template skeleton's joints
// (thesis 3.3.5.1: "the user pairs joints"; this is the automatic proposal the
// user can accept or edit). Both joint sets are compared in the session
// camera's image (the sketch is drawn over the template's view, thesis
// Fig. 35; optionally after mapping the sketch joints' bounding box onto the
// template joints'), ends preferring ends and junctions junctions; pairs are
// taken greedily, cheapest first, one to one. Sketch joints of degree 2
// (bends left where a branch was pruned) are not paired.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/camera.h"
#include "algorithms/core/param_schema.h"
#include "algorithms/core/session.h"
#include "algorithms/skeleton/skeleton.h"
#include "algorithms/skeleton/sketch_skeleton.h"

namespace sb {

// The skeleton step as vtkSbSkeletonDeform publishes it (thesis 3.3.5.1).
struct SkeletonStepParams {
  bool automaticJoints = false; // joint pairs proposed from the sketch's skeleton instead of the session's
};
const ParamSchema<SkeletonStepParams>& skeletonStepSchema();

struct TemplateJoint {
  std::string key;        // "BONE:tail", or "BONE:head" for a root's head
  Eigen::Vector2d pixel;  // projected in the camera
  int degree = 0;         // bones meeting at the joint (1 = end, >= 3 = junction)
};

// The template's distinct joints in the camera's image; joints projecting
// within `mergePx` of one higher in the hierarchy are left out (fingers
// bunched at a hand, for example).
std::vector<TemplateJoint> projectedJoints(const std::vector<Bone>& bones, const Camera& camera, double mergePx = 6.0);

struct JointPairingParams {
  double maxDistance = 0.08;     // largest pairing distance, as a share of the template joints' image diagonal
  double degreePenalty = 0.05;   // added to the distance (same units) when an end meets a junction
  double mergePx = 6.0;          // see projectedJoints
  // Pair a root's head too (translating the whole skeleton to a sketch
  // junction). Off: medial junctions of a sketch and of a surface differ by
  // tens of pixels, and the shift is better left to the final deformation.
  bool pairRoots = false;
  bool alignBoxes = false;       // map the sketch joints' bounding box onto the template joints' first (uniform scale + shift)
};

struct JointPairing {
  std::vector<SketchPoint> sketchJoints; // the sketch skeleton's joints, named "s0", "s1", ...
  std::vector<JointPair> pairs;
};

// Throws sb::Error (InvalidSketch) when the sketch skeleton has no joints, or
// (InvalidArgument) when the template has no bones.
JointPairing pairJoints(const SketchSkeleton& sketch, const std::vector<Bone>& bones, const Camera& camera,
                        const JointPairingParams& params = {});

// The session with its sketch's joints and joint pairs replaced by the automatic ones.
Session withAutomaticJointPairs(const Session& session, const std::vector<Bone>& bones, const JointPairingParams& params = {},
                                const SketchSkeletonParams& skeletonParams = {});

} // namespace sb
