#pragma once
// The base-mesh primitives of the hybrid modeller (thesis 4.3.1; ALGORITHMS.md
// chapter 4 items 1-2): the generalized cylinder of eq 4.1-4.3 (after Gingold
// et al. 2009), the ellipsoid of eq 4.4 and the box, as closed triangle meshes.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/bspline.h"
#include "algorithms/core/param_schema.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/progress.h"
#include "algorithms/primitives/primitive_spec.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

// One cross-section control of the cylinder: the ellipse's scales s_u, s_v and
// its rotation theta about the spine (eq 4.2-4.3), at a spine control point.
struct SectionControl {
  double su = 1, sv = 1; // semi-axes, same units as the spine
  double thetaRad = 0;
};

struct GeneralizedCylinderParams {
  int subdivisions = 3;   // 0..5: rings along the spine = segments x 2^level + 1 (Fig. 52, 57)
  int sectionPoints = 16; // vertices per ring (the ellipse u(r) = cos r, v(r) = sin r)
  int capRings = 4;       // rings of each end cap (x 2^min(level, 2) / 2, at least 2)
  bool caps = true;       // closed, tangent-continuous shrinking end caps
};

// Rotation-minimising frames along a polyline (double reflection, Wang et
// al. 2008): per point the unit tangent t, normal n and binormal b = t x n,
// the first normal the depth axis z made perpendicular to the first tangent
// (x when the tangent runs in depth): for a spine in the view plane n stays
// in depth, so a section's s_u lies across the stroke and s_v in depth.
struct Frame {
  Eigen::Vector3d t, n, b;
};
std::vector<Frame> rotationMinimisingFrames(const std::vector<Eigen::Vector3d>& points);

struct GeneralizedCylinder {
  TriMesh mesh;
  std::vector<Eigen::Vector3d> spine; // the sampled spine p(t), one point per ring
  std::vector<Frame> frames;          // n(t), b(t) of eq 4.1 at those points
};

// P(t, r) = p(t) + v_t(r) n(t) + u_t(r) b(t) (eq 4.1) with the rotated, scaled
// ellipse of eq 4.2-4.3; the spine is the cubic B-spline through `spine`'s
// control points (clamped: it starts and ends at the first and last), the
// sections interpolated linearly between the controls (one per control
// point, or one for all). End caps continue the tube along the end tangents
// with the section shrinking as cos: tangent-continuous, closed at a pole.
// Throws sb::Error (InvalidArgument) for fewer than 4 control points (a cubic
// needs 4), a section count that is neither 1 nor the control count,
// non-positive scales, or levels outside 0..5.
GeneralizedCylinder generalizedCylinder(const std::vector<Eigen::Vector3d>& controls, const std::vector<SectionControl>& sections,
                                        const GeneralizedCylinderParams& params = {});

// The cylinder from a stroke (view pixels, y down, drawn at depth 0): the
// stroke's cubic B-spline fit with `controlPoints` controls as the spine, a
// circular section of `radius` throughout.
GeneralizedCylinder cylinderFromStroke(const Polyline2& strokePx, double radius, int controlPoints = 4,
                                       const GeneralizedCylinderParams& params = {});

// A cylinder drawn as one stroke (vtkSbGeneralizedCylinder): the section's
// radius, the spine's control points and the mesh's resolution.
struct CylinderStrokeParams {
  double radius = 10;     // px of the view
  int controlPoints = 4;  // of the spine's least-squares cubic B-spline
  GeneralizedCylinderParams cylinder;
};
const ParamSchema<CylinderStrokeParams>& cylinderStrokeSchema();

// The ellipsoid and box primitives as filters publish them (thesis 4.3.1.2).
struct EllipsoidParams {
  Eigen::Vector3d semiAxes = Eigen::Vector3d::Ones();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  int rings = 16, segments = 32;
};
const ParamSchema<EllipsoidParams>& ellipsoidSchema();
struct BoxPrimitiveParams {
  Eigen::Vector3d lengths = Eigen::Vector3d::Ones();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
};
const ParamSchema<BoxPrimitiveParams>& boxPrimitiveSchema();

// The ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 (eq 4.4) centred at the origin,
// a UV sphere with `rings` latitude rings (>= 2) and `segments` meridians (>= 3).
TriMesh ellipsoidMesh(const Eigen::Vector3d& semiAxes, int rings = 16, int segments = 32);

// An axis-aligned box with the given centre and edge lengths, 12 outward triangles.
TriMesh boxPrimitive(const Eigen::Vector3d& centre, const Eigen::Vector3d& lengths);

// The mesh of a stored primitive (project.h), in place. Throws sb::Error naming the problem.
TriMesh primitiveMesh(const PrimitiveSpec& primitive);

struct BaseMeshResult {
  TriMesh mesh;
  std::vector<int> trianglesPerPrimitive;
  int perturbed = 0; // unions that needed the 1e-5 rad turn (primitives meeting on a shared plane of symmetry)
  double ms = 0;
};

// One watertight base mesh: the boolean union (CGAL corefinement) of all
// primitives, in order; a union that comes out open is retried once with the
// primitive turned by 1e-5 rad (primitives on a shared symmetry plane). Throws sb::Error (InvalidMesh) naming the primitive
// that intersects itself, (NumericalFailure) when a union fails. `progress`
// hears of each union before it runs (fraction k / n for the k-th of n
// primitives, then 1); a cancel there throws sb::Error (Cancelled).
BaseMeshResult baseMesh(const std::vector<PrimitiveSpec>& primitives, const ProgressFn& progress = {});

// The same union of ready meshes (placed in one frame); `names` (optional, one
// per mesh) name them in errors. Throws and reports progress as baseMesh does.
BaseMeshResult unionMeshes(const std::vector<TriMesh>& meshes, const std::vector<std::string>& names = {},
                           const ProgressFn& progress = {});

} // namespace sb
