#pragma once
// MVC, LME and ARAP side by side on one template and session (thesis 3.4's
// comparison of the two deformations, with ARAP as the reference method):
// each method runs the product's template pipeline (runTemplatePipeline, as
// `sketchbench deform` and the workbench do), is measured by
// deformationQuality, and the three give one results table, a timing chart
// and the gallery columns. The workbench's Template > Compare MVC / LME / ARAP
// shows exactly these.
#include <string>
#include <vector>

#include "algorithms/core/session.h"
#include "algorithms/core/tri_mesh.h"
#include "evaluation/charts.h"
#include "evaluation/deformation_gallery.h"
#include "evaluation/deformation_metrics.h"
#include "evaluation/results_table.h"
#include "workbench/filters/template_pipeline.h"

namespace sb {

struct MethodRun {
  std::string method; // "mvc", "lme" or "arap"
  TemplatePipelineRun run;
  DeformationQuality quality; // of run.mesh against the template, for the session
};

struct DeformationComparison {
  std::vector<MethodRun> runs; // in the order asked
  // One row per method: method, setup / solve / total (ms), fit (px),
  // flipped faces, collapsed (%), far vertices moved, plausible (yes / no).
  ResultsTable table;
  ChartSpec timing;                     // bars: set-up, solve and total per method
  std::vector<GalleryColumn> gallery;   // "template + sketch", then each method's result (upper case)
};

// Runs every method of `methods` with `options` (its method field replaced)
// on `mesh` for `session`. Throws sb::Error (InvalidArgument) for an empty or
// unknown method list, and what the pipeline throws for a failed method.
DeformationComparison compareDeformationMethods(const TriMesh& mesh, const Session& session,
                                                const TemplatePipelineOptions& options, const std::string& meshName,
                                                const std::vector<std::string>& methods = {"mvc", "lme", "arap"});

} // namespace sb
