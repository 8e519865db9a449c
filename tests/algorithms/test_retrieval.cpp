// Line-drawing views, GALIF + bag of features and the retrieval index,
// on small meshes and drawings whose answers are known.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/descriptors/galif.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/retrieval/line_drawing.h"
#include "algorithms/retrieval/sketch_index.h"
#include "algorithms/retrieval/upright_frame.h"
#include "tests/test_util.h"

using namespace sb;
using sb::test::uvSphere;

namespace {

Camera frontCamera(int size = 128) { return cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.0, size); }

// Dark vertical (or horizontal) stripes with the given period on white.
cv::Mat stripes(int size, int period, bool vertical) {
  cv::Mat img(size, size, CV_8U, cv::Scalar(255));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      if (((vertical ? x : y) % period) == 0) img.at<uchar>(y, x) = 0;
  return img;
}

IndexParams tinyParams() {
  IndexParams p;
  p.views.elevationsDeg = {20};
  p.views.azimuths = 4;
  p.views.size = 128;
  p.galif.size = 128;
  p.galif.samples = 16;
  p.galif.peakFrequency = 0.1;
  p.galif.sigmaX = p.galif.sigmaY = 3;
  p.lines.suggestive = false;
  p.vocabulary = 24;
  p.trainingFeatures = 5000;
  p.outlineViews = false; // one drawing per view (OutlineViewsScoreAViewsBetterDrawing turns them on)
  return p;
}

std::vector<TriMesh> tinyCollection() {
  return {uvSphere(1.0, 16, 24), boxPrimitive({0, 0, 0}, {2.0, 0.5, 0.5}), ellipsoidMesh({1.5, 0.4, 0.9}, 12, 24),
          boxPrimitive({0, 0, 0}, {0.6, 2.0, 1.2})};
}

std::vector<ModelSource> sourcesOf(int n) {
  std::vector<ModelSource> s;
  for (int i = 0; i < n; ++i) s.push_back({"m" + std::to_string(i), "mesh" + std::to_string(i), "c" + std::to_string(i), i, {}});
  return s;
}

} // namespace

TEST(LineDrawing, ViewRingIsFourCirclesOfEightByDefault) {
  const auto v = viewSpecs(ViewRing{});
  ASSERT_EQ(v.size(), 32u);
  EXPECT_DOUBLE_EQ(v[0].elevationDeg, -45);
  EXPECT_DOUBLE_EQ(v[9].azimuthDeg, 45);
  EXPECT_DOUBLE_EQ(v[31].elevationDeg, 45);
  EXPECT_THROW(viewSpecs(ViewRing{{}, 8, 256}), Error);
}

TEST(LineDrawing, DepthBufferOfASphereCoversItsDiscAtTheRightDepth) {
  const TriMesh s = uvSphere(1.0, 32, 48);
  const Camera cam = frontCamera(128);
  const cv::Mat d = depthBuffer(s, cam);
  const int covered = cv::countNonZero(d < std::numeric_limits<float>::infinity());
  const double rPix = 64.0 / 1.05; // parallel scale 1.05 = half the image
  EXPECT_NEAR(covered, M_PI * rPix * rPix, 0.03 * M_PI * rPix * rPix);
  // The centre pixel sees the sphere's front pole: 1 unit nearer than the centre (camera 3 units away).
  EXPECT_NEAR(d.at<float>(64, 64), 2.0, 0.02);
}

TEST(LineDrawing, SilhouetteOfASphereIsACircleAndHiddenLinesAreRemoved) {
  TriMesh big = uvSphere(1.0, 32, 48);
  const Camera cam = frontCamera(128);
  const auto lines = visibleLines(big, cam, nullptr);
  ASSERT_FALSE(lines.empty());
  const double rPix = 64.0 / 1.05;
  for (const auto& l : lines)
    for (const auto& p : l.points) EXPECT_NEAR((p - Eigen::Vector2d(64, 64)).norm(), rPix, 2.5);
  // A small sphere straight behind the big one adds no visible line.
  TriMesh small = uvSphere(0.3, 12, 16);
  small.V.col(2).array() -= 1.5;
  const TriMesh both = concatenateMeshes({big, small});
  const auto lines2 = visibleLines(both, cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.0, 128), nullptr);
  for (const auto& l : lines2)
    for (const auto& p : l.points) EXPECT_GT((p - Eigen::Vector2d(64, 64)).norm(), rPix - 2.5);
}

// An occluding contour in front of another part of the mesh is drawn: a ball
// in front of a wall, seen head-on, shows its whole rim inside the wall's
// outline (the surface beside the rim is nearer than the rim itself, at a
// grazing angle, and must not hide it), and the outline alone leaves it out.
TEST(LineDrawing, TheRimOfABallInFrontOfAWallIsDrawn) {
  TriMesh ball = uvSphere(0.4, 24, 32);
  ball.V.col(2).array() += 0.8;
  const TriMesh scene = concatenateMeshes({boxPrimitive({0, 0, 0}, {2.0, 2.0, 0.2}), ball});
  const Camera cam = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.6, 256);
  LineDrawingParams full;
  full.suggestive = false;
  LineDrawingParams outline = full;
  outline.occluding = false;
  const std::vector<Polyline2> lines = visibleLines(scene, cam, nullptr, full), rims = visibleLines(scene, cam, nullptr, outline);
  const cv::Mat drawn = rasterizeLines(lines, 256), bare = rasterizeLines(rims, 256);
  // The rim: the ball's centre and a point on its rim, projected.
  const Eigen::Vector2d c = cam.project(Eigen::Vector3d(0, 0, 0.8)), r = cam.project(Eigen::Vector3d(0.4, 0, 0.8));
  const double radius = (r - c).norm();
  ASSERT_GT(radius, 20.0);
  const auto inkNear = [](const cv::Mat& img, const Eigen::Vector2d& p) {
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const int x = static_cast<int>(std::lround(p.x())) + dx, y = static_cast<int>(std::lround(p.y())) + dy;
        if (x >= 0 && y >= 0 && x < img.cols && y < img.rows && img.at<uchar>(y, x) < 128) return true;
      }
    return false;
  };
  int onFull = 0, onOutline = 0;
  const int samples = 72;
  for (int k = 0; k < samples; ++k) {
    const double a = 2 * M_PI * k / samples;
    const Eigen::Vector2d p = c + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
    onFull += inkNear(drawn, p), onOutline += inkNear(bare, p);
  }
  EXPECT_GE(onFull, samples * 9 / 10);
  EXPECT_EQ(onOutline, 0);
}

TEST(LineDrawing, FitCentresTheBoundingBox) {
  Polyline2 l;
  l.points = {Eigen::Vector2d(10, 20), Eigen::Vector2d(30, 60)};
  const Fit2 f = fitDrawing({l}, 100, 0.8);
  EXPECT_DOUBLE_EQ(f.scale, 2.0); // the longer side 40 -> 80
  const auto g = applyFit({l}, f);
  EXPECT_TRUE(g[0].points[0].isApprox(Eigen::Vector2d(30, 10)));
  EXPECT_TRUE(g[0].points[1].isApprox(Eigen::Vector2d(70, 90)));
  Polyline2 dot;
  dot.points = {Eigen::Vector2d(5, 5), Eigen::Vector2d(5, 5)};
  EXPECT_THROW(fitDrawing({dot}, 100, 0.9), Error);
}

TEST(LineDrawing, NormalizedImageMatchesEitherPolarity) {
  cv::Mat dark(200, 300, CV_8U, cv::Scalar(255));
  cv::rectangle(dark, {50, 50}, {150, 100}, cv::Scalar(0), 3);
  const cv::Mat a = normalizeDrawingImage(dark, 64), b = normalizeDrawingImage(255 - dark, 64);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_EQ(a.at<uchar>(0, 0), 255);       // paper stays white
  EXPECT_LT(a.at<uchar>(32, 32 - 29), 128); // the box's left side, fitted to 0.9 of 64 wide
  EXPECT_THROW(normalizeDrawingImage(cv::Mat(10, 10, CV_8U, cv::Scalar(255)), 64), Error);
}

TEST(LineDrawing, SketchifyKeepsTheShapeNearbyAndIsSeeded) {
  Polyline2 circle;
  circle.closed = true;
  for (int i = 0; i < 64; ++i) circle.points.emplace_back(100 + 50 * std::cos(2 * M_PI * i / 64), 100 + 50 * std::sin(2 * M_PI * i / 64));
  SketchNoise n;
  n.breakProbability = 0.05;
  const auto a = sketchify({circle}, n, 7), b = sketchify({circle}, n, 7), c = sketchify({circle}, n, 8);
  ASSERT_FALSE(a.empty());
  EXPECT_GT(a.size(), 1u); // broken and over-stroked
  for (const auto& l : a)
    for (const auto& p : l.points) EXPECT_NEAR((p - Eigen::Vector2d(100, 100)).norm(), 50, 3 * n.jitter + n.spacing + 1);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a[0].points[3].isApprox(b[0].points[3]));
  EXPECT_FALSE(a.size() == c.size() && a[0].points[3].isApprox(c[0].points[3]));
}

TEST(Galif, GaborOrientationSelectsStripeDirection) {
  GalifParams p;
  p.size = 128;
  // Period 8 px = 0.125 cycles per pixel, near the peak frequency.
  const auto rv = gaborResponses(stripes(128, 8, true), p), rh = gaborResponses(stripes(128, 8, false), p);
  ASSERT_EQ(rv.size(), 4u);
  // Vertical lines vary along x: the theta = 0 filter (u axis) responds, theta = pi/2 hardly.
  EXPECT_GT(cv::sum(rv[0])[0], 20 * cv::sum(rv[2])[0]);
  EXPECT_GT(cv::sum(rh[2])[0], 20 * cv::sum(rh[0])[0]);
  EXPECT_THROW(gaborResponses(cv::Mat(64, 64, CV_8U, cv::Scalar(255)), p), Error);
}

TEST(Galif, FeaturesAreUnitAndOnlyWhereThereAreLines) {
  GalifParams p;
  p.size = 128;
  p.samples = 8;
  EXPECT_EQ(galifFeatures(cv::Mat(128, 128, CV_8U, cv::Scalar(255)), p).rows(), 0);
  cv::Mat img(128, 128, CV_8U, cv::Scalar(255));
  cv::line(img, {10, 20}, {40, 20}, cv::Scalar(0), 1);
  std::vector<Eigen::Vector2f> pts;
  const Eigen::MatrixXf f = galifFeatures(img, p, &pts);
  ASSERT_GT(f.rows(), 0);
  EXPECT_EQ(f.cols(), 64);
  EXPECT_EQ(static_cast<std::size_t>(f.rows()), pts.size());
  for (Eigen::Index r = 0; r < f.rows(); ++r) EXPECT_NEAR(f.row(r).norm(), 1.0f, 1e-5f);
  for (const auto& q : pts) EXPECT_LT(q.y(), 20 + std::sqrt(p.featureSize) * 128 / 2 + 8); // patches reach the line
  // A horizontal line excites the horizontal-frequency-free filter: theta = pi/2 (v axis) dominates.
  Eigen::VectorXf byOrientation = Eigen::VectorXf::Zero(4);
  for (Eigen::Index r = 0; r < f.rows(); ++r)
    for (int c = 0; c < 64; ++c) byOrientation[c % 4] += f(r, c);
  Eigen::Index best = 0;
  byOrientation.maxCoeff(&best);
  EXPECT_EQ(best, 2);
}

TEST(Galif, QuantizeCountsNearestWords) {
  Eigen::MatrixXf words(3, 2);
  words << 1, 0, 0, 1, -1, 0;
  Eigen::MatrixXf f(4, 2);
  f << 0.9, 0.1, 0.1, 0.8, 1, 0.05, -0.7, 0.2;
  const TermCounts t = quantizeFeatures(f, words);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0], (std::pair<std::uint32_t, float>(0, 2.0f)));
  EXPECT_EQ(t[1], (std::pair<std::uint32_t, float>(1, 1.0f)));
  EXPECT_EQ(t[2], (std::pair<std::uint32_t, float>(2, 1.0f)));
}

TEST(Galif, TfIdfAndCosineByHand) {
  const TermCounts a{{0, 1}}, b{{0, 1}, {1, 3}};
  const Eigen::VectorXf idf = inverseDocumentFrequency({&a, &b}, 3);
  EXPECT_FLOAT_EQ(idf[0], 0.0f); // in every document
  EXPECT_NEAR(idf[1], std::log(2.0), 1e-6);
  EXPECT_FLOAT_EQ(idf[2], 0.0f); // in none
  const Eigen::VectorXf vb = tfidf(b, idf);
  EXPECT_NEAR(vb[1], 0.75 * std::log(2.0), 1e-6);
  EXPECT_DOUBLE_EQ(cosineSimilarity(tfidf(a, idf), vb), 0.0); // a holds only the uninformative word
  Eigen::VectorXf x(2), y(2);
  x << 1, 0;
  y << 1, 1;
  EXPECT_NEAR(cosineSimilarity(x, y), 1 / std::sqrt(2.0), 1e-6);
}

TEST(Galif, KMeansFindsTwoClusters) {
  Eigen::MatrixXf f(40, 2);
  for (int i = 0; i < 40; ++i) f.row(i) << (i < 20 ? 5.0f : -5.0f) + 0.01f * static_cast<float>(i % 7), 0.02f * static_cast<float>(i % 5);
  const Eigen::MatrixXf w = trainVocabulary(f, 2, 3);
  EXPECT_NEAR(std::abs(w(0, 0)), 5.0, 0.1);
  EXPECT_NEAR(w(0, 0) + w(1, 0), 0.0, 0.2);
  EXPECT_THROW(trainVocabulary(f, 41), Error);
}

TEST(SketchIndex, EveryViewRetrievesItsOwnModelFirst) {
  const auto meshes = tinyCollection();
  const auto sources = sourcesOf(static_cast<int>(meshes.size()));
  const MeshLoader load = [&](const ModelSource& s) { return meshes[static_cast<std::size_t>(s.classId)]; };
  int calls = 0;
  const IndexParams p = tinyParams();
  const SketchIndex idx = buildIndex(sources, load, p, "test", 0, 1, [&](double f, const std::string&) { EXPECT_GE(f, 0.0); EXPECT_LE(f, 1.0); ++calls; return true; });
  EXPECT_GT(calls, 2);
  ASSERT_EQ(idx.models.size(), meshes.size());
  for (int m = 0; m < static_cast<int>(meshes.size()); ++m) {
    const Camera cam = viewCamera(idx, m, 1);
    const cv::Mat d = renderLineDrawing(meshes[static_cast<std::size_t>(m)], cam, nullptr, p.lines);
    const auto hits = retrieve(idx, describeDrawing(idx, d), 2);
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_EQ(hits[0].model, m);
    EXPECT_NEAR(hits[0].score, 1.0, 1e-4); // the very same drawing
    EXPECT_GE(hits[0].score, hits[1].score);
  }
  EXPECT_THROW(buildIndex(sources, load, p, "test", 0, 1, [](double, const std::string&) { return false; }), Error);
}

TEST(SketchIndex, ShardsMergeIntoTheWholeAndSavesRoundTrip) {
  const auto meshes = tinyCollection();
  const auto sources = sourcesOf(static_cast<int>(meshes.size()));
  const MeshLoader load = [&](const ModelSource& s) { return meshes[static_cast<std::size_t>(s.classId)]; };
  const IndexParams p = tinyParams();
  const SketchIndex whole = buildIndex(sources, load, p, "test");
  const SketchIndex s1 = buildIndex(sources, load, p, "test", 1, 2), s0 = buildIndex(sources, load, p, "test", 0, 2);
  EXPECT_EQ(s0.models.size() + s1.models.size(), meshes.size());
  const SketchIndex merged = mergeIndices({s1, s0});
  EXPECT_EQ(serializeIndex(merged), serializeIndex(whole)); // shards train the same vocabulary and agree bit for bit
  EXPECT_THROW(mergeIndices({s0}), Error);      // shard 1/2 missing
  EXPECT_THROW(mergeIndices({s0, s0, s1}), Error); // twice
  SketchIndex other = s1;
  other.dataset = "elsewhere";
  EXPECT_THROW(mergeIndices({s0, other}), Error);

  const std::string bytes = serializeIndex(whole);
  const SketchIndex back = parseIndex(bytes);
  EXPECT_EQ(serializeIndex(back), bytes);
  EXPECT_TRUE(back.weights.isApprox(whole.weights));
  const std::string dir = testing::TempDir() + "/sb_index_test";
  std::filesystem::create_directories(dir);
  saveIndex(whole, dir + "/a.sbidx");
  EXPECT_EQ(serializeIndex(loadIndex(dir + "/a.sbidx")), bytes);
  // Broken files are refused with a message, never trusted.
  auto refuses = [](const std::string& b, const std::string& words) {
    try {
      parseIndex(b, "x.sbidx");
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::FileFormat);
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refuses("hello world, not an index", "not a SketchBench");
  refuses(bytes.substr(0, bytes.size() - 3), "truncated");
  refuses(bytes.substr(0, 20), "truncated");
  refuses(bytes + "xyz", "trailing");
  std::string newer = bytes;
  newer[8] = 9;
  refuses(newer, "newer");
  std::string older = bytes;
  older[8] = 0;
  refuses(older, "stale");
}

// IndexParams::outlineViews: beside each view's line drawing the index keeps
// the words of its outline alone, and a view scores the better of the two. A
// ball on either face of a slab draws an interior contour (the ball's rim inside the
// slab's silhouette) that the outline leaves out: the outline drawing of a view
// finds that view with its outline words (cosine 1), the full drawing with its
// full ones, and the file keeps both.
TEST(SketchIndex, OutlineViewsScoreAViewsBetterDrawing) {
  TriMesh front = uvSphere(0.45, 16, 24), behind = front;
  front.V.col(2).array() += 0.6;
  behind.V.col(2).array() -= 0.6;
  const std::vector<TriMesh> meshes = {concatenateMeshes({boxPrimitive({0, 0, 0}, {1.6, 1.6, 0.4}), front, behind}), uvSphere(1.0, 16, 24),
                                       boxPrimitive({0, 0, 0}, {2.0, 0.5, 0.5})};
  const auto sources = sourcesOf(static_cast<int>(meshes.size()));
  const MeshLoader load = [&](const ModelSource& s) { return meshes[static_cast<std::size_t>(s.classId)]; };
  IndexParams p = tinyParams();
  p.outlineViews = true;
  ASSERT_TRUE(storesOutlines(p));
  const SketchIndex idx = buildIndex(sources, load, p, "test");
  ASSERT_EQ(idx.outlineWeights.rows(), idx.weights.rows());
  for (const auto& m : idx.models) EXPECT_EQ(m.outlines.size(), m.views.size());
  LineDrawingParams outline = p.lines;
  outline.occluding = outline.suggestive = false;
  const Camera cam = viewCamera(idx, 0, 0);
  const cv::Mat full = renderLineDrawing(meshes[0], cam, nullptr, p.lines), rim = renderLineDrawing(meshes[0], cam, nullptr, outline);
  ASSERT_GT(cv::countNonZero(full != rim), 100); // the ball's rim is drawn in the full view only
  const ViewShapeOptions plain{0, 0, {}, 0.0, DrawingFusion::Better};
  const auto byOutline = retrieve(idx, describeDrawing(idx, rim), 1, plain), byFull = retrieve(idx, describeDrawing(idx, full), 1, plain);
  EXPECT_EQ(byOutline[0].model, 0);
  EXPECT_TRUE(byOutline[0].outline);
  EXPECT_NEAR(byOutline[0].galif, 1.0, 1e-4);
  EXPECT_EQ(byFull[0].model, 0);
  EXPECT_FALSE(byFull[0].outline);
  EXPECT_NEAR(byFull[0].galif, 1.0, 1e-4);
  // DrawingFusion::Mean (the default) scores a view the mean of its two cosines.
  ViewShapeOptions mean = plain;
  mean.fusion = DrawingFusion::Mean;
  const auto byMean = retrieve(idx, describeDrawing(idx, rim), 1, mean);
  Eigen::VectorXf q = tfidf(describeDrawing(idx, rim), idx.idf);
  q.normalize();
  const Eigen::Index row = byMean[0].model * idx.viewCount() + byMean[0].view;
  const Eigen::VectorXf fullCos = idx.weights.middleRows(row, 1) * q, outlineCos = idx.outlineWeights.middleRows(row, 1) * q;
  EXPECT_NEAR(byMean[0].galif, 0.5 * (fullCos[0] + outlineCos[0]), 1e-5);
  EXPECT_LT(byMean[0].galif, 0.9999);
  // Without outline views the outline query finds the view less well.
  IndexParams fullOnly = p;
  fullOnly.outlineViews = false;
  const SketchIndex plainIdx = buildIndex(sources, load, fullOnly, "test");
  EXPECT_TRUE(plainIdx.models[0].outlines.empty());
  EXPECT_LT(retrieve(plainIdx, describeDrawing(plainIdx, rim), 1, plain)[0].galif, 0.999);
  // The file keeps the outline words; a format-2 file (no outlines) still reads.
  const std::string bytes = serializeIndex(idx);
  const SketchIndex back = parseIndex(bytes);
  EXPECT_EQ(serializeIndex(back), bytes);
  EXPECT_TRUE(back.outlineWeights.isApprox(idx.outlineWeights));
  std::string v2 = serializeIndex(plainIdx);
  v2[8] = 2;
  EXPECT_TRUE(parseIndex(v2).models[0].outlines.empty());
  std::string badV2 = bytes;
  badV2[8] = 2;
  EXPECT_THROW(parseIndex(badV2), Error); // outline views cannot be in a format-2 file
}

TEST(SketchIndex, SketchStrokesBecomeAFittedDrawing) {
  Sketch s;
  Stroke st;
  for (int i = 0; i <= 20; ++i) st.points.push_back({Eigen::Vector2d(100 + 10 * i, 300), 0, 1});
  s.strokes.push_back(st);
  const cv::Mat d = sketchDrawing(s, tinyParams());
  EXPECT_EQ(d.rows, 128);
  EXPECT_LT(d.at<uchar>(64, 64), 128); // the horizontal line through the middle
  EXPECT_EQ(d.at<uchar>(10, 64), 255);
  EXPECT_THROW(sketchDrawing(Sketch{}, tinyParams()), Error);
  EXPECT_THROW(parseShard("3/3"), Error);
  EXPECT_THROW(parseShard("1-3"), Error);
  EXPECT_EQ(parseShard("2/5"), (std::pair<int, int>(2, 5)));
  EXPECT_EQ(shardRange(10, 2, 3), (std::pair<int, int>(6, 10)));
}

// Upright models: views turn about each model's own up axis.
TEST(ModelFrames, ViewsOfAZUpModelTurnAboutZAndLookAtItsFront) {
  const ModelFrame zUp = makeModelFrame(parseAxis("+Z"), parseAxis("-Y"));
  const Eigen::Vector3d c(1, 2, 3);
  const Camera front = cameraForView({0, 0}, c, 2.0, 128, zUp);
  EXPECT_LT((front.up - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  EXPECT_LT((front.position - (c + Eigen::Vector3d(0, -6, 0))).norm(), 1e-12); // in front: on -Y, 3 radii out
  const Camera side = cameraForView({90, 0}, c, 2.0, 128, zUp);
  EXPECT_LT((side.position - (c + Eigen::Vector3d(6, 0, 0))).norm(), 1e-12);  // right = up x front = +X
  EXPECT_LT((side.up - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  // The default frame is the view-spec convention.
  const Camera plain = cameraForView({30, 15}, c, 2.0, 128), framed = cameraForView({30, 15}, c, 2.0, 128, ModelFrame{});
  EXPECT_LT((plain.position - framed.position).norm(), 1e-12);
  EXPECT_THROW(parseAxis("w"), Error);
  EXPECT_THROW(makeModelFrame(parseAxis("+Z"), parseAxis("-Z")), Error);
}

TEST(ModelFrames, AnIndexedZUpMeshYieldsUprightViews) {
  // A box five times taller along Z than wide: upright, every ring view is taller than wide.
  TriMesh m = test::unitCube();
  for (int v = 0; v < m.vertexCount(); ++v) m.V.row(v) = m.V.row(v).cwiseProduct(Eigen::RowVector3d(0.2, 0.2, 1.0));
  SketchIndex idx;
  idx.params.views.azimuths = 4;
  IndexModel im;
  im.source.frame = makeModelFrame(parseAxis("+Z"), parseAxis("-Y"));
  boundingSphere(m, im.center, im.radius);
  im.views.resize(static_cast<std::size_t>(idx.viewCount()));
  idx.models.push_back(im);
  LineDrawingParams lines;
  lines.suggestive = false;
  for (int v = 0; v < idx.viewCount(); ++v) {
    const Camera cam = viewCamera(idx, 0, v);
    const cv::Mat d = renderLineDrawing(m, cam, nullptr, lines);
    std::vector<cv::Point> ink;
    cv::findNonZero(d < 128, ink);
    ASSERT_FALSE(ink.empty());
    const cv::Rect box = cv::boundingRect(ink);
    EXPECT_GT(box.height, 2 * box.width) << "view " << v;
  }
  // The same box without its frame lies on its side in the views at elevation 15 (the Y-up convention).
  idx.models[0].source.frame = ModelFrame{};
  std::vector<cv::Point> ink;
  cv::findNonZero(renderLineDrawing(m, viewCamera(idx, 0, 2 * 4 + 1), nullptr, lines) < 128, ink);
  EXPECT_LT(cv::boundingRect(ink).height, cv::boundingRect(ink).width);
}

namespace {
// An empty index of one view per model (azimuth 0, elevation 0) with a zero vocabulary of `words`.
SketchIndex oneViewIndex(int words) {
  SketchIndex idx;
  idx.params.views.azimuths = 1;
  idx.params.views.elevationsDeg = {0};
  idx.params.vocabulary = words;
  idx.params.outlineViews = false; // hand-made views of one drawing each
  idx.vocabulary = Eigen::MatrixXf::Zero(words, galifDimension(idx.params.galif));
  return idx;
}
} // namespace

TEST(ModelFrames, TheIndexFileKeepsEachModelsFrame) {
  SketchIndex idx = oneViewIndex(2);
  IndexModel im;
  im.source.name = "man";
  im.source.frame = makeModelFrame(parseAxis("+Z"), parseAxis("-Y"));
  im.views.resize(1);
  idx.models.push_back(im);
  idx.collectionSize = 1;
  const SketchIndex back = parseIndex(serializeIndex(idx));
  EXPECT_LT((back.models[0].source.frame.up - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  EXPECT_LT((back.models[0].source.frame.front - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
}

// The drawing-shape term (ViewShapeOptions): two models whose views have the
// same words, one drawn tall and thin, one as wide as the query: with the term
// the wide one ranks first, without it the tie keeps the collection order.
TEST(ViewShape, AspectTermPrefersViewsShapedLikeTheQuery) {
  SketchIndex idx = oneViewIndex(3);
  for (int k = 0; k < 3; ++k) { // the third model's other word gives words 0 and 1 an idf
    IndexModel m;
    m.source.name = k == 0 ? "blade" : k == 1 ? "person" : "other";
    m.position = k;
    m.views = {k < 2 ? TermCounts{{0, 2.0f}, {1, 1.0f}} : TermCounts{{2, 1.0f}}};
    m.aspects = {k == 0 ? 0.08f : k == 1 ? 0.45f : 1.0f};
    idx.models.push_back(m);
  }
  idx.collectionSize = 3;
  idx.finalize();
  const TermCounts q{{0, 2.0f}, {1, 1.0f}};
  EXPECT_EQ(retrieve(idx, q, 2)[0].model, 0); // plain GALIF: a tie, collection order
  EXPECT_NEAR(retrieve(idx, q, 2)[0].score, retrieve(idx, q, 2)[1].score, 1e-6);
  ViewShapeOptions o;
  o.queryAspect = 0.5;
  o.aspectWeight = 1.0;
  const auto hits = retrieve(idx, q, 2, o);
  EXPECT_EQ(hits[0].model, 1);
  EXPECT_NEAR(hits[0].score / hits[1].score, std::exp(std::log(0.5 / 0.08) - std::log(0.5 / 0.45)), 1e-4);
  // The aspects survive the index file.
  EXPECT_NEAR(parseIndex(serializeIndex(idx)).models[1].aspects[0], 0.45f, 1e-6);
  // A drawing's aspect: a 40 x 10 px black bar on white.
  cv::Mat d(64, 64, CV_8U, cv::Scalar(255));
  d(cv::Rect(5, 20, 40, 10)).setTo(0);
  EXPECT_NEAR(drawingAspect(d), 4.0, 1e-12);
  EXPECT_EQ(drawingAspect(cv::Mat(8, 8, CV_8U, cv::Scalar(255))), 0.0);
}

// The region a drawing encloses and its layout (region_layout.h), on drawings
// whose regions are known.
namespace {
cv::Mat circleDrawing(int size, cv::Point c, int r, double gapDeg = 0) {
  cv::Mat d(size, size, CV_8U, cv::Scalar(255));
  cv::ellipse(d, c, cv::Size(r, r), 0, gapDeg / 2, 360 - gapDeg / 2, cv::Scalar(0), 1, cv::LINE_AA);
  return d;
}
} // namespace

TEST(RegionLayout, AClosedOutlineEnclosesItsDisc) {
  const cv::Mat region = drawingRegion(circleDrawing(256, {128, 128}, 80));
  EXPECT_NEAR(cv::countNonZero(region), M_PI * 80 * 80, 0.04 * M_PI * 80 * 80);
  EXPECT_EQ(region.at<uchar>(128, 128), 255);
  EXPECT_EQ(region.at<uchar>(10, 10), 0);
}

TEST(RegionLayout, GapsBetweenStrokesDoNotLetThePaperIn) {
  // A 6-degree gap (8 px of a radius-80 circle): the region is still the disc.
  const cv::Mat region = drawingRegion(circleDrawing(256, {128, 128}, 80, 6));
  EXPECT_NEAR(cv::countNonZero(region), M_PI * 80 * 80, 0.06 * M_PI * 80 * 80);
  EXPECT_EQ(region.at<uchar>(128, 128), 255);
  // A line encloses nothing: its thickened ink, a small area.
  cv::Mat line(256, 256, CV_8U, cv::Scalar(255));
  cv::line(line, {40, 128}, {216, 128}, cv::Scalar(0), 1, cv::LINE_AA);
  EXPECT_LT(cv::countNonZero(drawingRegion(line)), 176 * 8);
  EXPECT_THROW(drawingRegion(cv::Mat(64, 64, CV_8U, cv::Scalar(255))), Error);
}

TEST(RegionLayout, LayoutsIgnoreScaleAndPositionButNotShape) {
  const LayoutParams p;
  const auto big = drawingLayout(circleDrawing(256, {128, 128}, 100), p);
  const auto smallOffCentre = drawingLayout(circleDrawing(256, {70, 90}, 40), p);
  ASSERT_EQ(big.size(), static_cast<std::size_t>(p.grid * p.grid));
  EXPECT_NEAR(layoutSimilarity(big, big), 1.0, 1e-12);
  EXPECT_GT(layoutSimilarity(big, smallOffCentre), 0.9);
  // A tall thin bar against the disc: little overlap.
  cv::Mat bar(256, 256, CV_8U, cv::Scalar(255));
  cv::rectangle(bar, cv::Rect(118, 20, 20, 216), cv::Scalar(0), 1);
  const auto tall = drawingLayout(bar, p);
  EXPECT_LT(layoutSimilarity(big, tall), 0.35);
  // Ruzicka similarity by hand: sum(min) / sum(max).
  EXPECT_NEAR(layoutSimilarity({10, 0, 5}, {5, 5, 5}), (5.0 + 0 + 5) / (10.0 + 5 + 5), 1e-12);
  EXPECT_EQ(layoutSimilarity({}, {}), 0.0);
  EXPECT_EQ(layoutSimilarity({1, 2}, {1}), 0.0);
}

// The layout term (ViewShapeOptions::layoutWeight): two models whose views
// have the same words, one drawn as a disc, one as a bar; a disc query ranks
// the disc first only with the term, by (1 - w) cos + w layout.
TEST(ViewShape, LayoutTermPrefersViewsThatEncloseTheSameRegion) {
  SketchIndex idx = oneViewIndex(3);
  const cv::Mat disc = circleDrawing(256, {128, 128}, 90);
  cv::Mat bar(256, 256, CV_8U, cv::Scalar(255));
  cv::rectangle(bar, cv::Rect(118, 20, 20, 216), cv::Scalar(0), 1);
  for (int k = 0; k < 3; ++k) {
    IndexModel m;
    m.source.name = k == 0 ? "bar" : k == 1 ? "disc" : "other";
    m.position = k;
    m.views = {k < 2 ? TermCounts{{0, 2.0f}, {1, 1.0f}} : TermCounts{{2, 1.0f}}};
    m.layouts = {drawingLayout(k == 1 ? disc : bar, idx.params.layout)};
    idx.models.push_back(m);
  }
  idx.collectionSize = 3;
  idx.finalize();
  const TermCounts q{{0, 2.0f}, {1, 1.0f}};
  ViewShapeOptions off = queryShape(idx, disc, 0.0, 0.0);
  EXPECT_EQ(retrieve(idx, q, 2, off)[0].model, 0); // a tie: collection order
  const ViewShapeOptions on = queryShape(idx, disc, 0.0, 0.75);
  const auto hits = retrieve(idx, q, 2, on);
  EXPECT_EQ(hits[0].model, 1);
  EXPECT_NEAR(hits[0].layout, 1.0, 1e-12);
  EXPECT_NEAR(hits[0].score, 0.25 * hits[0].galif + 0.75 * hits[0].layout, 1e-9);
  ViewShapeOptions bad = on;
  bad.layoutWeight = 1.5;
  EXPECT_THROW(retrieve(idx, q, 2, bad), Error);
  // Layouts survive the index file; a layout of the wrong size is refused.
  const SketchIndex back = parseIndex(serializeIndex(idx));
  EXPECT_EQ(back.models[1].layouts[0], idx.models[1].layouts[0]);
  SketchIndex wrong = idx;
  wrong.models[1].layouts[0].resize(7);
  EXPECT_THROW(parseIndex(serializeIndex(wrong)), Error);
}

// Upright frames where a data set has none (upright_frame.h), on box figures
// whose up, right and front are known.
namespace {
// A four-legged animal standing on -Z (Z up), its body along X, legs at the corners.
TriMesh boxAnimal() {
  std::vector<TriMesh> parts{boxPrimitive({0, 0, 1.0}, {2.0, 0.8, 0.6})};
  for (const double x : {-0.8, 0.8})
    for (const double y : {-0.3, 0.3}) parts.push_back(boxPrimitive({x, y, 0.35}, {0.15, 0.15, 0.7}));
  parts.push_back(boxPrimitive({1.15, 0, 1.45}, {0.4, 0.4, 0.5})); // the head, up and in front (+X)
  return concatenateMeshes(parts);
}
// A person standing on -Y (Y up), facing -Z: two legs apart, a body, a head, arms down.
TriMesh boxPerson() {
  return concatenateMeshes({boxPrimitive({-0.2, 0.5, 0}, {0.18, 1.0, 0.2}), boxPrimitive({0.2, 0.5, 0}, {0.18, 1.0, 0.2}),
                            boxPrimitive({0, 1.35, 0}, {0.6, 0.7, 0.3}), boxPrimitive({0, 1.9, -0.05}, {0.25, 0.3, 0.3}),
                            boxPrimitive({-0.4, 1.35, 0}, {0.12, 0.65, 0.12}), boxPrimitive({0.4, 1.35, 0}, {0.12, 0.65, 0.12})});
}
} // namespace

TEST(UprightFrame, AnAnimalStandsOnItsLegsWhicheverAxisIsUp) {
  const UprightEstimate e = estimateUprightFrame(boxAnimal());
  EXPECT_EQ(e.rightAxis, 1); // mirrored left-right across Y = 0
  EXPECT_LT(e.mirrorResidual[1], 0.7 * std::min(e.mirrorResidual[0], e.mirrorResidual[2]));
  EXPECT_LT((e.frame.up - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12) << e.frame.up.transpose();
  EXPECT_LT((e.frame.front - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12) << e.frame.front.transpose(); // the head leans forward
  EXPECT_GT(e.upScore, e.runnerUpScore);
  // Turned upside down, the estimate turns with it.
  TriMesh flipped = boxAnimal();
  flipped.V.col(2) *= -1;
  flipped.V.col(1) *= -1; // keep the faces' orientation (a rotation by 180 degrees about X)
  EXPECT_LT((estimateUprightFrame(flipped).frame.up - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
}

TEST(UprightFrame, APersonStandsOnTheFeetNotOnTheBack) {
  const UprightEstimate e = estimateUprightFrame(boxPerson());
  EXPECT_EQ(e.rightAxis, 0);
  EXPECT_LT((e.frame.up - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12) << e.frame.up.transpose();
  EXPECT_THROW(estimateUprightFrame(TriMesh{}), Error);
  UprightParams bad;
  bad.contactSlab = 0;
  EXPECT_THROW(estimateUprightFrame(boxPerson(), bad), Error);
  EXPECT_EQ(axisName(Eigen::Vector3d(0, 0, -1)), "-Z");
  EXPECT_THROW(axisName(Eigen::Vector3d(1, 1, 0).normalized()), Error);
}
