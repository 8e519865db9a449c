#pragma once
// Editing the hybrid modeller's primitives (thesis 4.3.1.2-4.3.1.4; ALGORITHMS.md
// chapter 4 items 2-4): primitives from strokes drawn in the front view
// (world = (x, -y, depth) of the view pixels, as cylinderFromStroke), the
// automatic connection of a stroke whose end touches another primitive,
// mirroring across another primitive's symmetry plane, translate / rotate /
// scale, the front-view outline for overlays and picking, and vertex
// manipulation with a smooth falloff neighbourhood.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/polyline.h"
#include "algorithms/primitives/primitive_spec.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

// type: "cylinder" (the stroke's B-spline spine with `controlPoints` controls,
// circular sections of `radius`), "ellipsoid" (the stroke's bounding ellipse:
// semi-axes half its width and height, depth the smaller) or "box" (its
// bounding rectangle, depth the smaller side). Throws sb::Error (InvalidSketch)
// for a stroke with fewer than 2 points or no extent.
PrimitiveSpec primitiveFromStroke(const std::string& type, const Polyline2& strokePx, double radius = 10, int controlPoints = 4);

// The primitive's centre: the controls' centroid (cylinder) or its centre.
Eigen::Vector3d primitiveCentre(const PrimitiveSpec& p);

// Automatic connection (Gingold et al. 2009, thesis 4.3.1.3): each end of a
// cylinder's spine that lies within `tolerance` of another primitive's surface
// (or inside it) is drawn halfway into it, towards the nearest point of its
// axis (a cylinder's spine, an ellipsoid's or box's centre), so the union joins
// them. Returns the indices of `others` it connected to (one per snapped end).
std::vector<int> connectToPrimitives(PrimitiveSpec& p, const std::vector<PrimitiveSpec>& others, double tolerance);

// A primitive drawn with a tool as the Hybrid workspace adds it: from the
// stroke (primitiveFromStroke) at the subdivision level, connected to the
// primitive its end touches (tolerance half the radius; `connected`, when
// given, receives their indices), and built once so a primitive that cannot
// be built is refused (sb::Error) before it is kept.
PrimitiveSpec drawnPrimitive(const std::string& type, const Polyline2& strokePx, double radius, int level,
                                const std::vector<PrimitiveSpec>& others, std::vector<int>* connected = nullptr);
// The section editor: the (s_u, s_v, theta) of one spine control, or of every
// one (control -1); a cylinder with one section for all gets one per control
// first. Throws sb::Error for a primitive that is not a cylinder, a control
// out of range or a section that cannot be built.
void setPrimitiveSection(PrimitiveSpec& p, int control, const Eigen::Vector3d& suSvTheta);
// Mirror's symmetry plane: the first primitive not selected (its centre's x
// is the plane). Throws sb::Error when every primitive is selected.
int mirrorPlanePrimitive(const std::vector<PrimitiveSpec>& primitives, const std::vector<int>& selected);

// The mirror image across the plane x = planeX (the symmetry plane of another primitive: its centre's x).
PrimitiveSpec mirrorPrimitive(const PrimitiveSpec& p, double planeX);
void translatePrimitive(PrimitiveSpec& p, const Eigen::Vector3d& t);
void scalePrimitive(PrimitiveSpec& p, double factor); // about its centre; factor > 0
// About its centre. Ellipsoids and boxes are stored axis-aligned: a rotation
// other than a quarter turn about an axis is refused (sb::Error) for them.
void rotatePrimitive(PrimitiveSpec& p, const Eigen::Matrix3d& R);

// The primitive's outline in the front view (view pixels, y down): a closed
// polyline around its projection (per spine sample for cylinders, the convex
// hull otherwise).
Polyline2 primitiveOutlinePx(const PrimitiveSpec& p);
// The topmost (last drawn) primitive whose outline contains the view pixel, or -1.
int primitiveAt(const std::vector<PrimitiveSpec>& primitives, const Eigen::Vector2d& px);

// The vertex a click at a front-view pixel picks: the vertex nearest to the
// first surface point the pixel's ray meets (world (x, -y), coming from +z),
// or -1 when the ray misses the mesh.
int frontVertexAtPixel(const TriMesh& mesh, const Eigen::Vector2d& px);

// Vertex manipulation with a smooth falloff (thesis 4.3.1.4): every vertex
// within geodesic (edge-path) distance `radius` of `vertex` moves by the
// transform blended with the weight w = (1 - (d / radius)^2)^2 (1 at the
// vertex, 0 with zero slope at the rim): translated by w t, rotated about the
// picked vertex by w * angle, scaled about it by 1 + w (s - 1).
struct FalloffTransform {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double angleRad = 0;
  double scale = 1;
};
// Throws sb::Error for a vertex out of range, a radius <= 0 or a zero axis with a non-zero angle.
TriMesh falloffEdit(const TriMesh& mesh, int vertex, double radius, const FalloffTransform& transform,
                    std::vector<double>* weights = nullptr);

} // namespace sb
