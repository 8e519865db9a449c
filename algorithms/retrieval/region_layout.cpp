#include "algorithms/retrieval/region_layout.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"

namespace sb {

namespace {

// The pixels of `closed` (255 = ink) that the paper reachable from the image border does not reach.
cv::Mat enclosed(const cv::Mat& closed) {
  cv::Mat paper(closed.rows + 2, closed.cols + 2, CV_8U, cv::Scalar(255)); // a paper frame around: the flood starts everywhere on the border
  paper(cv::Rect(1, 1, closed.cols, closed.rows)).setTo(0, closed);
  cv::floodFill(paper, cv::Point(0, 0), cv::Scalar(128), nullptr, cv::Scalar(0), cv::Scalar(0), 4);
  return paper(cv::Rect(1, 1, closed.cols, closed.rows)) != 128;
}

} // namespace

cv::Mat drawingRegion(const cv::Mat& drawing, const LayoutParams& params) {
  if (drawing.empty() || drawing.type() != CV_8U) throw Error(ErrorCode::InvalidArgument, "drawingRegion: a grey CV_8U drawing is needed");
  if (params.gapMin < 1 || params.gapMax < params.gapMin) throw Error(ErrorCode::InvalidArgument, "drawingRegion: gap sizes out of range");
  const cv::Mat ink = drawing < params.inkThreshold;
  const int inkArea = cv::countNonZero(ink);
  if (inkArea == 0) throw Error(ErrorCode::InvalidSketch, "the drawing has no lines");
  const double scale = std::max(drawing.rows, drawing.cols) / 256.0;
  const auto disc = [](int radius) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1)); };
  for (int gap = params.gapMin;; gap = std::min(params.gapMax, std::max(gap + 1, 2 * gap))) { // 2, 4, 8, 16, 24 px
    const int r = std::max(1, static_cast<int>(std::lround(0.5 * gap * scale)));
    cv::Mat thick;
    cv::dilate(ink, thick, disc(r));
    cv::Mat region;
    cv::erode(enclosed(thick), region, disc(r)); // back to the drawn outline; a filled inside stays solid
    // Enclosing something: the region is clearly more than its lines.
    if (cv::countNonZero(region) > params.minFill * inkArea) return region;
    if (gap >= params.gapMax) break;
  }
  // Nothing enclosed (a stick figure, a spiral): the ink thickened.
  cv::Mat region;
  cv::dilate(ink, region, disc(std::max(1, static_cast<int>(std::lround(2 * scale)))));
  return region;
}

std::vector<std::uint8_t> regionLayout(const cv::Mat& region, const LayoutParams& params) {
  if (params.grid < 1 || params.grid > 256 || params.blurCells < 0) throw Error(ErrorCode::InvalidArgument, "regionLayout: grid or blur out of range");
  std::vector<cv::Point> pts;
  cv::findNonZero(region, pts);
  if (pts.empty()) throw Error(ErrorCode::InvalidSketch, "the drawing encloses no region");
  const cv::Rect box = cv::boundingRect(pts);
  const int side = std::max(box.width, box.height);
  cv::Mat square(side, side, CV_32F, cv::Scalar(0));
  cv::Mat crop;
  region(box).convertTo(crop, CV_32F, 1.0 / 255.0);
  crop.copyTo(square(cv::Rect((side - box.width) / 2, (side - box.height) / 2, box.width, box.height)));
  cv::Mat cells;
  cv::resize(square, cells, cv::Size(params.grid, params.grid), 0, 0, side >= params.grid ? cv::INTER_AREA : cv::INTER_LINEAR);
  if (params.blurCells > 0) cv::GaussianBlur(cells, cells, cv::Size(0, 0), params.blurCells, params.blurCells, cv::BORDER_CONSTANT);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(params.grid) * static_cast<std::size_t>(params.grid));
  for (int y = 0; y < params.grid; ++y)
    for (int x = 0; x < params.grid; ++x)
      out[static_cast<std::size_t>(y * params.grid + x)] = static_cast<std::uint8_t>(std::lround(std::clamp(cells.at<float>(y, x), 0.0f, 1.0f) * 255.0f));
  return out;
}

std::vector<std::uint8_t> drawingLayout(const cv::Mat& drawing, const LayoutParams& params) {
  return regionLayout(drawingRegion(drawing, params), params);
}

double layoutSimilarity(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size() || a.empty()) return 0;
  long long lo = 0, hi = 0;
  for (std::size_t i = 0; i < a.size(); ++i) lo += std::min(a[i], b[i]), hi += std::max(a[i], b[i]);
  return hi > 0 ? static_cast<double>(lo) / static_cast<double>(hi) : 0.0;
}

} // namespace sb
