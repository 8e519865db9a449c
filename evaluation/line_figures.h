#pragma once
// Line figures for the command line and the report, drawn on white: a view's
// occluding (black) and suggestive (blue) contours, a sketch with its 2D
// skeleton (strokes grey, bones orange, joints blue), and the matching of a
// model-from-sketch run. OpenCV BGR images.
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/core/polyline.h"
#include "algorithms/core/sketch.h"
#include "algorithms/skeleton/sketch_skeleton.h"

namespace sb {
struct ModelFromSketchResult;
}

namespace sb {

cv::Mat contoursFigure(int size, const std::vector<Polyline2>& occluding, const std::vector<Polyline2>& suggestive = {});
cv::Mat sketchSkeletonFigure(const Sketch& sketch, const SketchSkeleton& skeleton);

// A model-from-sketch run in its session camera's image: the sketch region
// (grey), the placed template's outline (blue), the strokes matched to it
// (red) with their anchors (green), and the skeleton step's limbs: the rig's
// (magenta), the sketch's (orange), their pairing (black).
cv::Mat modelMatchingFigure(const ModelFromSketchResult& r);

} // namespace sb
