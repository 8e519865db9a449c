#include "evaluation/deformation_comparison.h"

#include <algorithm>
#include <cctype>

#include "algorithms/core/error.h"

namespace sb {

namespace {
std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}
} // namespace

DeformationComparison compareDeformationMethods(const TriMesh& mesh, const Session& session,
                                                const TemplatePipelineOptions& options, const std::string& meshName,
                                                const std::vector<std::string>& methods) {
  if (methods.empty()) throw Error(ErrorCode::InvalidArgument, "compare deformations: no method to compare");
  for (const auto& m : methods)
    if (m != "mvc" && m != "lme" && m != "arap")
      throw Error(ErrorCode::InvalidArgument, "compare deformations: unknown method '" + m + "' (mvc, lme or arap)");
  DeformationComparison out;
  out.table.name = "deformation_comparison";
  out.table.title = "MVC, LME and ARAP on " + meshName;
  out.table.source = "workbench: Template > Compare MVC / LME / ARAP";
  for (const auto& [name, unit] : std::vector<std::pair<std::string, std::string>>{{"method", ""},
                                                                                   {"setup", "ms"},
                                                                                   {"solve", "ms"},
                                                                                   {"total", "ms"},
                                                                                   {"fit", "px"},
                                                                                   {"flipped", ""},
                                                                                   {"collapsed", "%"},
                                                                                   {"far_moved", ""},
                                                                                   {"plausible", ""}})
    out.table.addColumn(name, unit);
  out.timing.type = ChartType::Bar;
  out.timing.title = "Deformation time on " + meshName;
  out.timing.yLabel = "ms";
  out.timing.categories = {"set-up", "solve", "total"};
  out.gallery.push_back({"template + sketch", mesh});
  for (const auto& m : methods) {
    TemplatePipelineOptions o = options;
    o.method = m;
    MethodRun r{m, runTemplatePipeline(mesh, session, o), {}};
    r.quality = deformationQuality(mesh, r.run.mesh, session, r.run.handles.vertices);
    out.table.addRow({{"method", upper(m)},
                      {"setup", r.run.setupMs},
                      {"solve", r.run.solveMs},
                      {"total", r.run.totalMs},
                      {"fit", r.quality.fitMeanPx},
                      {"flipped", static_cast<long long>(r.quality.flippedFaces)},
                      {"collapsed", 100 * r.quality.collapsedShare},
                      {"far_moved", static_cast<long long>(r.quality.farMoved)},
                      {"plausible", std::string(r.quality.plausible ? "yes" : "no")}});
    out.timing.series.push_back({m, {0, 1, 2}, {r.run.setupMs, r.run.solveMs, r.run.totalMs}, {}});
    out.gallery.push_back({upper(m), r.run.mesh});
    out.runs.push_back(std::move(r));
  }
  return out;
}

} // namespace sb
