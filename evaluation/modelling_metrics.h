#pragma once
// How well a model follows a whole-character sketch (EVALUATION.md,
// Modelling from a sketch): the overlap of the sketch's enclosed region with
// the model's projection, the distance from the silhouette strokes to the
// model's visible outline, and the two-sided distance to the mesh the sketch
// was drawn from. Image distances are px of a 1024 px view.
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/core/camera.h"
#include "algorithms/core/sketch.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

// The mesh's projection in the camera (CV_8U, 255 where a face shows).
cv::Mat projectionMask(const TriMesh& mesh, const Camera& camera);

// |A n B| / |A u B| of two masks of one size (0 when both are empty).
double maskIoU(const cv::Mat& a, const cv::Mat& b);

// The overlap of a sketch's enclosed region (sketchRegion: the strokes drawn
// 3 px wide, the inside filled) with a model's projection. The region is
// first eroded by the 2 px its border lies beyond the strokes' centre lines:
// with the ink counted, a model lying exactly on the lines loses a 2 px band
// all round, about 0.08 of the IoU on a slim figure in a 1024 px canvas.
double sketchIoU(const cv::Mat& sketchRegion, const cv::Mat& projection);

// Distance of every point of the strokes to the border of the mesh's
// projection in the camera (the visible silhouette), px scaled to a 1024 px view.
// With `region` (the sketch's enclosed region, sketchRegion), only the points
// that redraw the silhouette count: those within `tolPx` of the region's
// border (interior lines are not silhouette). Every such point counts,
// whether or not the modelling used it.
std::vector<double> strokeToSilhouettePx(const TriMesh& mesh, const Camera& camera, const Sketch& sketch,
                                         const cv::Mat* region = nullptr, double tolPx = 8.0);

struct FitSummary {
  double meanPx = 0, p95Px = 0, maxPx = 0;
};
FitSummary summarizeFit(std::vector<double> distances);

// Two-sided mean surface distance between a model and a ground-truth mesh,
// both seen through their cameras onto the same sketch (each camera maps its
// mesh onto the canvas): points of each are carried into the other's world by
// the pixel they project to and their depth relative to the projection's
// centroid (scaled like the pixels), then matched to the nearest point of the
// other's sample. In % of the ground truth's bounding-box diagonal.
double alignedSurfaceDistancePercent(const TriMesh& model, const Camera& modelCamera, const TriMesh& truth,
                                     const Camera& truthCamera, int samples = 4000);

} // namespace sb
