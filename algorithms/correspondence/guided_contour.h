#pragma once
// The stretch of a template's occluding contour that a sketched stroke
// redraws, found automatically: the contour chain nearest to the stroke in
// the sketch camera, cut between the points nearest to the stroke's ends and
// resampled uniformly in the image. This stands in for the guided contour the
// user draws on the mesh (thesis 3.3.3) when they sketch close to the
// silhouette shown under the sketch pane.
#include "algorithms/core/session.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct GuidedContourParams {
  double maxDistancePx = 60.0; // mean stroke-to-contour distance above which the stroke matches no contour
  double spacingPx = 3.0;      // resampling step of the guided contour, px
};

// Throws sb::Error (InvalidSketch) for strokes of fewer than 2 points or far from every contour.
SessionCurve guidedContourForStroke(const TriMesh& mesh, const Camera& camera, const Sketch& sketch, int strokeIndex,
                                    const GuidedContourParams& params = {});

// The template session a sketch makes on a template mesh (thesis 3.3.3): the
// sketch and its camera, the joint pairs, and for each stroke the guided
// contour drawn for it (`drawn`, by sketchStroke) or else the one found
// along the template's silhouette (guidedContourForStroke). Strokes that lie
// along no silhouette are left out and listed in `skipped` (0-based). Throws
// sb::Error (InvalidSketch) without a sketch camera or when no stroke is used.
Session sessionForTemplate(const TriMesh& mesh, const Sketch& sketch, const std::vector<SessionCurve>& drawn,
                           const std::vector<JointPair>& jointPairs, std::vector<int>* skipped = nullptr,
                           const GuidedContourParams& params = {});

struct DrawnContourParams {
  double spacingPx = 3.0;        // sample spacing of the fitted curve, px of the camera
  double pointsPerControl = 4.0; // picked points per B-spline control point (at least 4 controls, at most 64)
};

// The guided occluding contour as the thesis has the user draw it (3.3.3):
// `drawnPx` is a stroke drawn over the template in the 3D view (pixels of
// `camera`); each point is picked onto the surface (the first hit of its
// ray; points missing the mesh are left out), the picked points are fitted
// with a cubic B-spline (bspline.h), and its samples are put back onto the
// surface (closest point). Throws sb::Error (InvalidSketch) when fewer than
// two points of the stroke land on the template.
Polyline3 guidedContourFromDrawing(const TriMesh& mesh, const Camera& camera, const Polyline2& drawnPx,
                                   const DrawnContourParams& params = {});

} // namespace sb
