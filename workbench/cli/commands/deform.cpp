// sketchbench deform: a template deformed to a session's sketch by the
// template pipeline the workbench runs (skeleton step -> correspondence ->
// MVC, LME or ARAP), with its timings and quality figures.
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "algorithms/core/error.h"
#include "algorithms/core/session.h"
#include "algorithms/skeleton/skeleton.h"
#include "datasets/rig_cache.h"
#include "evaluation/deformation_gallery.h"
#include "evaluation/deformation_metrics.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/schema_options.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/offscreen_renderer.h"
#include "workbench/filters/template_pipeline.h"

namespace sb::cli {
namespace {

class DeformCommand final : public Subcommand {
public:
  explicit DeformCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("deform", "deform a template to a session's sketch (thesis 3.3.4-3.3.5)")) {
    sub_->add_option("--template", template_,
                     "mesh file, cgal:NAME or makehuman:VARIANT[@TRIANGLES] (with its rig; default: the session's template)");
    sub_->add_option("--session", session_, "session JSON")->required();
    sub_->add_option("--method", method_, "mvc, lme or arap")->check(CLI::IsMember({"mvc", "lme", "arap"}));
    sub_->add_option("--out", out_, "deformed mesh (obj, ply, stl, off, vtp, gltf)")->required();
    sub_->add_option("--metrics", metrics_, "write timings and quality figures here as JSON (default: stdout)");
    sub_->add_option("--gallery", gallery_,
                     "PNG: the template with the sketch and the result, from the session's view, close up and from the side (needs X)");
    sub_->add_option("--correspondence", correspondence_, "anchors (thesis 3.3.4) or kraevoy-hmm (the baseline)")
        ->check(CLI::IsMember({"anchors", "kraevoy-hmm"}));
    sub_->add_option("--joints", joints_,
                     "session (the session's joint pairs) or auto (pairs proposed from the sketch's skeleton); templates "
                     "without a rig get a curve skeleton (CGAL mean-curvature flow)")
        ->check(CLI::IsMember({"session", "auto"}));
    // The stages' parameters, generated from their schemas (template_deformation.h).
    using TP = sb::TemplateDeformationParams;
    stageOptions_.push_back(std::make_unique<SchemaOptions<TP>>(sub_, sb::correspondenceSchema(), "", std::set<std::string>{"Method"},
                                                                "Correspondence (thesis 3.3.4)"));
    stageOptions_.push_back(std::make_unique<SchemaOptions<TP>>(sub_, sb::deformationRegionSchema(), "", std::set<std::string>{},
                                                                "Region of interest"));
    stageOptions_.push_back(std::make_unique<SchemaOptions<TP>>(sub_, sb::laplacianEditingSchema(), "lme-", std::set<std::string>{},
                                                                "LME (thesis 3.3.5.3)"));
    stageOptions_.push_back(std::make_unique<SchemaOptions<TP>>(sub_, sb::meanValueSchema(), "mvc-", std::set<std::string>{},
                                                                "MVC (thesis 3.3.5.2)"));
    stageOptions_.push_back(std::make_unique<SchemaOptions<TP>>(sub_, sb::arapSchema(), "arap-", std::set<std::string>{}, "ARAP"));
  }

  int run(const RunContext&) override {
    const sb::Session session = sb::loadSession(session_);
    const std::string tpl = template_.empty() ? session.templateMesh : template_;
    if (tpl.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "no template: pass --template or set \"template\" in the session");
    std::optional<sb::Rig> rig;
    sb::TriMesh mesh = loadTemplate(tpl, &rig);
    sb::TemplatePipelineOptions po;
    po.method = method_;
    po.correspondence = correspondence_;
    po.automaticJoints = joints_ == "auto";
    // A template without a rig: its curve skeleton from the rig cache, so a session made on it replays (rig_cache.h).
    const bool ownRig = rig.has_value();
    if (!rig && sb::skeletonStepSkins(session, po.automaticJoints)) rig = sb::cachedCurveSkeletonRig(mesh);
    po.rig = rig ? &*rig : nullptr;
    po.what = session_;
    for (const auto& o : stageOptions_) o->apply(po.params);
    const sb::TemplatePipelineRun r = sb::runTemplatePipeline(mesh, session, po);
    mesh = r.start; // the template the final deformation started from
    sb::writeMesh(r.mesh, out_);
    const sb::DeformationQuality q = sb::deformationQuality(mesh, r.mesh, session, r.handles.vertices);
    if (!gallery_.empty()) {
      sb::requireDisplay("sketchbench deform --gallery");
      sb::OffscreenRenderer renderer;
      sb::writeImage(gallery_, sb::deformationGallery({{"template + sketch", mesh}, {method_, r.mesh}}, session, 400, renderer));
    }
    const sb::HandleShift shift = sb::handleShift(session.camera, mesh, r.handles.vertices, r.handles.targets);
    emit({{"template", tpl}, {"correspondence", correspondence_}, {"handle_shift_mean_px", shift.meanPx},
          {"handle_shift_max_px", shift.maxPx}, {"region_vertices", r.regionVertices}, {"session", session_}, {"method", method_},
          {"out", out_}, {"triangles", mesh.faceCount()}, {"handles", r.handles.vertices.size()},
          {"merged_points", r.handles.mergedPoints}, {"correspondence_ms", r.correspondenceMs}, {"skeleton_ms", r.skeletonMs},
          {"skeleton", r.skeletonApplied ? "applied (" + std::to_string(r.jointPairs.size()) + " joint pairs, " +
                                               std::to_string(r.rigBones) + (ownRig ? " rig bones)" : " curve-skeleton bones)")
                                         : std::string("not applied (no joint pairs)")},
          {"joint_pairs", jointPairsJson(r.jointPairs)}, {"setup_ms", r.setupMs},
          {"solve_ms", r.solveMs}, {"total_ms", r.totalMs}, {"fit_mean_px", q.fitMeanPx}, {"fit_max_px", q.fitMaxPx},
          {"detail_change", q.detailChange}, {"region_detail_change", q.regionDetailChange},
          {"flipped_faces", q.flippedFaces}, {"collapsed_share", q.collapsedShare}, {"min_angle_deg", q.minAngleDeg},
          {"max_edge_stretch", q.maxEdgeStretch}, {"max_edge_compression", q.maxEdgeCompression},
          {"far_vertices", q.farVertices}, {"far_moved", q.farMoved}, {"far_move_max", q.farMoveMax},
          {"plausible", q.plausible}, {"parameters", parametersJson(po.params)}},
         metrics_);
    return 0;
  }

private:
  // The parameters the run used: the correspondence's, the region's and the method's.
  ojson parametersJson(const sb::TemplateDeformationParams& p) const {
    ojson out = ojson::object();
    for (const auto* schema : {&sb::correspondenceSchema(), &sb::deformationRegionSchema(),
                               &sb::deformationMethodSchema(sb::parseDeformationMethod(method_))})
      for (const auto& f : schema->fields())
        if (f.spec.name != "Method") out[f.spec.name] = sb::toString(f.get(p));
    return out;
  }

  std::vector<std::unique_ptr<SchemaOptions<sb::TemplateDeformationParams>>> stageOptions_;
  std::string template_, session_, method_ = "lme", out_, metrics_, gallery_, correspondence_ = "anchors", joints_ = "session";
};

} // namespace

std::unique_ptr<Command> makeDeformCommand(CLI::App& app) { return std::make_unique<DeformCommand>(app); }

} // namespace sb::cli
