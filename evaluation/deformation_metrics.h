#pragma once
// Quality figures of a template deformation (EVALUATION.md, Deformation):
// contour fit error between the deformed model's occluding contour and the
// sketch (px of a 1024 px view of the session camera), detail preservation,
// and triangle quality.
#include <vector>

#include "algorithms/core/session.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct DeformationQuality {
  double fitMeanPx = 0, fitMaxPx = 0; // sketch points -> nearest projected contour segment
  double detailChange = 0;  // mean | |delta'_i| - |delta_i| | / mean |delta_i| over non-handle vertices (uniform Laplacian)
  int flippedFaces = 0;     // faces whose normal turned by more than 90 degrees
  double minAngleDeg = 0;   // smallest triangle angle of the deformed mesh
};

// Distances in pixels of a 1024 px view: the session camera's pixels scaled by 1024 / max(width, height).
DeformationQuality deformationQuality(const TriMesh& rest, const TriMesh& deformed, const Session& session,
                                      const std::vector<int>& handles);

// Distance of each sketch point of the session's curves to the contour of `mesh`.
std::vector<double> contourFitErrorsPx(const TriMesh& mesh, const Session& session);

} // namespace sb
