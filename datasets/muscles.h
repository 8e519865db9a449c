#pragma once
// The muscle database of the Sketch-to-Box muscle sculptor (thesis 5.3.2.1;
// ALGORITHMS.md chapter 5 item 4): the surface-anatomy muscles the thesis
// names, three variants each, as closed meshes the project generates itself
// (procedural bellies: fusiform, fan-shaped or sheet-like, with taper, bend
// and flattening per variant), each stored with its OBB tree (vtkOBBTree,
// Gottschalk et al. 1996) whose root box is the entry's OBB representation.
// Retrieval compares the user's box with those OBBs; the retrieved muscle is
// fitted into the box by a cage deformation (3D mean value coordinates,
// algorithms/deformation/cage_deformation.h) of its OBB cage.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <vtkSmartPointer.h>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/core/tri_mesh.h"

class vtkOBBTree;

namespace sb {

struct OrientedBox {
  Eigen::Vector3d corner = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); // columns: unit axes, longest first
  Eigen::Vector3d lengths = Eigen::Vector3d::Zero();  // along the axes, descending
};

struct MuscleEntry {
  std::string group;   // e.g. "biceps"
  std::string name;    // e.g. "biceps-2"
  TriMesh mesh;        // closed, in its own frame (long axis x)
  OrientedBox obb;     // the root box of its OBB tree
  vtkSmartPointer<vtkOBBTree> tree;
  std::string source = "procedural"; // or "makehuman:<body variant>:<region>"
};

// The muscle groups of the database, in the thesis's order.
const std::vector<std::string>& muscleGroups();

// All groups x 3 variants (39 entries), generated (a few ms).
std::vector<MuscleEntry> muscleDatabase();

struct MakeHumanData;

// The same groups fitted to MakeHuman body regions (ALGORITHMS.md chapter 5
// item 4, "fitted to MakeHuman body regions when a MakeHuman folder is
// given"): each group has a region of the body (the vertices skinned at least
// half to its bones, of the left side, on the front, back or outer side of
// the limb or trunk); the principal extents of that region on the min-muscle,
// average and max-muscle bodies give the length, width and thickness of the
// group's belly, variants 1, 2 and 3. Throws sb::Error when a region has too
// few vertices (the data is not hm08's).
std::vector<MuscleEntry> muscleDatabase(const MakeHumanData& data);

// The database the workbench and the scenarios use, built once: fitted to the
// MakeHuman body regions when the data sets hold MakeHuman hm08 (about 0.2 s),
// else (or when that data cannot be read) the procedural bellies.
const std::vector<MuscleEntry>& defaultMuscleDatabase();

// The oriented bounding box of a mesh (vtkOBBTree::ComputeOBB), axes sorted by length.
OrientedBox orientedBox(const TriMesh& mesh);

struct MuscleMatch {
  int entry = -1;
  double distance = 0; // between the box's and the OBB's normalised extents
};

// Entries ranked by how well their OBB's proportions match the box's (sorted
// extents, scaled to unit diagonal), optionally only one group. Throws
// sb::Error for an unknown group or a box with a non-positive length.
std::vector<MuscleMatch> retrieveMuscles(const std::vector<MuscleEntry>& db, const Eigen::Vector3d& boxLengths,
                                         const std::string& group = "", int top = 5);

// The entry's mesh fitted into `box` (view frame, pixel units; box_inference.h)
// by the cage deformation of its OBB (slightly enlarged) onto the box, longest
// OBB axis to the box's longest edge, and so on.
TriMesh fitMuscleIntoBox(const MuscleEntry& entry, const BoxSolution& box);

} // namespace sb
