#pragma once
// The template-modelling pipeline, assembled in one place for the CLI
// (`sketchbench deform`) and the workbench: template -> vtkSbSkeletonDeform
// -> vtkSbContourCorrespondence -> a vtkSbHandleDeform filter, with the
// stages' timings and handles read back from their outputs.
#include <string>

#include <vtkSmartPointer.h>

#include "algorithms/core/session.h"
#include "algorithms/correspondence/contour_correspondence.h"
#include "algorithms/skeleton/skeleton.h"

class vtkPolyData;

namespace sb {

struct TemplatePipelineRun {
  TriMesh start;  // the template the final deformation started from (skinned when joints were paired)
  TriMesh mesh;   // the result
  Handles handles;
  vtkSmartPointer<vtkPolyData> handlesData; // the correspondence output (points at targets, "vertex_id")
  bool skeletonApplied = false;
  double skeletonMs = 0, correspondenceMs = 0, setupMs = 0, solveMs = 0, totalMs = 0;
  int regionVertices = 0;
};

// method: "mvc", "lme" or "arap"; correspondence: "anchors" or "kraevoy-hmm".
// Throws sb::Error, prefixed with `what`, when a stage fails.
TemplatePipelineRun runTemplatePipeline(const TriMesh& mesh, const Session& session, const std::string& method,
                                        const std::string& correspondence = "anchors", const Rig* rig = nullptr,
                                        const std::string& what = "template deformation");

} // namespace sb
