#pragma once
// MakeHuman hm08 templates (thesis 3.3.2.1; ALGORITHMS.md chapter 3 item 2):
// the base mesh, macro targets, default skeleton and skin weights of a
// MakeHuman data folder, turned into triangulated body templates of chosen
// gender, muscle and weight in rest, A or T pose. The rig's joints are
// computed on the FULL base mesh (most joints use helper vertices) before the
// helper groups are dropped; the .mhw weights are normalised per vertex
// (PLATFORM.md, Data facts).
#include <string>
#include <vector>

#include "algorithms/core/tri_mesh.h"
#include "algorithms/deformation/linear_blend_skinning.h"
#include "algorithms/skeleton/skeleton.h"

namespace sb {

struct MakeHumanData {
  std::string dir;
  Eigen::MatrixX3d fullV;                 // all 19,158 base vertices
  std::vector<std::vector<int>> bodyFaces; // the "body" group's quads (0-based, full indexing)
  std::vector<std::string> boneNames;
  std::vector<int> boneParents;
  std::vector<std::vector<int>> headJoint, tailJoint; // vertex lists of each bone's head / tail joint
  SkinWeights weights;                     // full vertices x bones, rows normalised
};

// Reads and checks base/hm08/base.obj, rigs/hm08/default.mhskel and
// default_weights.mhw; throws sb::Error naming the file and the problem.
MakeHumanData loadMakeHuman(const std::string& dir);

// The rig files' parsers (loadMakeHuman reads the files; fuzzed on their own):
// a .mhskel's bones, parents and joint vertex lists (indices checked against
// vertexCount) into `data`; a .mhw's weights of the named bones, normalised per
// vertex. Throw sb::Error (FileFormat) naming `what` and the problem.
void parseMhskel(const std::string& text, const std::string& what, int vertexCount, MakeHumanData& data);
SkinWeights parseMhw(const std::string& text, const std::string& what, int vertexCount, const std::vector<std::string>& boneNames);

// Offsets of one .target file: (vertex index, dx, dy, dz) lines; indices are
// checked against `vertexCount`.
std::vector<std::pair<int, Eigen::Vector3d>> readTarget(const std::string& path, int vertexCount);

enum class HumanPose { Rest, A, T };

struct HumanVariant {
  double gender = 0.5; // 0 female .. 1 male
  double muscle = 0.5; // 0 min .. 0.5 average .. 1 max
  double weight = 0.5; // 0 min .. 0.5 average .. 1 max
  HumanPose pose = HumanPose::Rest;
  std::string name() const; // e.g. "male-maxmuscle-averageweight-T"
};

// Parses a name() back ("female-minmuscle-maxweight-A"); throws sb::Error naming the bad part.
HumanVariant parseHumanVariant(const std::string& name);

struct HumanTemplate {
  TriMesh mesh;                // body only, triangulated (26,756 triangles)
  SkinWeights weights;         // mesh vertices x bones
  std::vector<Bone> bones;     // posed with the mesh
};

// The macro targets blended by the product of the factors' interpolation
// weights (ALGORITHMS.md): macro_age's ethnic-gender-young files (ethnicities
// at 1/3 each) and macro_muscle's gender-young-muscle-weight files (the
// average-average combination is the base itself); then the upper arms
// rotated to the pose (A: 45 degrees below horizontal, T: horizontal) by
// linear blend skinning; children follow through the hierarchy.
HumanTemplate makeHumanTemplate(const MakeHumanData& data, const HumanVariant& variant);

// The template brought to about `triangles` (thesis Table 4: ~32K, ~39K,
// ~80K) by Loop steps and quadric decimation (template_meshes.h), its skin
// weights carried along (transferSkinWeights: barycentric at the closest
// point of the original surface). Bones are unchanged.
HumanTemplate resizeHumanTemplate(const HumanTemplate& tpl, int triangles);

// "VARIANT" or "VARIANT@TRIANGLES" (e.g. "male-maxmuscle-averageweight-T@39000"):
// the variant, resized when a size is given. Throws sb::Error on a bad spec.
HumanTemplate makeHumanTemplate(const MakeHumanData& data, const std::string& spec);

} // namespace sb
