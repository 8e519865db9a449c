#pragma once
// Automatic guided contours for a whole sketch (thesis 3.3.3-3.3.4).
// In the thesis the user draws, for each sketched curve, the occluding
// contour it redraws on the template (the guided contour) and ties the two by
// anchors. Here both are proposed from the sketch alone:
//
//  1. The template's outline in the camera: the boundary loops (outer and
//     holes) of the region its depth buffer covers, each boundary pixel
//     carrying the surface point behind it. This is the visible part of the
//     occluding contour (eq 3.6) a person redraws, as one closed curve per
//     loop instead of chains cut wherever the zero set runs behind the body.
//  2. The sketch's silhouette: the region its strokes enclose
//     (region_layout.h, gaps bridged); the stroke points within
//     silhouetteTolPx of that region's border redraw the silhouette, the
//     others are interior lines (a belt, a fold) and are ignored.
//  3. Each silhouette stretch of a stroke is mapped point by point to its
//     nearest outline sample; it is cut where the match jumps along the
//     outline (an armpit, the crotch), changes loop or lies farther than
//     maxDistancePx. Each piece becomes a curve of the session: the piece of
//     the stroke, the outline between its ends' matches (3D, on the surface)
//     as guided contour, anchors at both ends and at the outline's corners.
//
// Over-sketched passes of the same line give curves on the same stretch
// (their handles are averaged); a closed stroke around the body maps to a
// whole loop.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "algorithms/core/camera.h"
#include "algorithms/core/session.h"
#include "algorithms/core/sketch.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct OutlineLoop {
  std::vector<Eigen::Vector2d> pixels;  // closed (the last joins the first), evenly spaced
  std::vector<Eigen::Vector3d> surface; // the surface point behind each pixel
  bool hole = false;                    // the border of a hole (between an arm and the body)
  std::vector<char> excluded;           // samples no stroke may be matched to (empty: none); see modelFromSketch's fold release
};

struct OutlineParams {
  double spacingPx = 3.0;     // sample spacing along the loops
  double minLengthPx = 40.0;  // shorter loops (specks) are dropped
};

// The boundary loops of the mesh's projection in the camera (depthBuffer,
// silhouette.h). Throws sb::Error (InvalidMesh) for an empty mesh, or
// (InvalidArgument) when the mesh does not show in the camera.
std::vector<OutlineLoop> projectedOutline(const TriMesh& mesh, const Camera& camera, const OutlineParams& params = {});

// The filled region (CV_8U, 255 inside, canvas size) that a sketch's strokes
// enclose, drawn 3 px wide; gaps between strokes bridged by region_layout's
// drawingRegion. Throws sb::Error (InvalidSketch) for a sketch without
// strokes or whose strokes enclose nothing (one line, an open scribble).
cv::Mat sketchRegion(const Sketch& sketch);

struct OutlineMatchParams {
  double silhouetteTolPx = 8.0; // stroke points farther from the sketch region's border are interior lines
  double maxDistancePx = 60.0;  // farther from every outline sample: no match
  double jumpPx = 24.0;         // a match moving along the outline by more than this beyond the stroke's own step cuts the stroke
  double minLengthPx = 15.0;    // shorter pieces (on the stroke or on the outline) are dropped
  double maxMeanDistancePx = 12.0; // a piece farther than this on average from its stretch is dropped: the
                                   // final deformation fixes small differences; a bigger one is a wrong match
  double minDirectionCos = 0.5; // a piece must run along its stretch: |cos| of their chords' angle at least this
  double cornerDeg = 45.0;      // outline turns sharper than this within cornerWindowPx ...
  double cornerWindowPx = 9.0;  // ... on either side are corners (anchor candidates)
  int maxAnchors = 10;          // per curve, ends included (the thesis allows up to 10)
};

struct StrokePiece {
  int stroke = 0;       // index into the input sketch's strokes
  int first = 0, last = 0; // its point range (inclusive)
  int loop = 0;         // the outline loop it redraws
  int outlineFrom = 0, outlineTo = 0; // outline sample indices (unwrapped: may run past the loop's size or below 0)
  double meanDistancePx = 0;          // mean distance of the piece to its matches
};

struct OutlineMatching {
  Sketch sketch;                   // the input with the pieces as its strokes (joints, anchors, camera kept)
  std::vector<SessionCurve> curves; // one per piece: sketchStroke indexes `sketch`
  std::vector<StrokePiece> pieces;
  std::vector<int> interiorStrokes;   // input strokes without a silhouette stretch
  std::vector<int> unmatchedStrokes;  // silhouette strokes no outline lies near
  int silhouettePoints = 0, matchedPoints = 0;
  std::vector<std::string> messages;  // what was ignored, for the user
};

// `region` is sketchRegion(sketch) (passed in: the caller has it already).
// Throws sb::Error (InvalidSketch) when no stroke piece matches the outline.
OutlineMatching matchStrokesToOutline(const Sketch& sketch, const cv::Mat& region, const std::vector<OutlineLoop>& outline,
                                      const OutlineMatchParams& params = {});

} // namespace sb
