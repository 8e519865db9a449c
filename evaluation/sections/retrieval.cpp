// Report section "retrieval" (EVALUATION.md): 2D descriptors on a
// silhouette data set (MPEG-7 by default, Kimia-99, Tari-1000) or 3D ones on a
// mesh collection: the PSB measures, the bull's-eye (MPEG-7, Tari) or the
// ranks 1-10 (Kimia-99), the 20-point precision-recall curve, and the time per
// descriptor and per query, with the published figures beside ours; any
// descriptor's distances re-ranked by diffusion (NAME+diffusion, reranking.h)
// with its parameter sweep.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include <opencv2/core.hpp>

#include "algorithms/core/error.h"
#include "algorithms/retrieval/parallel_chunks.h"
#include "algorithms/core/timer.h"
#include "algorithms/descriptors/shape2d.h"
#include "algorithms/descriptors/shape3d.h"
#include "algorithms/descriptors/shape_context.h"
#include "algorithms/descriptors/css.h"
#include "algorithms/descriptors/galif.h"
#include "algorithms/descriptors/sift_bof.h"
#include "algorithms/retrieval/reranking.h"
#include "algorithms/retrieval/sketch_index.h"
#include "workbench/filters/mesh_io.h"
#include "datasets/dataset_paths.h"
#include "datasets/shape_sets.h"
#include "evaluation/benchmark.h"
#include "evaluation/distance_cache.h"
#include "evaluation/report.h"
#include "evaluation/retrieval_metrics.h"
#include "evaluation/sketch_queries.h"
#include "datasets/model_collection.h"
#include "workbench/filters/image_io.h"

namespace sb {

namespace {

// Non-zero = shape; a silhouette drawn dark on light (its border mostly bright) is inverted.
cv::Mat loadSilhouette(const std::string& path) {
  const cv::Mat g = readImage(path, ImageReadMode::Gray8);
  cv::Mat bin = g > 127;
  const int r = bin.rows, c = bin.cols;
  double border = (cv::sum(bin.row(0))[0] + cv::sum(bin.row(r - 1))[0] + cv::sum(bin.col(0))[0] + cv::sum(bin.col(c - 1))[0]) / 255.0;
  if (border > (r + c)) bin = 255 - bin; // more than half the border is "shape": the figure is the dark part
  return bin;
}

const std::map<std::string, double>& publishedBullseye() {
  static const std::map<std::string, double> p = {{"zernike", 70.22}, {"css", 75.44}, {"sc", 76.51}, {"idsc", 85.40}};
  return p;
}

} // namespace

static std::vector<std::string> builtDescriptors2d() {
  return {"fd", "zernike", "art", "sc", "css", "sift-bof", "idsc", "idsc+mirror", "idsc+diffusion", "idsc+mirror+diffusion", "sc+diffusion"};
}

// A descriptor name's re-ranking suffix: "NAME+diffusion" is NAME's distances
// re-ranked by the locally constrained diffusion process (reranking.h).
static const std::string kDiffusionSuffix = "+diffusion";
static std::pair<std::string, bool> splitRerank(const std::string& name) {
  const bool rerank = name.size() > kDiffusionSuffix.size() && name.compare(name.size() - kDiffusionSuffix.size(), std::string::npos, kDiffusionSuffix) == 0;
  return {rerank ? name.substr(0, name.size() - kDiffusionSuffix.size()) : name, rerank};
}

// A descriptor name's KEY=VALUE option (e.g. the "skip=0.5" of idsc+skip=0.5),
// read as a number in [lo, hi] (a whole one where `whole`); throws naming the
// descriptor, the key and the text otherwise.
// A number as a stream writes it (3, 0.5, 1e-06), for messages and summaries.
static std::string shown(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

static double nameOptionNumber(const std::string& name, const std::string& key, const std::string& text, double lo, double hi, bool whole = false) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(v >= lo && v <= hi))
    throw Error(ErrorCode::InvalidArgument, "descriptor '" + name + "': " + key + " must be a number in [" + shown(lo) + ", " + shown(hi) + "], not '" + text + "'");
  if (whole && v != std::floor(v)) throw Error(ErrorCode::InvalidArgument, "descriptor '" + name + "': " + key + " must be a whole number, not '" + text + "'");
  return v;
}

// Calls option(key, value) for each "+KEY=VALUE" and flag(word) for each "+WORD" after the first `skip` characters of name.
template <typename Option, typename Flag>
static void forEachNameOption(const std::string& name, std::size_t skip, const Option& option, const Flag& flag) {
  std::size_t at = skip;
  while (at < name.size()) {
    const std::size_t next = name.find('+', at + 1);
    const std::string word = name.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1);
    const std::size_t eq = word.find('=');
    if (eq != std::string::npos) option(word.substr(0, eq), word.substr(eq + 1));
    else flag(word);
    at = next == std::string::npos ? name.size() : next;
  }
}

// Shape-context variants by name: "sc" (Belongie's assignment in the tangent
// frame) or "idsc" (Ling & Jacobs' inner-distance shape context with its DP
// matching), with options appended by '+': mirror (the mirror image matched
// too), ordered (Ling & Jacobs' order-preserving alignment), absolute (the
// image frame, no rotation invariance), and parameters as key=value for
// sweeps (points, rbins, abins, rinner, router, skip, shifts; e.g.
// idsc+mirror+skip=0.25). Throws for another option or a value out of range.
static bool isShapeContextName(const std::string& name) {
  return name == "sc" || name.rfind("sc+", 0) == 0 || name == "idsc" || name.rfind("idsc+", 0) == 0;
}
static ShapeContextParams shapeContextParamsOf(const std::string& name) {
  const bool inner = name.rfind("idsc", 0) == 0;
  ShapeContextParams p = inner ? innerDistanceShapeContextParams() : ShapeContextParams{};
  forEachNameOption(name, inner ? 4 : 2,
      [&](const std::string& key, const std::string& text) {
        const auto number = [&](double lo, double hi) { return nameOptionNumber(name, key, text, lo, hi); };
        const auto whole = [&](int lo, int hi) { return static_cast<int>(nameOptionNumber(name, key, text, lo, hi, true)); };
        if (key == "points") p.points = whole(3, 1000);
        else if (key == "rbins") p.radialBins = whole(1, 32);
        else if (key == "abins") p.angularBins = whole(1, 64);
        else if (key == "rinner") p.rInner = number(1e-3, 10);
        else if (key == "router") p.rOuter = number(1e-3, 100);
        else if (key == "skip") p.skipCost = number(0, 10);
        else if (key == "shifts") p.shiftCandidates = whole(1, 1000);
        else throw Error(ErrorCode::InvalidArgument, "descriptor '" + name + "': unknown shape-context parameter '" + key + "' (points, rbins, abins, rinner, router, skip, shifts)");
        if (!(p.rOuter > p.rInner)) throw Error(ErrorCode::InvalidArgument, "descriptor '" + name + "': router must exceed rinner");
      },
      [&](const std::string& option) {
        if (option == "mirror") p.mirror = true;
        else if (option == "ordered") p.matching = ShapeContextMatching::Ordered;
        else if (option == "absolute") p.rotationInvariant = false;
        else throw Error(ErrorCode::InvalidArgument, "descriptor '" + name + "': unknown shape-context option '" + option + "' (mirror, ordered, absolute, or KEY=VALUE: points, rbins, abins, rinner, router, skip, shifts)");
      });
  return p;
}

// CSS by name: "css", with parameters as KEY=VALUE for sweeps (samples,
// minheight, align, maxshift, global; e.g. css+global=0.3). Throws otherwise.
static bool isCssName(const std::string& name) { return name == "css" || name.rfind("css+", 0) == 0; }
static CssParams cssParamsOf(const std::string& name) {
  CssParams p;
  forEachNameOption(name, 3,
      [&](const std::string& key, const std::string& text) {
        if (key == "samples") p.samples = static_cast<int>(nameOptionNumber(name, key, text, 16, 4096, true));
        else if (key == "minheight") p.minHeight = nameOptionNumber(name, key, text, 0, 1);
        else if (key == "align") p.alignRatio = nameOptionNumber(name, key, text, 0, 1);
        else if (key == "maxshift") p.maxShift = nameOptionNumber(name, key, text, 0, 1);
        else if (key == "global") p.globalWeight = nameOptionNumber(name, key, text, 0, 100);
        else throw Error(ErrorCode::InvalidArgument, "descriptor '" + name + "': unknown CSS parameter '" + key + "' (samples, minheight, align, maxshift, global)");
      },
      [&](const std::string& option) {
        throw Error(ErrorCode::InvalidArgument, "descriptor '" + name + "': unknown CSS option '" + option + "' (KEY=VALUE: samples, minheight, align, maxshift, global)");
      });
  return p;
}
// 3D descriptors by name: the base ("shd") with parameters for sweeps as
// KEY=VALUE: shd+sigma=V (the distance Gaussian's sigma, voxels), lfd+fields=N
// (light fields). meshBaseName strips them.
static std::string meshBaseName(const std::string& name) { return name.substr(0, name.find('+')); }
static ShdParams shdParamsOf(const std::string& name) {
  ShdParams p;
  forEachNameOption(name, 3,
      [&](const std::string& key, const std::string& text) {
        if (key == "sigma") p.edtSigma = nameOptionNumber(name, key, text, 0.5, 16);
        else throw Error(ErrorCode::InvalidArgument, "descriptor '" + name + "': unknown SHD parameter '" + key + "' (sigma)");
      },
      [&](const std::string& option) { throw Error(ErrorCode::InvalidArgument, "descriptor '" + name + "': unknown SHD option '" + option + "' (sigma=V)"); });
  return p;
}
static LfdParams lfdParamsOf(const std::string& name) {
  LfdParams p;
  forEachNameOption(name, 3,
      [&](const std::string& key, const std::string& text) {
        if (key == "fields") p.lightFields = static_cast<int>(nameOptionNumber(name, key, text, 1, 100, true));
        else throw Error(ErrorCode::InvalidArgument, "descriptor '" + name + "': unknown LFD parameter '" + key + "' (fields)");
      },
      [&](const std::string& option) { throw Error(ErrorCode::InvalidArgument, "descriptor '" + name + "': unknown LFD option '" + option + "' (fields=N)"); });
  return p;
}
static std::vector<std::string> builtDescriptors3d() { return {"d2", "shd", "lfd", "spectrum", "esf", "vfh", "galif"}; }

namespace {

// The PSB test set's published micro NN and DCG (Shilane et al. 2004; EVALUATION.md), as fractions.
const std::pair<double, double>* publishedPsb(const std::string& name) {
  static const std::map<std::string, std::pair<double, double>> p = {{"lfd", {0.657, 0.643}}, {"shd", {0.556, 0.584}}, {"d2", {0.311, 0.434}}};
  const auto it = p.find(name);
  return it == p.end() ? nullptr : &it->second;
}

// Every parameter that shapes a descriptor's distances, for the cache key.
std::string descriptorParamsText(const std::string& name) {
  std::ostringstream o;
  o.precision(17);
  if (name == "fd") { const FourierParams p; o << p.samples << ',' << p.coefficients; }
  else if (name == "zernike") { const ZernikeParams p; o << p.order << ',' << p.grid; }
  else if (name == "art") { const ArtParams p; o << p.radial << ',' << p.angular << ',' << p.grid; }
  else if (isShapeContextName(name)) {
    const ShapeContextParams p = shapeContextParamsOf(name);
    o << p.points << ',' << p.radialBins << ',' << p.angularBins << ',' << p.rInner << ',' << p.rOuter << ',' << p.rotationInvariant << ','
      << static_cast<int>(p.matching) << ',' << p.skipCost << ',' << p.shiftCandidates << ',' << p.iterations << ',' << p.regularisation << ','
      << p.bendingWeight << ',' << p.matchedCost << ',' << p.mirror;
    if (p.innerDistance) o << ",inner"; // older sc keys stay as they were
  }
  else if (isCssName(name)) { const CssParams p = cssParamsOf(name); o << p.samples << ',' << p.minHeight << ',' << p.alignRatio << ',' << p.maxShift << ',' << p.globalWeight << ',' << p.maxPasses; }
  else if (name == "sift-bof") { const SiftBofParams p; o << p.size << ',' << p.fill << ',' << p.blurSigma << ',' << p.words << ',' << p.trainingFeatures << ',' << p.seed; }
  else if (name == "d2") { const D2Params p; o << p.pairs << ',' << p.bins << ',' << p.maxRatio << ',' << p.seed; }
  else if (meshBaseName(name) == "shd") { const ShdParams p = shdParamsOf(name); o << p.grid << ',' << p.radii << ',' << p.bandwidth << ',' << p.angularSamples << ',' << p.surfaceSamples << ',' << p.blurPasses << ',' << p.edtSigma << ',' << p.seed; }
  else if (meshBaseName(name) == "lfd") { const LfdParams p = lfdParamsOf(name); o << p.size << ',' << p.zernikeOrder << ',' << p.fourierCoefficients << ',' << p.fourierWeight << ',' << p.lightFields << ',' << p.seed; }
  else if (name == "spectrum") { const SpectrumParams p; o << p.bins << ',' << p.planarCurvedness; }
  else if (name == "esf" || name == "vfh") { const PclGlobalParams p; o << p.points << ',' << p.seed; }
  return o.str();
}

struct DistanceRun {
  Eigen::MatrixXd D;
  double msDescriptor = 0, msQuery = 0; // per descriptor on one thread; per query against all
  // galif: the index built for the measures, how long it took, and a sketch drawing for the speed rows.
  std::shared_ptr<const SketchIndex> index;
  double buildSeconds = 0;
  cv::Mat sketch;
};

template <typename Describe> std::vector<std::string> describeAll(int N, const Describe& describe) {
  std::vector<std::string> errors(static_cast<std::size_t>(N));
  cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i) {
      try {
        describe(i);
      } catch (const Error& e) {
        errors[static_cast<std::size_t>(i)] = e.what();
      }
    }
  });
  return errors;
}

void throwFirstError(const std::vector<std::string>& errors, const std::vector<std::string>& files) {
  for (std::size_t i = 0; i < errors.size(); ++i)
    if (!errors[i].empty()) throw Error(ErrorCode::InvalidArgument, files[i] + ": " + errors[i]);
}

// Shape context: every pair matched (linear assignment, or the ordered alignment, symmetric to 0.1 %; without TPS
// warps, so only i < j is matched), rows in parallel, progress between chunks of rows.
DistanceRun shapeContextDistances(const std::vector<cv::Mat>& shapes, const ShapeSet& set, const ShapeContextParams& p, const ProgressFn& progress) {
  const int N = static_cast<int>(shapes.size());
  std::vector<ShapeContext> d(static_cast<std::size_t>(N));
  Timer td;
  throwFirstError(describeAll(N, [&](int i) { d[static_cast<std::size_t>(i)] = shapeContextDescriptor(shapes[static_cast<std::size_t>(i)], p); }), set.files);
  DistanceRun r;
  r.msDescriptor = td.milliseconds() * cv::getNumThreads() / N;
  const bool symmetric = p.iterations <= 0;
  r.D = Eigen::MatrixXd::Zero(N, N);
  Timer tq;
  parallelChunks(0, N, [&](int i) {
    for (int j = symmetric ? i + 1 : 0; j < N; ++j)
      if (j != i) r.D(i, j) = shapeContextDistance(d[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(j)], p);
  }, progress, 0.0, 1.0, "shape context: rows matched");
  if (symmetric) r.D.triangularView<Eigen::StrictlyLower>() = r.D.transpose().eval(); // no aliasing of the two halves
  r.msQuery = tq.milliseconds() * cv::getNumThreads() / N; // one query matched against every shape, one thread
  return r;
}

// CSS: peaks matched both ways (the greedy pairing is not symmetric): the smaller.
DistanceRun cssDistances(const std::vector<cv::Mat>& shapes, const ShapeSet& set, const CssParams& cp) {
  const int N = static_cast<int>(shapes.size());
  std::vector<CssDescriptor> d(static_cast<std::size_t>(N));
  Timer td;
  throwFirstError(describeAll(N, [&](int i) { d[static_cast<std::size_t>(i)] = cssDescriptor(shapes[static_cast<std::size_t>(i)], cp); }), set.files);
  DistanceRun r;
  r.msDescriptor = td.milliseconds() * cv::getNumThreads() / N;
  r.D.resize(N, N);
  Timer tq;
  cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i)
      for (int j = 0; j < N; ++j) r.D(i, j) = cssDistance(d[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(j)], cp);
  });
  r.D = r.D.cwiseMin(r.D.transpose()).eval();
  r.msQuery = tq.milliseconds() * cv::getNumThreads() / N;
  return r;
}

// SIFT + bag of features: the vocabulary from the data set's own features (unsupervised), 1 - cosine.
DistanceRun siftBofDistances(const std::vector<cv::Mat>& shapes, const ShapeSet& set) {
  const int N = static_cast<int>(shapes.size());
  std::vector<Eigen::MatrixXf> f(static_cast<std::size_t>(N));
  Timer td;
  throwFirstError(describeAll(N, [&](int i) { f[static_cast<std::size_t>(i)] = siftFeatures(shapes[static_cast<std::size_t>(i)]); }), set.files);
  SiftBofParams p;
  std::size_t features = 0;
  for (const auto& x : f) features += static_cast<std::size_t>(x.rows());
  p.words = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(p.words), std::max<std::size_t>(1, features / 10)));
  const std::vector<Eigen::VectorXf> w = bagOfFeatures(f, p);
  DistanceRun r;
  r.msDescriptor = td.milliseconds() * cv::getNumThreads() / N; // features, vocabulary and weights, per shape
  r.D.resize(N, N);
  Timer tq;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) r.D(i, j) = 1.0 - cosineSimilarity(w[static_cast<std::size_t>(i)], w[static_cast<std::size_t>(j)]);
  r.msQuery = tq.milliseconds() / N;
  return r;
}

DistanceRun silhouetteDistances(const std::string& name, const std::vector<cv::Mat>& shapes, const ShapeSet& set, const ProgressFn& progress) {
  if (isShapeContextName(name)) return shapeContextDistances(shapes, set, shapeContextParamsOf(name), progress);
  if (isCssName(name)) return cssDistances(shapes, set, cssParamsOf(name));
  if (name == "sift-bof") return siftBofDistances(shapes, set);
  const int N = static_cast<int>(shapes.size());
  std::vector<Eigen::VectorXd> d(static_cast<std::size_t>(N));
  Timer td;
  throwFirstError(describeAll(N, [&](int i) {
    const cv::Mat& sh = shapes[static_cast<std::size_t>(i)];
    d[static_cast<std::size_t>(i)] = name == "fd" ? fourierDescriptor(sh) : name == "art" ? artDescriptor(sh) : zernikeDescriptor(sh);
  }), set.files);
  DistanceRun r;
  r.msDescriptor = td.milliseconds() * cv::getNumThreads() / N;
  Timer tq;
  r.D.resize(N, N);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j)
      r.D(i, j) = name == "art" ? descriptorDistanceL1(d[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(j)])
                                : descriptorDistance(d[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(j)]);
  r.msQuery = tq.milliseconds() / N;
  return r;
}

// 3D descriptors model against model; galif: one synthetic sketch per model
// (sketch_index.h) against the index of every model's line-drawing views,
// the sketched model held apart (the diagonal is not ranked).
DistanceRun meshDistances(const std::string& name, const std::vector<TriMesh>& models, const ShapeSet& set, bool quick, const ProgressFn& progress) {
  const int N = static_cast<int>(models.size());
  DistanceRun r;
  r.D.resize(N, N);
  if (name == "galif") {
    IndexParams p;
    if (quick) p.views.azimuths = 4, p.vocabulary = 300, p.trainingModels = 12;
    std::vector<ModelSource> sources;
    for (int i = 0; i < N; ++i) sources.push_back({"m" + std::to_string(i), set.files[static_cast<std::size_t>(i)], "", set.classes[static_cast<std::size_t>(i)], {}});
    Timer tb;
    const SketchIndex idx = buildIndex(sources, [&](const ModelSource& s) {
      return models[static_cast<std::size_t>(&s - sources.data())]; // buildIndex hands out references into `sources`
    }, p, set.name, 0, 1, [&](double f, const std::string& m) { return !progress || progress(0.8 * f, m); });
    r.buildSeconds = tb.milliseconds() / 1000.0;
    r.msDescriptor = tb.milliseconds() * cv::getNumThreads() / (static_cast<double>(N) * idx.viewCount()); // per view drawing + GALIF
    std::vector<TermCounts> queries(static_cast<std::size_t>(N));
    throwFirstError(describeAll(N, [&](int i) {
      queries[static_cast<std::size_t>(i)] = describeDrawing(idx, syntheticSketchQuery(models[static_cast<std::size_t>(i)], p, SketchNoise{}, 1000 + static_cast<std::uint64_t>(i)));
    }), set.files);
    reportProgress(progress, 0.95, "ranking the sketch queries");
    Timer tq;
    for (int i = 0; i < N; ++i) {
      for (const RetrievalHit& h : retrieve(idx, queries[static_cast<std::size_t>(i)], 0)) r.D(i, h.model) = 1.0 - h.score;
    }
    r.msQuery = tq.milliseconds() / N;
    r.sketch = syntheticSketchQuery(models.front(), p, SketchNoise{}, 999);
    r.index = std::make_shared<const SketchIndex>(idx);
    return r;
  }
  const std::string base = meshBaseName(name);
  std::vector<Eigen::VectorXd> d(static_cast<std::size_t>(N));
  std::vector<LightField> lf(base == "lfd" ? static_cast<std::size_t>(N) : 0);
  const ShdParams shd = base == "shd" ? shdParamsOf(name) : ShdParams{};
  const LfdParams lfd = base == "lfd" ? lfdParamsOf(name) : LfdParams{};
  Timer td;
  throwFirstError(describeAll(N, [&](int i) {
    const TriMesh& m = models[static_cast<std::size_t>(i)];
    if (base == "lfd") lf[static_cast<std::size_t>(i)] = lightFieldDescriptor(m, lfd);
    else if (base == "shd") d[static_cast<std::size_t>(i)] = sphericalHarmonicsDescriptor(m, shd);
    else if (name == "spectrum") d[static_cast<std::size_t>(i)] = shapeSpectrumDescriptor(m);
    else if (name == "esf") d[static_cast<std::size_t>(i)] = esfDescriptor(m);
    else if (name == "vfh") d[static_cast<std::size_t>(i)] = vfhDescriptor(m);
    else d[static_cast<std::size_t>(i)] = d2Descriptor(m);
  }), set.files);
  r.msDescriptor = td.milliseconds() * cv::getNumThreads() / N;
  Timer tq;
  cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i)
      for (int j = 0; j < N; ++j)
        r.D(i, j) = base == "lfd" ? lightFieldDistance(lf[static_cast<std::size_t>(i)], lf[static_cast<std::size_t>(j)])
                    : base == "shd" ? descriptorDistance(d[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(j)])
                                    : descriptorDistanceL1(d[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(j)]);
  });
  r.msQuery = tq.milliseconds() * cv::getNumThreads() / N;
  return r;
}


// The index variants the sketch-query table compares: the full
// line drawing (silhouette, occluding and suggestive contours), the
// outline alone, and both drawings of every view (IndexParams::outlineViews:
// a view scores the better of the two).
struct IndexVariant {
  std::string name;
  IndexParams params;
};
std::vector<IndexVariant> sketchIndexVariants(bool quick) {
  IndexParams base;
  if (quick) base.views.azimuths = 4, base.vocabulary = 300, base.trainingModels = 12;
  IndexParams full = base, outline = base, both = base;
  full.outlineViews = false;
  outline.lines.occluding = false, outline.lines.suggestive = false, outline.outlineViews = false;
  both.outlineViews = true;
  return {{"full", full}, {"outline", outline}, {"full+outline", both}};
}

// The class a collection calls its humans (-1: none).
int humanClassOf(const std::vector<std::string>& classNames) {
  for (const char* name : {"humans", "Humanoid", "human"}) {
    const auto it = std::find(classNames.begin(), classNames.end(), name);
    if (it != classNames.end()) return static_cast<int>(it - classNames.begin());
  }
  return -1;
}

// The classes the goals name: humans and quadrupeds on the CGAL
// set, every class elsewhere (empty = all).
std::vector<int> goalClassesOf(const std::string& set, const std::vector<std::string>& classNames) {
  std::vector<int> out;
  if (set != "cgal") return out;
  for (std::size_t c = 0; c < classNames.size(); ++c)
    if (classNames[c] == "humans" || classNames[c] == "quadrupeds") out.push_back(static_cast<int>(c));
  return out;
}

// The sketch_queries table: sketch-like queries (evaluation/sketch_queries.h)
// of every model against indices of the whole collection.
ResultsTable sketchQueryTable(const std::string& spec, const MeshSet& set, const std::vector<TriMesh>& models, bool quick, const ProgressFn& progress) {
  ResultsTable t;
  t.name = "sketch_queries_" + set.name;
  t.title = "Sketch-like queries on " + set.name + " (outline, or outline and half the interior lines; cameras between the views)";
  t.source = "sketchbench bench retrieval --dataset " + spec + " --descriptor galif" + (quick ? " --quick" : "");
  t.addColumn("dataset").addColumn("index").addColumn("sketch").addColumn("layout_weight").addColumn("aspect_weight").addColumn("steep_view_weight").addColumn("queries").addColumn("p_at_1")
      .addColumn("p_at_5").addColumn("nn").addColumn("ft").addColumn("dcg").addColumn("goal_classes").addColumn("goal_p_at_1")
      .addColumn("held_out_p_at_1").addColumn("held_out_goal_p_at_1").addColumn("own_at_1").addColumn("own_median_rank").addColumn("human_at_1").addColumn("makehuman_human_at_1").addColumn("ms_median", "ms");
  std::vector<ModelSource> sources = modelCollection(spec, quick ? 4 : 0);
  if (sources.size() != models.size()) throw Error(ErrorCode::InvalidArgument, "sketch queries: the collection changed while it was read");
  const int human = humanClassOf(set.classNames);
  const std::vector<int> goal = goalClassesOf(set.name, set.classNames);
  std::string goalText;
  for (int c : goal) goalText += (goalText.empty() ? "" : "+") + set.classNames[static_cast<std::size_t>(c)];
  // MakeHuman bodies as drawings of people outside the index (where the data are there).
  std::vector<TriMesh> bodies;
  std::vector<ModelFrame> bodyFrames;
  if (human >= 0 && set.name != "makehuman") {
    const auto root = datasetsRoot();
    if (root && std::filesystem::exists(*root + "/makehuman-hm08")) {
      const MeshSet mh = loadMeshSet("makehuman", 0, progress);
      const std::size_t step = quick ? 9 : 3; // every third body (12), or one per class (4)
      for (std::size_t i = 0; i < mh.files.size(); i += step) bodies.push_back(readMesh(mh.files[i])), bodyFrames.push_back(modelFrameOfFile(mh.files[i]));
    }
  }
  const std::vector<IndexVariant> variants = sketchIndexVariants(quick);
  // (layout, aspect) weights: plain GALIF, each term alone, both, and the defaults.
  const ViewShapeOptions defaults;
  std::vector<std::pair<double, double>> weightPairs = {{0.0, 0.0}, {0.0, 0.5}, {0.5, 0.0}, {0.6, 0.0}, {0.75, 0.0}, {0.75, 0.5}, {0.5, 0.5}};
  if (std::find(weightPairs.begin(), weightPairs.end(), std::make_pair(defaults.layoutWeight, defaults.aspectWeight)) == weightPairs.end())
    weightPairs.emplace_back(defaults.layoutWeight, defaults.aspectWeight);
  int step = 0;
  for (const IndexVariant& v : variants) {
    reportProgress(progress, static_cast<double>(step++) / variants.size(), "sketch queries: building the " + v.name + " index");
    const SketchIndex idx = buildIndex(sources, [&](const ModelSource& s) { return models[static_cast<std::size_t>(&s - sources.data())]; }, v.params,
                                       set.name);
    // The settings of the queries: per fusion of the two drawings (an index
    // with outline views), every weight pair with all views alike; and on
    // the default fusion the eye-level prior (steep views scaled by 0.9, 0.8).
    struct Setting {
      DrawingFusion fusion;
      double layout, aspect, steep;
    };
    std::vector<Setting> settings;
    const std::vector<DrawingFusion> fusions = storesOutlines(v.params) ? std::vector<DrawingFusion>{DrawingFusion::Better, DrawingFusion::Mean}
                                                                        : std::vector<DrawingFusion>{DrawingFusion::Better};
    for (const DrawingFusion fusion : fusions) {
      for (const auto& [w, a] : weightPairs) settings.push_back({fusion, w, a, 1.0});
      if (fusion == defaults.fusion && storesOutlines(v.params) == storesOutlines(IndexParams{}))
        for (const double w : {0.5, 0.6, 0.75})
          for (const double steep : {0.9, 0.8}) settings.push_back({fusion, w, 0.0, steep});
    }
    for (const bool interior : {false, true}) {
      for (const Setting& setting : settings) {
        const DrawingFusion fusion = setting.fusion;
        const double w = setting.layout, a = setting.aspect;
        SketchQueryOptions o;
        o.style.interior = interior;
        o.perModel = quick ? 1 : 3;
        o.shape.aspectWeight = a;
        o.shape.layoutWeight = w;
        o.shape.fusion = fusion;
        o.shape.steepViewWeight = setting.steep;
        const std::vector<SketchQueryRecord> rec = runSketchQueries(idx, models, o);
        const SketchQuerySummary all = summarizeSketchQueries(rec), g = summarizeSketchQueries(rec, goal);
        Cell humanAt1 = std::string("-"), foreignAt1 = std::string("-");
        if (human >= 0) {
          int n = 0, hit = 0;
          for (const auto& r : rec)
            if (r.classId == human && r.scored) ++n, hit += r.p1 > 0; // the sketch protocol: its own model counts
          if (n > 0) humanAt1 = hit / static_cast<double>(n);
          if (!bodies.empty()) {
            const auto fr = runForeignSketchQueries(idx, bodies, bodyFrames, std::vector<int>(bodies.size(), human), o);
            int fh = 0;
            for (const auto& r : fr) fh += !r.topClasses.empty() && r.topClasses.front() == human;
            foreignAt1 = fh / static_cast<double>(fr.size());
          }
        }
        t.addRow({{"dataset", set.name + (quick ? " (first 4 classes)" : "")},
                  {"index", v.name + (fusion == DrawingFusion::Mean ? " (mean)" : "")},
                  {"sketch", std::string(interior ? "outline+interior" : "outline")},
                  {"layout_weight", w},
                  {"aspect_weight", a},
                  {"steep_view_weight", setting.steep},
                  {"queries", static_cast<long long>(all.queries)},
                  {"p_at_1", all.p1},
                  {"p_at_5", all.p5},
                  {"nn", all.nn},
                  {"ft", all.ft},
                  {"dcg", all.dcg},
                  {"goal_classes", goalText.empty() ? std::string("all") : goalText},
                  {"goal_p_at_1", g.p1},
                  {"held_out_p_at_1", all.heldP1},
                  {"held_out_goal_p_at_1", g.heldP1},
                  {"own_at_1", all.trueAt1},
                  {"own_median_rank", all.medianTrueRank},
                  {"human_at_1", humanAt1},
                  {"makehuman_human_at_1", foreignAt1},
                  {"ms_median", all.medianMs}});
      }
    }
  }
  return t;
}

// The GALIF parameter sweep (ALGORITHMS.md chapter 3 item 4): the
// vocabulary and the Gabor bandwidths around the defaults, each an index of
// the whole collection queried by sketch-like outline drawings. The queries
// of the tuning half's models (meshSetHalf's rule: the 1st, 3rd, ... model of
// each class) choose; the test half's report.
ResultsTable galifSweepTable(const std::string& spec, const MeshSet& set, const std::vector<TriMesh>& models, bool quick,
                             const ProgressFn& progress) {
  ResultsTable t;
  t.name = "galif_sweep";
  t.title = "GALIF parameters on sketch-like outline queries of " + set.name + ": chosen on the tuning half's queries, reported on the test half's";
  t.source = "sketchbench bench retrieval --dataset " + spec + " --descriptor galif --galif-sweep" + (quick ? " --quick" : "");
  t.addColumn("dataset").addColumn("vocabulary").addColumn("sigma_x", "px").addColumn("sigma_y", "px").addColumn("setting")
      .addColumn("tuning_queries").addColumn("tuning_p_at_1").addColumn("tuning_dcg").addColumn("test_queries").addColumn("test_p_at_1")
      .addColumn("test_dcg").addColumn("all_p_at_1").addColumn("build_s", "s");
  const std::vector<ModelSource> sources = modelCollection(spec, quick ? 4 : 0);
  if (sources.size() != models.size()) throw Error(ErrorCode::InvalidArgument, "GALIF sweep: the collection changed while it was read");
  IndexParams base = sketchIndexVariants(quick).front().params;
  // Eitz et al. 2012: 2500 words (on 1815 models); their bandwidths are not
  // ours to copy (our filters are in pixels): ours 4 px, and half and twice it.
  const int words = base.vocabulary;
  const std::vector<int> vocabularies = quick ? std::vector<int>{words / 2, words, 2 * words} : std::vector<int>{500, 1000, 2500};
  struct Setting {
    int vocabulary;
    double sx, sy;
  };
  std::vector<Setting> settings;
  for (int v : vocabularies) settings.push_back({v, base.galif.sigmaX, base.galif.sigmaY});
  for (double f : {0.5, 2.0}) settings.push_back({words, base.galif.sigmaX * f, base.galif.sigmaY * f});
  settings.push_back({words, base.galif.sigmaX, base.galif.sigmaY * 2});
  const std::vector<int> tuning = halfMembers(set.classes, "tuning", true);
  std::vector<char> inTuning(set.classes.size(), 0);
  for (int m : tuning) inTuning[static_cast<std::size_t>(m)] = 1;
  int best = -1;
  double bestScore = -1;
  std::vector<std::map<std::string, Cell>> rows;
  for (std::size_t k = 0; k < settings.size(); ++k) {
    const Setting& st = settings[k];
    reportProgress(progress, static_cast<double>(k) / settings.size(),
                   "GALIF sweep: " + std::to_string(st.vocabulary) + " words, sigma " + shown(st.sx) + " x " + shown(st.sy));
    IndexParams ip = base;
    ip.vocabulary = st.vocabulary;
    ip.galif.sigmaX = st.sx;
    ip.galif.sigmaY = st.sy;
    Timer tb;
    const SketchIndex idx = buildIndex(sources, [&](const ModelSource& src) { return models[static_cast<std::size_t>(&src - sources.data())]; },
                                       ip, set.name);
    const double buildS = tb.milliseconds() / 1000.0;
    SketchQueryOptions o;
    o.style.interior = false;
    o.perModel = quick ? 1 : 3;
    const std::vector<SketchQueryRecord> rec = runSketchQueries(idx, models, o);
    std::vector<SketchQueryRecord> tun, tst;
    for (const auto& r : rec) (inTuning[static_cast<std::size_t>(r.model)] ? tun : tst).push_back(r);
    const SketchQuerySummary a = summarizeSketchQueries(tun), b = summarizeSketchQueries(tst), all = summarizeSketchQueries(rec);
    if (a.dcg > bestScore) bestScore = a.dcg, best = static_cast<int>(k);
    const bool isDefault = st.vocabulary == words && st.sx == base.galif.sigmaX && st.sy == base.galif.sigmaY;
    const bool eitz = st.vocabulary == 2500 && st.sx == base.galif.sigmaX && st.sy == base.galif.sigmaY;
    rows.push_back({{"dataset", set.name + (quick ? " (first 4 classes)" : "")},
                    {"vocabulary", static_cast<long long>(st.vocabulary)},
                    {"sigma_x", st.sx},
                    {"sigma_y", st.sy},
                    {"setting", std::string(isDefault ? "default" : eitz ? "Eitz 2012's vocabulary" : "")},
                    {"tuning_queries", static_cast<long long>(a.queries)},
                    {"tuning_p_at_1", a.p1},
                    {"tuning_dcg", a.dcg},
                    {"test_queries", static_cast<long long>(b.queries)},
                    {"test_p_at_1", b.p1},
                    {"test_dcg", b.dcg},
                    {"all_p_at_1", all.p1},
                    {"build_s", buildS}});
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (static_cast<int>(k) == best) {
      const std::string was = cellToString(rows[k]["setting"]);
      rows[k]["setting"] = std::string(was.empty() ? "best on tuning" : was + "; best on tuning");
    }
    t.addRow(rows[k]);
  }
  return t;
}

} // namespace

// The re-ranking's defaults in words, from DiffusionParams.
static std::string diffusionDefaultsText() {
  const DiffusionParams d;
  std::ostringstream o;
  o << d.neighbours << " neighbours, alpha " << d.alpha << ", " << d.iterations << " steps";
  return o.str();
}

std::vector<std::string> retrievalDescriptors(bool meshes) { return meshes ? builtDescriptors3d() : builtDescriptors2d(); }

SectionResult retrievalSection(const ReportContext& ctx) {
  SectionResult out;
  std::string spec = ctx.dataset.empty() ? "mpeg7" : ctx.dataset;
  if (ctx.dataset.empty()) {
    const auto root = datasetsRoot();
    if (!root || !std::filesystem::exists(*root + "/mpeg7-ce-shape1")) {
      out.summary = "Skipped: no silhouette data set (give one with --dataset mpeg7:DIR, kimia99:DIR or tari:DIR, or set "
                    "SKETCHBENCH_DATASETS to a folder holding mpeg7-ce-shape1/).";
      return out;
    }
  }
  const std::string kind = resolveDataset(spec).name;
  const bool meshes = kind == "psb" || kind == "cgal" || kind == "makehuman";
  const bool halved = !ctx.split.empty() && ctx.split != "all";
  if (meshes && halved && (ctx.descriptors.empty() || std::find(ctx.descriptors.begin(), ctx.descriptors.end(), "galif") != ctx.descriptors.end()))
    throw Error(ErrorCode::InvalidArgument, "--split " + ctx.split + " on " + kind + ": name the descriptors, and not galif (its sketch-query table reads the whole collection)");
  if (ctx.galifSweep && (!meshes || halved || (!ctx.descriptors.empty() &&
                                                std::find(ctx.descriptors.begin(), ctx.descriptors.end(), "galif") == ctx.descriptors.end())))
    throw Error(ErrorCode::InvalidArgument, "--galif-sweep sweeps the sketch index: it needs galif on a whole mesh collection (psb, cgal, "
                                            "makehuman; no --split: the sweep reports both halves itself), not " + kind);
  ShapeSet set;
  if (meshes) { // a PSB-style mesh collection: the 3D descriptors
    const MeshSet m = meshSetHalf(loadMeshSet(spec, ctx.quick ? 4 : 0, ctx.progress), ctx.split);
    set.name = m.name, set.folder = m.folder, set.files = m.files, set.classes = m.classes, set.classNames = m.classNames;
  } else {
    set = shapeSetHalf(loadShapeSet(spec, ctx.quick ? 10 : 0), ctx.split);
  }
  const std::string datasetLabel = set.name + (ctx.quick ? (meshes ? " (first 4 classes)" : " (first 10 classes)") : "");
  const std::string halfUnit = meshes ? "models of each class" : "classes";
  const std::string halfLabel = ctx.split == "tuning" ? " (tuning half: odd-numbered " + halfUnit + ")"
                              : ctx.split == "test"   ? " (test half: even-numbered " + halfUnit + ")"
                                                      : "";
  std::vector<std::string> names = ctx.descriptors.empty() ? (meshes ? builtDescriptors3d() : builtDescriptors2d()) : ctx.descriptors;
  for (const auto& full : names) {
    const auto built = meshes ? builtDescriptors3d() : builtDescriptors2d();
    const std::string n = splitRerank(full).first; // any descriptor takes +diffusion
    if (!meshes && isShapeContextName(n)) {
      shapeContextParamsOf(n); // refuses unknown options
      continue;
    }
    if (!meshes && isCssName(n)) {
      cssParamsOf(n);
      continue;
    }
    if (meshes && n.find('+') != std::string::npos && (meshBaseName(n) == "shd" || meshBaseName(n) == "lfd")) {
      if (meshBaseName(n) == "shd") shdParamsOf(n);
      else lfdParamsOf(n);
      continue;
    }
    if (std::find(built.begin(), built.end(), n) == built.end())
      throw Error(ErrorCode::InvalidArgument, "descriptor '" + n + "' does not apply to " + set.name +
                                                  ": silhouette data sets take fd, zernike, art, sc (sc+mirror, sc+ordered, sc+absolute), idsc (idsc+mirror), css, sift-bof; "
                                                  "mesh collections take d2, shd, lfd, spectrum, esf, vfh, galif; any of them + diffusion (re-ranked)");
  }
  const int N = static_cast<int>(set.files.size());
  std::vector<cv::Mat> shapes(meshes ? 0 : static_cast<std::size_t>(N));
  std::vector<TriMesh> models(meshes ? static_cast<std::size_t>(N) : 0);
  for (int i = 0; i < N; ++i) {
    if (meshes) models[static_cast<std::size_t>(i)] = readMesh(set.files[static_cast<std::size_t>(i)]);
    else shapes[static_cast<std::size_t>(i)] = loadSilhouette(set.files[static_cast<std::size_t>(i)]);
  }

  ResultsTable t;
  t.name = "summary";
  t.title = std::string(meshes ? "3D descriptors and sketch queries" : "2D descriptors") + " on " + set.name + " (" + std::to_string(N) +
            (meshes ? " models, " : " shapes, ") + std::to_string(set.classNames.size()) + " classes)" + halfLabel;
  t.source = ctx.command.empty() ? "sketchbench bench retrieval --dataset " + spec : ctx.command;
  t.addColumn("dataset").addColumn("descriptor").addColumn("queries").addColumn("nn").addColumn("ft").addColumn("st").addColumn("e")
      .addColumn("dcg").addColumn("map").addColumn("bullseye", "%").addColumn("published_bullseye", "%").addColumn("published_nn")
      .addColumn("published_dcg").addColumn("ms_per_query", "ms").addColumn("ms_per_descriptor", "ms").addColumn("rerank_ms", "ms").addColumn("from_cache");
  ResultsTable kimia;
  kimia.name = "kimia99";
  kimia.title = "Kimia-99: correct matches at ranks 1-10 (of 99)";
  kimia.source = t.source;
  kimia.addColumn("descriptor");
  for (int r = 1; r <= 10; ++r) kimia.addColumn("rank" + std::to_string(r));
  // The re-ranking's parameters around the defaults, for each re-ranked descriptor (the defaults were chosen on Tari-1000).
  ResultsTable sweep;
  sweep.name = "diffusion_sweep";
  sweep.title = "Diffusion re-ranking (LCDP) parameters on " + set.name + " (defaults chosen on Tari-1000)";
  sweep.source = t.source;
  sweep.addColumn("descriptor").addColumn("neighbours").addColumn("alpha").addColumn("iterations").addColumn("nn").addColumn("ft")
      .addColumn("bullseye", "%").addColumn("kimia_top10", "of 990").addColumn("default");
  ChartSpec pr;
  pr.type = ChartType::Line;
  pr.title = "Precision-recall on " + set.name;
  pr.xLabel = "recall";
  pr.yLabel = "precision";
  ResultsTable speed;
  speed.name = "galif_speed";
  speed.title = "GALIF retrieval speed (medians; the interactive targets beside)";
  speed.source = t.source;
  speed.addColumn("operation").addColumn("models").addColumn("views").addColumn("median_ms", "ms").addColumn("min_ms", "ms")
      .addColumn("per_100_models_ms", "ms").addColumn("target_ms", "ms").addColumn("within_target");
  // Each base descriptor's measures on the two halves of the split (--split), from the same distances: the figures on the
  // half a parameter was chosen on beside those on the half it was not (not for re-ranked rows, whose diffusion ran on the whole).
  ResultsTable halves;
  halves.name = "tuning_split";
  halves.title = std::string("The same distances on the tuning and test halves (") + (meshes ? "models of each class" : "classes") +
                 " alternating; --split tuning|test; parameters chosen on the tuning half: docs/methods)";
  halves.source = t.source;
  halves.addColumn("dataset").addColumn("descriptor").addColumn("half").addColumn("queries").addColumn("nn").addColumn("ft").addColumn("dcg")
      .addColumn("bullseye", "%");
  int step = 0;
  // Base distances already computed in this run, for the re-ranked rows (NAME+diffusion beside NAME).
  std::map<std::string, std::pair<DistanceRun, bool>> computed;
  for (const std::string& name : names) {
    reportProgress(ctx.progress, step++ / static_cast<double>(names.size()), "retrieval: " + name + " on " + set.name);
    const auto [baseName, rerank] = splitRerank(name);
    const ProgressFn sub = [&](double f, const std::string& m) {
      return !ctx.progress || ctx.progress((step - 1 + f) / static_cast<double>(names.size()), "retrieval: " + name + ": " + m);
    };
    // Cached distances (not for galif: its speed rows time the index build itself).
    auto known = computed.find(baseName);
    if (known == computed.end()) {
      const bool cacheable = ctx.cache && baseName != "galif";
      const std::string key = cacheable ? distanceCacheKey(baseName, descriptorParamsText(baseName) + (meshes ? "|mesh" : "|silhouette v1"), set.files) : "";
      const std::optional<CachedDistances> cached = cacheable ? loadCachedDistances(key) : std::nullopt;
      DistanceRun fresh;
      const bool hit = cached && cached->D.rows() == N && cached->D.cols() == N;
      if (hit) {
        fresh.D = cached->D, fresh.msDescriptor = cached->msDescriptor, fresh.msQuery = cached->msQuery;
      } else {
        fresh = meshes ? meshDistances(baseName, models, set, ctx.quick, sub) : silhouetteDistances(baseName, shapes, set, sub);
        if (cacheable) storeCachedDistances(key, {fresh.D, fresh.msDescriptor, fresh.msQuery});
      }
      known = computed.emplace(baseName, std::make_pair(std::move(fresh), hit)).first;
    }
    DistanceRun run = known->second.first;
    const bool fromCache = known->second.second;
    double rerankMs = -1;
    if (rerank) { // re-ranked from the base distances; rerank_ms is the re-ranking's alone (median of 3)
      reportProgress(ctx.progress, (step - 0.5) / static_cast<double>(names.size()), "retrieval: re-ranking " + baseName + " by diffusion");
      Eigen::MatrixXd reranked;
      rerankMs = measure([&] { reranked = diffusionRerank(run.D); }, 3, 0).medianMs;
      run.D = std::move(reranked);
      run.index.reset(); // the speed rows belong to the base descriptor
    }
    const Eigen::MatrixXd& D = run.D;
    const double msDescriptor = run.msDescriptor, msQuery = run.msQuery;
    const RetrievalSummary s = evaluateRetrieval(D, set.classes);
    const bool kimiaSet = set.name == "kimia99";
    const bool noBullseye = kimiaSet || meshes; // the bull's-eye is the 2D protocols' (EVALUATION.md)
    const double be = noBullseye ? 0.0 : 100.0 * bullseye(D, set.classes, 40);
    const auto pub = publishedBullseye().find(name);
    const auto* psbPublished = set.name == "psb" ? publishedPsb(name) : nullptr; // the PSB test set's figures, beside PSB runs only
    t.addRow({{"dataset", datasetLabel + halfLabel},
              {"descriptor", name},
              {"queries", static_cast<long long>(s.queries)},
              {"nn", s.nn},
              {"ft", s.ft},
              {"st", s.st},
              {"e", s.e},
              {"dcg", s.dcg},
              {"map", s.map},
              {"bullseye", noBullseye ? Cell(std::string("-")) : Cell(be)},
              {"published_bullseye", set.name == "mpeg7" && pub != publishedBullseye().end() ? Cell(pub->second) : Cell(std::string("-"))},
              {"published_nn", psbPublished ? Cell(psbPublished->first) : Cell(std::string("-"))},
              {"published_dcg", psbPublished ? Cell(psbPublished->second) : Cell(std::string("-"))},
              {"ms_per_query", msQuery},
              {"ms_per_descriptor", msDescriptor},
              {"rerank_ms", rerank ? Cell(rerankMs) : Cell(std::string("-"))},
              {"from_cache", std::string(fromCache ? "yes" : "no")}});
    if (!halved && !rerank && baseName != "galif") {
      for (const std::string half : {"tuning", "test"}) {
        const std::vector<int> members = halfMembers(set.classes, half, meshes);
        if (members.size() < 2) continue;
        std::vector<int> classes;
        for (const int i : members) classes.push_back(set.classes[static_cast<std::size_t>(i)]);
        const Eigen::MatrixXd Dh = D(members, members);
        const RetrievalSummary hs = evaluateRetrieval(Dh, classes);
        halves.addRow({{"dataset", datasetLabel},
                       {"descriptor", name},
                       {"half", half},
                       {"queries", static_cast<long long>(hs.queries)},
                       {"nn", hs.nn},
                       {"ft", hs.ft},
                       {"dcg", hs.dcg},
                       {"bullseye", noBullseye ? Cell(std::string("-")) : Cell(100.0 * bullseye(Dh, classes, 40))}});
      }
    }
    if (run.index) { // the GALIF speed rows (<= 20 ms, <= 10 ms for 100 x 32, build <= 60 s for 100 x 32)
      const SketchIndex& idx = *run.index;
      const long long models = static_cast<long long>(idx.models.size()), views = idx.viewCount();
      const TimingStats desc = measure([&] { (void)describeDrawing(idx, run.sketch); }, 15, 2);
      const TermCounts q = describeDrawing(idx, run.sketch);
      const TimingStats query = measure([&] { (void)retrieve(idx, q, 10); }, 50, 3);
      const double per100 = 100.0 / static_cast<double>(models);
      const auto row = [&](const std::string& op, const TimingStats& st, bool scales, double target) {
        const double p100 = scales ? st.medianMs * per100 : st.medianMs;
        speed.addRow({{"operation", op}, {"models", models}, {"views", views}, {"median_ms", st.medianMs}, {"min_ms", st.minMs},
                      {"per_100_models_ms", p100}, {"target_ms", target}, {"within_target", std::string(p100 <= target ? "yes" : "no")}});
      };
      row("GALIF descriptor of a 256x256 sketch (features + words)", desc, false, 20.0);
      row("query: rank the index, best view per model", query, true, 10.0);
      TimingStats build;
      build.medianMs = build.minMs = build.maxMs = run.buildSeconds * 1000.0;
      row("index build: vocabulary, line drawings, GALIF; " + std::to_string(cv::getNumThreads()) + " threads (one run)", build, true, 60000.0);
    }
    if (kimiaSet) {
      const auto ranks = kimiaRanks(D, set.classes);
      std::vector<Cell> row;
      row.emplace_back(std::string(name));
      for (int r : ranks) row.push_back(static_cast<long long>(r));
      kimia.rows.push_back(row);
    }
    if (rerank) { // the sweep around the defaults, from the same base distances
      const DiffusionParams def;
      for (const int k : {5, 10, 15, 20})
        for (const double alpha : {0.25, 0.4, 0.6})
          for (const int iterations : {5, 10, 20}) {
            DiffusionParams dp = def;
            dp.neighbours = k, dp.alpha = alpha, dp.iterations = iterations;
            const Eigen::MatrixXd R = diffusionRerank(known->second.first.D, dp);
            const RetrievalSummary rs = evaluateRetrieval(R, set.classes);
            Cell top10 = std::string("-");
            if (kimiaSet) {
              long long sum = 0;
              for (int c : kimiaRanks(R, set.classes)) sum += c;
              top10 = sum;
            }
            const bool isDefault = k == def.neighbours && alpha == def.alpha && iterations == def.iterations;
            sweep.addRow({{"descriptor", name}, {"neighbours", static_cast<long long>(k)}, {"alpha", alpha},
                          {"iterations", static_cast<long long>(iterations)}, {"nn", rs.nn}, {"ft", rs.ft},
                          {"bullseye", noBullseye ? Cell(std::string("-")) : Cell(100.0 * bullseye(R, set.classes, 40))},
                          {"kimia_top10", top10}, {"default", std::string(isDefault ? "yes" : "")}});
          }
    }
    ChartSeries series{name, {}, {}, {}};
    for (int j = 0; j < 20; ++j) {
      if (s.prQueries[static_cast<std::size_t>(j)] == 0) continue; // no query has that many relevant items to sample
      series.x.push_back((j + 1) / 20.0);
      series.y.push_back(s.pr[static_cast<std::size_t>(j)]);
    }
    pr.series.push_back(series);
  }
  out.summary = meshes
      ? "Every model queried against the rest (micro averages of the PSB measures, EVALUATION.md). d2: the D2 shape distribution "
        "(200,000 seeded surface point pairs, distances over their mean, 64 bins to 3, L1); shd: spherical harmonics energies "
        "(a 64^3 grid of the Gaussian, sigma " + shown(ShdParams{}.edtSigma) + " voxels chosen on the tuning half of the models, of the distance "
        "to the surface, 32 shells, l <= 16, L2); lfd: light fields "
        "(" + std::to_string(LfdParams{}.lightFields) + " camera sets of 10 dodecahedron silhouettes at 128 px, Zernike order 10 + 10 Fourier magnitudes, L1, minimum over the 60 rotations "
        "and the 10 x 10 pairs of camera sets, as Chen et al.); "
        "spectrum: the MPEG-7 3D shape spectrum (shape index of the principal curvatures, 100 bins + planar + singular, area-weighted, L1); "
        "esf, vfh: PCL 1.13's ESF and VFH on 4,000 seeded surface samples (L1; ESF's 20,000 point triples from a stream of the same seed, not PCL's clock-seeded std::rand); "
        "galif: one synthetic sketch per model (a random ring view turned by up to 10 degrees, wobbled, broken and over-stroked lines) "
        "against the GALIF index of every model's 32 line-drawing views, the sketched model held apart; ms_per_descriptor is per "
        "view for galif, whose speed rows (galif_speed) time the index built for the measures. Published figures: the full PSB test "
        "set (ours is a 14-class subset: compare the order, not the values). Distance matrices are cached (from_cache). "
        "With galif, the sketch_queries table: per model three sketch-like queries (a random camera between the views, "
        "elevation -20 to 30; the outline alone, or with half the interior lines; wobbled, broken, over-stroked; jittered fill and offset) "
        "against the full, the outline and the both-drawings index (IndexParams::outlineViews: the better or the mean of a view's two cosines), "
        "with GALIF alone, the aspect term, the region layout (region_layout.h) and both, and the eye-level prior (steep_view_weight); "
        "p_at_1 etc. follow the sketch protocol (the query's own model is a target), held_out_* leave it out, human_at_1 is the share "
        "of human queries with a human first, makehuman_human_at_1 the same for MakeHuman bodies outside the index. Seeds: d2 " +
            std::to_string(D2Params{}.seed) + ", shd " + std::to_string(ShdParams{}.seed) + ", lfd " + std::to_string(LfdParams{}.seed) +
            ", esf and vfh " + std::to_string(PclGlobalParams{}.seed) + " (their surface samples; ESF's triples too); galif's synthetic "
            "sketch of model i 1000 + i; sketch queries " + std::to_string(SketchQueryOptions{}.seed) + " (per query a seed of it, the model and the query's number)."
      : "Silhouettes as given (non-zero = shape; dark-on-light ones inverted), each descriptor on every shape, every shape queried "
        "against the rest. nn, ft, st, e, dcg, map: micro averages of the PSB measures "
        "(EVALUATION.md); bull's-eye: same-class shapes among the 40 nearest (itself included) over 20 per query. "
        "fd: centroid-distance Fourier descriptor (128 samples, 32 magnitudes / F0, L2); zernike: moment magnitudes up to "
        "order 12 on a 96 x 96 lattice over the unit disk around the centroid (L2); art: the MPEG-7 angular radial transform (3 x 12, L1); "
        "sc: shape context (100 contour points, 5 x 12 log-polar bins in each point's tangent frame, chi-square, the optimal assignment's mean cost; no TPS warps; sc+mirror also matches the mirror image, sc+ordered aligns the contours in order by DP, sc+absolute uses the image frame); "
        "css: curvature scale space peaks of a 200-point contour with circularity and eccentricity, shift- and mirror-aligned matching; "
        "sift-bof: OpenCV SIFT keypoints of the blurred silhouette, a 200-word k-means vocabulary of the set's own features "
        "(k-means seeded " + std::to_string(SiftBofParams{}.seed) + "), tf-idf, 1 - cosine; idsc: the inner-distance shape context (Ling & Jacobs 2007: shortest paths inside the silhouette through "
        "the 100 contour samples, " + std::to_string(innerDistanceShapeContextParams().radialBins) + " x " +
        std::to_string(innerDistanceShapeContextParams().angularBins) + " log-distance and inner-angle bins in the tangent frame, chi-square, "
        "the order-preserving DP alignment from 8 start points at a skip cost of " + shown(innerDistanceShapeContextParams().skipCost) +
        "; the bins and the skip cost chosen on MPEG-7's tuning half, --split tuning, the rest Ling & Jacobs'); NAME+diffusion: NAME's distance matrix re-ranked by the "
        "locally constrained diffusion process (Yang, Koknar-Tezel & Latecki 2009; " + diffusionDefaultsText() + ", chosen on "
        "Tari-1000), rerank_ms its own time (median of 3; the matching's time is NAME's), diffusion_sweep its parameters around the "
        "defaults. tuning_split: the same distances on the two halves (--split tuning|test). Published figures from the papers (EVALUATION.md). "
        "Distance matrices are cached (from_cache).";
  out.tables.push_back(t);
  if (meshes && std::find(names.begin(), names.end(), "galif") != names.end()) {
    MeshSet m;
    m.name = set.name, m.folder = set.folder, m.files = set.files, m.classes = set.classes, m.classNames = set.classNames;
    ResultsTable q = sketchQueryTable(spec, m, models, ctx.quick, ctx.progress);
    q.name = "sketch_queries";
    out.tables.push_back(q);
    if (ctx.galifSweep) out.tables.push_back(galifSweepTable(spec, m, models, ctx.quick, ctx.progress));
  }
  if (!halves.rows.empty()) out.tables.push_back(halves);
  if (!kimia.rows.empty()) out.tables.push_back(kimia);
  if (!sweep.rows.empty()) out.tables.push_back(sweep);
  if (!speed.rows.empty()) out.tables.push_back(speed);
  out.charts.push_back({pr, "retrieval_pr_" + set.name + ".png"});
  return out;
}

SectionResult sketchRetrievalSection(const ReportContext& ctx) {
  SectionResult out;
  std::vector<std::string> specs = {"cgal"};
  const auto root = datasetsRoot();
  if (!ctx.quick && root) {
    if (std::filesystem::exists(*root + "/psb-dev")) specs.push_back("psb");
    if (std::filesystem::exists(*root + "/makehuman-hm08")) specs.push_back("makehuman");
  }
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const std::string& spec = specs[k];
    const ProgressFn sub = [&](double f, const std::string& m) {
      return !ctx.progress || ctx.progress((static_cast<double>(k) + f) / static_cast<double>(specs.size()), spec + ": " + m);
    };
    const MeshSet set = loadMeshSet(spec, ctx.quick ? 4 : 0, sub);
    std::vector<TriMesh> models;
    for (const std::string& f : set.files) models.push_back(readMesh(f));
    out.tables.push_back(sketchQueryTable(spec, set, models, ctx.quick, sub));
  }
  out.summary = "Per model of each template collection, sketch-like queries (evaluation/sketch_queries.h: a random camera between the "
                "indexed views, elevation -20 to 30 degrees; the outline alone or with half the interior lines; wobbled, broken and "
                "over-stroked; jittered fill and offset) against the full, the outline and the both-drawings index of the collection "
                "(outline views beside the full ones, a view scoring the better or the mean of its two cosines: the mean is the default), "
                "with GALIF alone, the aspect term, the region layout (the default, 0.75) and both, and the eye-level prior "
                "(steep_view_weight: the scores of the +-45 degree views scaled). p_at_1 etc.: the sketch protocol (the query's own "
                "model is a target); held_out_*: without it; human_at_1: human queries with a human first; makehuman_human_at_1: "
                "MakeHuman bodies outside the index drawn the same way, with a human first. The defaults were chosen on the CGAL set (the highest mean p_at_1 of the two sketch kinds) and are reported on the PSB subset. "
                "The PSB subset and the MakeHuman set are measured where ../shared/datasets (or SKETCHBENCH_DATASETS) holds them, "
                "in full runs" + std::string(ctx.quick ? "; this quick run: the CGAL set's first 4 classes, 4 views per circle, 300 words." : ".");
  return out;
}

} // namespace sb
