// Sketch-like queries and their measures (evaluation/sketch_queries.h) on a
// collection whose answers are known: two spheres and two standing posts.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/primitives/primitives.h"
#include "evaluation/sketch_queries.h"
#include "tests/test_util.h"

using namespace sb;

namespace {

IndexParams smallParams() {
  IndexParams p;
  p.views.elevationsDeg = {-15, 15};
  p.views.azimuths = 8;
  p.views.size = p.galif.size = 128;
  p.galif.samples = 16;
  p.lines.suggestive = false;
  p.vocabulary = 40;
  p.trainingFeatures = 8000;
  return p;
}

struct Collection {
  std::vector<TriMesh> meshes;
  std::vector<ModelSource> sources;
  SketchIndex index;
};

// Two classes: round (two spheres) and long (two posts standing along Y, seen tall from every camera near eye level).
const Collection& collection() {
  static const Collection c = [] {
    Collection k;
    k.meshes = {test::uvSphere(1.0, 16, 24), test::uvSphere(0.8, 12, 18), boxPrimitive({0, 0, 0}, {0.6, 2.5, 0.6}),
                boxPrimitive({0, 0, 0}, {0.4, 3.0, 0.4})};
    const char* cls[] = {"round", "round", "long", "long"};
    for (int i = 0; i < 4; ++i) k.sources.push_back({"m" + std::to_string(i), "", cls[i], i < 2 ? 0 : 1, {}});
    k.index = buildIndex(k.sources, [&](const ModelSource& s) { return k.meshes[static_cast<std::size_t>(&s - k.sources.data())]; }, smallParams(),
                         "test");
    return k;
  }();
  return c;
}

} // namespace

TEST(SketchQueries, QueriesAreSeededFittedDrawingsOfTheModel) {
  const Collection& c = collection();
  SketchQueryStyle style;
  Camera cam1, cam2;
  const cv::Mat a = sketchLikeQuery(c.meshes[3], ModelFrame{}, c.index.params, style, 7, nullptr, &cam1);
  const cv::Mat b = sketchLikeQuery(c.meshes[3], ModelFrame{}, c.index.params, style, 7, nullptr, &cam2);
  ASSERT_EQ(a.rows, 128);
  EXPECT_EQ(cv::countNonZero(a != b), 0); // the same seed, the same query
  EXPECT_LT((cam1.position - cam2.position).norm(), 1e-12);
  // The post stands: its query is taller than wide.
  EXPECT_GT(1.0 / drawingAspect(a), 2.0);
  // The camera is near eye level (elevation within the style's range).
  const Eigen::Vector3d dir = (cam1.position - cam1.focalPoint).normalized();
  EXPECT_LE(std::asin(dir.y()) * 180 / M_PI, style.elevationMaxDeg + 1e-9);
  EXPECT_GE(std::asin(dir.y()) * 180 / M_PI, style.elevationMinDeg - 1e-9);
  SketchQueryStyle bad;
  bad.fillMax = 2;
  EXPECT_THROW(sketchLikeQuery(c.meshes[0], ModelFrame{}, c.index.params, bad, 1), Error);
}

TEST(SketchQueries, OwnModelsAndClassesAreFoundAndMeasured) {
  const Collection& c = collection();
  SketchQueryOptions o;
  o.perModel = 3;
  const auto rec = runSketchQueries(c.index, c.meshes, o);
  ASSERT_EQ(rec.size(), 12u);
  for (const auto& r : rec) {
    EXPECT_GE(r.trueRank, 1);
    EXPECT_LE(r.trueRank, 4);
    EXPECT_TRUE(r.scored);
    EXPECT_TRUE(r.heldScored);
    EXPECT_EQ(r.topClasses.size(), 3u); // four models, its own held out
    EXPECT_GE(r.p1, 0.0);
    EXPECT_LE(r.p5, 1.0);
  }
  const SketchQuerySummary s = summarizeSketchQueries(rec);
  EXPECT_EQ(s.queries, 12);
  // Round against standing long is easy: the class comes first for every query.
  EXPECT_GE(s.p1, 0.99);
  EXPECT_GE(s.heldP1, 0.99);
  // P@5 over a list of four, two of them relevant: exactly 2/4 with the own model counted.
  EXPECT_NEAR(s.p5, 0.5, 1e-12);
  EXPECT_EQ(summarizeSketchQueries(rec, {1}).queries, 6);
  EXPECT_EQ(summarizeSketchQueries(rec, {5}).queries, 0);
  // Foreign queries: a sphere outside the index is round.
  const auto fr = runForeignSketchQueries(c.index, {test::uvSphere(2.0, 12, 18)}, {ModelFrame{}}, {0}, o);
  ASSERT_EQ(fr.size(), 3u);
  for (const auto& r : fr) {
    EXPECT_EQ(r.trueRank, 0);
    EXPECT_EQ(r.topClasses.front(), 0);
  }
  EXPECT_THROW(runSketchQueries(c.index, {c.meshes[0]}, o), Error);
}
