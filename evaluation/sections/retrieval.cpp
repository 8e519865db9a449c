// Report section "retrieval" (issue 4; EVALUATION.md): 2D descriptors on a
// silhouette data set (MPEG-7 by default, Kimia-99, Tari-1000): the PSB
// measures, the bull's-eye (MPEG-7, Tari) or the ranks 1-10 (Kimia-99), the
// 20-point precision-recall curve, and the time per descriptor and per query,
// with the published figures beside ours. Built so far: Fourier (fd),
// Zernike (zernike) and ART (art); the other descriptors of the issue are not.
#include <filesystem>
#include <map>

#include <opencv2/core.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/descriptors/shape2d.h"
#include "algorithms/descriptors/shape3d.h"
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
  const bool meshes = resolveDataset(spec).name == "psb";
  ShapeSet set;
  if (meshes) { // a PSB-style mesh collection: the 3D descriptors
    const MeshSet m = loadMeshSet(spec, ctx.quick ? 4 : 0);
    set.name = m.name, set.folder = m.folder, set.files = m.files, set.classes = m.classes, set.classNames = m.classNames;
  } else {
    set = loadShapeSet(spec, ctx.quick ? 10 : 0);
  }
  std::vector<std::string> names = ctx.descriptors.empty() ? (meshes ? std::vector<std::string>{"d2"} : builtDescriptors2d()) : ctx.descriptors;
  for (const auto& n : names) {
    const bool known = meshes ? n == "d2" : (n == "fd" || n == "zernike" || n == "art");
    if (!known)
      throw Error(ErrorCode::InvalidArgument, "descriptor '" + n + "' is not built for " + set.name +
                                                  " (built: fd, zernike, art for silhouettes, d2 for meshes; sc, css, sift-bof, galif, lfd, shd, spectrum, esf, vfh are not yet)");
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
  t.title = "2D descriptors on " + set.name + " (" + std::to_string(N) + " shapes, " + std::to_string(set.classNames.size()) + " classes)";
  t.source = ctx.command.empty() ? "sketchbench bench retrieval --dataset " + spec : ctx.command;
  t.addColumn("dataset").addColumn("descriptor").addColumn("queries").addColumn("nn").addColumn("ft").addColumn("st").addColumn("e")
      .addColumn("dcg").addColumn("map").addColumn("bullseye", "%").addColumn("published_bullseye", "%").addColumn("ms_per_query", "ms")
      .addColumn("ms_per_descriptor", "ms");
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
    std::vector<Eigen::VectorXd> d(static_cast<std::size_t>(N));
    std::vector<std::string> errors(static_cast<std::size_t>(N));
    Timer td;
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& range) {
      for (int i = range.start; i < range.end; ++i) {
        try {
          if (meshes) {
            d[static_cast<std::size_t>(i)] = d2Descriptor(models[static_cast<std::size_t>(i)]);
            continue;
          }
          const cv::Mat& sh = shapes[static_cast<std::size_t>(i)];
          d[static_cast<std::size_t>(i)] = name == "fd" ? fourierDescriptor(sh) : name == "art" ? artDescriptor(sh) : zernikeDescriptor(sh);
        } catch (const Error& e) {
          errors[static_cast<std::size_t>(i)] = e.what();
        }
      }
    });
    const double msDescriptor = td.milliseconds() * cv::getNumThreads() / N; // per descriptor on one thread
    for (int i = 0; i < N; ++i)
      if (!errors[static_cast<std::size_t>(i)].empty()) throw Error(ErrorCode::InvalidArgument, set.files[static_cast<std::size_t>(i)] + ": " + errors[static_cast<std::size_t>(i)]);
    Timer tq;
    Eigen::MatrixXd D(N, N);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        D(i, j) = name == "art" || name == "d2" ? descriptorDistanceL1(d[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(j)])
                                : descriptorDistance(d[static_cast<std::size_t>(i)], d[static_cast<std::size_t>(j)]);
    const RetrievalSummary s = evaluateRetrieval(D, set.classes);
    const double msQuery = tq.milliseconds() / N;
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
  out.summary = "Silhouettes as given (non-zero = shape; dark-on-light ones inverted), each descriptor on every shape, Euclidean "
                "distances, every shape queried against the rest. nn, ft, st, e, dcg, map: micro averages of the PSB measures "
                "(EVALUATION.md); bull's-eye: same-class shapes among the 40 nearest (itself included) over 20 per query. "
                "fd: centroid-distance Fourier descriptor (128 samples, 32 magnitudes / F0); zernike: moment magnitudes up to "
                "order 12 on a 96 x 96 lattice over the unit disk around the centroid; art: the MPEG-7 angular radial transform (3 x 12, L1); "
                "d2 (meshes): the D2 shape distribution (200,000 seeded surface point pairs, distances over their mean, 64 bins to 3, L1). Published figures from the papers "
                "(EVALUATION.md). The descriptors sc, css, sift-bof, galif and the 3D ones are not built yet.";
  out.tables.push_back(t);
  if (!kimia.rows.empty()) out.tables.push_back(kimia);
  out.charts.push_back({pr, "retrieval_pr_" + set.name + ".png"});
  return out;
}

} // namespace sb
