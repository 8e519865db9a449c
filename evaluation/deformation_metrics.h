#pragma once
// Quality figures of a template deformation (EVALUATION.md, Deformation):
// contour fit error between the deformed model's occluding contour and the
// sketch (px of a 1024 px view of the session camera), and the measures that
// see damage a fit error cannot: flipped faces, collapsed triangles, edge
// stretch and compression, the displacement of vertices far from every
// handle, and the change of local detail over the moved region. A run is
// *plausible* when it has no flipped face, no far vertex moved by more than
// farMoveTolerance of the bounding-box diagonal and a mean fit under maxFitPx.
#include <vector>

#include "algorithms/core/session.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct DeformationQualityParams {
  // A vertex is "far" when its edge-path distance from every handle exceeds
  // this fraction of the template's bounding-box diagonal (the default region
  // radius of the deformation: such vertices should not move at all).
  double farRadius = 0.15;
  double farMoveTolerance = 0.001; // of the bounding-box diagonal
  double maxFitPx = 1.0;           // mean contour fit, px@1024
};

struct DeformationQuality {
  double fitMeanPx = 0, fitMaxPx = 0; // sketch points -> nearest visible contour segment (contourFitErrorsPx)
  double detailChange = 0;  // mean | |delta'_i| - |delta_i| | / mean |delta_i| over non-handle vertices (uniform Laplacian)
  double regionDetailChange = 0; // the same over the non-handle vertices within farRadius of a handle (the moved region)
  int flippedFaces = 0;     // faces whose normal turned by more than 90 degrees relative to the template
  double collapsedShare = 0; // share of triangles whose smallest angle fell to less than half of the template's
  double minAngleDeg = 0;   // smallest triangle angle of the deformed mesh
  double maxEdgeStretch = 1;     // largest ratio deformed / template edge length
  double maxEdgeCompression = 1; // smallest ratio deformed / template edge length
  int farVertices = 0;           // vertices farther than farRadius from every handle
  double farMoveMax = 0;         // their largest displacement, fraction of the bounding-box diagonal
  int farMoved = 0;              // how many of them moved by more than farMoveTolerance
  bool plausible = false;        // flippedFaces == 0, farMoved == 0, fitMeanPx < maxFitPx
};

// How far the sketch asks the handles to move: the distance in the camera's
// pixels between each handle vertex of `rest` and its target (one row of
// `targets` per vertex).
struct HandleShift {
  double meanPx = 0, maxPx = 0;
};
HandleShift handleShift(const Camera& camera, const TriMesh& rest, const std::vector<int>& vertices, const Eigen::MatrixX3d& targets);

// Distances in pixels of a 1024 px view: the session camera's pixels scaled by 1024 / max(width, height).
// `rest` is the template the final deformation started from; `deformed` has its vertices and faces.
DeformationQuality deformationQuality(const TriMesh& rest, const TriMesh& deformed, const Session& session,
                                      const std::vector<int>& handles, const DeformationQualityParams& params = {});

// The damage measures alone (no session: no fit), for tests and other modellers.
// Fills every field but fitMeanPx / fitMaxPx / plausible.
void meshDamage(const TriMesh& rest, const TriMesh& deformed, const std::vector<int>& handles,
                const DeformationQualityParams& params, DeformationQuality& out);

// Distance of each sketch point of the session's curves to the visible
// occluding contours of `mesh` in the session's view (silhouetteRuns, depth
// tested, interior runs included): hidden chains do not count. +inf where the
// view shows no contour at all.
std::vector<double> contourFitErrorsPx(const TriMesh& mesh, const Session& session);

} // namespace sb
