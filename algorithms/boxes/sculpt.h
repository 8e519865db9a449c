#pragma once
// Sculpting operations of the muscle sculptor (thesis 5.3.2.2) on closed
// meshes in the view frame (pixel units, x right, y up, z towards the viewer):
// every result is closed and manifold (CGAL Polygon_mesh_processing::clip with
// clip_volume for the plane cuts).
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/param_schema.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

// A sculpting operation as vtkSbBoxSculpt publishes it (thesis 5.3.2.2).
struct SculptParams {
  std::string operation = "cut"; // cut | break | join | stretch | bend | extrude
  double factor = 1.25;          // stretch (> 1) or contract (< 1) along the stroke's direction
};
const ParamSchema<SculptParams>& sculptSchema();

struct CutPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX(); // unit
};

// The plane of a one-stroke cut: the stroke (view pixels, y down) is picked
// onto the mesh seen from the viewer (first hits along -z); the plane holds the
// picked stroke's line and the normal of the stroked face there (the plane is
// perpendicular to that face). Throws sb::Error (InvalidSketch) when fewer than
// two stroke points land on the mesh or the stroke is too short.
CutPlane cutPlaneFromStroke(const TriMesh& mesh, const Polyline2& strokePx);

// The plane of a two-stroke cut: both strokes picked onto the mesh (first
// hits along -z); the least-squares plane through all picked points (the
// thesis's "plane through them"). Throws sb::Error (InvalidSketch) when a
// stroke misses the mesh or the points are collinear.
CutPlane cutPlaneFromTwoStrokes(const TriMesh& mesh, const Polyline2& firstPx, const Polyline2& secondPx);

// Join: the closed union of two closed meshes (CGAL corefinement), e.g. the
// pieces of a break stitched back. Throws sb::Error (InvalidMesh) for open or
// self-intersecting input, (NumericalFailure) when the union is not a valid solid.
TriMesh joinMeshes(const TriMesh& a, const TriMesh& b);

// The part of the closed mesh on the negative side of the plane (opposite to
// its normal), closed by the cut face. Throws sb::Error (InvalidMesh) for an
// open or self-intersecting mesh, (InvalidSketch) when the plane misses it.
TriMesh cutMesh(const TriMesh& mesh, const CutPlane& plane);

// Break: both closed pieces, (negative side, positive side).
std::pair<TriMesh, TriMesh> breakMesh(const TriMesh& mesh, const CutPlane& plane);

// Stretch (factor > 1) or contract (< 1) the mesh along a face's normal,
// keeping the opposite extreme fixed: x' = x + (factor - 1) ((x - x0).n) n.
TriMesh stretchMesh(const TriMesh& mesh, const Eigen::Vector3d& faceNormal, double factor);

// Splits every triangle that the plane crosses (new vertices on the crossing
// edges, shared between neighbours), so that no triangle has vertices on both
// sides; a closed manifold mesh stays closed and manifold. Vertices within
// `eps` of the plane count as on it.
TriMesh splitAlongPlane(const TriMesh& mesh, const CutPlane& plane, double eps = 1e-9);

struct BendResult {
  TriMesh mesh;
  std::vector<double> jointAnglesDeg; // the turn at each corner of the simplified stroke over the mesh
  int pieces = 0;                     // rigid pieces the mesh was bent into
};

// Bend (thesis 5.3.2.2, "bend muscle"): the stroke (view pixels, y down) is
// simplified to a polyline (Douglas-Peucker, `simplifyPx`); the mesh's long
// axis in the view plane is cut at the polyline's corners into pieces that are
// laid along its segments, in the view plane. Rather than breaking and
// re-joining with booleans, each piece is mapped rigidly after a shear that
// takes its end planes to the mitre planes of the bent configuration (the
// bisectors of consecutive segments), so neighbouring pieces meet exactly and
// the result stays closed and manifold (the mesh is first split along the cut
// planes). For a prism centred on the axis (a box) the result is the mitred
// bent prism and the volume is kept. Throws sb::Error (InvalidSketch) for a
// straight stroke or one without a corner over the mesh, (InvalidMesh) for an
// open mesh, and refuses a bend so tight that the mesh would cross itself.
BendResult bendMesh(const TriMesh& mesh, const Polyline2& strokePx, double simplifyPx = 4.0);

struct ExtrudeResult {
  TriMesh mesh;
  int faceTriangles = 0;             // triangles of the extruded face
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero(); // of the face, view frame
  double faceArea = 0;
};

// Extrude (thesis 5.3.2.2, "extrude face", after Lipp et al. 2014): the face
// at the stroke's first point that the stroke leaves most directly (among the
// visible or nearly edge-on triangles (n_z > -0.25) within 6 px, the one whose normal points most
// along the stroke; then the planar region of triangles coplanar with it) is
// swept along the stroke (view pixels, y down; simplified to a polyline, one
// ring of side walls per segment) in the view plane. Throws sb::Error
// (InvalidSketch) when the stroke does not start on the mesh, is too short, or
// leaves no face outwards (a face that faces the viewer is extruded from a
// view that sees it from the side), and (InvalidMesh) when the result would
// intersect itself.
ExtrudeResult extrudeFace(const TriMesh& mesh, const Polyline2& strokePx, double simplifyPx = 4.0);

// True when two triangles of the mesh intersect (CGAL).
bool meshSelfIntersects(const TriMesh& mesh);

// Enclosed volume (divergence theorem; positive for outward faces).
double meshVolume(const TriMesh& mesh);

} // namespace sb
