#pragma once
// Occluding contours of a mesh seen from a camera (thesis 3.3.3, eq 3.6).
// The exact contour is the zero set of g(p) = n(p) . v(p), with n the
// interpolated vertex normal and v the direction from p to the eye (constant
// for orthographic cameras): per face, g is linear between its vertices, so
// the zero set crosses each face in at most one segment whose ends lie on the
// face's edges; shared edge crossings chain the segments into polylines. The
// thesis's guide shown to the user is the band of vertices with |n.v| <= 0.3.
#include <vector>

#include "algorithms/core/camera.h"
#include "algorithms/core/polyline.h"
#include "algorithms/contours/zero_set.h"
#include "algorithms/core/param_schema.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct OccludingContourParams {
  double bandThreshold = 0.3; // eq 3.6: vertices with |n.v| <= this form the band
  int minPoints = 2;          // drop chains shorter than this many points
};

const ParamSchema<OccludingContourParams>& occludingContourSchema();

struct OccludingContours {
  std::vector<Polyline3> curves;                 // ordered chains (closed when they loop)
  std::vector<std::vector<ContourPoint>> points; // per curve point: where it lies on the mesh
  std::vector<int> bandVertices;                 // |n.v| <= bandThreshold
  Eigen::VectorXd ndotv;                         // g per vertex
};

// Throws sb::Error (InvalidMesh) for an empty mesh.
OccludingContours occludingContours(const TriMesh& mesh, const Camera& camera,
                                    const OccludingContourParams& params = {});

// The curves projected into the camera's image (pixels).
std::vector<Polyline2> projectCurves(const std::vector<Polyline3>& curves, const Camera& camera);

} // namespace sb
