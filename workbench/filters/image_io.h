#pragma once
// Image I/O through one loader: PNG, PGM/PPM, TIFF (8/16-bit and 32-bit
// float) and JPEG via OpenCV; GIF via giflib (OpenCV 4.6 cannot read GIF;
// PLATFORM.md). Unreadable files become sb::Error naming the file.
#include <string>

#include <opencv2/core.hpp>

namespace sb {

enum class ImageReadMode {
  Unchanged, // keep depth and channels (float TIFF stays CV_32F)
  Gray8,     // single-channel 8-bit (silhouettes, sketches)
  Color8     // 3-channel 8-bit BGR
};

cv::Mat readImage(const std::string& path, ImageReadMode mode = ImageReadMode::Unchanged);
// Atomic; PNG takes 8/16-bit, TIFF also 32-bit float.
void writeImage(const std::string& path, const cv::Mat& image);

} // namespace sb
