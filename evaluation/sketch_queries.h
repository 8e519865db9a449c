#pragma once
// Sketch-like retrieval queries and their measures (EVALUATION.md
// "Sketch queries"). Where no human sketches of a collection exist, a query is
// made from a model the way a person draws it: seen from a random camera
// between the indexed views (any azimuth, near eye level), its outline (the
// silhouette) or its outline plus part of its interior lines, broken into
// strokes, wobbled and over-sketched (sketchify, line_drawing.h), and placed
// with a jittered scale and position before the drawing is fitted like a
// user's sketch.
//
// Each query is ranked against an index that holds its own model. Measured per
// query: the rank of that model (the "own silhouette" rank), and, with the
// model itself held out, the class measures a user meets when their character
// is not in the index: precision at 1 and at 5, NN, first tier, DCG
// (retrieval_metrics.h). Queries of meshes outside the index (MakeHuman bodies
// against the CGAL index) give the class of their first hits only.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "algorithms/contours/curvature.h"
#include "algorithms/retrieval/sketch_index.h"

namespace sb {

struct SketchQueryStyle {
  bool interior = false;           // false: the outline alone; true: the outline and part of the interior lines
  double interiorKeep = 0.5;       // with `interior`: each interior line is drawn with this probability
  double elevationMinDeg = -20;    // the camera's elevation, uniform in [min, max] (people draw near eye level)
  double elevationMaxDeg = 30;
  double fillMin = 0.7, fillMax = 0.95; // the drawing's extent over the canvas (the views fill 0.9)
  double offsetJitter = 0.04;      // and its centre moved by up to this fraction of the canvas
  SketchNoise noise = defaultNoise();
  static SketchNoise defaultNoise() {
    SketchNoise n;
    n.jitter = 1.5, n.breakProbability = 0.02, n.overStroke = 0.3;
    return n;
  }
};

// One sketch-like query drawing (params.views.size square, as sketchDrawing
// makes) of `mesh` in `frame`, seeded. `curvatures` (of mesh) are needed for
// interior suggestive contours when params.lines.suggestive; nullptr skips
// them. The camera it looked from is returned through `camera` when asked.
// Throws sb::Error (InvalidSketch) when the view shows no line.
cv::Mat sketchLikeQuery(const TriMesh& mesh, const ModelFrame& frame, const IndexParams& params, const SketchQueryStyle& style,
                        std::uint64_t seed, const Curvatures* curvatures = nullptr, Camera* camera = nullptr);

struct SketchQueryRecord {
  int model = 0;                // into index.models (-1 for a mesh outside the index)
  int classId = -1;             // the query's class (-1: unlabelled)
  int trueRank = 0;             // 1-based rank of its own model (0 outside the index)
  std::vector<int> topClasses;  // class ids of the first hits, own model held out (up to 5)
  // The sketch protocol (Eitz et al. 2012; EVALUATION.md): every index model
  // is a target, the query's own model included (a sketch is not a model).
  double p1 = 0, p5 = 0, nn = 0, ft = 0, dcg = 0;
  // Its own model held out: the class measures a user meets whose character
  // is not in the index (0 where the class has no other member).
  double heldP1 = 0, heldP5 = 0;
  bool scored = false;          // the class measures are defined (its class is in the index)
  bool heldScored = false;      // the held-out ones are (its class has another member)
  double ms = 0;                // descriptor + ranking
};

struct SketchQueryOptions {
  SketchQueryStyle style;
  int perModel = 2;             // queries per model
  std::uint64_t seed = 24;
  ViewShapeOptions shape;       // its weights (the query's aspect and layout are measured per query)
};

// Queries of every index model (meshes[i] is index.models[i]'s mesh, in its
// source frame), in parallel. Throws sb::Error naming a mesh that gives no query.
std::vector<SketchQueryRecord> runSketchQueries(const SketchIndex& index, const std::vector<TriMesh>& meshes, const SketchQueryOptions& options);
// Queries of meshes outside the index; classIds are the caller's labels, kept in the records.
std::vector<SketchQueryRecord> runForeignSketchQueries(const SketchIndex& index, const std::vector<TriMesh>& meshes,
                                                       const std::vector<ModelFrame>& frames, const std::vector<int>& classIds,
                                                       const SketchQueryOptions& options);

struct SketchQuerySummary {
  int queries = 0, scored = 0;
  double p1 = 0, p5 = 0, nn = 0, ft = 0, dcg = 0; // means over the scored queries
  double heldP1 = 0, heldP5 = 0; int heldScored = 0;
  double trueAt1 = 0;           // fraction of queries whose own model ranks first
  double medianTrueRank = 0;
  double medianMs = 0;
};
// Over the records whose class is in `classes` (empty: all).
SketchQuerySummary summarizeSketchQueries(const std::vector<SketchQueryRecord>& records, const std::vector<int>& classes = {});

} // namespace sb
