#include "workbench/cli/commands/retrieval.h"
#include "workbench/cli/commands/command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/timer.h"
#include "algorithms/retrieval/sketch_index.h"
#include "algorithms/retrieval/upright_frame.h"
#include "datasets/dataset_paths.h"
#include "datasets/model_collection.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace sb::cli {

struct RetrievalCommands::Options {
  CLI::App *build = nullptr, *merge = nullptr, *info = nullptr, *retrieve = nullptr, *views = nullptr, *frames = nullptr;
  std::string dataset, out, shard = "0/1", vocabularyFrom, index, sketch, mesh, up, front, queryPng;
  std::vector<std::string> inputs;
  std::vector<double> elevations;
  int azimuths = 8, size = 256, vocabulary = 1000, trainingModels = 24, maxClasses = 0, top = 10;
  double aspectWeight = ViewShapeOptions{}.aspectWeight, layoutWeight = ViewShapeOptions{}.layoutWeight,
         steepViewWeight = ViewShapeOptions{}.steepViewWeight;
  std::string fusion = ViewShapeOptions{}.fusion == DrawingFusion::Mean ? "mean" : "better";
  bool noSuggestive = false, outline = false, noOutlineViews = false;
};

RetrievalCommands::RetrievalCommands(CLI::App& app) : o_(std::make_unique<Options>()) {
  Options& o = *o_;
  auto* idx = app.add_subcommand("index", "the sketch-retrieval index (thesis 3.3.2): line-drawing views, GALIF bags of words");
  idx->require_subcommand(1);
  o.build = idx->add_subcommand("build", "build an index (or one shard of it) of a mesh collection");
  o.build->add_option("--dataset", o.dataset, "psb:DIR (Class/m<id>.obj + .cla), makehuman:DIR (a MakeHuman data folder or Class/<mesh> folders), cgal (the embedded default) or variants:N (N generated variants of the CGAL set: scale runs)")->required();
  o.build->add_option("--out", o.out, "the index file to write")->required();
  o.build->add_option("--shard", o.shard, "build shard i of n (0-based), e.g. 3/8; merge the shards with 'index merge'");
  o.build->add_option("--elevations", o.elevations, "camera circles' elevations in degrees (default -45,-15,15,45)")->delimiter(',');
  o.build->add_option("--azimuths", o.azimuths, "views per circle (default 8)");
  o.build->add_option("--size", o.size, "view image side in pixels (default 256)");
  o.build->add_option("--vocabulary", o.vocabulary, "visual words (default 1000)");
  o.build->add_option("--training-models", o.trainingModels, "models that train the vocabulary (default 24)");
  o.build->add_option("--vocabulary-from", o.vocabularyFrom, "reuse the vocabulary (and parameters) of this index instead of training one");
  o.build->add_option("--max-classes", o.maxClasses, "only the first N classes (quick runs)");
  o.build->add_flag("--no-suggestive", o.noSuggestive, "silhouette and occluding contours only");
  o.build->add_flag("--outline", o.outline, "the silhouette alone (for outline sketches)");
  o.build->add_flag("--no-outline-views", o.noOutlineViews,
                    "only the full line drawing of each view, without its outline alone beside it (a view then scores its one drawing)");
  o.merge = idx->add_subcommand("merge", "merge the shards of one build into one index");
  o.merge->add_option("inputs", o.inputs, "shard index files")->required();
  o.merge->add_option("--out", o.out, "the merged index file")->required();
  o.info = idx->add_subcommand("info", "print an index's parameters and models as JSON");
  o.info->add_option("index", o.index, "index file")->required();
  o.retrieve = app.add_subcommand("retrieve", "rank an index's models for a sketch (JSON: model, class, best view, camera, score)");
  o.retrieve->add_option("--index", o.index, "index file")->required();
  o.retrieve->add_option("--sketch", o.sketch, "a sketch JSON or an image of a drawing")->required();
  o.retrieve->add_option("--top", o.top, "how many models (default 10)");
  o.retrieve->add_option("--aspect-weight", o.aspectWeight,
                         "weight of the drawing-shape term (0 = plain GALIF; default " + std::to_string(ViewShapeOptions{}.aspectWeight) + ")");
  o.retrieve->add_option("--layout-weight", o.layoutWeight,
                         "weight of the region-layout term in [0, 1] (0 = plain GALIF; default " + std::to_string(ViewShapeOptions{}.layoutWeight) + ")")
      ->check(CLI::Range(0.0, 1.0));
  o.retrieve->add_option("--steep-view-weight", o.steepViewWeight,
                         "scale of the scores of views from the steep camera circles (|elevation| > " + std::to_string(ViewShapeOptions{}.eyeLevelDeg) +
                             " degrees) in (0, 1]: people draw near eye level (default " + std::to_string(ViewShapeOptions{}.steepViewWeight) + ")")
      ->check(CLI::Range(1e-6, 1.0));
  o.retrieve->add_option("--fusion", o.fusion, "with an index of outline views: a view scores the mean of its two drawings' cosines (mean) or the better one (better); default " + o.fusion)
      ->check(CLI::IsMember({"mean", "better"}));
  o.retrieve->add_option("--query-png", o.queryPng, "also write what the index compares: the fitted query drawing beside the region it encloses (PNG)");
  o.retrieve->add_option("--out", o.out, "write the JSON there instead of stdout");
  o.frames = app.add_subcommand("frames", "estimate each model's upright frame (up, front) and compare it with the data set's convention; "
                                          "--out writes the estimates as a frames.json to put beside the meshes (and edit)");
  o.frames->add_option("--dataset", o.dataset, "a mesh collection: cgal, psb:DIR, makehuman:DIR (Class/<mesh> folders)")->required();
  o.frames->add_option("--max-classes", o.maxClasses, "only the first N classes");
  o.frames->add_option("--out", o.out, "write the estimated frames there (a sketchbench-frames file)");
  o.views = app.add_subcommand("views", "render a mesh's line-drawing views (thesis Fig. 20) as PNG files and cameras.json");
  o.views->add_option("--mesh", o.mesh, "mesh file or cgal:NAME")->required();
  o.views->add_option("--out", o.out, "output folder")->required();
  o.views->add_option("--elevations", o.elevations, "elevations in degrees (default -45,-15,15,45)")->delimiter(',');
  o.views->add_option("--azimuths", o.azimuths, "views per circle (default 8)");
  o.views->add_option("--size", o.size, "image side (default 256)");
  o.views->add_flag("--no-suggestive", o.noSuggestive, "silhouette and occluding contours only");
  o.views->add_flag("--outline", o.outline, "the silhouette alone");
  o.views->add_option("--up", o.up, "the model's up axis, e.g. +Z (default: the data set's convention, datasets/default/cgal_frames.json)");
  o.views->add_option("--front", o.front, "the model's front axis, e.g. -Y (with --up)");
}

RetrievalCommands::~RetrievalCommands() = default;

namespace {

void emit(const ojson& j, const std::string& out) {
  const std::string text = j.dump(2) + "\n";
  if (out.empty()) std::cout << text;
  else atomicWriteFile(out, text);
}

ProgressFn progressLines() {
  const bool tty = ::isatty(STDERR_FILENO);
  return [tty, last = std::string()](double f, const std::string& msg) mutable {
    if (tty) std::fprintf(stderr, "\r[%3d%%] %-60.60s%s", static_cast<int>(100 * f), msg.c_str(), f >= 1.0 ? "\n" : "");
    else if (msg != last) std::fprintf(stderr, "[%3d%%] %s\n", static_cast<int>(100 * f), msg.c_str());
    last = msg;
    return true;
  };
}

ojson indexSummary(const SketchIndex& idx, const std::string& path) {
  std::size_t nnz = 0;
  for (const auto& m : idx.models)
    for (const auto& v : m.views) nnz += v.size();
  return {{"index", path},
          {"format_version", kIndexFormatVersion},
          {"dataset", idx.dataset},
          {"shard", std::to_string(idx.shard) + "/" + std::to_string(idx.shards)},
          {"collection_size", idx.collectionSize},
          {"models", idx.models.size()},
          {"views_per_model", idx.viewCount()},
          {"outline_views", storesOutlines(idx.params)},
          {"words", idx.vocabulary.rows()},
          {"dimension", idx.vocabulary.cols()},
          {"stored_words", nnz},
          {"bytes", path.empty() ? 0 : fileSize(path)},
          {"params", nlohmann::ordered_json::parse(toJson(idx.params).dump())}};
}

std::string meshPathOf(const std::string& spec) { return spec.rfind("cgal:", 0) == 0 ? cgalMesh(spec.substr(5)) : spec; }

} // namespace

bool RetrievalCommands::parsed() const {
  const Options& o = *o_;
  return o.build->parsed() || o.merge->parsed() || o.info->parsed() || o.retrieve->parsed() || o.frames->parsed() || o.views->parsed();
}

bool RetrievalCommands::run(int& status, const std::string& commandLine) {
  Options& o = *o_;
  status = 0;
  IndexParams params;
  if (!o.elevations.empty()) params.views.elevationsDeg = o.elevations;
  params.views.azimuths = o.azimuths;
  params.views.size = params.galif.size = o.size;
  params.vocabulary = o.vocabulary;
  params.trainingModels = o.trainingModels;
  params.lines.suggestive = !o.noSuggestive && !o.outline;
  params.lines.occluding = !o.outline;
  if (o.noOutlineViews) params.outlineViews = false;
  if (o.build->parsed()) {
    const auto [shard, shards] = parseShard(o.shard);
    const std::vector<ModelSource> collection = modelCollection(o.dataset, o.maxClasses);
    Timer t;
    SketchIndex idx;
    if (!o.vocabularyFrom.empty()) {
      const SketchIndex from = loadIndex(o.vocabularyFrom);
      idx = buildIndex(collection, fileMeshLoader(), from.params, o.dataset, shard, shards, progressLines(), &from.vocabulary);
    } else {
      idx = buildIndex(collection, fileMeshLoader(), params, o.dataset, shard, shards, progressLines());
    }
    const double ms = t.milliseconds();
    saveIndex(idx, o.out);
    ojson j = indexSummary(idx, o.out);
    j["build_s"] = ms / 1000.0;
    j["models_per_s"] = idx.models.empty() ? 0.0 : idx.models.size() / (ms / 1000.0);
    j["command"] = commandLine;
    emit(j, "");
    return true;
  }
  if (o.merge->parsed()) {
    std::vector<SketchIndex> parts;
    for (const auto& p : o.inputs) parts.push_back(loadIndex(p));
    const SketchIndex m = mergeIndices(parts);
    saveIndex(m, o.out);
    emit(indexSummary(m, o.out), "");
    return true;
  }
  if (o.info->parsed()) {
    const SketchIndex idx = loadIndex(o.index);
    ojson j = indexSummary(idx, o.index);
    ojson models = ojson::array();
    for (const auto& m : idx.models) models.push_back({{"name", m.source.name}, {"class", m.source.className}, {"file", m.source.file}});
    j["model_list"] = models;
    emit(j, "");
    return true;
  }
  if (o.retrieve->parsed()) {
    Timer tl;
    const SketchIndex idx = loadIndex(o.index);
    const double loadMs = tl.milliseconds();
    Timer tq;
    const cv::Mat drawing = queryDrawing(o.sketch, idx.params);
    const TermCounts q = describeDrawing(idx, drawing);
    ViewShapeOptions weights;
    weights.aspectWeight = o.aspectWeight, weights.layoutWeight = o.layoutWeight, weights.steepViewWeight = o.steepViewWeight;
    weights.fusion = o.fusion == "better" ? DrawingFusion::Better : DrawingFusion::Mean;
    const ViewShapeOptions ro = queryShape(idx, drawing, weights);
    if (!o.queryPng.empty()) {
      cv::Mat both;
      cv::hconcat(drawing, 255 - drawingRegion(drawing, idx.params.layout), both);
      writeImage(o.queryPng, both);
    }
    const std::vector<RetrievalHit> hits = retrieve(idx, q, o.top, ro);
    const double queryMs = tq.milliseconds();
    const auto specs = viewSpecs(idx.params.views);
    ojson results = ojson::array();
    int rank = 1;
    for (const auto& h : hits) {
      const IndexModel& m = idx.models[static_cast<std::size_t>(h.model)];
      const Camera cam = viewCamera(idx, h.model, h.view);
      results.push_back({{"rank", rank++},
                         {"model", m.source.name},
                         {"class", m.source.className},
                         {"file", m.source.file},
                         {"view", h.view},
                         {"azimuth_deg", specs[static_cast<std::size_t>(h.view)].azimuthDeg},
                         {"elevation_deg", specs[static_cast<std::size_t>(h.view)].elevationDeg},
                         {"camera", ojson::parse(nlohmann::json(toJson(cam)).dump())},
                         {"score", h.score},
                         {"galif", h.galif},
                         // Which drawing's cosine `galif` is: under the mean both count.
                         {"drawing", !storesOutlines(idx.params) ? "full" : ro.fusion == DrawingFusion::Mean ? "mean" : h.outline ? "outline" : "full"},
                         {"layout", h.layout >= 0 ? ojson(h.layout) : ojson(nullptr)}});
    }
    emit({{"index", o.index}, {"sketch", o.sketch}, {"features", q.size()}, {"load_ms", loadMs}, {"query_ms", queryMs}, {"results", results}}, o.out);
    return true;
  }
  if (o.frames->parsed()) {
    const std::vector<ModelSource> collection = modelCollection(o.dataset, o.maxClasses);
    const MeshLoader load = fileMeshLoader();
    ojson models = ojson::array();
    std::map<std::string, ModelFrame> estimates;
    int upAgrees = 0, bothAgree = 0;
    Timer t;
    for (const ModelSource& m : collection) {
      const UprightEstimate e = estimateUprightFrame(load(m));
      estimates[std::filesystem::path(m.file).stem().string()] = e.frame;
      const bool up = (e.frame.up - m.frame.up).norm() < 1e-9, front = (e.frame.front - m.frame.front).norm() < 1e-9;
      upAgrees += up, bothAgree += up && front;
      models.push_back({{"name", m.name}, {"class", m.className}, {"convention_up", axisName(m.frame.up)},
                        {"convention_front", axisName(m.frame.front)}, {"estimated_up", axisName(e.frame.up)},
                        {"estimated_front", axisName(e.frame.front)}, {"up_agrees", up}, {"front_agrees", front},
                        {"right_axis", std::string(1, "XYZ"[e.rightAxis])},
                        {"mirror_residuals", {e.mirrorResidual[0], e.mirrorResidual[1], e.mirrorResidual[2]}},
                        {"up_score", e.upScore}, {"runner_up_score", e.runnerUpScore}});
    }
    const double ms = t.milliseconds();
    if (!o.out.empty())
      writeModelFrames(o.out, estimates, "Estimated by sketchbench frames --dataset " + o.dataset +
                                             " (mirror axis, ground contact, top lean); edit any model whose views lie on their side, "
                                             "and put the file beside the meshes as frames.json.");
    emit({{"dataset", o.dataset}, {"models", collection.size()}, {"up_agrees", upAgrees}, {"up_and_front_agree", bothAgree},
          {"ms_per_model", collection.empty() ? 0.0 : ms / collection.size()}, {"out", o.out}, {"model_list", models}}, "");
    return true;
  }
  if (o.views->parsed()) {
    const TriMesh mesh = readMesh(meshPathOf(o.mesh));
    Eigen::Vector3d c;
    double r = 0;
    boundingSphere(mesh, c, r);
    ModelFrame frame = modelFrameOfFile(meshPathOf(o.mesh));
    if (!o.up.empty() || !o.front.empty()) {
      if (o.up.empty() || o.front.empty()) throw Error(ErrorCode::InvalidArgument, "--up and --front go together");
      frame = makeModelFrame(parseAxis(o.up), parseAxis(o.front));
    }
    const Curvatures curv = params.lines.suggestive ? principalCurvatures(mesh) : Curvatures{};
    fs::create_directories(o.out);
    ojson views = ojson::array();
    Timer t;
    int k = 0;
    for (const ViewSpec& v : viewSpecs(params.views)) {
      const Camera cam = cameraForView(v, c, r, params.views.size, frame);
      const cv::Mat d = renderLineDrawing(mesh, cam, params.lines.suggestive ? &curv : nullptr, params.lines);
      char name[32];
      std::snprintf(name, sizeof name, "view%02d.png", k++);
      writeImage((fs::path(o.out) / name).string(), d);
      views.push_back({{"file", name}, {"azimuth_deg", v.azimuthDeg}, {"elevation_deg", v.elevationDeg},
                       {"camera", ojson::parse(nlohmann::json(toJson(cam)).dump())}});
    }
    const double ms = t.milliseconds();
    const ojson j = {{"mesh", o.mesh}, {"out", o.out}, {"up", {frame.up.x(), frame.up.y(), frame.up.z()}},
                     {"front", {frame.front.x(), frame.front.y(), frame.front.z()}}, {"views", views}, {"ms_per_view", ms / std::max(1, k)}};
    atomicWriteFile((fs::path(o.out) / "cameras.json").string(), j.dump(2) + "\n");
    emit({{"mesh", o.mesh}, {"out", o.out}, {"views", k}, {"ms_per_view", ms / std::max(1, k)}}, "");
    return true;
  }
  return false;
}

namespace {
class RetrievalCommand final : public Command {
public:
  explicit RetrievalCommand(CLI::App& app) : c_(app) {}
  bool parsed() const override { return c_.parsed(); }
  int run(const RunContext& ctx) override {
    int status = 1;
    c_.run(status, ctx.commandLine);
    return status;
  }

private:
  RetrievalCommands c_;
};
} // namespace

std::unique_ptr<Command> makeRetrievalCommands(CLI::App& app) { return std::make_unique<RetrievalCommand>(app); }

} // namespace sb::cli
