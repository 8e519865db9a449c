#pragma once
// Sculpting operations of the muscle sculptor (thesis 5.3.2.2) on closed
// meshes in the view frame (pixel units, x right, y up, z towards the viewer):
// every result is closed and manifold (CGAL Polygon_mesh_processing::clip with
// clip_volume for the plane cuts).
#include <utility>

#include <Eigen/Core>

#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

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

// Enclosed volume (divergence theorem; positive for outward faces).
double meshVolume(const TriMesh& mesh);

} // namespace sb
