#pragma once
// The template-modelling pipeline, assembled in one place for the CLI
// (`sketchbench deform`) and the workbench: template -> vtkSbSkeletonDeform
// -> vtkSbContourCorrespondence -> a vtkSbHandleDeform filter, with the
// stages' timings and handles read back from their outputs.
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "algorithms/core/session.h"
#include "algorithms/correspondence/contour_correspondence.h"
#include "algorithms/deformation/template_deformation.h"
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
  int matchIterations = 0; // matchings the correspondence ran (kraevoy-hmm: its match-and-deform rounds; anchors: 1)
  int unknowns = 0;        // vertices the final deformation solved for
  int iterations = -1;     // its iterations (MVC's Gauss-Newton steps, ARAP's limit); -1: a direct solve
  double lastStep = -1;    // MVC: the last step's largest move, fraction of the bbox diagonal; -1: not iterative
  int rigBones = 0;                    // bones of the rig the skeleton step used (0 when not applied)
  std::vector<JointPair> jointPairs;   // the joint pairs it used (the session's, or the automatic ones)
};

struct TemplatePipelineOptions {
  std::string method = "lme";               // "mvc", "lme" or "arap"
  std::string correspondence = "anchors";   // "anchors" or "kraevoy-hmm"
  const Rig* rig = nullptr;                 // the template's rig; null: the curve-skeleton rig when needed
  bool automaticJoints = false;             // joint pairs proposed from the sketch skeleton
  std::string what = "template deformation"; // prefix of error messages
  // The stages' parameters (their schemas: correspondenceSchema,
  // deformationRegionSchema, the method's); the method and the correspondence
  // method are the strings above.
  TemplateDeformationParams params;
};

// Throws sb::Error, prefixed with options.what, when a stage fails.
// Whether the skeleton step skins the template for this session (its joint pairs, bone scales, or pairs
// proposed automatically): then the template needs a rig (vtkSbSkeletonDeform builds the curve-skeleton
// one when it is given none; the CLI and Python take it from the rig cache).
inline bool skeletonStepSkins(const Session& session, bool automaticJoints) {
  return !session.jointPairs.empty() || !session.boneScales.empty() || !session.boneLengths.empty() || automaticJoints;
}

TemplatePipelineRun runTemplatePipeline(const TriMesh& mesh, const Session& session,
                                        const TemplatePipelineOptions& options = {});

} // namespace sb
