// Report section "deformation": MVC vs LME vs ARAP on templates of the sizes
// of thesis Table 4, driven by synthetic sessions (datasets/synthetic_session),
// with the thesis's own figures printed beside ours.
#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>

#include <vtkPolyData.h>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/contours/silhouette.h"
#include "algorithms/core/timer.h"
#include "algorithms/deformation/template_deformation.h"
#include "algorithms/skeleton/skin_weights.h"
#include "datasets/dataset_paths.h"
#include "datasets/makehuman.h"
#include "datasets/synthetic_session.h"
#include "datasets/template_meshes.h"
#include "evaluation/benchmark.h"
#include "evaluation/deformation_gallery.h"
#include "evaluation/deformation_metrics.h"
#include "workbench/filters/offscreen_renderer.h"
#include "evaluation/report.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/template_pipeline.h"

namespace sb {

namespace fs = std::filesystem;

namespace {
// One template family of the bench: a base mesh brought to each size, with
// the view its synthetic sessions are drawn in and, for rigged templates, a
// joint pair so the skeleton step runs and is timed too.
struct BenchTemplate {
  std::string name;
  TriMesh mesh;
  std::optional<Rig> rig;
  ViewSpec view{0, 0};
  std::string jointBone; // "BONE:tail" moved in the sketch by jointShiftPx (rigged templates)
  Eigen::Vector2d jointShiftPx = Eigen::Vector2d(0, 20);
};

struct GalleryEntry {
  std::string name;
  Session session;
  std::vector<GalleryColumn> columns;
};

std::vector<BenchTemplate> benchTemplates(const ReportContext& ctx, std::string& sources) {
  std::vector<BenchTemplate> out;
  const bool makehumanOnly = ctx.dataset.rfind("makehuman", 0) == 0;
  if (!makehumanOnly) {
    const std::string basePath = ctx.dataset.empty() || ctx.dataset == "cgal" ? cgalMesh("man.off") : ctx.dataset;
    BenchTemplate t;
    t.name = fs::path(basePath).stem().string();
    t.mesh = readMesh(basePath);
    t.view = {0, -90}; // the CGAL man is Z-up: this is its front view
    out.push_back(std::move(t));
    sources = basePath;
  }
  // MakeHuman (rigged) when its data is present: the thesis's own template set.
  if (makehumanOnly || ctx.dataset.empty()) {
    try {
      const std::string dir = resolveDataset(makehumanOnly ? ctx.dataset : "makehuman").path;
      const HumanTemplate h = makeHumanTemplate(loadMakeHuman(dir), HumanVariant{});
      BenchTemplate t;
      t.name = "makehuman";
      t.mesh = h.mesh;
      t.rig = Rig{h.bones, h.weights};
      t.jointBone = "lowerarm01.L:tail";
      out.push_back(std::move(t));
      sources += (sources.empty() ? "" : " and ") + std::string("the MakeHuman hm08 base (") + dir + ", rigged)";
    } catch (const Error& e) {
      if (makehumanOnly) throw;
      // No MakeHuman data here: the CGAL template alone.
    }
  }
  return out;
}

// One row kind of the timings table: a method at given solver settings.
struct BenchMethod {
  std::string label;
  DeformationMethod method;
  int mvcIterations = 0;     // MVC only
  double mvcTolerance = 0;   // MVC only, fraction of the bbox diagonal
};

// The sketches the bench draws on each template (synthetic_session.h).
struct SessionKind {
  std::string name, what;
  SyntheticSessionParams params;
};

std::vector<SessionKind> sessionKinds() {
  std::vector<SessionKind> kinds;
  SyntheticSessionParams bump;
  kinds.push_back({"bump-12px", "the outline redrawn 12 px fuller (zero at both ends)", bump});
  SyntheticSessionParams push = bump;
  push.amplitudePx = 40;
  kinds.push_back({"push-40px", "the same stretch pushed out by 40 px (a belly drawn rounder)", push});
  SyntheticSessionParams crossing = bump;
  crossing.edit = SketchEdit::Crossing;
  kinds.push_back({"crossing-12px", "12 px out along the first half, 12 px in along the second: the stroke crosses the outline",
                   crossing});
  SyntheticSessionParams stretch = bump;
  stretch.edit = SketchEdit::Stretch;
  stretch.stretch = 1.2;
  kinds.push_back({"stretch-20pct", "the stretch drawn 20% longer about its first end (a limb drawn longer)", stretch});
  return kinds;
}

// A number as the tables print it (cellToString: 0.15, 0.0001).
std::string shown(double v) { return cellToString(Cell(v)); }
} // namespace

SectionResult deformationSection(const ReportContext& ctx) {
  std::vector<GalleryEntry> galleries;
  std::string sources;
  const std::vector<BenchTemplate> templates = benchTemplates(ctx, sources);
  const int repeats = ctx.quick ? 3 : 5;
  // MVC twice: run to a stated tolerance (its iterations and last step are
  // columns), and the thesis's fixed 5 lagged iterations (3.3.5.2).
  const double mvcTolerance = 1e-4;
  const int mvcMaxIterations = 100;
  const std::vector<BenchMethod> methods = {{"mvc", DeformationMethod::Mvc, mvcMaxIterations, mvcTolerance},
                                            {"mvc-" + std::to_string(MeanValueParams{}.iterations), DeformationMethod::Mvc,
                                             MeanValueParams{}.iterations, MeanValueParams{}.tolerance},
                                            {"lme", DeformationMethod::Lme},
                                            {"arap", DeformationMethod::Arap}};
  const std::vector<SessionKind> kinds = sessionKinds();
  const double defaultRadius = TemplateDeformationParams{}.roiRadius;

  ResultsTable t;
  t.name = "timings";
  t.title = "Template deformation: MVC vs LME vs ARAP (" + kinds.front().name + " rows: median of " + std::to_string(repeats) +
            " runs after a warm-up; other session kinds: one run)";
  t.source = ctx.command.empty() ? "sketchbench bench deformation" : ctx.command;
  t.addColumn("mesh").addColumn("triangles").addColumn("session").addColumn("region").addColumn("region_vertices")
      .addColumn("unknowns").addColumn("method").addColumn("correspondence").addColumn("contour_ms", "ms")
      .addColumn("matching_ms", "ms").addColumn("match_iterations").addColumn("correspondence_ms", "ms").addColumn("skeleton_ms", "ms")
      .addColumn("setup_ms", "ms").addColumn("solve_ms", "ms").addColumn("total_ms", "ms").addColumn("total_ms_min", "ms")
      .addColumn("total_ms_max", "ms").addColumn("iterations").addColumn("last_step", "of diag")
      .addColumn("fit_mean_px", "px@1024").addColumn("fit_max_px", "px@1024").addColumn("region_detail_change", "ratio")
      .addColumn("flipped_faces").addColumn("collapsed_share", "ratio").addColumn("min_angle_deg", "deg")
      .addColumn("max_edge_stretch", "x").addColumn("max_edge_compression", "x").addColumn("far_move_max", "of diag")
      .addColumn("plausible").addColumn("peak_mb", "MiB").addColumn("ratio_to_lme", "x").addColumn("ratio_to_arap", "x");

  // Per template and size: every session kind with both correspondences on the
  // default geodesic region, and the bump with anchors on the full mesh.
  struct RunSpec {
    const SessionKind* kind;
    CorrespondenceMethod correspondence;
    bool full;
  };
  std::vector<RunSpec> specs;
  for (const SessionKind& k : kinds)
    for (CorrespondenceMethod cm : {CorrespondenceMethod::Anchors, CorrespondenceMethod::KraevoyHmm}) specs.push_back({&k, cm, false});
  specs.push_back({&kinds.front(), CorrespondenceMethod::Anchors, true});

  int families = static_cast<int>(templates.size());
  const double steps = static_cast<double>(families * (ctx.quick ? 1 : 3) * specs.size() * methods.size());
  int step = 0;
  for (const BenchTemplate& bt : templates) {
  const std::vector<int> sizes = ctx.quick ? std::vector<int>{bt.mesh.faceCount()} : std::vector<int>{32000, 39000, 80000};
  for (int size : sizes) {
    reportProgress(ctx.progress, step / steps, "deformation: " + bt.name + " of " + std::to_string(size) + " triangles");
    TriMesh mesh = bt.mesh;
    std::optional<Rig> rig = bt.rig;
    if (size != bt.mesh.faceCount()) {
      mesh = templateOfSize(bt.mesh, size);
      if (rig) rig->weights = transferSkinWeights(bt.mesh, bt.rig->weights, mesh);
    }
    const std::string name = bt.name + "-" + std::to_string(mesh.faceCount() / 1000) + "k";
    std::map<std::string, Session> sessions; // per kind
    for (const SessionKind& k : kinds) {
      SyntheticSessionParams sp = k.params;
      sp.view = bt.view;
      Session session = syntheticSession(mesh, sp);
      if (rig) {
        for (const Bone& b : rig->bones)
          if (b.name + ":tail" == bt.jointBone) session.sketch.joints.push_back({"j", session.camera.project(b.tail) + bt.jointShiftPx});
        if (!session.sketch.joints.empty()) session.jointPairs.push_back({bt.jointBone, "j"});
      }
      sessions[k.name] = session;
    }
    std::map<std::string, GalleryEntry> kindGalleries;
    for (const RunSpec& spec : specs) {
    const Session& session = sessions.at(spec.kind->name);
    const std::string region = spec.full ? "full" : "geodesic " + shown(defaultRadius);
    const bool gallery = size == sizes.front() && spec.correspondence == CorrespondenceMethod::Anchors && !spec.full;
    GalleryEntry& g = kindGalleries[spec.kind->name];
    if (gallery) g = GalleryEntry{name + "_" + spec.kind->name, session, {}};
    std::map<std::string, double> totals;
    std::vector<std::map<std::string, Cell>> rows;
    for (const BenchMethod& bm : methods) {
      reportProgress(ctx.progress, step++ / steps, "deformation: " + bm.label + " + " + correspondenceMethodName(spec.correspondence) +
                                                       " on " + name + ", " + spec.kind->name + (spec.full ? ", full mesh" : ""));
      // The product's pipeline (the filters `sketchbench deform` and the workbench run), at its defaults
      // but for the region (full rows) and MVC's iterations.
      TemplatePipelineOptions options;
      options.method = deformationMethodName(bm.method);
      options.correspondence = correspondenceMethodName(spec.correspondence);
      options.rig = rig ? &*rig : nullptr;
      options.what = name;
      if (spec.full) options.params.roiRadius = 0;
      if (bm.method == DeformationMethod::Mvc) {
        options.params.mvc.iterations = bm.mvcIterations;
        options.params.mvc.tolerance = bm.mvcTolerance;
      }
      // The bump sessions are the timing rows (a warm-up, then the median of
      // `repeats`); the other kinds measure quality and are run once.
      const bool timing = spec.kind == &kinds.front();
      std::vector<double> contour, corr, skel, setup, solve;
      TemplatePipelineRun last;
      const TimingStats total = measure(
          [&] {
            last = runTemplatePipeline(mesh, session, options);
            // The guided contour a person traces is the template's visible
            // occluding contour in the view (thesis 3.3.3), extracted from the
            // skinned template before the matching: timed as part of the
            // correspondence, as thesis Table 4's correspondence column is.
            Timer ct;
            const OccludingContours oc = occludingContours(last.start, session.camera);
            silhouetteRuns(last.start, oc, session.camera);
            contour.push_back(ct.milliseconds());
            corr.push_back(last.correspondenceMs);
            skel.push_back(last.skeletonMs);
            setup.push_back(last.setupMs);
            solve.push_back(last.solveMs);
          },
          timing ? repeats : 1, timing ? 1 : 0);
      // The warm-up run is in the stage vectors too: drop it.
      if (timing)
        for (auto* v : {&contour, &corr, &skel, &setup, &solve}) v->erase(v->begin());
      // Quality against the template the final deformation started from (skinned when the skeleton step ran).
      const TriMesh& start = last.start;
      const DeformationQuality q = deformationQuality(start, last.mesh, session, last.handles.vertices);
      if (gallery) {
        if (g.columns.empty()) g.columns.push_back({"template", start});
        g.columns.push_back({bm.label, last.mesh});
      }
      totals[bm.label] = total.medianMs;
      const bool iterative = last.iterations >= 0;
      rows.push_back({{"mesh", name},
                      {"triangles", static_cast<long long>(mesh.faceCount())},
                      {"session", spec.kind->name},
                      {"region", region},
                      {"region_vertices", static_cast<long long>(last.regionVertices)},
                      {"unknowns", static_cast<long long>(last.unknowns)},
                      {"method", bm.label},
                      {"correspondence", std::string(correspondenceMethodName(spec.correspondence))},
                      {"contour_ms", median(contour)},
                      {"matching_ms", median(corr)},
                      {"match_iterations", static_cast<long long>(last.matchIterations)},
                      {"correspondence_ms", median(contour) + median(corr)},
                      {"skeleton_ms", median(skel)},
                      {"setup_ms", median(setup)},
                      {"solve_ms", median(solve)},
                      {"total_ms", total.medianMs},
                      {"total_ms_min", total.minMs},
                      {"total_ms_max", total.maxMs},
                      {"iterations", iterative ? Cell(static_cast<long long>(last.iterations)) : Cell(std::string("direct"))},
                      {"last_step", last.lastStep >= 0 ? Cell(last.lastStep) : Cell(std::string("-"))},
                      {"fit_mean_px", q.fitMeanPx},
                      {"fit_max_px", q.fitMaxPx},
                      {"region_detail_change", q.regionDetailChange},
                      {"flipped_faces", static_cast<long long>(q.flippedFaces)},
                      {"collapsed_share", q.collapsedShare},
                      {"min_angle_deg", q.minAngleDeg},
                      {"max_edge_stretch", q.maxEdgeStretch},
                      {"max_edge_compression", q.maxEdgeCompression},
                      {"far_move_max", q.farMoveMax},
                      {"plausible", std::string(q.plausible ? "yes" : "no")},
                      {"peak_mb", peakMemoryMb()}});
    }
    for (auto& r : rows) {
      const double tot = std::get<double>(r["total_ms"]);
      r["ratio_to_lme"] = tot / totals["lme"];
      r["ratio_to_arap"] = tot / totals["arap"];
      t.addRow(r);
    }
    }
    if (size == sizes.front())
      for (const SessionKind& k : kinds) galleries.push_back(std::move(kindGalleries[k.name]));
  }
  }

  // The shipped sessions (datasets/sessions): every method and correspondence.
  ResultsTable shipped;
  shipped.name = "sessions";
  shipped.title = "Shipped sessions (datasets/sessions): quality of every method and correspondence";
  shipped.source = t.source;
  shipped.addColumn("session").addColumn("template").addColumn("method").addColumn("correspondence").addColumn("handles")
      .addColumn("total_ms", "ms").addColumn("fit_mean_px", "px@1024").addColumn("fit_max_px", "px@1024")
      .addColumn("region_detail_change", "ratio").addColumn("flipped_faces").addColumn("collapsed_share", "ratio")
      .addColumn("max_edge_stretch", "x").addColumn("max_edge_compression", "x").addColumn("far_move_max", "of diag")
      .addColumn("plausible");
  for (const std::string& file : shippedSessionFiles()) {
    const Session session = loadSession(file);
    const std::string stem = fs::path(file).stem().string();
    reportProgress(ctx.progress, 0.99, "deformation: shipped session " + stem);
    std::optional<Rig> rig;
    const TriMesh mesh = loadTemplateMesh(session.templateMesh, &rig);
    GalleryEntry gallery{stem, session, {{"template", mesh}}};
    for (CorrespondenceMethod cm : {CorrespondenceMethod::Anchors, CorrespondenceMethod::KraevoyHmm})
      for (const BenchMethod& bm : methods) {
        TemplatePipelineOptions options;
        options.method = deformationMethodName(bm.method);
        options.correspondence = correspondenceMethodName(cm);
        options.rig = rig ? &*rig : nullptr;
        options.what = stem;
        if (bm.method == DeformationMethod::Mvc) {
          options.params.mvc.iterations = bm.mvcIterations;
          options.params.mvc.tolerance = bm.mvcTolerance;
        }
        const TemplatePipelineRun r = runTemplatePipeline(mesh, session, options);
        const TriMesh& start = r.start;
        const DeformationQuality q = deformationQuality(start, r.mesh, session, r.handles.vertices);
        if (cm == CorrespondenceMethod::Anchors) gallery.columns.push_back({bm.label, r.mesh});
        shipped.addRow({{"session", stem}, {"template", session.templateMesh}, {"method", bm.label},
                        {"correspondence", std::string(correspondenceMethodName(cm))},
                        {"handles", static_cast<long long>(r.handles.vertices.size())}, {"total_ms", r.totalMs},
                        {"fit_mean_px", q.fitMeanPx}, {"fit_max_px", q.fitMaxPx}, {"region_detail_change", q.regionDetailChange},
                        {"flipped_faces", static_cast<long long>(q.flippedFaces)}, {"collapsed_share", q.collapsedShare},
                        {"max_edge_stretch", q.maxEdgeStretch}, {"max_edge_compression", q.maxEdgeCompression},
                        {"far_move_max", q.farMoveMax}, {"plausible", std::string(q.plausible ? "yes" : "no")}});
      }
    galleries.push_back(std::move(gallery));
  }

  // The plausible share (the success rate) per session kind, region, method
  // and correspondence, over the bench templates and sizes; the shipped
  // sessions as one more kind.
  ResultsTable plausible;
  plausible.name = "plausible";
  plausible.title = "Plausible runs, the success rate per session kind (0 flipped faces, no far vertex moved by more than 0.1% "
                    "of the diagonal, mean fit to the visible contour < 1 px)";
  plausible.source = t.source;
  plausible.addColumn("session").addColumn("region").addColumn("method").addColumn("correspondence").addColumn("runs")
      .addColumn("plausible").addColumn("share", "ratio").addColumn("flipped_faces_total").addColumn("fit_mean_px_median", "px@1024");
  std::vector<std::pair<std::string, std::string>> groups; // (session kind, region) in table order
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::pair<std::string, std::string> key{cellToString(t.at(r, "session")), cellToString(t.at(r, "region"))};
    if (std::find(groups.begin(), groups.end(), key) == groups.end()) groups.push_back(key);
  }
  if (!shipped.rows.empty()) groups.push_back({"shipped", "geodesic " + shown(defaultRadius)});
  for (const auto& [kind, region] : groups)
    for (const BenchMethod& bm : methods)
      for (CorrespondenceMethod cm : {CorrespondenceMethod::Anchors, CorrespondenceMethod::KraevoyHmm}) {
        const bool isShipped = kind == "shipped";
        const ResultsTable& table = isShipped ? shipped : t;
        long long runs = 0, ok = 0, flips = 0;
        std::vector<double> fits;
        for (std::size_t r = 0; r < table.rows.size(); ++r) {
          if (cellToString(table.at(r, "method")) != bm.label ||
              cellToString(table.at(r, "correspondence")) != correspondenceMethodName(cm) ||
              (!isShipped && (cellToString(table.at(r, "session")) != kind || cellToString(table.at(r, "region")) != region)))
            continue;
          ++runs;
          ok += cellToString(table.at(r, "plausible")) == "yes" ? 1 : 0;
          flips += static_cast<long long>(table.number(r, "flipped_faces"));
          fits.push_back(table.number(r, "fit_mean_px"));
        }
        if (runs == 0) continue;
        plausible.addRow({{"session", kind}, {"region", region}, {"method", bm.label},
                          {"correspondence", std::string(correspondenceMethodName(cm))}, {"runs", runs}, {"plausible", ok},
                          {"share", static_cast<double>(ok) / runs}, {"flipped_faces_total", flips},
                          {"fit_mean_px_median", median(fits)}});
      }

  ResultsTable thesis;
  thesis.name = "thesis";
  thesis.title = "Published figures (thesis Tables 3 and 4, Xeon 3.33 GHz, 2015; Kraevoy et al. 2009)";
  thesis.source = "Kazmi, Efficient Sketch-Based 3D Character Modelling, Tables 3-4";
  thesis.addColumn("polygons").addColumn("stage").addColumn("ms", "ms");
  const struct {
    long long polys;
    const char* stage;
    double ms;
  } published[] = {{39000, "correspondence", 836}, {32000, "correspondence", 810}, {80000, "correspondence", 1108},
                   {39000, "mvc", 541},           {32000, "mvc", 522},           {80000, "mvc", 825},
                   {39000, "lme", 769},           {32000, "lme", 637},           {80000, "lme", 1095},
                   {28000, "kraevoy2009 (whole method)", 600000}};
  for (const auto& p : published) thesis.addRow({{"polygons", p.polys}, {"stage", std::string(p.stage)}, {"ms", p.ms}});

  SectionResult out;
  std::string kindList;
  for (const SessionKind& k : kinds) kindList += (kindList.empty() ? "" : "; ") + ("*" + k.name + "*: " + k.what);
  out.summary = "Each run: correspondences from a synthetic session (a stretch of the template's own visible outline in the "
                "session's view, redrawn by the sketch, four anchors; its pixel jitter seeded " +
                std::to_string(SyntheticSessionParams{}.seed) + "), then the final deformation. Session kinds: " + kindList +
                ". Templates: " + sources +
                ", brought to the sizes of thesis Table 4 by Loop subdivision and quadric decimation (the MakeHuman skin "
                "weights carried along). On the rigged MakeHuman template the skeleton step runs first (one joint pair: "
                "the left forearm's end moved 20 px down in the sketch; skeleton_ms is that step); the CGAL man has no "
                "joint pairs (skeleton_ms 0). Region: the default geodesic region of interest (vertices within " +
                shown(defaultRadius) + " of the diagonal of a handle, shrunk for handles that barely move) or "
                "the full mesh (bump sessions, anchors; `sketchbench deform --roi-radius 0`); region_vertices and unknowns "
                "(the vertices the solve moves) say how big the system was. MVC runs to a step tolerance of " +
                shown(mvcTolerance) + " of the diagonal (at most " + std::to_string(mvcMaxIterations) +
                " iterations; iterations and last_step are what it took), mvc-5 the thesis's fixed 5 lagged iterations "
                "(the product's default). correspondence_ms is the whole of thesis Table 4's column: contour_ms (the "
                "occluding contours of the skinned template and their visible runs in the view, from which a guided "
                "contour is traced) plus matching_ms (the resampling of eq 3.7-3.8 and the KD-tree); total_ms includes both. "
                "Correspondence 'kraevoy-hmm' is the anchor-free HMM baseline (Kraevoy et al. 2009, our implementation; "
                "the published 600 s is their whole method). Fit error: sketch points to the deformed model's visible "
                "occluding contours (depth-tested in the session's view), px of a 1024 px view; region_detail_change: "
                "the Laplacian detail change over the moved region only (vertices within " +
                shown(DeformationQualityParams{}.farRadius) + " of the diagonal of a handle).";
  out.tables.push_back(plausible);
  out.tables.push_back(t);
  out.tables.push_back(shipped);
  out.tables.push_back(thesis);
  // The gallery: each result seen, from the session's view, close up and from the side (needs X).
  if (hasDisplay()) {
    OffscreenRenderer renderer;
    for (const GalleryEntry& g : galleries)
      out.images.push_back({deformationGallery(g.columns, g.session, ctx.quick ? 224 : 288, renderer),
                            "deformation_gallery_" + g.name + ".png",
                            g.name + ": the template with the sketch (red), then MVC (to tolerance), MVC (5 iterations), LME "
                            "and ARAP (anchored correspondence); "
                            "rows: the session's view, close up on the sketch, from the side."});
  }
  // Charts: the bump sessions' times on the default region (anchors), and the
  // fit per session kind on the first template's first size.
  ResultsTable bumpTimes = t, kindFits = t;
  bumpTimes.rows.clear();
  kindFits.rows.clear();
  const std::string firstMesh = t.rows.empty() ? std::string() : cellToString(t.at(0, "mesh"));
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (cellToString(t.at(r, "correspondence")) != "anchors" || cellToString(t.at(r, "region")) == "full") continue;
    if (cellToString(t.at(r, "session")) == kinds.front().name) bumpTimes.rows.push_back(t.rows[r]);
    if (cellToString(t.at(r, "mesh")) == firstMesh) kindFits.rows.push_back(t.rows[r]);
  }
  out.charts.push_back({barChartFromTable(bumpTimes, "mesh", "method", "total_ms",
                                          "Total deformation time per method (" + kinds.front().name + ", anchors)"),
                        "deformation_total_ms.png"});
  out.charts.push_back({barChartFromTable(kindFits, "session", "method", "fit_mean_px",
                                          "Fit to the visible contour (mean) per session kind, " + firstMesh + ", anchors"),
                        "deformation_fit_px.png"});
  return out;
}

} // namespace sb
