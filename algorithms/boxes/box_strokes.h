#pragma once
// A box drawn as strokes (thesis 5.3.1 and Fig. 67: artists draw a box as its
// edges, Bridgman-style, not as seven clicked corners). The strokes may come
// in any number and order, each tracing one edge or running on round several,
// over-sketched, wobbly, overshooting a corner or stopping short of it. The
// drawing is read as a box in four steps:
//
// 1. Edges: every stroke is cut into straight pieces (Douglas-Peucker), and
//    pieces that lie on one line (an edge drawn twice, or in two goes, or cut
//    by its own wobble) are merged; each edge is the total-least-squares line
//    of its points, clipped to their extent.
// 2. Corners: edge ends whose lines meet within JoinPx of both ends are one
//    corner (overshoot and gaps alike), at the least-squares meeting point of
//    its lines; an end that meets no other edge is a corner of its own.
// 3. Labels: under orthographic projection a box's parallel edges stay
//    parallel, so the edges fall into three directions; walking the corner
//    graph, each edge flips its direction's bit of the corner's offset, which
//    must close up consistently (a cube's graph). The corner left undrawn is
//    the hidden one, farthest from the viewer (a drawing of the visible edges
//    fixes the Necker reversal); F is the corner opposite it, E is reached
//    along the direction nearest the image vertical.
// 4. Fit: the closed form (inferBox) from the corners, refined by fitting the
//    orthographic cuboid (rotation, lengths, origin: its parallel edges and
//    right angles hold by construction) to every stroke point's distance from
//    its edge's projected line, and dangling corners to their stroke ends.
//
// A drawing refused at this reading is read once more with the straightness
// and same-line tolerances at 60% (a shallow corner between two short edges
// can read as one straight piece); the first reading's reason stands if that
// fails too.
//
// Refused with a clear sb::Error(InvalidSketch): no straight edges, strokes of
// two separate drawings (two boxes), edges in more than three directions or
// fewer, edges that do not connect as a box's, too few corners to root the
// box. A visible edge that was not drawn is named in `messages` and inferred
// from the others.
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/core/param_schema.h"
#include "algorithms/core/polyline.h"

namespace sb {

struct BoxStrokeParams {
  double straightnessPx = 3.0;  // Douglas-Peucker tolerance: a stroke bending farther from its chord is cut there
  double sameLinePx = 3.5;      // pieces whose joint line fits all their points within this are one edge...
  double sameLineOffsetPx = 3.0; // ...and whose own lines lie this close sideways (two parallel edges of a thin face do not)
  double minEdgePx = 8.0;       // straight pieces shorter than this (a hook at a stroke's end, a rounded corner) are dropped
  double joinPx = 10.0;         // edge ends whose lines meet this close to both are one corner (overshoot, gaps)
  double parallelDeg = 12.0;    // an edge farther than this from its direction's mean is refused
};
const ParamSchema<BoxStrokeParams>& boxStrokeSchema();

struct BoxStrokeEdge {
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero(); // its drawn ends (view px), on its fitted line
  char from = 0, to = 0; // the corners it joins
  int direction = 0;     // 0, 1, 2: x (FG), y (FE), z (FB)
  int points = 0;        // stroke points on it
};

struct BoxFromStrokes {
  BoxSolution box;                          // the cuboid fitted to the strokes (view px, as inferBox's)
  BoxSolution alternative;                  // its Necker reversal (x and y edges swapped); the answer when `neckerAmbiguous`
  std::map<char, Eigen::Vector2d> corners;  // the corners found, labelled (view px)
  std::vector<BoxStrokeEdge> edges;         // the edges found
  char hidden = 0;                          // the corner no stroke reaches ('D'); 0 when all eight are drawn
  bool neckerAmbiguous = false;             // all eight corners drawn: no visibility cue picks the reversal
  double lineResidualPx = 0;                // RMS distance of the stroke points from the fitted box's projected edges
  std::vector<std::string> messages;        // undrawn edges, ignored strokes
};

// Reads a box from its strokes (view pixels, y down). Throws sb::Error(InvalidSketch)
// naming what is wrong with the drawing.
BoxFromStrokes boxFromStrokes(const std::vector<Polyline2>& strokes, const BoxStrokeParams& params = {});

// The cube's twelve edges as corner-label pairs, from F's three outwards.
const std::vector<std::pair<char, char>>& boxEdgeLabels();

// Rotation error (degrees) and largest relative edge-length error between two
// boxes, up to the cube's 24 relabellings (a box read from strokes picks its own
// labels): the relabelling that turns `got` closest onto `truth`.
struct BoxComparison {
  double rotationDeg = 0;
  double maxLengthError = 0; // max over the three edges of |got - truth| / truth
};
BoxComparison compareBoxes(const Eigen::Matrix3d& truthRotation, const Eigen::Vector3d& truthLengths, const BoxSolution& got);

} // namespace sb
