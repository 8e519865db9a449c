#pragma once
// The visible outline of a mesh in a camera: a depth buffer rasterised on the
// CPU (no GL context: runs in threads, without a display, identically on
// every machine) and the stretches of the occluding contours (thesis 3.3.3,
// eq 3.6) that it shows. A person redraws what they see: sessions and guided
// contours are built from these runs, never from the hidden folds of the zero
// set (behind the face, inside the armpit).
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/core/camera.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

// Depth along the view direction per pixel (CV_32F; +inf where no triangle
// projects); with `faceIds`, the index of the nearest face per pixel (CV_32S,
// -1 for background). Throws sb::Error (InvalidMesh) for an empty mesh.
cv::Mat depthBuffer(const TriMesh& mesh, const Camera& camera, cv::Mat* faceIds = nullptr);

struct SilhouetteParams {
  // A contour point is visible when nothing in its 3 x 3 pixel neighbourhood
  // is nearer than this (fraction of the view's half height; orthographic) ...
  double depthTolerance = 0.02;
  // ... or, failing that, when one of those pixels shows a face within this
  // edge-path distance of the point (fraction of the bounding-sphere radius):
  // at grazing angles the surface beside an outline point is much nearer in
  // depth, but it is the same sheet; an occluder is another part.
  double localRadius = 0.15;
  double probePx = 3.0;    // the outline: within this distance of the background
  int maxGap = 4;          // points bridged inside a run
  bool outlineOnly = true; // false: every visible stretch (interior contours too)
};

// A stretch of consecutive visible contour points of one chain.
struct SilhouetteRun {
  int chain = -1;                     // index into the contour chains
  std::vector<int> points;            // consecutive point indices along the chain (wrapping for closed chains)
  // Unit image normal towards the background (zero where neither side reaches it within 3 probePx).
  std::vector<Eigen::Vector2d> outward;
  double lengthPx = 0;                // projected length
};

// The visible runs of the occluding contours `oc` of `mesh` in `camera`.
std::vector<SilhouetteRun> silhouetteRuns(const TriMesh& mesh, const OccludingContours& oc, const Camera& camera,
                                          const SilhouetteParams& params = {});

} // namespace sb
