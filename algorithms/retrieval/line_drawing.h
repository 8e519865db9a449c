#pragma once
// Line-drawing views of a mesh for sketch-based retrieval (thesis 3.3.2.2,
// Fig. 20; ALGORITHMS.md chapter 3 item 3): cameras on 4 circles around the
// bounding sphere, and per camera the visible silhouette, occluding contours
// and suggestive contours (DeCarlo et al. 2003) drawn as black lines on white.
//
// Hidden lines are removed with a depth buffer that this module rasterises on
// the CPU (no GL context), so views render in parallel threads, without an X
// display, and identically on every machine: index shards built on different
// cluster nodes agree bit for bit. The GUI's VTK renderer
// (workbench/filters/offscreen_renderer.h) is for on-screen pictures only.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/contours/curvature.h"
#include "algorithms/contours/silhouette.h"
#include "algorithms/contours/suggestive_contours.h"
#include "algorithms/core/camera.h"
#include "algorithms/core/polyline.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

// The cameras of Fig. 20: `azimuths` views evenly spaced on each circle of
// latitude `elevationsDeg`, looking at the bounding sphere's centre.
struct ViewRing {
  std::vector<double> elevationsDeg{-45, -15, 15, 45};
  int azimuths = 8;
  int size = 256; // image side in pixels
};
std::vector<ViewSpec> viewSpecs(const ViewRing& ring);

struct LineDrawingParams {
  bool silhouette = true;          // the outline of the projected mesh (depth-buffer mask boundary)
  bool occluding = true;           // interior occluding contours n.v = 0 (eq 3.6), visible parts (a point whose 3 x 3 pixels show something not nearer: its near side is always nearer)
  bool suggestive = true;          // suggestive contours, visible parts
  double depthTolerance = 0.02;    // a line point is visible within this fraction of the view's half height
  double fill = 0.9;               // fitDrawing: the drawing's bounding box fills this fraction of the image
  int lineWidth = 1;               // pixels (anti-aliased)
  SuggestiveContourParams suggestiveParams;
};


// The visible lines of one view in pixel coordinates of `camera` (unfitted).
// `curvatures` (of `mesh`) are needed for suggestive contours; pass nullptr to skip them.
std::vector<Polyline2> visibleLines(const TriMesh& mesh, const Camera& camera, const Curvatures* curvatures,
                                    const LineDrawingParams& params = {});

// The similarity (scale s, offset t: p' = s p + t) that centres the lines'
// bounding box in a size x size image, its longer side filling `fill` of it;
// sketches and views go through the same normalisation before description.
// Throws sb::Error (InvalidSketch) when the lines have no extent.
struct Fit2 {
  double scale = 1;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
};
Fit2 fitDrawing(const std::vector<Polyline2>& lines, int size, double fill);
std::vector<Polyline2> applyFit(const std::vector<Polyline2>& lines, const Fit2& fit);

// Black anti-aliased lines on white, CV_8U, size x size.
cv::Mat rasterizeLines(const std::vector<Polyline2>& lines, int size, int lineWidth = 1);

// visibleLines -> fitDrawing -> rasterizeLines: the view's line drawing.
cv::Mat renderLineDrawing(const TriMesh& mesh, const Camera& camera, const Curvatures* curvatures,
                          const LineDrawingParams& params = {});

// A grey image of a drawing (dark lines on light, or light on dark: the
// majority of the border decides which is paper) cropped to its ink and
// scaled into a size x size drawing like a view's. Throws sb::Error
// (InvalidSketch) for an image without ink.
cv::Mat normalizeDrawingImage(const cv::Mat& gray, int size, double fill = 0.9);

// Synthetic sketch queries (where no human sketches exist): a view's
// lines made to look hand-drawn, seeded. Each line is resampled every
// `spacing` pixels and displaced along its normal by a smooth random wobble
// (amplitude `jitter`, wavelength about `wavelength` pixels), broken with
// probability `breakProbability` per sample (a gap of `gap` pixels), and each
// piece is drawn a second time, shifted and lengthened, with probability
// `overStroke`. Pieces shorter than `minLength` pixels are dropped.
struct SketchNoise {
  double jitter = 1.5;
  double wavelength = 40;
  double spacing = 3;
  double breakProbability = 0.01;
  double gap = 4;
  double overStroke = 0.3;
  double minLength = 6;
  double viewJitterDeg = 10; // queries look from a view this far (at most) from a ring view
};
std::vector<Polyline2> sketchify(const std::vector<Polyline2>& lines, const SketchNoise& noise, std::uint64_t seed);

} // namespace sb
