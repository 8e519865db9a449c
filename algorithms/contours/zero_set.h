#pragma once
// Zero sets of a piecewise-linear per-vertex scalar on a triangle mesh,
// chained into ordered polylines: shared by the occluding contours (g = n.v)
// and the suggestive contours (g = radial curvature).
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct ContourPoint {
  int edgeA = -1, edgeB = -1; // the mesh edge (vertex pair) the point lies on
  double t = 0;               // position along it: p = (1-t) V[edgeA] + t V[edgeB]
};

struct ZeroSetCurves {
  std::vector<Polyline3> curves;                 // ordered chains (closed when they loop)
  std::vector<std::vector<ContourPoint>> points; // per curve point: where it lies on the mesh
};

// Per face where g changes sign, one segment between its two crossed edges
// (linear interpolation); segments sharing an edge crossing are chained. A
// vertex with g = 0 counts as positive. `keepFace` (optional) filters faces.
ZeroSetCurves zeroSetCurves(const TriMesh& mesh, const Eigen::VectorXd& g, const std::function<bool(int)>& keepFace,
                            int minPoints = 2);

} // namespace sb
