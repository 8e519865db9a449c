#pragma once
// The boxy character of Sketch-to-Box (thesis 5.3.1.7-5.3.1.9, 5.3.2): a list
// of parts, each a box with, once refined, the muscle fitted into it and
// sculpted; parts connected into a tree ("the connection relationship would
// be generated from the adjacent boxes, where each connection would serve as
// a joint", 5.3.1.8). Everything is in the world frame, which is the front
// view's frame (x right, y up, z towards the viewer; pixel units); the side
// and top views are orthographic views of it, so a box sketched or a stroke
// drawn in any of them acts in 3D.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/line_of_action.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct BoxPart {
  BoxSolution box;    // world frame; the pose, the bone and the cage of its muscle
  int parent = -1;    // the part it is joined to, -1 for a root
  std::string muscle; // the retrieved muscle's name ("" for a plain box)
  TriMesh shape;      // world frame: the fitted or sculpted surface; empty = the box itself
};

// The part's surface: its shape, or its box as a closed 12-triangle mesh.
TriMesh partMesh(const BoxPart& part);

// The orthographic views the boxes are sketched in: world = R * view.
enum class BoxView { Front, Side, Top };
Eigen::Matrix3d boxViewRotation(BoxView view); // Front: I; Side: seen from +x (the character's left); Top: from +y
BoxView boxViewFromName(const std::string& name); // front | side | top; throws sb::Error (InvalidArgument)
const char* boxViewName(BoxView view);

// A box given in a view's frame (e.g. inferred from corners sketched there), in the world frame, and back.
BoxSolution boxToWorld(const BoxSolution& inView, BoxView view);
BoxSolution boxToView(const BoxSolution& inWorld, BoxView view);
// The part's box corners F.. projected into the view, pixels (y down).
std::vector<Eigen::Vector2d> partOutlinePx(const BoxPart& part, BoxView view);

// Rigid motion x -> R x + t of a part (box and shape), world frame.
void movePart(BoxPart& part, const Eigen::Matrix3d& R, const Eigen::Vector3d& t);

// Distance (px) between the convex outlines of two parts in the view; 0 when they overlap.
double partGap(const BoxPart& a, const BoxPart& b, BoxView view);

struct ConnectParams {
  double tolerancePx = 6.0; // outlines within this are adjacent
  bool alignDepth = true;   // slide a connected part along the view axis until the faces that meet lie in one plane
};

// Automatic connection (5.3.1.8): every part is joined to the earlier part
// whose outline in the view is nearest, when within the tolerance (earlier
// only, so the connections form a tree rooted at the first parts drawn).
// Returns the number of connections.
int connectParts(std::vector<BoxPart>& parts, BoxView view = BoxView::Front, const ConnectParams& params = {});
// Connects only part `index` (a part just added) to its nearest earlier part; returns its parent or -1.
int connectPart(std::vector<BoxPart>& parts, int index, BoxView view = BoxView::Front, const ConnectParams& params = {});

// The parts on the tree path from `from` to `to`, both included, in order
// (just the two, in order, when they are not connected).
std::vector<int> partPath(const std::vector<BoxPart>& parts, int from, int to);
// The part whose outline in the view is nearest the point (view pixels).
int partNearest(const std::vector<BoxPart>& parts, const Eigen::Vector2d& px, BoxView view);

struct PoseOutcome {
  std::vector<BoxPart> parts;
  std::vector<int> chain; // the posed chain, in order along the stroke
  int followers = 0;      // parts off the chain moved with their chain ancestor
  LineOfActionResult fit;
};

// Line-of-action posing (5.3.1.8-5.3.1.9) of connected parts in a view: the
// chain is the tree path between the parts nearest the stroke's ends (every
// part in order when none is connected), posed by poseBoxChain in the view's
// plane; every other part descending from a chain part follows the motion of
// its nearest chain ancestor rigidly.
PoseOutcome poseParts(const std::vector<BoxPart>& parts, const Polyline2& strokePx, BoxView view = BoxView::Front,
                      const LineOfActionParams& params = {});

// Box alignment to a spline (5.3.1.7): the given parts (a chain, in order),
// laid along a least-squares cubic B-spline fitted to a stroke drawn in an
// orthographic view (e.g. the side view, to pose legs sketched in the front
// view out of its plane), with the tangent term weighted up so each box
// follows the curve's direction; their descendants follow.
PoseOutcome alignPartsToSpline(const std::vector<BoxPart>& parts, const std::vector<int>& chain, const Polyline2& strokePx,
                               BoxView view);

// Mirror across the plane x = planeX of the world (the front view's vertical
// plane; e.g. the torso's symmetry plane): the box relabelled to stay proper,
// the shape's faces reoriented to stay outward.
BoxPart mirrorPart(const BoxPart& part, double planeX);

// Removes the parts (any order); their children are joined to the removed
// part's parent; the other parts' parent indices follow the renumbering.
std::vector<BoxPart> removeParts(const std::vector<BoxPart>& parts, std::vector<int> indices);

// Appends copies of the parts, moved by `offset` (world), joined among
// themselves as the originals were (a copied part whose parent is not copied
// keeps that parent). Returns the new parts' indices.
std::vector<int> copyParts(std::vector<BoxPart>& parts, const std::vector<int>& indices, const Eigen::Vector3d& offset);

// The sculpting operations of 5.3.2.2 on one part, strokes in a view's pixels.
enum class SculptOp { Cut, Break, Join, Stretch, Bend, Extrude };
SculptOp sculptOpFromName(const std::string& name); // cut | break | join | stretch | bend | extrude
const char* sculptOpName(SculptOp op);

struct SculptRequest {
  SculptOp op = SculptOp::Cut;
  int target = 0;
  int other = -1;       // join: the part joined into the target (removed afterwards)
  Polyline2 stroke;     // view pixels (y down)
  Polyline2 second;     // cut: a second stroke (the plane through both) when not empty
  double factor = 0;    // stretch: > 0 overrides the factor the stroke gives
  BoxView view = BoxView::Front;
};

struct SculptOutcome {
  std::vector<BoxPart> parts;
  std::string summary; // what was done, for the log
  double volumeBefore = 0, volumeAfter = 0; // of the target (after a break: both pieces; after a join: the union)
};

// Applies the operation (the target's surface in the view's frame, then back):
// cut keeps the larger side of the plane (the smaller piece is cut away); break replaces the target by both pieces (the
// second a new part joined to the first); join replaces the target by the
// union and removes `other`; stretch drags the face under the stroke's start
// by the stroke (factor = new / old extent along that face's normal); bend
// and extrude as in sculpt.h. Throws sb::Error for a bad target or what the
// operation refuses; the input is never changed.
SculptOutcome sculptParts(const std::vector<BoxPart>& parts, const SculptRequest& request);

} // namespace sb
