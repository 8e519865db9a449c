#include "workbench/filters/image_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include <gif_lib.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"

namespace sb {

namespace {

struct GifBuffer {
  const std::string* data;
  std::size_t pos = 0;
};

int gifRead(GifFileType* gif, GifByteType* out, int n) {
  auto* buf = static_cast<GifBuffer*>(gif->UserData);
  const std::size_t avail = buf->data->size() - buf->pos;
  const std::size_t take = std::min<std::size_t>(avail, static_cast<std::size_t>(n));
  std::memcpy(out, buf->data->data() + buf->pos, take);
  buf->pos += take;
  return static_cast<int>(take);
}

// First frame of a GIF as 8-bit BGR (palette applied, transparent -> background).
cv::Mat readGif(const std::string& path, const std::string& data) {
  GifBuffer buf{&data};
  // giflib's GifErrorString returns NULL for codes it does not know (found by fuzzing: image_*).
  const auto gifError = [](int code) {
    const char* m = GifErrorString(code);
    return m ? std::string(m) : "giflib error " + std::to_string(code);
  };
  int err = 0;
  GifFileType* gif = DGifOpen(&buf, gifRead, &err);
  if (!gif) throw Error(ErrorCode::FileFormat, path + ": not a GIF image (" + gifError(err) + ")");
  struct Closer {
    GifFileType* g;
    ~Closer() {
      int e = 0;
      DGifCloseFile(g, &e);
    }
  } closer{gif};
  if (DGifSlurp(gif) != GIF_OK || gif->ImageCount < 1)
    throw Error(ErrorCode::FileFormat, path + ": corrupt GIF (" + gifError(gif->Error) + ")");
  const int W = gif->SWidth, H = gif->SHeight;
  if (W <= 0 || H <= 0 || static_cast<long long>(W) * H > (1LL << 28))
    throw Error(ErrorCode::FileFormat, path + ": GIF has an invalid size");
  const SavedImage& frame = gif->SavedImages[0];
  const GifImageDesc& d = frame.ImageDesc;
  const ColorMapObject* cmap = d.ColorMap ? d.ColorMap : gif->SColorMap;
  if (!cmap) throw Error(ErrorCode::FileFormat, path + ": GIF has no colour map");
  if (d.Left < 0 || d.Top < 0 || d.Width <= 0 || d.Height <= 0 || d.Left + d.Width > W || d.Top + d.Height > H)
    throw Error(ErrorCode::FileFormat, path + ": GIF frame lies outside the image");
  int transparent = -1;
  GraphicsControlBlock gcb;
  if (DGifSavedExtensionToGCB(gif, 0, &gcb) == GIF_OK) transparent = gcb.TransparentColor;
  cv::Mat out(H, W, CV_8UC3);
  const int bg = gif->SBackGroundColor < cmap->ColorCount ? gif->SBackGroundColor : 0;
  const GifColorType bgc = gif->SColorMap && bg < gif->SColorMap->ColorCount ? gif->SColorMap->Colors[bg] : GifColorType{0, 0, 0};
  out.setTo(cv::Scalar(bgc.Blue, bgc.Green, bgc.Red));
  for (int y = 0; y < d.Height; ++y)
    for (int x = 0; x < d.Width; ++x) {
      const int idx = frame.RasterBits[y * d.Width + x];
      if (idx == transparent || idx >= cmap->ColorCount) continue;
      const GifColorType c = cmap->Colors[idx];
      out.at<cv::Vec3b>(d.Top + y, d.Left + x) = cv::Vec3b(c.Blue, c.Green, c.Red);
    }
  return out;
}

cv::Mat convert(const cv::Mat& img, ImageReadMode mode) {
  if (mode == ImageReadMode::Unchanged) return img;
  cv::Mat m = img;
  if (m.depth() != CV_8U) {
    double lo = 0, hi = 0;
    cv::minMaxLoc(m.reshape(1), &lo, &hi);
    const double scale = m.depth() == CV_16U ? 255.0 / 65535.0 : (hi > lo ? 255.0 / (hi - lo) : 1.0);
    const double shift = m.depth() == CV_16U ? 0.0 : -lo * scale;
    m.convertTo(m, CV_MAKETYPE(CV_8U, m.channels()), scale, shift);
  }
  cv::Mat out;
  if (mode == ImageReadMode::Gray8) {
    if (m.channels() == 1) out = m;
    else cv::cvtColor(m, out, m.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  } else {
    if (m.channels() == 3) out = m;
    else cv::cvtColor(m, out, m.channels() == 4 ? cv::COLOR_BGRA2BGR : cv::COLOR_GRAY2BGR);
  }
  return out;
}

// The formats SketchBench reads, by their first bytes: PNG, PNM (P1-P6), TIFF,
// JPEG, BMP. Anything else is refused before OpenCV, which would otherwise try
// every codec it links (JPEG 2000, NITF and more through GDAL: a fuzzed input
// kept OpenJPEG/GDAL busy for over 10 s per file).
bool knownImageMagic(const std::string& d) {
  const auto starts = [&](const char* m, std::size_t n) { return d.size() >= n && d.compare(0, n, m, n) == 0; };
  if (starts("\x89PNG", 4) || starts("II*\0", 4) || starts("MM\0*", 4) || starts("\xFF\xD8\xFF", 3) || starts("BM", 2)) return true;
  return d.size() >= 2 && d[0] == 'P' && d[1] >= '1' && d[1] <= '6';
}

// A PNM header (Netpbm: magic, width, height, maxval except for P1/P4; each
// a decimal after whitespace or # comments) checked against the file's
// length before OpenCV allocates width x height (a fuzzed 21-byte "P6" file
// made it ask for 6 GB). Throws sb::Error naming the problem.
void checkPnmHeader(const std::string& path, const std::string& d) {
  const int kind = d[1] - '0';
  std::size_t at = 2;
  const auto number = [&](const char* what) {
    for (;;) { // whitespace and comments
      while (at < d.size() && std::isspace(static_cast<unsigned char>(d[at]))) ++at;
      if (at < d.size() && d[at] == '#') {
        while (at < d.size() && d[at] != '\n') ++at;
        continue;
      }
      break;
    }
    if (at >= d.size() || !std::isdigit(static_cast<unsigned char>(d[at])))
      throw Error(ErrorCode::FileFormat, path + ": malformed PNM header (no " + std::string(what) + ")");
    double v = 0;
    while (at < d.size() && std::isdigit(static_cast<unsigned char>(d[at]))) v = v * 10 + (d[at++] - '0');
    if (at < d.size() && !std::isspace(static_cast<unsigned char>(d[at])) && d[at] != '#')
      throw Error(ErrorCode::FileFormat, path + ": malformed PNM header (" + std::string(what) + " is not a number)");
    return v;
  };
  const double w = number("width"), h = number("height");
  const double maxval = kind == 1 || kind == 4 ? 1 : number("maxval");
  if (w < 1 || h < 1 || maxval < 1 || maxval > 65535) throw Error(ErrorCode::FileFormat, path + ": PNM size or maxval out of range");
  const double channels = kind == 3 || kind == 6 ? 3 : 1;
  const double remaining = static_cast<double>(d.size() - std::min(d.size(), at + 1));
  double needed = w * h * channels; // ASCII: at least one character per value
  if (kind == 4) needed = std::ceil(w / 8) * h;
  else if (kind >= 5) needed *= maxval > 255 ? 2 : 1;
  if (needed > remaining)
    throw Error(ErrorCode::FileFormat, path + ": PNM declares " + std::to_string(static_cast<long long>(std::min(w, 1e15))) + " x " +
                                           std::to_string(static_cast<long long>(std::min(h, 1e15))) + " pixels, more than the file holds");
}

} // namespace

cv::Mat readImage(const std::string& path, ImageReadMode mode) {
  const std::string data = readFile(path);
  if (data.empty()) throw Error(ErrorCode::FileFormat, path + ": empty file");
  cv::Mat img;
  if (data.compare(0, 3, "GIF") == 0) {
    img = readGif(path, data);
  } else {
    if (!knownImageMagic(data))
      throw Error(ErrorCode::FileFormat, path + ": not a readable image (PNG, PGM, TIFF, JPEG, BMP or GIF expected)");
    if (data[0] == 'P') checkPnmHeader(path, data);
    const std::vector<uchar> bytes(data.begin(), data.end());
    try {
      img = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
      throw Error(ErrorCode::FileFormat, path + ": unreadable image (" + e.what() + ")");
    }
    if (img.empty())
      throw Error(ErrorCode::FileFormat, path + ": not a readable image (PNG, PGM, TIFF, JPEG, BMP or GIF expected)");
  }
  if (img.depth() != CV_8U && img.depth() != CV_16U && img.depth() != CV_32F)
    throw Error(ErrorCode::FileFormat, path + ": unsupported pixel type (8/16-bit unsigned or 32-bit float expected)");
  return convert(img, mode);
}

void writeImage(const std::string& path, const cv::Mat& image) {
  if (image.empty()) throw Error(ErrorCode::InvalidArgument, "cannot write an empty image to " + path);
  std::string ext = fileExtension(path);
  std::vector<uchar> bytes;
  try {
    if (!cv::imencode("." + ext, image, bytes))
      throw Error(ErrorCode::IoError, "cannot encode the image as ." + ext + " for " + path);
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::IoError, "cannot encode the image for " + path + ": " + e.what());
  }
  atomicWriteFile(path, std::string(bytes.begin(), bytes.end()));
}

} // namespace sb
