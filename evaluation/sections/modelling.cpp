// Report section "modelling": the whole online phase (sketch ->
// placement -> skeleton step -> automatic guided contours -> MVC / LME /
// ARAP) on the shipped sketch set (datasets/sketch_set), each sketch drawn
// from a character that is not its template, with the figures of
// EVALUATION.md "Modelling from a sketch".
#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>

#include <vtkNew.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/timer.h"
#include "algorithms/deformation/model_from_sketch.h"
#include "datasets/dataset_paths.h"
#include "datasets/model_collection.h"
#include "datasets/rig_cache.h"
#include "datasets/sketch_set.h"
#include "datasets/template_meshes.h"
#include "evaluation/charts.h"
#include "evaluation/deformation_gallery.h"
#include "evaluation/deformation_metrics.h"
#include "evaluation/modelling_metrics.h"
#include "evaluation/report.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtkSbModelFromSketch.h"
#include "workbench/filters/vtk_conversions.h"
#include "workbench/filters/offscreen_renderer.h"

namespace sb {

namespace fs = std::filesystem;

namespace {

struct ModelTemplate {
  TriMesh mesh;
  Rig rig;
  bool ownRig = false;
  Camera view;
  double rigMs = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

} // namespace

SectionResult modellingSection(const ReportContext& ctx) {
  SectionResult out;
  const std::string dir = ctx.dataset.empty() || ctx.dataset == "cgal" || ctx.dataset == "makehuman" ? shippedSketchSetDir() : ctx.dataset;
  const std::vector<SketchSetEntry> all = readSketchSet(dir);
  const bool haveMakeHuman = datasetsRoot().has_value() && fs::exists(resolveDataset("makehuman").path);
  std::vector<SketchSetEntry> set;
  int skipped = 0;
  for (const auto& e : all) {
    const bool mh = e.recipe.source.rfind("makehuman:", 0) == 0;
    if (mh && !haveMakeHuman) {
      ++skipped;
      continue;
    }
    if (ctx.quick && (mh || set.size() >= 2)) continue; // CI-sized: two CGAL sketches
    set.push_back(e);
  }
  if (set.empty()) throw Error(ErrorCode::FileNotFound, "modelling: no sketch of " + dir + " can be modelled here (MakeHuman data missing?)");

  ResultsTable t;
  t.name = "sketches";
  t.title = "Modelling from a sketch: each sketch of the set with each final deformation";
  t.source = "sketchbench bench modelling" + std::string(ctx.quick ? " --quick" : "");
  t.addColumn("sketch");
  t.addColumn("template");
  t.addColumn("method");
  t.addColumn("triangles");
  t.addColumn("curves");
  t.addColumn("joint_pairs");
  t.addColumn("iou_placed", "ratio");
  t.addColumn("iou_skeleton", "ratio");
  t.addColumn("iou_warp", "ratio");
  t.addColumn("iou_final", "ratio");
  t.addColumn("fit_mean_px", "px@1024");
  t.addColumn("fit_p95_px", "px@1024");
  t.addColumn("truth_distance", "% of diag");
  t.addColumn("flipped_faces");  // against the template
  t.addColumn("flipped_final");  // by the final deformation alone (against the silhouette warp's mesh)
  t.addColumn("skeleton_ms", "ms");
  t.addColumn("warp_ms", "ms");
  t.addColumn("contours_ms", "ms");
  t.addColumn("deformation_ms", "ms");
  t.addColumn("total_ms", "ms");
  t.addColumn("success");
  t.addColumn("error");

  std::map<std::string, ModelTemplate> templates;
  struct Shown {
    std::string name;
    Session session;
    Sketch sketch; // every stroke drawn, shown over each column
    std::vector<GalleryColumn> columns;
  };
  std::vector<Shown> gallery;
  const char* methods[] = {"mvc", "lme", "arap"};
  std::map<std::string, std::vector<std::vector<double>>> stages; // method -> [region+placement, skeleton, warp, contours, correspondence+setup, solve]
  const double steps = static_cast<double>(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    const SketchSetEntry& e = set[i];
    reportProgress(ctx.progress, i / steps, "modelling: " + e.recipe.name);
    auto it = templates.find(e.recipe.templateSpec);
    if (it == templates.end()) {
      ModelTemplate mt;
      std::optional<Rig> rig;
      mt.mesh = loadTemplateMesh(e.recipe.templateSpec, &rig);
      Timer tr;
      mt.ownRig = rig.has_value();
      mt.rig = rig ? *rig : cachedCurveSkeletonRig(mt.mesh);
      mt.rigMs = tr.milliseconds();
      const ModelFrame frame = templateModelFrame(e.recipe.templateSpec);
      const BoundingBox box = boundingBox(mt.mesh);
      mt.view = cameraForView(ViewSpec{0, 0}, box.center(), 0.5 * box.diagonal(), 1024, frame);
      it = templates.emplace(e.recipe.templateSpec, std::move(mt)).first;
    }
    const ModelTemplate& mt = it->second;
    const Sketch sketch = sketchFromString(readFile((fs::path(dir) / e.sketchFile).string()));
    const TriMesh truth = posedTruth(e.recipe);
    std::vector<GalleryColumn> columns;
    Session shownSession;
    for (const char* m : methods) {
      std::map<std::string, Cell> row{{"sketch", e.recipe.name}, {"template", e.recipe.templateSpec}, {"method", std::string(m)},
                                      {"triangles", static_cast<long long>(mt.mesh.faceCount())}};
      try {
        // The product's node (vtkSbModelFromSketch, as in a pipeline) at its defaults, on the template's rig.
        vtkNew<vtkSbModelFromSketch> node;
        node->SetInputData(toPolyData(mt.mesh));
        node->SetRig(mt.rig);
        Session input;
        input.camera = mt.view;
        input.sketch = sketch;
        node->SetSession(input);
        node->properties().set("Method", std::string(m));
        updateOrThrow(node, std::string("model from sketch (") + m + ")");
        const ModelFromSketchResult& r = *node->GetResult();
        const Camera& cam = r.session.camera;
        DeformationQuality dq, total;
        meshDamage(r.warped, r.mesh, r.handles.vertices, {}, dq);    // the final deformation's own damage
        meshDamage(mt.mesh, r.mesh, r.handles.vertices, {}, total);  // the model against the template: the skeleton step's too
        const FitSummary fit = summarizeFit(strokeToSilhouettePx(r.mesh, cam, sketch, &r.region));
        const double iou = sketchIoU(r.region, projectionMask(r.mesh, cam));
        const bool success = fit.meanPx < 2.0 && iou > 0.9 && total.flippedFaces == 0;
        row["curves"] = static_cast<long long>(r.session.curves.size());
        row["joint_pairs"] = static_cast<long long>(r.session.jointPairs.size());
        row["iou_placed"] = sketchIoU(r.region, projectionMask(mt.mesh, cam));
        row["iou_skeleton"] = sketchIoU(r.region, projectionMask(r.skinned, cam));
        row["iou_warp"] = sketchIoU(r.region, projectionMask(r.warped, cam));
        row["iou_final"] = iou;
        row["fit_mean_px"] = fit.meanPx;
        row["fit_p95_px"] = fit.p95Px;
        row["truth_distance"] = alignedSurfaceDistancePercent(r.mesh, cam, truth, e.truthCamera, ctx.quick ? 1500 : 3000);
        row["flipped_faces"] = static_cast<long long>(total.flippedFaces);
        row["flipped_final"] = static_cast<long long>(dq.flippedFaces);
        row["skeleton_ms"] = r.skeletonMs;
        row["warp_ms"] = r.warpMs;
        row["contours_ms"] = r.contoursMs;
        row["deformation_ms"] = r.correspondenceMs + r.setupMs + r.solveMs;
        row["total_ms"] = r.totalMs;
        row["success"] = std::string(success ? "yes" : "no");
        stages[m].push_back({r.regionMs + r.placementMs, r.skeletonMs, r.warpMs, r.contoursMs, r.correspondenceMs + r.setupMs, r.solveMs});
        if (columns.empty()) {
          columns.push_back({"template", mt.mesh});
          columns.push_back({"skeleton step", r.skinned});
          columns.push_back({"silhouette warp", r.warped});
          shownSession = r.session;
        }
        columns.push_back({m, r.mesh});
      } catch (const Error& err) {
        row["success"] = std::string("no");
        row["error"] = std::string(err.what());
      }
      t.addRow(row);
    }
    if (!columns.empty() && gallery.size() < (ctx.quick ? 1u : 4u) && i % 4 == 0) gallery.push_back({e.recipe.name, shownSession, sketch, columns});
  }

  // Per method: the success rate and the typical figures.
  ResultsTable s;
  s.name = "summary";
  s.title = "Modelling from a sketch per final deformation: success (mean fit < 2 px, IoU > 0.9, no flipped face), fit, overlap, stage times";
  s.source = t.source;
  s.addColumn("method");
  s.addColumn("sketches");
  s.addColumn("failed_runs");
  s.addColumn("success_rate", "ratio");
  s.addColumn("iou_final_mean", "ratio");
  s.addColumn("fit_mean_px_median", "px@1024");
  s.addColumn("truth_distance_median", "% of diag");
  s.addColumn("flipped_free_share", "ratio");
  s.addColumn("total_ms_median", "ms");
  for (const char* m : methods) {
    int n = 0, ok = 0, failed = 0, clean = 0;
    std::vector<double> iou, fit, dist, total;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      if (cellToString(t.at(r, "method")) != m) continue;
      ++n;
      if (!std::holds_alternative<std::monostate>(t.at(r, "error"))) {
        ++failed;
        continue;
      }
      ok += cellToString(t.at(r, "success")) == "yes";
      clean += t.number(r, "flipped_faces") == 0;
      iou.push_back(t.number(r, "iou_final"));
      fit.push_back(t.number(r, "fit_mean_px"));
      dist.push_back(t.number(r, "truth_distance"));
      total.push_back(t.number(r, "total_ms"));
    }
    double iouMean = 0;
    for (double v : iou) iouMean += v / std::max<std::size_t>(1, iou.size());
    s.addRow({{"method", std::string(m)}, {"sketches", static_cast<long long>(n)}, {"failed_runs", static_cast<long long>(failed)},
              {"success_rate", n ? static_cast<double>(ok) / n : 0.0}, {"iou_final_mean", iouMean},
              {"fit_mean_px_median", median(fit)}, {"truth_distance_median", median(dist)},
              {"flipped_free_share", n ? static_cast<double>(clean) / n : 0.0}, {"total_ms_median", median(total)}});
  }
  // The stage times (medians), stacked: one bar per method, its height the whole action.
  ChartSpec chart;
  chart.type = ChartType::Bar;
  chart.stacked = true;
  chart.title = "Modelling from a sketch: median stage times, stacked (retrieval and the template's rig excluded)";
  chart.yLabel = "ms";
  const char* stageNames[6] = {"region + placement", "skeleton step", "silhouette warp", "guided contours", "correspondence + set-up", "solve"};
  std::vector<const char*> shown;
  for (const char* m : methods)
    if (!stages[m].empty()) shown.push_back(m);
  for (const char* m : shown) chart.categories.push_back(m);
  for (int k = 0; k < 6 && !shown.empty(); ++k) {
    ChartSeries cs{stageNames[k], {}, {}, {}};
    for (std::size_t i = 0; i < shown.size(); ++i) {
      std::vector<double> v;
      for (const auto& st : stages[shown[i]]) v.push_back(st[static_cast<std::size_t>(k)]);
      cs.x.push_back(static_cast<double>(i));
      cs.y.push_back(median(v));
    }
    chart.series.push_back(cs);
  }
  if (!chart.series.empty()) out.charts.push_back({chart, "modelling_stages.png"});
  std::string rigs;
  for (const auto& [spec, mt] : templates)
    rigs += (rigs.empty() ? "" : "; ") + spec + (mt.ownRig ? " (own rig)" : " (curve skeleton built in " + std::to_string(static_cast<int>(mt.rigMs)) + " ms, once)");
  out.summary = std::to_string(set.size()) + " sketches of " + dir + (skipped ? " (" + std::to_string(skipped) + " MakeHuman sketches skipped: no MakeHuman data)" : "") +
                ", each drawn from a posed character that is not its template (each file keeps its recipe, the seed of its strokes' "
                "wobble and gaps included). Templates: " + rigs +
                ". The IoU compares the region the strokes' centre lines enclose with the model's projection in the fitted camera, the fit is the distance "
                "of the silhouette strokes to the model's visible outline, the truth distance the two-sided surface distance to the "
                "character the sketch was drawn from (aligned through both cameras).";
  if (!gallery.empty() && hasDisplay()) {
    OffscreenRenderer renderer;
    for (const Shown& g : gallery)
      out.images.push_back({deformationGallery(g.columns, g.session, ctx.quick ? 200 : 240, renderer, &g.sketch), "modelling_gallery_" + g.name + ".png",
                            g.name + ": the sketch (red) over the template, after the skeleton step and the silhouette warp, then MVC, LME "
                                     "and ARAP; rows: the fitted view, close up, from the side."});
  }
  out.tables.push_back(std::move(s));
  out.tables.push_back(std::move(t));
  return out;
}

} // namespace sb
