// Report section "gallery": every shipped scenario's character (evaluation/
// scenario.h), replayed, in front and side renders beside the numbers a
// reader compares with the thesis figure it corresponds to (by number; no
// copied images): parts, triangles, closed parts, joints, user actions, time.
#include <map>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vtkPolyData.h>

#include "algorithms/core/camera.h"
#include "evaluation/report.h"
#include "evaluation/scenario.h"
#include "workbench/filters/offscreen_renderer.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb {

SectionResult gallerySection(const ReportContext& ctx) {
  SectionResult out;
  ResultsTable t;
  t.name = "scenarios";
  t.title = "Whole characters replayed from the shipped scenarios (sketchbench scenario run NAME)";
  t.source = ctx.command.empty() ? "sketchbench bench gallery" : ctx.command;
  t.addColumn("scenario").addColumn("thesis_figures").addColumn("steps").addColumn("user_actions").addColumn("parts")
      .addColumn("closed_parts").addColumn("roots").addColumn("muscles").addColumn("triangles").addColumn("sketch_overlap", "ratio")
      .addColumn("fit_mean_px", "px").addColumn("flipped_faces").addColumn("union_pieces").addColumn("detailed_vertices").addColumn("relief_normal_deg", "deg")
      .addColumn("total_ms", "ms");
  const std::vector<std::string> files = shippedScenarioFiles();
  const bool render = hasDisplay();
  std::unique_ptr<OffscreenRenderer> renderer;
  if (render) renderer = std::make_unique<OffscreenRenderer>();
  for (std::size_t i = 0; i < files.size(); ++i) {
    const Scenario s = loadScenario(files[i]);
    reportProgress(ctx.progress, static_cast<double>(i) / static_cast<double>(files.size()), "gallery: " + s.name);
    const ScenarioRun r = runScenario(s);
    long long muscles = 0;
    for (const auto& p : r.parts) muscles += !p.muscle.empty();
    std::map<std::string, Cell> row{{"scenario", s.name}, {"thesis_figures", s.thesisFigures}, {"steps", static_cast<long long>(r.steps.size())},
                                    {"user_actions", static_cast<long long>(r.userActions)},
                                    {"parts", static_cast<long long>(s.system == "hybrid" ? r.primitives.size() : r.modelled ? 1 : r.parts.size())},
                                    {"closed_parts", static_cast<long long>(r.closedParts)}, {"roots", static_cast<long long>(r.roots)}, {"muscles", muscles},
                                    {"triangles", static_cast<long long>(r.character.faceCount())}, {"total_ms", r.totalMs}};
    if (r.modelled) {
      row["sketch_overlap"] = r.iou;
      row["fit_mean_px"] = r.fitMeanPx;
      row["flipped_faces"] = static_cast<long long>(r.flippedFaces);
    }
    if (s.system == "boxes" && r.unionFailure.empty()) row["union_pieces"] = static_cast<long long>(r.unionComponents);
    if (s.system == "hybrid") {
      row["union_pieces"] = 1LL;
      row["flipped_faces"] = static_cast<long long>(r.flippedFaces);
      row["detailed_vertices"] = static_cast<long long>(r.detailed);
      if (r.reliefNormalErrorDeg >= 0) row["relief_normal_deg"] = r.reliefNormalErrorDeg;
    }
    t.addRow(row);
    if (!render) continue;
    const int size = ctx.quick ? 240 : 480;
    cv::Mat front = renderer->render(toPolyData(r.character), scenarioViewCamera(r, 0, size));
    cv::Mat side = renderer->render(toPolyData(r.character), scenarioViewCamera(r, 90, size));
    cv::Mat both;
    cv::hconcat(front, side, both);
    out.images.push_back({both, "gallery_" + s.name + ".png",
                          s.title + " (" + s.thesisFigures + "), front and side: " +
                              (r.modelled || s.system == "hybrid" ? std::to_string(r.character.faceCount()) + " triangles" : std::to_string(r.parts.size()) + " parts") + ", " +
                              std::to_string(r.userActions) + " user actions"});
  }
  out.summary = "Each shipped scenario (datasets/scenarios/) replayed by the same runner as `sketchbench scenario run`, its "
                "character rendered from the front and the side. closed_parts: parts whose surface is closed and manifold; "
                "roots: parts joined to none (1 = one tree); union_pieces: the pieces of the parts' boolean union (1: one solid; the Sketch-to-Box "
                "figure's refined muscles leave their joints open); for a template scenario (Template > Model from sketch) the model is one "
                "part, and sketch_overlap, fit_mean_px and flipped_faces are its IoU with the sketch's region, its strokes' mean "
                "distance to the model's outline and its faces turned over against the template (sketchbench model's iou_final, "
                "fit_mean_px and flipped_faces); for a hybrid scenario (thesis chapter 4) parts are its primitives, closed_parts is 1 when "
                "their union is one closed manifold, flipped_faces are the faces the relief turned over against the base surface, detailed_vertices are the vertices the relief moved and relief_normal_deg the "
                "mean angle between the relief's normals (shape from shading of the photo) and the photo's own height's." +
                std::string(render ? "" : " (No X display: the renders were skipped; run under xvfb-run.)");
  out.tables.push_back(t);
  return out;
}

} // namespace sb
