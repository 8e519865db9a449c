#pragma once
// Seeded drawings of boxes as strokes, a repeatable stand-in for an artist
// drawing a box as its edges (thesis Fig. 67): the visible edges (or all
// twelve), each stroke overshooting its corners or stopping short of them,
// wobbling smoothly, some edges drawn twice, the outline sometimes in one or
// two strokes that turn at the corners, strokes in any order and direction.
// The box-from-strokes benchmark and tests draw their inputs with it.
#include <cstdint>
#include <random>
#include <vector>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/core/polyline.h"

namespace sb {

struct BoxDrawingStyle {
  double wobblePx = 1.5;         // largest sideways wobble of a stroke (smooth, along its length)
  double jitterPx = 0.3;         // per-point noise (standard deviation)
  double overshootMinPx = 2.0;   // a stroke end runs this far past its corner...
  double overshootMaxPx = 4.0;   // ...up to this
  double gapShare = 0.25;        // share of stroke ends that stop short of the corner instead
  double gapMaxPx = 3.0;         // by up to this
  double outlineStrokeShare = 0.3; // share of drawings whose outline is drawn in one or two strokes turning at the corners
  double overSketchShare = 0.3;  // share of edges drawn a second time
  bool hiddenEdges = false;      // draw the three edges at the hidden corner too
  double spacingPx = 2.0;        // distance between a stroke's points
};

// The corner farthest from the viewer (view frame z towards the viewer).
char hiddenBoxCorner(const BoxSolution& box);

// The strokes (view pixels) of one drawing of `box`.
std::vector<Polyline2> drawBoxStrokes(const BoxSolution& box, const BoxDrawingStyle& style, std::mt19937_64& rng);

// Whether a box can be drawn legibly in its view: every visible edge at least
// `minEdgePx` long in the image and the three edge directions pairwise at
// least `minAngleDeg` apart (a box seen almost face-on or edge-on is not).
bool boxIsDrawable(const BoxSolution& box, double minEdgePx = 20.0, double minAngleDeg = 20.0);

} // namespace sb
