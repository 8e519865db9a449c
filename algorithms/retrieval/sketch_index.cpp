// The sketch-retrieval index: build (parallel, sharded), merge, save/load, query.
#include "algorithms/retrieval/sketch_index.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <numeric>
#include <random>

#include <opencv2/core.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/json_util.h"
#include "algorithms/retrieval/parallel_chunks.h"

namespace sb {

using nlohmann::json;

json toJson(const IndexParams& p) {
  const auto& s = p.lines.suggestiveParams;
  return {{"views", {{"elevations_deg", p.views.elevationsDeg}, {"azimuths", p.views.azimuths}, {"size", p.views.size}}},
          {"lines",
           {{"silhouette", p.lines.silhouette},
            {"occluding", p.lines.occluding},
            {"suggestive", p.lines.suggestive},
            {"depth_tolerance", p.lines.depthTolerance},
            {"fill", p.lines.fill},
            {"line_width", p.lines.lineWidth},
            {"suggestive_threshold", s.threshold},
            {"suggestive_feature_size", s.featureSizeFraction},
            {"suggestive_min_ndotv", s.minNdotV},
            {"suggestive_min_points", s.minPoints}}},
          {"galif",
           {{"orientations", p.galif.orientations},
            {"tiles", p.galif.tiles},
            {"peak_frequency", p.galif.peakFrequency},
            {"sigma_x", p.galif.sigmaX},
            {"sigma_y", p.galif.sigmaY},
            {"feature_size", p.galif.featureSize},
            {"samples", p.galif.samples},
            {"min_ink", p.galif.minInk},
            {"size", p.galif.size}}},
          {"layout",
           {{"grid", p.layout.grid},
            {"blur_cells", p.layout.blurCells},
            {"gap_min", p.layout.gapMin},
            {"gap_max", p.layout.gapMax},
            {"min_fill", p.layout.minFill},
            {"ink_threshold", p.layout.inkThreshold}}},
          {"outline_views", p.outlineViews},
          {"vocabulary", p.vocabulary},
          {"training_models", p.trainingModels},
          {"training_features", p.trainingFeatures},
          {"seed", p.seed}};
}

IndexParams indexParamsFromJson(const json& j) {
  try {
    IndexParams p;
    const json& v = j.at("views");
    p.views.elevationsDeg = v.at("elevations_deg").get<std::vector<double>>();
    p.views.azimuths = v.at("azimuths").get<int>();
    p.views.size = v.at("size").get<int>();
    const json& l = j.at("lines");
    p.lines.silhouette = l.at("silhouette").get<bool>();
    p.lines.occluding = l.at("occluding").get<bool>();
    p.lines.suggestive = l.at("suggestive").get<bool>();
    p.lines.depthTolerance = l.at("depth_tolerance").get<double>();
    p.lines.fill = l.at("fill").get<double>();
    p.lines.lineWidth = l.at("line_width").get<int>();
    p.lines.suggestiveParams.threshold = l.at("suggestive_threshold").get<double>();
    p.lines.suggestiveParams.featureSizeFraction = l.at("suggestive_feature_size").get<double>();
    p.lines.suggestiveParams.minNdotV = l.at("suggestive_min_ndotv").get<double>();
    p.lines.suggestiveParams.minPoints = l.at("suggestive_min_points").get<int>();
    const json& g = j.at("galif");
    p.galif.orientations = g.at("orientations").get<int>();
    p.galif.tiles = g.at("tiles").get<int>();
    p.galif.peakFrequency = g.at("peak_frequency").get<double>();
    p.galif.sigmaX = g.at("sigma_x").get<double>();
    p.galif.sigmaY = g.at("sigma_y").get<double>();
    p.galif.featureSize = g.at("feature_size").get<double>();
    p.galif.samples = g.at("samples").get<int>();
    p.galif.minInk = g.at("min_ink").get<double>();
    p.galif.size = g.at("size").get<int>();
    if (j.contains("layout")) {
      const json& y = j.at("layout");
      p.layout.grid = y.at("grid").get<int>();
      p.layout.blurCells = y.at("blur_cells").get<double>();
      p.layout.gapMin = y.at("gap_min").get<int>();
      p.layout.gapMax = y.at("gap_max").get<int>();
      p.layout.minFill = y.at("min_fill").get<double>();
      p.layout.inkThreshold = y.at("ink_threshold").get<double>();
    } else {
      p.layout.grid = 0; // parameters written before layouts existed
    }
    if (p.layout.grid < 0 || p.layout.grid > 256 || !(p.layout.blurCells >= 0) || p.layout.gapMin < 1 || p.layout.gapMax < p.layout.gapMin)
      throw Error(ErrorCode::FileFormat, "index layout parameters out of range");
    p.outlineViews = j.value("outline_views", false); // absent before format 3
    p.vocabulary = j.at("vocabulary").get<int>();
    p.trainingModels = j.at("training_models").get<int>();
    p.trainingFeatures = j.at("training_features").get<int>();
    p.seed = j.at("seed").get<std::uint64_t>();
    if (p.views.size != p.galif.size || p.views.size < 8 || p.views.size > 4096 || p.views.azimuths < 1 || p.views.azimuths > 360 ||
        p.views.elevationsDeg.empty() || p.views.elevationsDeg.size() > 64 || p.vocabulary < 1 || p.vocabulary > 1000000 ||
        p.galif.orientations < 1 || p.galif.orientations > 64 || p.galif.tiles < 1 || p.galif.tiles > 64)
      throw Error(ErrorCode::FileFormat, "index parameters out of range");
    return p;
  } catch (const json::exception& e) {
    throw Error(ErrorCode::FileFormat, std::string("index parameters are incomplete: ") + e.what());
  }
}

bool storesOutlines(const IndexParams& p) { return p.outlineViews && p.lines.silhouette && (p.lines.occluding || p.lines.suggestive); }

std::pair<int, int> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  int i = -1, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t a = 0, b = 0;
    i = std::stoi(text.substr(0, slash), &a);
    n = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw Error(ErrorCode::InvalidArgument, "shard '" + text + "' must be i/n, e.g. 0/4");
  }
  if (n < 1 || i < 0 || i >= n) throw Error(ErrorCode::InvalidArgument, "shard '" + text + "' needs 0 <= i < n");
  return {i, n};
}

std::pair<int, int> shardRange(int count, int shard, int shards) {
  const long long c = count;
  return {static_cast<int>(c * shard / shards), static_cast<int>(c * (shard + 1) / shards)};
}

namespace {

struct ModelViews {
  Eigen::Vector3d center;
  double radius = 1;
  std::vector<cv::Mat> drawings;
  std::vector<cv::Mat> outlines; // with storesOutlines(params): each view's silhouette alone
};

// The view's lines fitted and drawn like a sketch (blank when there are none).
cv::Mat drawFitted(const std::vector<Polyline2>& lines, const IndexParams& params) {
  if (lines.empty()) return cv::Mat(params.views.size, params.views.size, CV_8U, cv::Scalar(255));
  return rasterizeLines(applyFit(lines, fitDrawing(lines, params.views.size, params.lines.fill)), params.views.size, params.lines.lineWidth);
}

ModelViews renderViews(const TriMesh& mesh, const IndexParams& params, const ModelFrame& frame) {
  ModelViews out;
  boundingSphere(mesh, out.center, out.radius);
  Curvatures curv;
  const bool suggestive = params.lines.suggestive;
  if (suggestive) curv = principalCurvatures(mesh);
  LineDrawingParams outline = params.lines;
  outline.occluding = outline.suggestive = false;
  const bool outlines = storesOutlines(params);
  for (const ViewSpec& v : viewSpecs(params.views)) {
    const Camera cam = cameraForView(v, out.center, out.radius, params.views.size, frame);
    out.drawings.push_back(drawFitted(visibleLines(mesh, cam, suggestive ? &curv : nullptr, params.lines), params));
    if (outlines) out.outlines.push_back(drawFitted(visibleLines(mesh, cam, nullptr, outline), params));
  }
  return out;
}

void checkBuildParams(const IndexParams& p) {
  if (p.views.size != p.galif.size)
    throw Error(ErrorCode::InvalidArgument, "the view size (" + std::to_string(p.views.size) + ") must equal the GALIF image size (" +
                                                std::to_string(p.galif.size) + ")");
  if (p.vocabulary < 1 || p.trainingModels < 1 || p.trainingFeatures < p.vocabulary)
    throw Error(ErrorCode::InvalidArgument, "the vocabulary needs >= 1 word, >= 1 training model and at least as many training features as words");
}


} // namespace

Eigen::MatrixXf trainIndexVocabulary(const std::vector<ModelSource>& collection, const MeshLoader& load, const IndexParams& params,
                                     const ProgressFn& progress) {
  checkBuildParams(params);
  if (collection.empty()) throw Error(ErrorCode::InvalidArgument, "cannot train a vocabulary on an empty collection");
  const int N = static_cast<int>(collection.size()), T = std::min(N, params.trainingModels);
  std::vector<int> chosen(static_cast<std::size_t>(T));
  for (int i = 0; i < T; ++i) chosen[static_cast<std::size_t>(i)] = T == 1 ? 0 : static_cast<int>((static_cast<long long>(N - 1) * i) / (T - 1));
  std::vector<Eigen::MatrixXf> feats(static_cast<std::size_t>(T));
  std::mutex loadLock;
  parallelChunks(0, T, [&](int i) {
    const ModelSource& src = collection[static_cast<std::size_t>(chosen[static_cast<std::size_t>(i)])];
    TriMesh mesh;
    {
      std::lock_guard<std::mutex> lock(loadLock);
      mesh = load(src);
    }
    try {
      const ModelViews mv = renderViews(mesh, params, src.frame);
      std::vector<Eigen::MatrixXf> parts;
      Eigen::Index rows = 0;
      for (const auto* set : {&mv.drawings, &mv.outlines}) // the vocabulary knows the words of both drawings
        for (const cv::Mat& d : *set) parts.push_back(galifFeatures(d, params.galif)), rows += parts.back().rows();
      Eigen::MatrixXf all(rows, galifDimension(params.galif));
      Eigen::Index r = 0;
      for (const auto& p : parts) all.middleRows(r, p.rows()) = p, r += p.rows();
      feats[static_cast<std::size_t>(i)] = std::move(all);
    } catch (const Error& e) {
      throw Error(e.code(), src.file + ": " + e.what());
    }
  }, progress, 0.0, 0.8, "vocabulary: describing training models");
  Eigen::Index total = 0;
  for (const auto& f : feats) total += f.rows();
  std::vector<std::pair<int, int>> ids;
  ids.reserve(static_cast<std::size_t>(total));
  for (int m = 0; m < T; ++m)
    for (int r = 0; r < feats[static_cast<std::size_t>(m)].rows(); ++r) ids.emplace_back(m, r);
  std::mt19937_64 rng(params.seed);
  std::shuffle(ids.begin(), ids.end(), rng);
  if (ids.size() > static_cast<std::size_t>(params.trainingFeatures)) ids.resize(static_cast<std::size_t>(params.trainingFeatures));
  Eigen::MatrixXf sample(static_cast<Eigen::Index>(ids.size()), galifDimension(params.galif));
  for (std::size_t k = 0; k < ids.size(); ++k) sample.row(static_cast<Eigen::Index>(k)) = feats[static_cast<std::size_t>(ids[k].first)].row(ids[k].second);
  reportProgress(progress, 0.85, "vocabulary: k-means of " + std::to_string(sample.rows()) + " features into " + std::to_string(params.vocabulary) + " words");
  return trainVocabulary(sample, params.vocabulary, params.seed);
}

IndexModel describeModel(const TriMesh& mesh, const ModelSource& source, const IndexParams& params, const Eigen::MatrixXf& vocabulary) {
  IndexModel m;
  m.source = source;
  const ModelViews mv = renderViews(mesh, params, source.frame);
  m.center = mv.center, m.radius = mv.radius;
  for (const cv::Mat& d : mv.drawings) {
    m.views.push_back(quantizeFeatures(galifFeatures(d, params.galif), vocabulary));
    m.aspects.push_back(static_cast<float>(drawingAspect(d)));
    const bool blank = cv::countNonZero(d < params.layout.inkThreshold) == 0;
    m.layouts.push_back(params.layout.grid > 0 && !blank ? drawingLayout(d, params.layout) : std::vector<std::uint8_t>{});
  }
  for (const cv::Mat& d : mv.outlines) m.outlines.push_back(quantizeFeatures(galifFeatures(d, params.galif), vocabulary));
  return m;
}

SketchIndex buildIndex(const std::vector<ModelSource>& collection, const MeshLoader& load, const IndexParams& params,
                       const std::string& dataset, int shard, int shards, const ProgressFn& progress, const Eigen::MatrixXf* vocabulary) {
  checkBuildParams(params);
  if (shards < 1 || shard < 0 || shard >= shards) throw Error(ErrorCode::InvalidArgument, "shard must satisfy 0 <= i < n");
  SketchIndex idx;
  idx.params = params, idx.dataset = dataset, idx.shard = shard, idx.shards = shards;
  idx.collectionSize = static_cast<int>(collection.size());
  if (vocabulary) {
    if (vocabulary->rows() != params.vocabulary || vocabulary->cols() != galifDimension(params.galif))
      throw Error(ErrorCode::InvalidArgument, "the given vocabulary does not match the parameters (words x GALIF dimension)");
    idx.vocabulary = *vocabulary;
  } else {
    idx.vocabulary = trainIndexVocabulary(collection, load, params, [&](double f, const std::string& m) {
      return !progress || progress(0.3 * f, m);
    });
  }
  const std::pair<int, int> range = shardRange(static_cast<int>(collection.size()), shard, shards);
  const int b = range.first, e = range.second; // plain ints: C++17 lambdas cannot capture structured bindings (clang)
  idx.models.resize(static_cast<std::size_t>(e - b));
  std::mutex loadLock;
  parallelChunks(b, e, [&](int i) {
    const ModelSource& src = collection[static_cast<std::size_t>(i)];
    TriMesh mesh;
    {
      std::lock_guard<std::mutex> lock(loadLock);
      mesh = load(src);
    }
    try {
      IndexModel m = describeModel(mesh, src, params, idx.vocabulary);
      m.position = i;
      idx.models[static_cast<std::size_t>(i - b)] = std::move(m);
    } catch (const Error& err) {
      throw Error(err.code(), src.file + ": " + err.what());
    }
  }, progress, vocabulary ? 0.0 : 0.3, 1.0, "index: describing models");
  idx.finalize();
  return idx;
}

namespace {
// Unit tf-idf rows of `docs`.
Eigen::SparseMatrix<float, Eigen::RowMajor> unitTfidfRows(const std::vector<const TermCounts*>& docs, const Eigen::VectorXf& idf, int words) {
  std::vector<Eigen::Triplet<float>> trips;
  int row = 0;
  for (const TermCounts* d : docs) {
    const Eigen::VectorXf w = tfidf(*d, idf);
    const float n = w.norm();
    if (n > 0)
      for (const auto& wc : *d)
        if (w[static_cast<Eigen::Index>(wc.first)] != 0.0f) trips.emplace_back(row, static_cast<int>(wc.first), w[static_cast<Eigen::Index>(wc.first)] / n);
    ++row;
  }
  Eigen::SparseMatrix<float, Eigen::RowMajor> out(row, words);
  out.setFromTriplets(trips.begin(), trips.end());
  return out;
}
} // namespace

void SketchIndex::finalize() {
  const int words = static_cast<int>(vocabulary.rows());
  std::vector<const TermCounts*> docs, outlineDocs;
  for (const auto& m : models) {
    for (const auto& v : m.views) docs.push_back(&v);
    for (const auto& v : m.outlines) outlineDocs.push_back(&v);
  }
  std::vector<const TermCounts*> all = docs;
  all.insert(all.end(), outlineDocs.begin(), outlineDocs.end());
  idf = inverseDocumentFrequency(all, words);
  weights = unitTfidfRows(docs, idf, words);
  outlineWeights = unitTfidfRows(outlineDocs, idf, words);
}

SketchIndex mergeIndices(const std::vector<SketchIndex>& parts) {
  if (parts.empty()) throw Error(ErrorCode::InvalidArgument, "nothing to merge");
  const SketchIndex& first = parts.front();
  const std::string p0 = toJson(first.params).dump();
  std::vector<int> seen(static_cast<std::size_t>(first.shards), 0);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const SketchIndex& s = parts[k];
    const std::string which = "index " + std::to_string(k + 1) + " (shard " + std::to_string(s.shard) + "/" + std::to_string(s.shards) + ")";
    if (toJson(s.params).dump() != p0) throw Error(ErrorCode::InvalidArgument, which + " was built with other parameters than the first");
    if (s.dataset != first.dataset) throw Error(ErrorCode::InvalidArgument, which + " is of data set '" + s.dataset + "', the first of '" + first.dataset + "'");
    if (s.shards != first.shards || s.collectionSize != first.collectionSize)
      throw Error(ErrorCode::InvalidArgument, which + " splits a collection of " + std::to_string(s.collectionSize) + " into " + std::to_string(s.shards) +
                                                  " shards, the first " + std::to_string(first.collectionSize) + " into " + std::to_string(first.shards));
    if (s.vocabulary.rows() != first.vocabulary.rows() || s.vocabulary.cols() != first.vocabulary.cols() || s.vocabulary != first.vocabulary)
      throw Error(ErrorCode::InvalidArgument, which + " has another vocabulary: build the shards with the same parameters (or --vocabulary-from)");
    if (++seen[static_cast<std::size_t>(s.shard)] > 1) throw Error(ErrorCode::InvalidArgument, which + ": shard given twice");
  }
  std::string missing;
  for (int i = 0; i < first.shards; ++i)
    if (!seen[static_cast<std::size_t>(i)]) missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(first.shards);
  if (!missing.empty()) throw Error(ErrorCode::InvalidArgument, "shards missing from the merge: " + missing);
  SketchIndex out;
  out.params = first.params, out.dataset = first.dataset, out.collectionSize = first.collectionSize;
  out.vocabulary = first.vocabulary;
  for (const auto& s : parts) out.models.insert(out.models.end(), s.models.begin(), s.models.end());
  std::stable_sort(out.models.begin(), out.models.end(), [](const IndexModel& a, const IndexModel& b) { return a.position < b.position; });
  out.finalize();
  return out;
}

namespace {
constexpr char kMagic[8] = {'S', 'B', 'I', 'N', 'D', 'E', 'X', '\0'};

template <typename T> void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

void putTerms(std::string& out, const TermCounts& terms) {
  put<std::uint32_t>(out, static_cast<std::uint32_t>(terms.size()));
  for (const auto& [w, c] : terms) put<std::uint32_t>(out, w), put<float>(out, c);
}

struct Reader {
  const std::string& bytes;
  std::size_t at = 0;
  std::string what;
  void need(std::size_t n, const char* field) const {
    if (n > bytes.size() - at) throw Error(ErrorCode::FileFormat, what + " is truncated (reading " + field + " at byte " + std::to_string(at) + ")");
  }
  template <typename T> T get(const char* field) {
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
};
} // namespace

std::string serializeIndex(const SketchIndex& idx) {
  json models = json::array();
  for (const auto& m : idx.models)
    models.push_back({{"name", m.source.name},
                      {"file", m.source.file},
                      {"class", m.source.className},
                      {"class_id", m.source.classId},
                      {"position", m.position},
                      {"center", toJson(m.center)},
                      {"radius", m.radius},
                      {"up", toJson(m.source.frame.up)},
                      {"front", toJson(m.source.frame.front)},
                      {"aspects", m.aspects}, // [] when unknown
                      {"views", m.views.size()}});
  const json header = {{"format", "sketchbench-index"},
                       {"format_version", kIndexFormatVersion},
                       {"params", toJson(idx.params)},
                       {"dataset", idx.dataset},
                       {"collection_size", idx.collectionSize},
                       {"shard", idx.shard},
                       {"shards", idx.shards},
                       {"words", idx.vocabulary.rows()},
                       {"dimension", idx.vocabulary.cols()},
                       {"models", models}};
  const std::string h = header.dump();
  std::string out(kMagic, sizeof(kMagic));
  put<std::uint32_t>(out, kIndexFormatVersion);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(h.size()));
  out += h;
  for (Eigen::Index r = 0; r < idx.vocabulary.rows(); ++r)
    for (Eigen::Index c = 0; c < idx.vocabulary.cols(); ++c) put<float>(out, idx.vocabulary(r, c));
  for (const auto& m : idx.models)
    for (std::size_t k = 0; k < m.views.size(); ++k) {
      putTerms(out, m.views[k]);
      const std::vector<std::uint8_t> none;
      const std::vector<std::uint8_t>& y = k < m.layouts.size() ? m.layouts[k] : none;
      put<std::uint32_t>(out, static_cast<std::uint32_t>(y.size()));
      out.append(reinterpret_cast<const char*>(y.data()), y.size());
      if (storesOutlines(idx.params)) {
        if (m.outlines.size() != m.views.size()) throw Error(ErrorCode::InvalidArgument, "model " + m.source.name + " lacks outline drawings");
        putTerms(out, m.outlines[k]);
      }
    }
  return out;
}

SketchIndex parseIndex(const std::string& bytes, const std::string& what) {
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw Error(ErrorCode::FileFormat, what + " is not a SketchBench retrieval index (build one with: sketchbench index build)");
  Reader rd{bytes, sizeof(kMagic), what};
  const auto version = rd.get<std::uint32_t>("the format version");
  if (version > static_cast<std::uint32_t>(kIndexFormatVersion))
    throw Error(ErrorCode::FileFormat, what + " was written by a newer SketchBench (index format " + std::to_string(version) + ", this one reads " +
                                           std::to_string(kIndexFormatVersion) + "): update SketchBench");
  if (version < 2) // format 2 is format 3 without outline drawings
    throw Error(ErrorCode::FileFormat, what + " is stale (index format " + std::to_string(version) + "): rebuild it with sketchbench index build");
  const auto hlen = rd.get<std::uint32_t>("the header length");
  rd.need(hlen, "the header");
  const json header = parseJson(bytes.substr(rd.at, hlen), what + " header");
  rd.at += hlen;
  SketchIndex idx;
  try {
    if (header.at("format").get<std::string>() != "sketchbench-index") throw Error(ErrorCode::FileFormat, what + " header is of another format");
    idx.params = indexParamsFromJson(header.at("params"));
    idx.dataset = header.at("dataset").get<std::string>();
    idx.collectionSize = header.at("collection_size").get<int>();
    idx.shard = header.at("shard").get<int>();
    idx.shards = header.at("shards").get<int>();
    const long long words = header.at("words").get<long long>(), dim = header.at("dimension").get<long long>();
    if (words != idx.params.vocabulary || dim != galifDimension(idx.params.galif))
      throw Error(ErrorCode::FileFormat, what + ": the vocabulary's size does not match its parameters");
    if (idx.shards < 1 || idx.shard < 0 || idx.shard >= idx.shards || idx.collectionSize < 0)
      throw Error(ErrorCode::FileFormat, what + ": shard numbers out of range");
    const int views = idx.viewCount();
    if (version < 3 && idx.params.outlineViews) throw Error(ErrorCode::FileFormat, what + ": outline views in an index of format " + std::to_string(version));
    const bool outlines = storesOutlines(idx.params);
    rd.need(static_cast<std::size_t>(words * dim) * sizeof(float), "the vocabulary");
    idx.vocabulary.resize(words, dim);
    for (Eigen::Index r = 0; r < words; ++r)
      for (Eigen::Index c = 0; c < dim; ++c) {
        idx.vocabulary(r, c) = rd.get<float>("the vocabulary");
        if (!std::isfinite(idx.vocabulary(r, c))) throw Error(ErrorCode::FileFormat, what + ": the vocabulary holds a non-finite number");
      }
    const json& ms = header.at("models");
    if (!ms.is_array()) throw Error(ErrorCode::FileFormat, what + ": models must be an array");
    for (const json& mj : ms) {
      IndexModel m;
      m.source.name = mj.at("name").get<std::string>();
      m.source.file = mj.at("file").get<std::string>();
      m.source.className = mj.at("class").get<std::string>();
      m.source.classId = mj.at("class_id").get<int>();
      m.position = mj.at("position").get<int>();
      m.center = vec3FromJson(mj.at("center"), what + ": a model's center");
      m.radius = mj.at("radius").get<double>();
      // Indices written before frames were stored are Y-up, front +Z.
      if (mj.contains("up") || mj.contains("front")) {
        try {
          m.source.frame = makeModelFrame(vec3FromJson(mj.at("up"), what + ": a model's up"), vec3FromJson(mj.at("front"), what + ": a model's front"));
        } catch (const Error& e) {
          throw Error(ErrorCode::FileFormat, what + ": model " + m.source.name + ": " + e.what());
        }
      }
      if (mj.contains("aspects") && !(mj["aspects"].is_array() && mj["aspects"].empty())) {
        if (!mj["aspects"].is_array() || mj["aspects"].size() != static_cast<std::size_t>(views))
          throw Error(ErrorCode::FileFormat, what + ": model " + m.source.name + " has the wrong number of view aspects");
        for (const auto& a : mj["aspects"]) {
          if (!a.is_number() || !(a.get<double>() >= 0) || !std::isfinite(a.get<double>()))
            throw Error(ErrorCode::FileFormat, what + ": model " + m.source.name + " has a bad view aspect");
          m.aspects.push_back(a.get<float>());
        }
      }
      if (mj.at("views").get<long long>() != views) throw Error(ErrorCode::FileFormat, what + ": model " + m.source.name + " has the wrong number of views");
      if (!(m.radius > 0) || !std::isfinite(m.radius)) throw Error(ErrorCode::FileFormat, what + ": model " + m.source.name + " has a bad radius");
      const auto readTerms = [&](const char* count, const char* list) {
        const auto n = rd.get<std::uint32_t>(count);
        rd.need(static_cast<std::size_t>(n) * 8, list);
        TermCounts tc;
        tc.reserve(n);
        for (std::uint32_t k = 0; k < n; ++k) {
          const auto w = rd.get<std::uint32_t>("a word");
          const auto c = rd.get<float>("a count");
          if (w >= static_cast<std::uint32_t>(words) || !(c >= 0) || !std::isfinite(c))
            throw Error(ErrorCode::FileFormat, what + ": model " + m.source.name + " has a word or count out of range");
          tc.emplace_back(w, c);
        }
        return tc;
      };
      for (int v = 0; v < views; ++v) {
        m.views.push_back(readTerms("a view's word count", "a view's words"));
        const auto ln = rd.get<std::uint32_t>("a view's layout size");
        const std::uint32_t cells = static_cast<std::uint32_t>(idx.params.layout.grid * idx.params.layout.grid);
        if (ln != 0 && ln != cells) throw Error(ErrorCode::FileFormat, what + ": model " + m.source.name + " has a layout of the wrong size");
        rd.need(ln, "a view's layout");
        m.layouts.emplace_back(bytes.begin() + static_cast<std::ptrdiff_t>(rd.at), bytes.begin() + static_cast<std::ptrdiff_t>(rd.at + ln));
        rd.at += ln;
        if (outlines) m.outlines.push_back(readTerms("an outline's word count", "an outline's words"));
      }
      idx.models.push_back(std::move(m));
    }
  } catch (const json::exception& e) {
    throw Error(ErrorCode::FileFormat, what + " header is incomplete: " + e.what());
  }
  if (rd.at != bytes.size()) throw Error(ErrorCode::FileFormat, what + " has " + std::to_string(bytes.size() - rd.at) + " bytes of trailing data");
  idx.finalize();
  return idx;
}

void saveIndex(const SketchIndex& index, const std::string& path) { atomicWriteFile(path, serializeIndex(index)); }
SketchIndex loadIndex(const std::string& path) { return parseIndex(readFile(path), path); }

TermCounts describeDrawing(const SketchIndex& index, const cv::Mat& drawing) {
  return quantizeFeatures(galifFeatures(drawing, index.params.galif), index.vocabulary);
}

cv::Mat sketchDrawing(const Sketch& sketch, const IndexParams& params) {
  std::vector<Polyline2> lines;
  for (const Stroke& s : sketch.strokes) {
    Polyline2 p;
    for (const StrokePoint& q : s.points) p.points.push_back(q.position);
    if (p.points.size() >= 2) lines.push_back(std::move(p));
  }
  if (lines.empty()) throw Error(ErrorCode::InvalidSketch, "the sketch has no stroke of two or more points: draw the character first");
  return rasterizeLines(applyFit(lines, fitDrawing(lines, params.views.size, params.lines.fill)), params.views.size, params.lines.lineWidth);
}

cv::Mat syntheticSketchQuery(const TriMesh& mesh, const IndexParams& params, const SketchNoise& noise, std::uint64_t seed, Camera* camera,
                             const ModelFrame& frame) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const auto specs = viewSpecs(params.views);
  ViewSpec v = specs[static_cast<std::size_t>(rng() % specs.size())];
  v.azimuthDeg += noise.viewJitterDeg * U(rng);
  v.elevationDeg = std::clamp(v.elevationDeg + noise.viewJitterDeg * U(rng), -89.0, 89.0);
  Eigen::Vector3d c;
  double r = 0;
  boundingSphere(mesh, c, r);
  const Camera cam = cameraForView(v, c, r, params.views.size, frame);
  if (camera) *camera = cam;
  Curvatures curv;
  if (params.lines.suggestive) curv = principalCurvatures(mesh);
  const std::vector<Polyline2> lines = visibleLines(mesh, cam, params.lines.suggestive ? &curv : nullptr, params.lines);
  std::vector<Polyline2> sketch = sketchify(lines, noise, rng());
  if (sketch.empty()) sketch = lines;
  return rasterizeLines(applyFit(sketch, fitDrawing(sketch, params.views.size, params.lines.fill)), params.views.size, params.lines.lineWidth);
}

double drawingAspect(const cv::Mat& drawing) {
  if (drawing.empty()) return 0;
  cv::Mat gray = drawing;
  if (gray.channels() != 1) cv::cvtColor(drawing, gray, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point> ink;
  cv::findNonZero(gray < 128, ink);
  if (ink.empty()) return 0;
  const cv::Rect box = cv::boundingRect(ink);
  return static_cast<double>(box.width) / std::max(1, box.height);
}

std::vector<RetrievalHit> retrieve(const SketchIndex& index, const TermCounts& query, int topK, const ViewShapeOptions& options) {
  if (index.models.empty()) throw Error(ErrorCode::InvalidArgument, "the index holds no models");
  Eigen::VectorXf q = tfidf(query, index.idf);
  const float n = q.norm();
  if (!(n > 0)) throw Error(ErrorCode::InvalidSketch, "the query has no lines the index knows (no GALIF feature): draw more of the shape");
  q /= n;
  const Eigen::VectorXf scores = index.weights * q;
  const int V = index.viewCount();
  // A view scores the better of its drawings: the full one or its outline alone.
  const bool outlines = index.outlineWeights.rows() == index.weights.rows() && index.outlineWeights.rows() > 0;
  const Eigen::VectorXf outlineScores = outlines ? Eigen::VectorXf(index.outlineWeights * q) : Eigen::VectorXf();
  if (!(options.layoutWeight >= 0 && options.layoutWeight <= 1)) throw Error(ErrorCode::InvalidArgument, "the layout weight must be in [0, 1]");
  if (!(options.steepViewWeight > 0 && options.steepViewWeight <= 1))
    throw Error(ErrorCode::InvalidArgument, "the steep-view weight must be in (0, 1]");
  std::vector<double> viewWeight;
  for (const ViewSpec& spec : viewSpecs(index.params.views))
    viewWeight.push_back(std::abs(spec.elevationDeg) > options.eyeLevelDeg ? options.steepViewWeight : 1.0);
  const double wl = options.layoutWeight;
  std::vector<RetrievalHit> hits(index.models.size());
  for (std::size_t m = 0; m < index.models.size(); ++m) {
    RetrievalHit h{static_cast<int>(m), 0, -1.0};
    const auto& aspects = index.models[m].aspects;
    const auto& layouts = index.models[m].layouts;
    const bool shaped = options.aspectWeight > 0 && options.queryAspect > 0 && aspects.size() == static_cast<std::size_t>(V);
    const bool laid = wl > 0 && !options.queryLayout.empty() && layouts.size() == static_cast<std::size_t>(V);
    for (int v = 0; v < V; ++v) {
      const auto row = static_cast<Eigen::Index>(m * static_cast<std::size_t>(V) + static_cast<std::size_t>(v));
      double g = scores[row];
      bool outline = false;
      if (outlines && options.fusion == DrawingFusion::Mean) g = 0.5 * (g + outlineScores[row]);
      else if (outlines && outlineScores[row] > g) g = outlineScores[row], outline = true;
      const double l = laid ? layoutSimilarity(options.queryLayout, layouts[static_cast<std::size_t>(v)]) : -1.0;
      double s = laid ? (1 - wl) * g + wl * l : g;
      s *= viewWeight[static_cast<std::size_t>(v)];
      if (shaped && aspects[static_cast<std::size_t>(v)] > 0)
        s *= std::exp(-options.aspectWeight * std::abs(std::log(options.queryAspect / aspects[static_cast<std::size_t>(v)])));
      if (s > h.score) h.score = s, h.view = v, h.galif = g, h.layout = l, h.outline = outline;
    }
    hits[m] = h;
  }
  std::stable_sort(hits.begin(), hits.end(), [](const RetrievalHit& a, const RetrievalHit& b) { return a.score > b.score; });
  if (topK > 0 && hits.size() > static_cast<std::size_t>(topK)) hits.resize(static_cast<std::size_t>(topK));
  return hits;
}

ViewShapeOptions queryShape(const SketchIndex& index, const cv::Mat& drawing, const ViewShapeOptions& weights) {
  ViewShapeOptions o = weights;
  o.queryAspect = drawingAspect(drawing);
  o.queryLayout.clear();
  if (index.params.layout.grid > 0 && o.layoutWeight > 0) o.queryLayout = drawingLayout(drawing, index.params.layout);
  return o;
}

ViewShapeOptions queryShape(const SketchIndex& index, const cv::Mat& drawing, double aspectWeight, double layoutWeight) {
  ViewShapeOptions w;
  w.aspectWeight = aspectWeight;
  w.layoutWeight = layoutWeight;
  return queryShape(index, drawing, w);
}

Camera viewCamera(const SketchIndex& index, int model, int view) {
  if (model < 0 || model >= static_cast<int>(index.models.size()) || view < 0 || view >= index.viewCount())
    throw Error(ErrorCode::InvalidArgument, "no view " + std::to_string(view) + " of model " + std::to_string(model) + " in the index");
  const IndexModel& m = index.models[static_cast<std::size_t>(model)];
  return cameraForView(viewSpecs(index.params.views)[static_cast<std::size_t>(view)], m.center, m.radius, index.params.views.size,
                       m.source.frame);
}

} // namespace sb
