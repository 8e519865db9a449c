#pragma once
// Skeletons and the skeleton-based deformation step (thesis 3.3.5.1, eq 3.9):
// per-bone transforms aligning the template skeleton to the sketch's joints
// in the view plane, applied by linear blend skinning.
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "algorithms/core/camera.h"
#include "algorithms/deformation/linear_blend_skinning.h"

namespace sb {

struct Bone {
  std::string name;
  int parent = -1; // index into the bone list, -1 for a root; parents come before children or not, any order
  Eigen::Vector3d head = Eigen::Vector3d::Zero(), tail = Eigen::Vector3d::Zero();
};

struct Rig {
  std::vector<Bone> bones;
  SkinWeights weights; // mesh vertices x bones
};

// Joint targets in the sketch camera's pixels, keyed "BONE:head" or "BONE:tail".
using JointTargets = std::map<std::string, Eigen::Vector2d>;
// Per-bone length factors along each bone's rest axis, keyed by bone name
// (missing bones keep their length).
using BoneLengths = std::map<std::string, double>;

// Per-bone transforms M_c M_d^-1 (eq 3.9). Bones are visited parents first;
// a bone inherits its parent's transform, then, when its tail has a target,
// turns about its (moved) head around the view direction so that its
// projection points at the target; a root whose head has a target is first
// translated there in the view plane (at its own depth). Bones without
// targets follow their parents rigidly. With `lengths`, a bone is first
// stretched along its rest axis about its head by its factor (the scale of
// the thesis's translation, rotation and scale: a sketched arm longer than
// the template's), and each child's head is carried to where its parent's
// stretched transform puts it, so the chain stays joined; the turns aim the
// bones as before. Throws sb::Error for unknown joint or bone names, factors
// outside (0.05, 20), or cycles in the hierarchy.
std::vector<Eigen::Affine3d> alignBonesInView(const std::vector<Bone>& bones, const Camera& camera,
                                              const JointTargets& targets, const BoneLengths& lengths = {});

// The stretch of alignBonesInView: `factor` along the bone's rest axis about its head.
Eigen::Affine3d boneStretch(const Bone& bone, double factor);

} // namespace sb
