#pragma once
// The parameter blocks of an orthographic cuboid for the box module's Ceres
// fits (box_fit.cpp: to corners; box_strokes.cpp: to stroke points): the
// rotation as an axis-angle vector, the three edge lengths and corner F's
// position in the view frame (y up). No Ceres here (ARCHITECTURE.md).
#include "algorithms/boxes/box_inference.h"

namespace sb {

struct CuboidParams {
  double w[3];      // axis * angle
  double len[3];    // |FG|, |FE|, |FB|
  double origin[2]; // F, view frame (x right, y up)
  explicit CuboidParams(const BoxSolution& start);
  // The box these parameters give; depth and residual taken from `start`.
  BoxSolution solution(const BoxSolution& start) const;
};

} // namespace sb
