#pragma once
// Box inference (thesis 5.3.1.1-5.3.1.6; ALGORITHMS.md chapter 5 item 1): the
// 3D box whose orthographic projection is a sketched 2D box.
//
// Corners carry the thesis's labels of Fig. 69: F is the origin corner and FG,
// FE, FB the x, y and z edges, so that as offsets from F: G = x, E = y, B = z,
// H = x+y, C = x+z, A = y+z, D = x+y+z. Corners come in view pixels (x right,
// y down); the computation runs in a right-handed view frame (x right, y up,
// z towards the viewer).
//
// Closed form: with the edge vectors from the root corner written
// (a1, a2, b1), (a3, a4, b2), (a5, a6, b3), orthogonality (eq 5.2) gives
// b1 b2 = -p, b1 b3 = -q, b2 b3 = -r (p = a1a3 + a2a4, q = a1a5 + a2a6,
// r = a3a5 + a4a6), so b1^2 = -pq/r, b2 = -p/b1, b3 = -q/b1. The sign of b
// with det R = +1 is the answer; the other sign (the Necker reversal) is a
// box only with mirrored labels and is returned relabelled (x and y edges
// swapped) as the alternative. R = P' P^-1 (eq 5.3).
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/param_schema.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

enum class BoxStatus { Ok, Underdetermined };

struct BoxSolution {
  Eigen::Vector3d lengths = Eigen::Vector3d::Zero(); // |FG|, |FE|, |FB|, px
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity(); // columns: the x, y, z edge directions in the view frame; det +1
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();        // of the rotation (closed-form log map)
  double angleDeg = 0;
  Eigen::Vector2d originPx = Eigen::Vector2d::Zero(); // corner F in view pixels (also when F is hidden)
  double depth = 0; // z of F in the view frame (px); a box sketched in a view starts at 0
  double residualPx = 0; // RMS distance of the box's projected corners to the given ones
};

// Box inference as vtkSbBoxInference publishes it.
struct BoxInferenceParams {
  bool fit = true;             // least squares over all visible corners (sketched, noisy corners); false: the closed form alone
  bool useAlternative = false; // the Necker reversal instead of the answer
};
const ParamSchema<BoxInferenceParams>& boxInferenceSchema();

struct BoxInference {
  BoxStatus status = BoxStatus::Ok;
  BoxSolution answer;
  BoxSolution alternative; // the Necker reversal, relabelled (x <-> y edges) so its rotation is proper
  char root = 'F';         // the corner the closed form was rooted at
};

// Corner label ('A'..'H') -> offset in edge units (x, y, z).
Eigen::Vector3i boxCornerOffset(char label);

// The 2D corners (view pixels) of a box: F plus the projected edge vectors.
std::map<char, Eigen::Vector2d> projectBox(const Eigen::Vector2d& originPx, const Eigen::Matrix3d& rotation,
                                           const Eigen::Vector3d& lengths);

// Infers the box from its visible corners (a missing label = hidden corner),
// rooted at F or, when F or a neighbour of it is hidden, at any visible corner
// whose three neighbours are visible. Throws sb::Error(InvalidSketch) with the
// reason: too few corners / no root, "degenerate: a face projects to a line",
// "not an orthographic box" (-pq/r <= 0 or an inconsistent zero pattern).
// An edge parallel to the image plane gives status Underdetermined and the
// symmetric choice of the one-parameter family.
// `root` forces the corner to root at (0: F, else the first valid corner).
BoxInference inferBox(const std::map<char, Eigen::Vector2d>& cornersPx, char root = 0);

// The corners inferBox can be rooted at: visible, with their three neighbours visible.
std::vector<char> boxRoots(const std::map<char, Eigen::Vector2d>& cornersPx);

// Axis and angle of a rotation by the closed-form log map (angle in [0, pi]).
void rotationAxisAngle(const Eigen::Matrix3d& R, Eigen::Vector3d& axis, double& angleRad);

// The same by Levenberg-Marquardt (Ceres) on the nine equations R(w) = R of
// the axis-angle matrix (the thesis's first eq 5.6). Returns the axis-angle
// vector w (axis * angle); `iterations` reports the solver's iterations.
Eigen::Vector3d rotationAxisAngleLM(const Eigen::Matrix3d& R, int* iterations = nullptr);

// Least-squares fit (Ceres) of an orthographic cuboid to all the given
// (noisy) corners, started from `start` (e.g. inferBox's answer): rotation,
// edge lengths and the origin's pixel position. At least 6 corners with a
// root are needed (7 visible corners is the usual sketch).
BoxSolution fitBox(const std::map<char, Eigen::Vector2d>& cornersPx, const BoxSolution& start);

// The box as a closed triangle mesh (8 vertices, 12 outward triangles) in the
// view frame, pixel units (x right, y up, z towards the viewer); vertex i is
// the corner with offset (i & 1, (i >> 1) & 1, (i >> 2) & 1).
TriMesh boxMesh(const BoxSolution& box);

// The robust route for sketched (noisy) boxes: the closed form rooted at every
// possible corner, each answer refined by fitBox, the smallest residual kept.
// Throws sb::Error with the closed form's reason when no root gives a box.
BoxSolution fitBoxFromCorners(const std::map<char, Eigen::Vector2d>& cornersPx);

// The box of these corners under boxInferenceSchema()'s parameters, as the
// Sketch-to-Box filter and the Python binding infer it: the closed form's
// answer or its Necker alternative; with Fit, six or more corners and the
// answer, fitBoxFromCorners. `status` gets the closed form's status.
BoxSolution inferBoxSolution(const std::map<char, Eigen::Vector2d>& cornersPx, const BoxInferenceParams& params,
                             BoxStatus* status = nullptr);

} // namespace sb
