#include "evaluation/sketch_queries.h"

#include <algorithm>
#include <random>

#include <opencv2/core/utility.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/retrieval/line_drawing.h"
#include "evaluation/retrieval_metrics.h"

namespace sb {

cv::Mat sketchLikeQuery(const TriMesh& mesh, const ModelFrame& frame, const IndexParams& params, const SketchQueryStyle& style,
                        std::uint64_t seed, const Curvatures* curvatures, Camera* camera) {
  if (!(style.fillMin > 0) || style.fillMax < style.fillMin || style.fillMax > 1 || style.elevationMaxDeg < style.elevationMinDeg ||
      style.interiorKeep < 0 || style.interiorKeep > 1 || style.offsetJitter < 0)
    throw Error(ErrorCode::InvalidArgument, "sketch-query style out of range");
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  ViewSpec v;
  v.azimuthDeg = 360.0 * U(rng);
  v.elevationDeg = style.elevationMinDeg + (style.elevationMaxDeg - style.elevationMinDeg) * U(rng);
  Eigen::Vector3d c;
  double r = 0;
  boundingSphere(mesh, c, r);
  const int size = params.views.size;
  const Camera cam = cameraForView(v, c, r, size, frame);
  if (camera) *camera = cam;

  LineDrawingParams outline = params.lines;
  outline.silhouette = true, outline.occluding = false, outline.suggestive = false;
  std::vector<Polyline2> lines = visibleLines(mesh, cam, nullptr, outline);
  if (style.interior) {
    LineDrawingParams inner = params.lines;
    inner.silhouette = false, inner.occluding = true;
    inner.suggestive = params.lines.suggestive && curvatures != nullptr;
    for (Polyline2& l : visibleLines(mesh, cam, inner.suggestive ? curvatures : nullptr, inner))
      if (U(rng) < style.interiorKeep) lines.push_back(std::move(l));
  }
  if (lines.empty()) throw Error(ErrorCode::InvalidSketch, "the model shows no line from this camera");
  std::vector<Polyline2> strokes = sketchify(lines, style.noise, rng());
  if (strokes.empty()) strokes = lines;
  // Scale and position as a person's drawing on the canvas: the fit of the
  // views (fill 0.9, centred) moved and scaled.
  const double fill = style.fillMin + (style.fillMax - style.fillMin) * U(rng);
  Fit2 fit = fitDrawing(strokes, size, fill);
  fit.offset += Eigen::Vector2d(2 * U(rng) - 1, 2 * U(rng) - 1) * (style.offsetJitter * size);
  return rasterizeLines(applyFit(strokes, fit), size, params.lines.lineWidth);
}

namespace {

std::vector<int> classCounts(const SketchIndex& index) {
  std::vector<int> counts;
  for (const IndexModel& m : index.models) {
    const int c = m.source.classId;
    if (c < 0) continue;
    if (c >= static_cast<int>(counts.size())) counts.resize(static_cast<std::size_t>(c) + 1, 0);
    ++counts[static_cast<std::size_t>(c)];
  }
  return counts;
}

// Ranks one query and fills the record; own < 0: no model is held out.
void rankQuery(const SketchIndex& index, const cv::Mat& drawing, int own, int classId, const std::vector<int>& counts,
               const ViewShapeOptions& shape, SketchQueryRecord& rec) {
  Timer t;
  const ViewShapeOptions so = queryShape(index, drawing, shape);
  const std::vector<RetrievalHit> hits = retrieve(index, describeDrawing(index, drawing), 0, so);
  rec.ms = t.milliseconds();
  rec.model = own, rec.classId = classId;
  std::vector<char> relevant, held; // every hit; the hits without the own model
  relevant.reserve(hits.size()), held.reserve(hits.size());
  for (std::size_t k = 0; k < hits.size(); ++k) {
    const int c = index.models[static_cast<std::size_t>(hits[k].model)].source.classId;
    const char rel = classId >= 0 && c == classId;
    relevant.push_back(rel);
    if (hits[k].model == own) {
      rec.trueRank = static_cast<int>(k) + 1;
      continue;
    }
    if (rec.topClasses.size() < 5) rec.topClasses.push_back(c);
    held.push_back(rel);
  }
  const auto precisionAt = [](const std::vector<char>& r, std::size_t k) {
    k = std::min(k, r.size());
    return k == 0 ? 0.0 : std::count(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(k), 1) / static_cast<double>(k);
  };
  const int n = classId >= 0 && classId < static_cast<int>(counts.size()) ? counts[static_cast<std::size_t>(classId)] : 0;
  if (n >= 1) {
    const QueryScores s = scoreRanking(relevant, n);
    rec.scored = true;
    rec.nn = s.nn, rec.ft = s.ft, rec.dcg = s.dcg;
    rec.p1 = precisionAt(relevant, 1), rec.p5 = precisionAt(relevant, 5);
  }
  if (n - (own >= 0 ? 1 : 0) >= 1 && !held.empty()) {
    rec.heldScored = true;
    rec.heldP1 = precisionAt(held, 1), rec.heldP5 = precisionAt(held, 5);
  }
}

template <typename Make>
std::vector<SketchQueryRecord> runAll(int models, int perModel, const Make& make) {
  if (perModel < 1) throw Error(ErrorCode::InvalidArgument, "sketch queries: at least one query per model");
  std::vector<SketchQueryRecord> records(static_cast<std::size_t>(models) * static_cast<std::size_t>(perModel));
  std::vector<std::string> errors(static_cast<std::size_t>(models));
  cv::parallel_for_(cv::Range(0, models), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      try {
        make(i, &records[static_cast<std::size_t>(i) * static_cast<std::size_t>(perModel)]);
      } catch (const Error& e) {
        errors[static_cast<std::size_t>(i)] = e.what();
      }
    }
  });
  for (int i = 0; i < models; ++i)
    if (!errors[static_cast<std::size_t>(i)].empty())
      throw Error(ErrorCode::InvalidArgument, "sketch query of model " + std::to_string(i) + ": " + errors[static_cast<std::size_t>(i)]);
  return records;
}

Curvatures curvaturesFor(const TriMesh& mesh, const IndexParams& params, const SketchQueryStyle& style) {
  return style.interior && params.lines.suggestive ? principalCurvatures(mesh) : Curvatures{};
}

} // namespace

std::vector<SketchQueryRecord> runSketchQueries(const SketchIndex& index, const std::vector<TriMesh>& meshes, const SketchQueryOptions& options) {
  if (meshes.size() != index.models.size()) throw Error(ErrorCode::InvalidArgument, "sketch queries: one mesh per index model");
  const std::vector<int> counts = classCounts(index);
  return runAll(static_cast<int>(meshes.size()), options.perModel, [&](int i, SketchQueryRecord* rec) {
    const TriMesh& mesh = meshes[static_cast<std::size_t>(i)];
    const IndexModel& m = index.models[static_cast<std::size_t>(i)];
    const Curvatures curv = curvaturesFor(mesh, index.params, options.style);
    for (int k = 0; k < options.perModel; ++k) {
      const cv::Mat d = sketchLikeQuery(mesh, m.source.frame, index.params, options.style,
                                        options.seed * 1000003ull + static_cast<std::uint64_t>(m.position) * 97ull + static_cast<std::uint64_t>(k),
                                        curv.k1.size() ? &curv : nullptr);
      rankQuery(index, d, i, m.source.classId, counts, options.shape, rec[k]);
    }
  });
}

std::vector<SketchQueryRecord> runForeignSketchQueries(const SketchIndex& index, const std::vector<TriMesh>& meshes,
                                                       const std::vector<ModelFrame>& frames, const std::vector<int>& classIds,
                                                       const SketchQueryOptions& options) {
  if (frames.size() != meshes.size() || classIds.size() != meshes.size())
    throw Error(ErrorCode::InvalidArgument, "sketch queries: one frame and one class per mesh");
  const std::vector<int> counts = classCounts(index);
  return runAll(static_cast<int>(meshes.size()), options.perModel, [&](int i, SketchQueryRecord* rec) {
    const TriMesh& mesh = meshes[static_cast<std::size_t>(i)];
    const Curvatures curv = curvaturesFor(mesh, index.params, options.style);
    for (int k = 0; k < options.perModel; ++k) {
      const cv::Mat d = sketchLikeQuery(mesh, frames[static_cast<std::size_t>(i)], index.params, options.style,
                                        options.seed * 1000003ull + static_cast<std::uint64_t>(i) * 97ull + static_cast<std::uint64_t>(k),
                                        curv.k1.size() ? &curv : nullptr);
      rankQuery(index, d, -1, classIds[static_cast<std::size_t>(i)], counts, options.shape, rec[k]);
    }
  });
}

SketchQuerySummary summarizeSketchQueries(const std::vector<SketchQueryRecord>& records, const std::vector<int>& classes) {
  SketchQuerySummary s;
  std::vector<double> ranks, ms;
  for (const SketchQueryRecord& r : records) {
    if (!classes.empty() && std::find(classes.begin(), classes.end(), r.classId) == classes.end()) continue;
    ++s.queries;
    ms.push_back(r.ms);
    if (r.trueRank > 0) ranks.push_back(r.trueRank), s.trueAt1 += r.trueRank == 1;
    if (r.heldScored) ++s.heldScored, s.heldP1 += r.heldP1, s.heldP5 += r.heldP5;
    if (!r.scored) continue;
    ++s.scored;
    s.p1 += r.p1, s.p5 += r.p5, s.nn += r.nn, s.ft += r.ft, s.dcg += r.dcg;
  }
  if (s.scored > 0) s.p1 /= s.scored, s.p5 /= s.scored, s.nn /= s.scored, s.ft /= s.scored, s.dcg /= s.scored;
  if (s.heldScored > 0) s.heldP1 /= s.heldScored, s.heldP5 /= s.heldScored;
  const auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  if (!ranks.empty()) s.trueAt1 /= static_cast<double>(ranks.size());
  s.medianTrueRank = median(ranks);
  s.medianMs = median(ms);
  return s;
}

} // namespace sb
