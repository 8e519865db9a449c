#pragma once
// Synthetic template-modelling sessions: a repeatable stand-in for a person
// drawing (thesis 3.3, Figs. 34-37) where no recorded sessions exist. The
// guided contour is a stretch of the template's visible outline in the
// session camera (occluding-contour points that the depth buffer shows and
// that have background on one side: what a person sees and redraws, never a
// hidden fold behind the face); the sketch is its projection pushed outwards
// by a smooth bump (zero at both ends) with seeded pixel jitter, as a user
// redrawing a silhouette fuller; evenly spaced anchor pairs tie the curves.
#include <cstdint>

#include "algorithms/core/session.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

// How the sketch redraws the chosen stretch of outline.
enum class SketchEdit {
  Bump,     // pushed outwards by amplitudePx * sin(pi u), zero at both ends (a fuller silhouette)
  Crossing, // amplitudePx * sin(2 pi u): out along the first half, in along the second (crosses the outline)
  Stretch   // scaled by `stretch` about the stretch's first point in the image (a limb drawn longer)
};

struct SyntheticSessionParams {
  ViewSpec view{0, 0};
  int imageSize = 1024;           // the session camera's image, px
  SketchEdit edit = SketchEdit::Bump;
  double amplitudePx = 12.0;      // largest sideways push of the sketch, px (Bump, Crossing)
  double stretch = 1.2;           // Stretch: the stroke's length over the outline's
  double fraction = 0.35;         // share of the chosen outline run used as guided contour
  double centre = 0.5;            // where along that run the used stretch is centred (0..1)
  // When set (image fractions, x right, y down, 0..1), the outline run passing
  // nearest this point is used and the stretch is centred there ("the legs");
  // otherwise the longest run, at `centre`.
  bool hasNear = false;
  Eigen::Vector2d near = Eigen::Vector2d(0.5, 0.5);
  double maxLengthPx = 0;         // when > 0, the stretch is at most this long in the image
  // The zero set's longest chain instead of the visible outline, hidden folds
  // and all (what sessions used before 2026-12: not what a person draws, but a
  // whole-body loop for tests of sketches that enclose a region).
  bool longestChain = false;
  // The outline is cut where it turns by more than cornerDeg within
  // cornerWindowPx on either side (a crotch, an armpit, the toes).
  double cornerDeg = 60.0;
  double cornerWindowPx = 8.0;
  double spacingPx = 3.0;         // sketch point spacing, px
  double jitterPx = 0.3;          // standard deviation of the hand jitter, px
  double contourDensity = 0.9;    // guided-contour points per sketch point (counts differ, as for a person)
  int anchors = 4;                // anchor pairs, evenly spaced along both curves (thesis: up to 10)
  std::uint64_t seed = 1;
};

// Throws sb::Error when the view shows no usable contour.
Session syntheticSession(const TriMesh& mesh, const SyntheticSessionParams& params);

} // namespace sb
