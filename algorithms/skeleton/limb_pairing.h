#pragma once
// Limb-by-limb pairing of a sketch skeleton with a template rig (thesis
// 3.3.5.1). Pairing single joints by proximity (joint_pairing.h)
// fails as soon as the pose differs: a raised arm's hand lies nearer the
// template's head than its hand. Limbs keep the structure:
//
//  - a sketch limb is the path of the 2D skeleton from an end (a hand, a
//    foot, the head) through bends to the first junction;
//  - a rig limb is a chain of bones from a significant junction (at least
//    two long subtrees meet: the pelvis, the chest) down one long subtree,
//    onwards along the child of longest reach that does not turn back (by
//    more than 110 degrees) and is not tiny (a quarter of a long subtree): a
//    hand's middle finger carries on, a head's jaw and tongue turn back and
//    its eyes are tiny, so the head's chain ends at its top; the other
//    fingers and toes follow their limb;
//  - limbs are paired greedily, cheapest first, one to one, by how far their
//    ends lie apart (share of the template's image height) plus how much
//    their directions (base to end) differ;
//  - every joint of a paired rig limb gets a target on the sketch limb at the
//    same share of its length, measured from the sketch limb's point nearest
//    the rig limb's base (a sketch's arm starts at the chest, a rig's at the
//    shoulder), so the limb bends and turns as drawn
//    (alignBonesInView then turns each bone towards its target).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/camera.h"
#include "algorithms/core/session.h"
#include "algorithms/skeleton/skeleton.h"
#include "algorithms/skeleton/sketch_skeleton.h"

namespace sb {

struct LimbPairingParams {
  double significantShare = 0.15; // a subtree is long when its projected length exceeds this share of the rig's image height
  double minSketchLimbShare = 0.06; // shorter sketch limbs (left-over spurs) are not paired: share of the template's image height
  double directionWeight = 0.5;   // cost = end distance / height + weight * (1 - cos(direction angle))
  double maxCost = 0.6;
  // A paired limb that points within this angle of its sketch limb is left
  // as it is (the final deformation takes up the rest): turning a limb about
  // a joint placed off its centre (a curve skeleton's shoulder) dents the
  // surface, worth it only for a real change of pose.
  double minTurnDeg = 12.0;
};

struct Limb {
  std::vector<Eigen::Vector2d> path; // pixels, base first
  std::vector<int> bones;            // rig limbs: the bones along it, base first (empty for sketch limbs)
  double length() const;
};

// The limbs of a 2D sketch skeleton.
std::vector<Limb> sketchLimbs(const SketchSkeleton& skeleton);
// The limbs of a rig seen in a camera (path: the first bone's head, then every bone's tail).
std::vector<Limb> rigLimbs(const std::vector<Bone>& bones, const Camera& camera, double significantShare = 0.15);

struct LimbPairing {
  std::vector<Limb> sketch, rig;
  std::vector<std::pair<int, int>> pairs; // (sketch limb, rig limb)
  std::vector<double> turnDeg;            // per pair: the angle between the limbs' directions
  std::vector<SketchPoint> sketchJoints;  // the targets, named "limbK.J"
  std::vector<JointPair> jointPairs;      // "BONE:tail" <-> "limbK.J"
};

// Throws sb::Error (InvalidSketch) when the sketch skeleton has no limb, or
// (InvalidArgument) when the rig has none.
LimbPairing pairLimbs(const SketchSkeleton& sketch, const std::vector<Bone>& bones, const Camera& camera,
                      const LimbPairingParams& params = {});

} // namespace sb
