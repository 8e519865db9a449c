// The one image loader: PNG, PGM, TIFF (8/16/32-bit float) via OpenCV, GIF via giflib.
#include <filesystem>

#include <gif_lib.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/core/error.h"
#include "datasets/dataset_paths.h"
#include "workbench/filters/image_io.h"
#include "tests/test_util.h"

using namespace sb;

TEST(ImageIo, PngPgmTiffRoundTrips) {
  test::TempDir dir;
  cv::Mat gray(7, 5, CV_8UC1);
  cv::randu(gray, 0, 255);
  for (const char* ext : {"png", "pgm", "tif"}) {
    const std::string p = dir.file(std::string("g.") + ext);
    writeImage(p, gray);
    EXPECT_EQ(cv::norm(readImage(p), gray, cv::NORM_INF), 0) << ext;
  }
  cv::Mat deep(4, 4, CV_16UC1, cv::Scalar(60000));
  writeImage(dir.file("d.png"), deep);
  const cv::Mat d = readImage(dir.file("d.png"));
  EXPECT_EQ(d.depth(), CV_16U);
  EXPECT_EQ(d.at<unsigned short>(2, 2), 60000);
  EXPECT_EQ(readImage(dir.file("d.png"), ImageReadMode::Gray8).at<uchar>(0, 0), 233); // 60000/65535*255
  cv::Mat height(3, 3, CV_32FC1);
  cv::randu(height, -1.0, 1.0);
  writeImage(dir.file("h.tif"), height);
  const cv::Mat h = readImage(dir.file("h.tif"));
  EXPECT_EQ(h.type(), CV_32FC1);
  EXPECT_EQ(cv::norm(h, height, cv::NORM_INF), 0);
  EXPECT_EQ(readImage(dir.file("g.png"), ImageReadMode::Color8).channels(), 3);
}

TEST(ImageIo, GifThroughGiflib) {
  // A 2x2 GIF with a black/white palette, written by giflib's encoder: black, white / white, black.
  test::TempDir dir;
  const std::string p = dir.file("t.gif");
  int err = 0;
  GifFileType* g = EGifOpenFileName(p.c_str(), false, &err);
  ASSERT_NE(g, nullptr);
  GifColorType colors[2] = {{0, 0, 0}, {255, 255, 255}};
  ColorMapObject* cmap = GifMakeMapObject(2, colors);
  ASSERT_EQ(EGifPutScreenDesc(g, 2, 2, 1, 0, cmap), GIF_OK);
  ASSERT_EQ(EGifPutImageDesc(g, 0, 0, 2, 2, false, nullptr), GIF_OK);
  GifPixelType row0[2] = {0, 1}, row1[2] = {1, 0};
  ASSERT_EQ(EGifPutLine(g, row0, 2), GIF_OK);
  ASSERT_EQ(EGifPutLine(g, row1, 2), GIF_OK);
  ASSERT_EQ(EGifCloseFile(g, &err), GIF_OK);
  GifFreeMapObject(cmap);
  const cv::Mat img = readImage(p, ImageReadMode::Gray8);
  ASSERT_EQ(img.rows, 2);
  ASSERT_EQ(img.cols, 2);
  EXPECT_EQ(img.at<uchar>(0, 0), 0);
  EXPECT_EQ(img.at<uchar>(0, 1), 255);
  EXPECT_EQ(img.at<uchar>(1, 0), 255);
  EXPECT_EQ(img.at<uchar>(1, 1), 0);
}

TEST(ImageIo, Mpeg7GifIsReadWhenTheDatasetIsPresent) {
  const auto root = datasetsRoot();
  const std::string p = root ? *root + "/mpeg7-ce-shape1/apple-1.gif" : "";
  if (p.empty() || !std::filesystem::exists(p)) GTEST_SKIP() << "MPEG-7 data set absent (../shared/datasets)";
  const cv::Mat img = readImage(p, ImageReadMode::Gray8);
  EXPECT_GT(img.rows, 10);
  EXPECT_GT(cv::countNonZero(img), 0);
  EXPECT_LT(cv::countNonZero(img), img.rows * img.cols); // a silhouette: both colours present
}

TEST(ImageIo, UnreadableFilesGiveNamedErrors) {
  test::TempDir dir;
  auto expectError = [](const std::string& path, const std::string& needle) {
    try {
      readImage(path);
      ADD_FAILURE() << path;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError(dir.write("e.png", ""), "empty file");
  expectError(dir.write("junk.png", "this is not an image"), "not a readable image");
  expectError(dir.write("bad.gif", "GIF89a\x01"), "GIF");
  expectError(dir.file("missing.png"), "not found");
  EXPECT_THROW(writeImage(dir.file("x.png"), cv::Mat()), Error);
}

// PNM headers are checked against the file's length before OpenCV allocates
// (a fuzzed 21-byte P6 made it ask for 6 GB); unknown formats never reach OpenCV.
TEST(ImageIo, PnmHeadersAndUnknownFormatsAreCheckedFirst) {
  test::TempDir dir;
  const cv::Mat small = readImage(dir.write("ok.pgm", "P2\n# a comment\n2 2\n255\n0 64 128 255\n"), ImageReadMode::Gray8);
  ASSERT_EQ(small.rows, 2);
  EXPECT_EQ(small.at<uchar>(1, 1), 255);
  const auto expectError = [&](const std::string& name, const std::string& content, const std::string& needle) {
    try {
      readImage(dir.write(name, content), ImageReadMode::Gray8);
      ADD_FAILURE() << "accepted " << name;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  };
  expectError("huge.ppm", "P6\n99999 9999\n255\n]", "more than the file holds");
  expectError("fuzzed.ppm", "P6\n99999P9999(699P9\n]", "malformed PNM header");
  expectError("nomax.pgm", "P5\n4 4\n", "no maxval");
  expectError("j2k.png", std::string("\0\0\0\x0cjP  \r\n\x87\n", 12), "not a readable image");
}
