#include "workbench/cli/commands/model.h"
#include "workbench/cli/commands/command.h"

#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <vector>

#include <CLI/CLI.hpp>
#include <vtkNew.h>
#include <opencv2/imgproc.hpp>
#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "workbench/project/project.h"
#include "algorithms/core/timer.h"
#include "algorithms/deformation/model_from_sketch.h"
#include "algorithms/retrieval/sketch_index.h"
#include "datasets/dataset_paths.h"
#include "datasets/model_collection.h"
#include "datasets/rig_cache.h"
#include "datasets/sketch_set.h"
#include "datasets/template_meshes.h"
#include "evaluation/deformation_gallery.h"
#include "evaluation/deformation_metrics.h"
#include "evaluation/line_figures.h"
#include "evaluation/modelling_metrics.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/schema_options.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/offscreen_renderer.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtkSbModelFromSketch.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb::cli {

using ojson = nlohmann::ordered_json;

struct ModelCommands::Options {
  CLI::App* model = nullptr;
  std::string sketch, index, templ, view = "0,0", method = "lme", out, stagesOut, sessionOut, metrics, gallery, matchingPng;
  bool noSkeleton = false, noThicken = false;
  CLI::App* set = nullptr;
  std::string setOut;
  bool setNoMakeHuman = false;
  // The method's parameters and its final deformation's, generated from their schemas.
  std::unique_ptr<SchemaOptions<ModelFromSketchParams>> params;
  std::vector<std::unique_ptr<SchemaOptions<TemplateDeformationParams>>> deformation;
};

ModelCommands::ModelCommands(CLI::App& app) : o_(std::make_unique<Options>()) {
  registerSketchSet(app);
  Options& o = *o_;
  o.model = app.add_subcommand("model", "model a character from one full-body sketch (thesis 3.2, Fig. 16): retrieval or a given template, "
                                        "placement, skeleton step, silhouette warp, automatic guided contours, final deformation");
  o.model->add_option("--sketch", o.sketch, "sketch JSON, session JSON or project file (its strokes)")->required();
  auto* idx = o.model->add_option("--index", o.index, "an index of templates (sketchbench index build): the best model and view are used");
  o.model->add_option("--template", o.templ, "mesh file, cgal:NAME or makehuman:VARIANT[@TRIANGLES] (with its rig)")->excludes(idx);
  o.model->add_option("--view", o.view, "with --template: the view the sketch shows, AZIMUTH,ELEVATION in the model's upright frame");
  o.model->add_option("--method", o.method, "final deformation: mvc, lme or arap")->check(CLI::IsMember({"mvc", "lme", "arap"}));
  o.model->add_option("--out", o.out, "the model (obj, ply, stl, off, vtp, gltf)")->required();
  o.model->add_option("--stages-out", o.stagesOut,
                      "a folder for the template as placed, the mesh after the skeleton step and after the silhouette warp (template.obj, skeleton_step.obj, silhouette_warp.obj), vertex for vertex like the model");
  o.model->add_option("--session-out", o.sessionOut, "the session it built (sketchbench deform replays it; the workbench opens it)");
  o.model->add_option("--metrics", o.metrics, "stage times and fit figures as JSON (default: stdout)");
  o.model->add_option("--gallery", o.gallery, "PNG: sketch over the placed template, after the skeleton step and the model, front and side (needs X)");
  o.model->add_option("--matching-png", o.matchingPng,
                      "PNG: the sketch's region (grey), the aligned template's outline (blue), the matched stroke pieces (red) and "
                      "their anchors tied to the outline (green)");
  o.model->add_flag("--no-skeleton", o.noSkeleton, "skip the skeleton step (placement, then contours and deformation)");
  o.model->add_flag("--no-thicken", o.noThicken, "the skeleton step poses the bones but does not thicken them");
  o.params = std::make_unique<SchemaOptions<ModelFromSketchParams>>(
      o.model, modelFromSketchSchema(), "", std::set<std::string>{"Method", "SkeletonStep", "ThickenBones"}, "Model from sketch");
  using TP = TemplateDeformationParams;
  o.deformation.push_back(std::make_unique<SchemaOptions<TP>>(o.model, correspondenceSchema(), "", std::set<std::string>{"Method", "MaxAnchors"},
                                                              "Correspondence (thesis 3.3.4)"));
  o.deformation.push_back(std::make_unique<SchemaOptions<TP>>(o.model, deformationRegionSchema(), "", std::set<std::string>{},
                                                              "Region of interest"));
  o.deformation.push_back(std::make_unique<SchemaOptions<TP>>(o.model, laplacianEditingSchema(), "lme-", std::set<std::string>{},
                                                              "LME (thesis 3.3.5.3)"));
  o.deformation.push_back(std::make_unique<SchemaOptions<TP>>(o.model, meanValueSchema(), "mvc-", std::set<std::string>{},
                                                              "MVC (thesis 3.3.5.2)"));
  o.deformation.push_back(std::make_unique<SchemaOptions<TP>>(o.model, arapSchema(), "arap-", std::set<std::string>{}, "ARAP"));
}

ModelCommands::~ModelCommands() = default;

void ModelCommands::registerSketchSet(CLI::App& app) {
  Options& o = *o_;
  o.set = app.add_subcommand("sketchset", "regenerate the modelling sketch set (datasets/sketch_set: full-body sketches of posed "
                                          "characters that are not the templates, with their recipes)");
  o.set->add_option("--out", o.setOut, "folder (manifest.json and one sketch per recipe)")->required();
  o.set->add_flag("--no-makehuman", o.setNoMakeHuman, "only the CGAL characters (no MakeHuman data needed)");
}

namespace {

Sketch readSketchAny(const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(readFile(path), nullptr, false);
  if (j.is_discarded()) throw Error(ErrorCode::FileFormat, path + ": not valid JSON");
  const std::string format = j.value("format", std::string());
  if (format == "sketchbench-session") return sessionFromJson(j).sketch;
  if (format == "sketchbench-project") return loadProject(path).sketch;
  return sketchFromJson(j);
}


} // namespace

bool ModelCommands::parsed() const { return (o_->set && o_->set->parsed()) || o_->model->parsed(); }

bool ModelCommands::run(int& status) {
  const Options& o = *o_;
  if (o.set && o.set->parsed()) {
    const bool mh = !o.setNoMakeHuman && datasetsRoot().has_value();
    const auto entries = writeSketchSet(o.setOut, defaultSketchRecipes(mh));
    std::cout << ojson({{"out", o.setOut}, {"sketches", entries.size()}, {"makehuman", mh}}).dump(2) << "\n";
    status = 0;
    return true;
  }
  if (!o.model->parsed()) return false;
  const Sketch sketch = readSketchAny(o.sketch);
  std::optional<Rig> rig;
  std::string tplSpec = o.templ;
  Camera view;
  ojson retrieval = nullptr;
  TriMesh mesh;
  if (!o.index.empty()) {
    Timer t;
    const SketchIndex idx = loadIndex(o.index);
    const cv::Mat drawing = sketchDrawing(sketch, idx.params);
    const auto hits = retrieve(idx, describeDrawing(idx, drawing), 3, queryShape(idx, drawing));
    if (hits.empty()) throw Error(ErrorCode::InvalidSketch, "retrieval: the index returned no template for this sketch");
    const IndexModel& m = idx.models[static_cast<std::size_t>(hits.front().model)];
    tplSpec = m.source.file;
    view = viewCamera(idx, hits.front().model, hits.front().view);
    retrieval = {{"index", o.index}, {"model", m.source.name}, {"class", m.source.className}, {"view", hits.front().view},
                 {"score", hits.front().score}, {"ms", t.milliseconds()}};
    mesh = loadTemplateMesh(tplSpec, &rig);
  } else {
    if (o.templ.empty()) throw Error(ErrorCode::InvalidArgument, "model: give --template or --index");
    mesh = loadTemplateMesh(tplSpec, &rig);
    const ModelFrame frame = templateModelFrame(tplSpec);
    const BoundingBox box = boundingBox(mesh);
    view = cameraForView(parseViewSpec(o.view), box.center(), 0.5 * box.diagonal(), 1024, frame);
  }
  ModelFromSketchParams params;
  params.deformation.method = parseDeformationMethod(o.method);
  params.skeletonStep = !o.noSkeleton;
  params.thickenBones = !o.noThicken;
  o.params->apply(params);
  for (const auto& d : o.deformation) d->apply(params.deformation);
  bool rigCached = false;
  const Rig useRig = rig ? *rig : cachedCurveSkeletonRig(mesh, params.curveSkeleton, &rigCached);
  // The pipeline's node, as the workbench, `pipeline run` and the benchmark run it; Ctrl-C cancels inside it.
  vtkNew<vtkSbModelFromSketch> node;
  node->SetInputData(toPolyData(mesh));
  node->SetRig(useRig);
  Session asked;
  asked.camera = view;
  asked.sketch = sketch;
  node->SetSession(asked);
  node->SetParams(params);
  updateWithProgress(node, interruptOnly(), "model from sketch");
  const ModelFromSketchResult& r = *node->GetResult();
  writeMesh(r.mesh, o.out);
  if (!o.stagesOut.empty()) {
    std::filesystem::create_directories(o.stagesOut);
    writeMesh(mesh, (std::filesystem::path(o.stagesOut) / "template.obj").string());
    writeMesh(r.skinned, (std::filesystem::path(o.stagesOut) / "skeleton_step.obj").string());
    writeMesh(r.warped, (std::filesystem::path(o.stagesOut) / "silhouette_warp.obj").string());
  }
  Session session = r.session;
  session.templateMesh = tplSpec;
  if (!o.sessionOut.empty()) saveSession(session, o.sessionOut);

  // Figures: the overlap with the sketch's region at each stage, the fit of the silhouette strokes, damage.
  const Camera& cam = session.camera;
  const double iouPlaced = sketchIoU(r.region, projectionMask(mesh, cam));
  const double iouSkinned = sketchIoU(r.region, projectionMask(r.skinned, cam));
  const double iouWarped = sketchIoU(r.region, projectionMask(r.warped, cam));
  const double iouModel = sketchIoU(r.region, projectionMask(r.mesh, cam));
  const FitSummary fitPlaced = summarizeFit(strokeToSilhouettePx(mesh, cam, sketch, &r.region));
  const FitSummary fit = summarizeFit(strokeToSilhouettePx(r.mesh, cam, sketch, &r.region));
  DeformationQuality dq, total;
  meshDamage(r.warped, r.mesh, r.handles.vertices, {}, dq);
  meshDamage(mesh, r.mesh, r.handles.vertices, {}, total);
  const DeformationQuality contour = deformationQuality(r.warped, r.mesh, session, r.handles.vertices);
  if (!o.matchingPng.empty()) writeImage(o.matchingPng, sb::modelMatchingFigure(r));
  if (!o.gallery.empty()) {
    requireDisplay("sketchbench model --gallery");
    OffscreenRenderer renderer;
    writeImage(o.gallery, deformationGallery({{"template", mesh}, {"skeleton step", r.skinned}, {"silhouette warp", r.warped}, {o.method, r.mesh}}, session, 360, renderer, &sketch));
  }
  ojson pairs = ojson::array();
  for (const auto& jp : session.jointPairs) pairs.push_back({jp.templateJoint, jp.sketchJoint});
  ojson limbs = ojson::array(); // the skeleton step's limb pairs: which sketch limb drives which rig limb, and by how much it turns
  for (std::size_t k = 0; k < r.limbs.pairs.size(); ++k) {
    const auto& [s, t] = r.limbs.pairs[k];
    ojson bones = ojson::array();
    for (int b : r.limbs.rig[static_cast<std::size_t>(t)].bones) bones.push_back(r.rig.bones[static_cast<std::size_t>(b)].name);
    limbs.push_back({{"sketch_limb", s}, {"rig_bones", bones}, {"turn_deg", k < r.limbs.turnDeg.size() ? r.limbs.turnDeg[k] : 0.0},
                     {"length_factor", k < r.limbs.lengthFactor.size() ? r.limbs.lengthFactor[k] : 1.0}});
  }
  ojson scales = ojson::object();
  for (const auto& [bone, sc] : session.boneScales) scales[bone] = sc;
  ojson messages = ojson::array();
  for (const auto& m : r.messages) messages.push_back(m);
  const bool success = fit.meanPx < 2.0 && iouModel > 0.9 && total.flippedFaces == 0;
  const ojson j = {{"sketch", o.sketch}, {"template", tplSpec}, {"retrieval", retrieval}, {"method", o.method}, {"out", o.out},
                   {"session", o.sessionOut.empty() ? ojson(nullptr) : ojson(o.sessionOut)},
                   {"triangles", mesh.faceCount()}, {"strokes", sketch.strokes.size()}, {"curves", session.curves.size()},
                   {"interior_strokes", r.matching.interiorStrokes.size()}, {"messages", messages},
                   {"skeleton", r.skeletonApplied ? "applied" : "not applied"}, {"rig", rig ? "template" : (rigCached ? "curve skeleton (cached)" : "curve skeleton (built and cached)")},
                   {"joint_pairs", pairs}, {"limbs", limbs}, {"bone_scales", scales}, {"handles", r.handles.vertices.size()}, {"region_vertices", r.regionVertices},
                   {"iou_placed", iouPlaced}, {"iou_skeleton", iouSkinned}, {"iou_warp", iouWarped}, {"iou_final", iouModel},
                   {"warp_pairs", session.warp.pairs.size()},
                   {"fit_placed_mean_px", fitPlaced.meanPx}, {"fit_mean_px", fit.meanPx}, {"fit_p95_px", fit.p95Px}, {"fit_max_px", fit.maxPx},
                   {"contour_fit_mean_px", contour.fitMeanPx}, {"flipped_faces", total.flippedFaces}, {"flipped_final", dq.flippedFaces}, {"collapsed_share", dq.collapsedShare},
                   {"success", success},
                   {"ms", {{"region", r.regionMs}, {"placement", r.placementMs}, {"rig", r.rigMs}, {"skeleton", r.skeletonMs}, {"warp", r.warpMs},
                           {"contours", r.contoursMs}, {"correspondence", r.correspondenceMs}, {"setup", r.setupMs},
                           {"solve", r.solveMs}, {"total", r.totalMs}}}};
  const std::string text = j.dump(2) + "\n";
  if (o.metrics.empty()) std::cout << text;
  else atomicWriteFile(o.metrics, text);
  status = 0;
  return true;
}

namespace {
class ModelCommand final : public Command {
public:
  explicit ModelCommand(CLI::App& app) : c_(app) {}
  bool parsed() const override { return c_.parsed(); }
  int run(const RunContext&) override {
    int status = 1;
    c_.run(status);
    return status;
  }

private:
  ModelCommands c_;
};
} // namespace

std::unique_ptr<Command> makeModelCommands(CLI::App& app) { return std::make_unique<ModelCommand>(app); }

} // namespace sb::cli
