#pragma once
// The region a drawing encloses, and its coarse layout. A bag of
// GALIF words forgets where the lines are: an edge-on turbine blade (one tall
// rectangle) shares its long vertical strokes with a standing person, a camel
// its legs with a table. What the bag forgets, the filled outline keeps: a
// person is a tall region with a head on top and two legs apart below. This
// is the silhouette matching of light-field retrieval (Chen et al. 2003) and
// of Funkhouser et al.'s 2003 sketch search, applied to the region a sketch's
// outline closes:
//
//  1. Region: the ink is thickened by half a gap g (g growing from gapMin to
//     gapMax until the region below covers more than minFill times the ink's
//     own pixels, so the gaps between a sketch's strokes do not let the paper
//     flood in), the paper reachable from the image border is flood-filled
//     (4-connected), what it does not reach is filled in, and the result is
//     thinned back by g / 2 (the outer boundary returns to the drawn line, the
//     filled inside stays solid). A drawing that encloses nothing at any g (a
//     stick figure) gives its thickened ink.
//  2. Layout: the region cropped to its bounding box, centred in a square
//     (the longer side fills it, as the views are fitted), area-averaged into
//     grid x grid cells, blurred by blurCells (a pose that differs a little
//     still overlaps), stored as bytes.
//  3. Similarity of two layouts: sum(min) / sum(max) (the Ruzicka, or
//     weighted Jaccard, similarity; 1 for the same region, 0 for disjoint).
//
// Scale and position of the drawing do not matter (step 2 crops); rotation
// does, on purpose: the views are upright (ModelFrame) and so are sketches.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace sb {

struct LayoutParams {
  int grid = 24;           // cells per side (0: no layout is stored or used)
  double blurCells = 0.75; // Gaussian sigma in cells
  int gapMin = 2;          // stroke gaps bridged, pixels (of a 256 drawing; scaled with the drawing's size)
  int gapMax = 24;
  double minFill = 2.5;    // a region that covers less than this many times the ink encloses nothing
  double inkThreshold = 160; // a pixel darker than this is ink
};

// The filled region (CV_8U, 255 inside) of a drawing (CV_8U, dark lines on
// white). Throws sb::Error (InvalidSketch) for a drawing without ink.
cv::Mat drawingRegion(const cv::Mat& drawing, const LayoutParams& params = {});
// grid x grid bytes (row-major, top row first) of a region.
std::vector<std::uint8_t> regionLayout(const cv::Mat& region, const LayoutParams& params = {});
// drawingRegion then regionLayout.
std::vector<std::uint8_t> drawingLayout(const cv::Mat& drawing, const LayoutParams& params = {});
// sum(min) / sum(max) in [0, 1]; 0 when both are empty or sizes differ.
double layoutSimilarity(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

} // namespace sb
