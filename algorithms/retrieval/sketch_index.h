#pragma once
// The sketch-retrieval index (thesis 3.3.2.3): per model and view
// (line-drawing views, line_drawing.h) the GALIF bag of words (galif.h), with
// the vocabulary and every parameter that made it; built in parallel with
// progress and cancellation, in shards (`--shard i/n`) that merge into one
// index, saved and reloaded in a versioned binary file.
//
// File layout (little endian): "SBINDEX" NUL, u32 format version, u32 header
// bytes, a JSON header (parameters, data set, shard, models with their class,
// bounding sphere and view count), the vocabulary (words x dim float32), and
// per model and view u32 n followed by n pairs (u32 word, float32 count),
// then u32 m (0 or the layout grid squared) and m layout bytes.
// Every count is checked against the bytes left before it is used.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <nlohmann/json_fwd.hpp>

#include "algorithms/core/camera.h"
#include "algorithms/core/progress.h"
#include "algorithms/core/sketch.h"
#include "algorithms/descriptors/galif.h"
#include "algorithms/retrieval/line_drawing.h"
#include "algorithms/retrieval/region_layout.h"

namespace sb {

// 2: per view the region layout (region_layout.h) after its words.
// 3: with IndexParams::outlineViews, per view the words of its outline
//    drawing after the layout (format 2 files are read as without them).
constexpr int kIndexFormatVersion = 3;

struct IndexParams {
  ViewRing views;
  LineDrawingParams lines;
  GalifParams galif;
  LayoutParams layout;            // the views' region layouts (grid 0: none stored)
  // Beside each view's line drawing (`lines`), the words of its outline alone
  // (the silhouette, no interior lines): a person's sketch is mostly outline,
  // a view's drawing has its interior lines too. A view scores the mean (or
  // the better) of its two drawings' cosines (retrieve, DrawingFusion). Ignored when `lines` already
  // draws the silhouette alone. Chosen on the CGAL set's sketch queries
  // (docs/methods/sketch-retrieval.md).
  bool outlineViews = true;
  int vocabulary = 1000;          // words
  int trainingModels = 24;        // models (spread over the whole collection) whose views train the vocabulary
  int trainingFeatures = 60000;   // at most this many features go into k-means
  std::uint64_t seed = 1;
};
nlohmann::json toJson(const IndexParams& params);
// Whether an index of these parameters stores outline drawings beside its
// views (outlineViews, and the views draw more than the silhouette).
bool storesOutlines(const IndexParams& params);
IndexParams indexParamsFromJson(const nlohmann::json& j);

struct ModelSource {
  std::string name;      // e.g. "m123"
  std::string file;      // mesh path
  std::string className; // "" when unlabelled
  int classId = -1;
  ModelFrame frame;      // the model's up and front: views are taken about its up axis
};

struct IndexModel {
  ModelSource source;
  int position = 0;                 // place in the whole collection (shards merge in this order)
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 1;
  std::vector<TermCounts> views;    // one per view spec of params.views
  // With params.outlineViews: the words of each view's outline drawing (one
  // per view spec; empty otherwise).
  std::vector<TermCounts> outlines;
  // Width / height of each view's fitted drawing (its ink's bounding box);
  // empty for indices written before they were stored.
  std::vector<float> aspects;
  // Each view's region layout (region_layout.h: params.layout.grid^2 bytes;
  // empty for a view without lines or an index without layouts).
  std::vector<std::vector<std::uint8_t>> layouts;
};

struct SketchIndex {
  IndexParams params;
  std::string dataset;              // the spec it was built from
  int collectionSize = 0;           // models in the whole collection
  int shard = 0, shards = 1;        // a merged index is shard 0 of 1
  Eigen::MatrixXf vocabulary;       // words x galifDimension
  std::vector<IndexModel> models;

  // Derived by finalize() (called by build, load and merge): idf over all
  // views (both drawings of each where outlines are stored), and the views'
  // unit tf-idf vectors as rows (model-major); outlineWeights the same for
  // the outline drawings (0 rows when there are none).
  Eigen::VectorXf idf;
  Eigen::SparseMatrix<float, Eigen::RowMajor> weights;
  Eigen::SparseMatrix<float, Eigen::RowMajor> outlineWeights;
  void finalize();
  int viewCount() const { return static_cast<int>(viewSpecs(params.views).size()); }
};

// Parses "i/n" (0 <= i < n); throws sb::Error naming the text.
std::pair<int, int> parseShard(const std::string& text);
// The models [begin, end) of shard i of n of a collection of `count`.
std::pair<int, int> shardRange(int count, int shard, int shards);

using MeshLoader = std::function<TriMesh(const ModelSource&)>;

// Trains the vocabulary on params.trainingModels models spread evenly over
// the whole collection (the same for every shard, so shards agree).
Eigen::MatrixXf trainIndexVocabulary(const std::vector<ModelSource>& collection, const MeshLoader& load,
                                     const IndexParams& params, const ProgressFn& progress = {});

// Builds shard `shard` of `shards` (0 of 1: everything). The vocabulary is
// trained (trainIndexVocabulary) unless given. Models are described in
// parallel (OpenCV's thread pool); the loader is called under a lock.
// Throws sb::Error naming the model that failed, or Cancelled.
SketchIndex buildIndex(const std::vector<ModelSource>& collection, const MeshLoader& load, const IndexParams& params,
                       const std::string& dataset, int shard = 0, int shards = 1, const ProgressFn& progress = {},
                       const Eigen::MatrixXf* vocabulary = nullptr);

// The bag of words of one model's views (what buildIndex stores per model).
// The views are taken in source.frame.
IndexModel describeModel(const TriMesh& mesh, const ModelSource& source, const IndexParams& params, const Eigen::MatrixXf& vocabulary);

// Merges shards of one build (same parameters, data set, vocabulary and shard
// count; each shard once). Throws sb::Error saying what differs or is missing.
SketchIndex mergeIndices(const std::vector<SketchIndex>& shards);

// Atomic save; load refuses foreign files, newer or older formats and
// truncated or inconsistent data with a clear message (sb::Error FileFormat).
void saveIndex(const SketchIndex& index, const std::string& path);
SketchIndex loadIndex(const std::string& path);
std::string serializeIndex(const SketchIndex& index);
SketchIndex parseIndex(const std::string& bytes, const std::string& what = "index");

struct RetrievalHit {
  int model = 0;      // into index.models
  int view = 0;       // best view
  double score = 0;   // the best view's score: the cosine of eq 3.5, with the shape terms (ViewShapeOptions)
  double galif = 0;   // that view's GALIF cosine alone
  double layout = -1; // and its region-layout similarity (-1: not used)
  bool outline = false; // the GALIF cosine is that of the view's outline drawing (IndexParams::outlineViews)
};

// Term counts of a query drawing (size x size, as rasterizeLines makes).
TermCounts describeDrawing(const SketchIndex& index, const cv::Mat& drawing);
// The query drawing of a sketch's strokes (fitted like the views).
cv::Mat sketchDrawing(const Sketch& sketch, const IndexParams& params);
// A synthetic sketch query of a model: a random ring view turned by
// up to noise.viewJitterDeg in azimuth and elevation, its visible lines
// sketchified (line_drawing.h) and fitted like the views. Seeded; the camera
// it looked from is returned through `camera` when asked.
cv::Mat syntheticSketchQuery(const TriMesh& mesh, const IndexParams& params, const SketchNoise& noise, std::uint64_t seed,
                             Camera* camera = nullptr, const ModelFrame& frame = {});
// Width / height of a drawing's ink (0 for a blank drawing).
double drawingAspect(const cv::Mat& drawing);

// How a view with both drawings (IndexParams::outlineViews) scores a query.
enum class DrawingFusion {
  Better, // the better of its two GALIF cosines
  Mean    // their mean
};

// The bag of words forgets where the lines are: an edge-on turbine blade (one
// tall thin rectangle) shares its long vertical strokes with a standing
// person. Two terms put the drawing's shape back:
//  - the region layout (region_layout.h): a view's score becomes
//    (1 - wl) cos + wl layoutSimilarity(query, view), wl = layoutWeight;
//  - the aspect: with a query aspect (> 0) and a weight wa, the score is
//    scaled by exp(-wa |ln(aspect_query / aspect_view)|).
// wl = wa = 0 (or an index without layouts and aspects): plain GALIF (eq 3.5).
// The defaults are chosen on the CGAL set's sketch queries and reported on
// the PSB subset (bench retrieval's sketch_queries table; docs/methods/sketch-retrieval.md).
struct ViewShapeOptions {
  double queryAspect = 0;
  double aspectWeight = 0;
  std::vector<std::uint8_t> queryLayout;
  double layoutWeight = 0.75;
  DrawingFusion fusion = DrawingFusion::Mean;
  // People draw a character from near eye level: a view of a camera circle
  // steeper than eyeLevelDeg (the rings at +-45 degrees) has its score scaled
  // by steepViewWeight (1: every view alike, eq 3.5's best view).
  double steepViewWeight = 1.0;
  double eyeLevelDeg = 30;
};
// `weights` (every field but the query's) with the query's aspect and layout
// for `index` (its layout parameters) filled in.
ViewShapeOptions queryShape(const SketchIndex& index, const cv::Mat& drawing, const ViewShapeOptions& weights);
// The same with the default options but the two weights.
ViewShapeOptions queryShape(const SketchIndex& index, const cv::Mat& drawing, double aspectWeight = ViewShapeOptions{}.aspectWeight,
                            double layoutWeight = ViewShapeOptions{}.layoutWeight);

// Models ranked by their best view's similarity (ties by position); topK <= 0: all.
std::vector<RetrievalHit> retrieve(const SketchIndex& index, const TermCounts& query, int topK = 10,
                                   const ViewShapeOptions& options = {});
// The camera of a model's view (the retrieved view fixes the camera of the
// template workflow, thesis 3.3.2.2).
Camera viewCamera(const SketchIndex& index, int model, int view);

} // namespace sb
