// Report section "retrieval" (issue 4; EVALUATION.md): 2D descriptors on a
// silhouette data set (MPEG-7 by default, Kimia-99, Tari-1000): the PSB
// measures, the bull's-eye (MPEG-7, Tari) or the ranks 1-10 (Kimia-99), the
// 20-point precision-recall curve, and the time per descriptor and per query,
// with the published figures beside ours. Built so far: Fourier (fd),
// Zernike (zernike) and ART (art); the other descriptors of the issue are not.
#include <algorithm>
#include <filesystem>
#include <map>

#include <opencv2/core.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/descriptors/shape2d.h"
#include "algorithms/descriptors/shape3d.h"
#include "algorithms/retrieval/sketch_index.h"
#include "workbench/filters/mesh_io.h"
#include "datasets/dataset_paths.h"
#include "datasets/shape_sets.h"
#include "evaluation/report.h"
#include "evaluation/retrieval_metrics.h"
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
  static const std::map<std::string, double> p = {{"zernike", 70.22}, {"css", 75.44}, {"sc", 76.51}};
  return p;
}

} // namespace

static std::vector<std::string> builtDescriptors2d() { return {"fd", "zernike", "art"}; }
static std::vector<std::string> builtDescriptors3d() { return {"d2", "shd", "lfd", "galif"}; }

namespace {

// The PSB test set's published micro NN and DCG (Shilane et al. 2004; EVALUATION.md), as fractions.
const std::pair<double, double>* publishedPsb(const std::string& name) {
  static const std::map<std::string, std::pair<double, double>> p = {{"lfd", {0.657, 0.643}}, {"shd", {0.556, 0.584}}, {"d2", {0.311, 0.434}}};
  const auto it = p.find(name);
  return it == p.end() ? nullptr : &it->second;
}

struct DistanceRun {
  Eigen::MatrixXd D;
  double msDescriptor = 0, msQuery = 0; // per descriptor on one thread; per query against all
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

DistanceRun silhouetteDistances(const std::string& name, const std::vector<cv::Mat>& shapes, const ShapeSet& set) {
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
    for (int i = 0; i < N; ++i) sources.push_back({"m" + std::to_string(i), set.files[static_cast<std::size_t>(i)], "", set.classes[static_cast<std::size_t>(i)]});
    Timer tb;
    const SketchIndex idx = buildIndex(sources, [&](const ModelSource& s) {
      return models[static_cast<std::size_t>(&s - sources.data())]; // buildIndex hands out references into `sources`
    }, p, set.name, 0, 1, [&](double f, const std::string& m) { return !progress || progress(0.8 * f, m); });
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
    return r;
  }
  std::vector<Eigen::VectorXd> d(static_cast<std::size_t>(N));
  std::vector<LightField> lf(name == "lfd" ? static_cast<std::size_t>(N) : 0);
  Timer td;
  throwFirstError(describeAll(N, [&](int i) {
    const TriMesh& m = models[static_cast<std::size_t>(i)];
    if (name == "lfd") lf[static_cast<std::size_t>(i)] = lightFieldDescriptor(m);
    else if (name == "shd") d[static_cast<std::size_t>(i)] = sphericalHarmonicsDescriptor(m);
    else d[static_cast<std::size_t>(i)] = d2Descriptor(m);
  }), set.files);
  r.msDescriptor = td.milliseconds() * cv::getNumThreads() / N;
  Timer tq;
  cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& range) {
    for (int i = range.start; i < range.end; ++i)
      for (int j = 0; j < N; ++j)
        r.D(i, j) = name == "lfd" ? lightFieldDistance(lf[static_cast<std::size_t>(i)], lf[static_cast<std::size_t>(j)])
                    : name == "shd" ? descriptorDistance(d[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(j)])
                                    : descriptorDistanceL1(d[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(j)]);
  });
  r.msQuery = tq.milliseconds() * cv::getNumThreads() / N;
  return r;
}

} // namespace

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
  const bool meshes = kind == "psb" || kind == "cgal";
  ShapeSet set;
  if (meshes) { // a PSB-style mesh collection: the 3D descriptors
    const MeshSet m = loadMeshSet(spec, ctx.quick ? 4 : 0);
    set.name = m.name, set.folder = m.folder, set.files = m.files, set.classes = m.classes, set.classNames = m.classNames;
  } else {
    set = loadShapeSet(spec, ctx.quick ? 10 : 0);
  }
  std::vector<std::string> names = ctx.descriptors.empty() ? (meshes ? builtDescriptors3d() : builtDescriptors2d()) : ctx.descriptors;
  for (const auto& n : names) {
    const auto built = meshes ? builtDescriptors3d() : builtDescriptors2d();
    if (std::find(built.begin(), built.end(), n) == built.end())
      throw Error(ErrorCode::InvalidArgument, "descriptor '" + n + "' is not built for " + set.name +
                                                  " (built: fd, zernike, art for silhouettes; d2, shd, lfd, galif for meshes; sc, css, sift-bof, spectrum, esf, vfh are not yet)");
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
            (meshes ? " models, " : " shapes, ") + std::to_string(set.classNames.size()) + " classes)";
  t.source = ctx.command.empty() ? "sketchbench bench retrieval --dataset " + spec : ctx.command;
  t.addColumn("dataset").addColumn("descriptor").addColumn("queries").addColumn("nn").addColumn("ft").addColumn("st").addColumn("e")
      .addColumn("dcg").addColumn("map").addColumn("bullseye", "%").addColumn("published_bullseye", "%").addColumn("published_nn")
      .addColumn("published_dcg").addColumn("ms_per_query", "ms").addColumn("ms_per_descriptor", "ms");
  ResultsTable kimia;
  kimia.name = "kimia99";
  kimia.title = "Kimia-99: correct matches at ranks 1-10 (of 99)";
  kimia.source = t.source;
  kimia.addColumn("descriptor");
  for (int r = 1; r <= 10; ++r) kimia.addColumn("rank" + std::to_string(r));
  ChartSpec pr;
  pr.type = ChartType::Line;
  pr.title = "Precision-recall on " + set.name;
  pr.xLabel = "recall";
  pr.yLabel = "precision";
  int step = 0;
  for (const std::string& name : names) {
    reportProgress(ctx.progress, step++ / static_cast<double>(names.size()), "retrieval: " + name + " on " + set.name);
    const ProgressFn sub = [&](double f, const std::string& m) {
      return !ctx.progress || ctx.progress((step - 1 + f) / static_cast<double>(names.size()), "retrieval: " + name + ": " + m);
    };
    const DistanceRun run = meshes ? meshDistances(name, models, set, ctx.quick, sub) : silhouetteDistances(name, shapes, set);
    const Eigen::MatrixXd& D = run.D;
    const double msDescriptor = run.msDescriptor, msQuery = run.msQuery;
    const RetrievalSummary s = evaluateRetrieval(D, set.classes);
    const bool kimiaSet = set.name == "kimia99";
    const bool noBullseye = kimiaSet || meshes; // the bull's-eye is the 2D protocols' (EVALUATION.md)
    const double be = noBullseye ? 0.0 : 100.0 * bullseye(D, set.classes, 40);
    const auto pub = publishedBullseye().find(name);
    t.addRow({{"dataset", set.name + (ctx.quick ? (meshes ? " (first 4 classes)" : " (first 10 classes)") : "")},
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
              {"published_nn", publishedPsb(name) ? Cell(publishedPsb(name)->first) : Cell(std::string("-"))},
              {"published_dcg", publishedPsb(name) ? Cell(publishedPsb(name)->second) : Cell(std::string("-"))},
              {"ms_per_query", msQuery},
              {"ms_per_descriptor", msDescriptor}});
    if (kimiaSet) {
      const auto ranks = kimiaRanks(D, set.classes);
      std::vector<Cell> row = {std::string(name)};
      for (int r : ranks) row.push_back(static_cast<long long>(r));
      kimia.rows.push_back(row);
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
        "(64^3 surface voxels blurred by sigma 1.4, 32 shells, l <= 16, L2); lfd: light field (10 dodecahedron silhouettes at 128 px, Zernike "
        "order 10 + 10 Fourier magnitudes, L1, minimum over the 60 rotations; one light field per model where Chen et al. use 10); "
        "galif: one synthetic sketch per model (a random ring view turned by up to 10 degrees, wobbled, broken and over-stroked lines) "
        "against the GALIF index of every model's 32 line-drawing views, the sketched model held apart; ms_per_descriptor is per "
        "view for galif. Published figures: the full PSB test set (ours is a 14-class subset: compare the order, not the values)."
      : "Silhouettes as given (non-zero = shape; dark-on-light ones inverted), each descriptor on every shape, Euclidean "
        "distances, every shape queried against the rest. nn, ft, st, e, dcg, map: micro averages of the PSB measures "
        "(EVALUATION.md); bull's-eye: same-class shapes among the 40 nearest (itself included) over 20 per query. "
        "fd: centroid-distance Fourier descriptor (128 samples, 32 magnitudes / F0); zernike: moment magnitudes up to "
        "order 12 on a 96 x 96 lattice over the unit disk around the centroid; art: the MPEG-7 angular radial transform (3 x 12, L1). "
        "Published figures from the papers (EVALUATION.md). sc, css and sift-bof are not built yet.";
  out.tables.push_back(t);
  if (!kimia.rows.empty()) out.tables.push_back(kimia);
  out.charts.push_back({pr, "retrieval_pr_" + set.name + ".png"});
  return out;
}

} // namespace sb
