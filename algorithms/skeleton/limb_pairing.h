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
//  - a paired rig limb is posed as a chain of a few rigid segments
//    (limbSegments): its straight runs of bones, a first run that is short
//    or crosses the limb's line (a clavicle, a hip bone, a curve skeleton's
//    stretch from the neck along the shoulder) left as it is, a long
//    straight run split at the joint nearest its middle (the elbow, the
//    knee). Segment by segment, base first, each turns about its pivot so
//    that its end lands on the sketch limb at the same share of length,
//    measured from the sketch limb's point nearest the first pivot (a
//    sketch's arm starts at the chest, a rig's at the shoulder); the turned
//    position of the segment's first bone's tail is that bone's target
//    (alignBonesInView turns it there, and the bones after it follow).
//    Aiming every bone at the medial axis instead zig-zags the chain along
//    the axis's wobble and folds the skin at each joint;
//  - the scale of the thesis's alignment, per limb (when the caller gives
//    LimbRadii): a paired rig limb is lengthened or shortened, from its
//    first pivot on, so that its reach matches the sketch limb's, within
//    maxLengthFactor. A reach is the straight distance from the rig limb's
//    pivot to the limb's tip: the end of the path carried on by the part's
//    half width there (a medial axis, and a curve skeleton, stop that short
//    of the drawn or modelled tip). Chords, not path lengths: a sketch's
//    medial axis and a rig branch at different places (a sketch's legs at
//    the crotch, a rig's at the pelvis). The chain's long bones below the
//    pivot take the difference alike (LimbPairing::boneLengths, for
//    alignBonesInView); a hand, its fingers, a foot are carried along.
#include <functional>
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
  // A segment that turns by less than this is left as it is (the final
  // deformation takes up the rest).
  double minTurnDeg = 3.0;
  // limbSegments: a bone turning more than segmentTurnDeg from its run starts a new run; runs shorter than
  // minSegmentShare of the limb join the previous one; a first run shorter than baseShare, or shorter than
  // baseCrossShare and turning more than baseTurnDeg from the rest of the limb, stays put; runs longer than
  // splitShare are split at their middle joint.
  double segmentTurnDeg = 30.0, minSegmentShare = 0.08, baseShare = 0.25, baseTurnDeg = 50.0, baseCrossShare = 0.4, splitShare = 0.4;
  // A base run that stays turns by baseFollowShare of the first segment's turn beyond baseFollowFromDeg (the
  // scapulohumeral rhythm: about one degree of shoulder girdle for two at the shoulder joint past the first
  // 30 degrees of abduction). 0: the base never turns.
  double baseFollowShare = 1.0 / 3.0, baseFollowFromDeg = 30.0;
  // Rig limbs leaving one junction within this angle of each other (a curve
  // skeleton's legs) keep their first bone still and turn about its tail.
  double twinLimbDeg = 60.0;
  // A limb is lengthened or shortened by at most this factor (or its
  // inverse) to the sketch limb's reach; 1: limbs keep their length. The
  // first minLengthChange of the asked change (a share of the stretched
  // bones' length) is left to the warp and the final deformation.
  // Only the chain's bones at least minStretchedBoneShare of the rig limb's
  // reach long are stretched (the upper arm and forearm; not a hand).
  double maxLengthFactor = 1.4, minLengthChange = 0.1, minStretchedBoneShare = 0.12;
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

// A run of bones of a rig limb turned as one (indices into Limb::bones, inclusive).
struct LimbSegment {
  int first = 0, last = 0;
};
// The rigid segments a rig limb is posed by (see above), base first. Throws
// sb::Error (InvalidArgument) when the limb's path does not match its bones.
std::vector<LimbSegment> limbSegments(const Limb& limb, const LimbPairingParams& params = {});

struct LimbPairing {
  std::vector<Limb> sketch, rig;
  std::vector<std::pair<int, int>> pairs; // (sketch limb, rig limb)
  std::vector<double> turnDeg;            // per pair: the angle between the limbs' directions (from the first pivot)
  std::vector<double> lengthFactor;       // per pair: the factor the rig limb is lengthened by (1: kept)
  BoneLengths boneLengths;                // the factors per bone (alignBonesInView)
  std::vector<SketchPoint> sketchJoints;  // the targets, named "limbK.J"
  std::vector<JointPair> jointPairs;      // "BONE:tail" <-> "limbK.J"
};

// The half widths (px) of the sketch's region and of the template's
// projection at a pixel, for the limbs' reach.
struct LimbRadii {
  std::function<double(const Eigen::Vector2d&)> sketch, rig;
};

// Throws sb::Error (InvalidSketch) when the sketch skeleton has no limb, or
// (InvalidArgument) when the rig has none. Without `radii` limbs keep their length.
LimbPairing pairLimbs(const SketchSkeleton& sketch, const std::vector<Bone>& bones, const Camera& camera,
                      const LimbPairingParams& params = {}, const LimbRadii* radii = nullptr);

} // namespace sb
