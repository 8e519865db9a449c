#pragma once
// The 2D skeleton of a sketch (thesis 3.3.5.1; ALGORITHMS.md chapter 3 item
// 9): the strokes are drawn into the canvas, small gaps closed
// morphologically, the enclosed region filled, then thinned (Zhang-Suen,
// OpenCV ximgproc) and traced into a graph of joints (ends and junctions)
// and branches; short end branches are pruned. The distance transform gives
// each joint its radius (half the local width of the drawn body part).
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/sketch.h"

namespace sb {

struct SketchSkeletonParams {
  int strokeWidthPx = 3;      // width the strokes are drawn with
  int closeRadiusPx = 6;      // gaps up to about twice this are closed
  double pruneLengthPx = 20;  // end branches shorter than this are removed
  double minAreaPx = 200;     // smaller enclosed regions are ignored
  double scale = 0.5;         // the raster's resolution relative to the canvas (thinning is the slow part)
};

struct SketchSkeleton {
  std::vector<Eigen::Vector2d> joints;    // canvas pixels
  std::vector<double> jointRadius;        // distance to the region's border, px
  std::vector<int> jointDegree;           // bones meeting at the joint: 1 = end, >= 3 = junction
  std::vector<std::pair<int, int>> bones; // joint index pairs
  std::vector<std::vector<Eigen::Vector2d>> branches; // the pixel path of each bone
};

// Throws sb::Error (InvalidSketch) for an empty sketch or strokes that enclose no region.
SketchSkeleton sketchSkeleton(const Sketch& sketch, const SketchSkeletonParams& params = {});

} // namespace sb
