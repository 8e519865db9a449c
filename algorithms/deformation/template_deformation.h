#pragma once
// The template-based modelling pipeline of thesis 3.3 on a session:
// correspondences of every sketched curve with its guided contour (3.3.4),
// then the final deformation by mean-value encoding (MVC), Laplacian editing
// (LME) or CGAL's ARAP, each timed by stage.
#include <string>

#include "algorithms/core/param_schema.h"
#include "algorithms/core/session.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/correspondence/contour_correspondence.h"
#include "algorithms/correspondence/hmm_correspondence.h"
#include "algorithms/deformation/arap.h"
#include "algorithms/deformation/laplacian_editing.h"
#include "algorithms/deformation/mean_value_encoding.h"
#include "algorithms/skeleton/skeleton.h"

namespace sb {

enum class DeformationMethod { Mvc, Lme, Arap };
// Anchors: the thesis's anchor-based resampling (3.3.4). KraevoyHmm: the
// anchor-free HMM baseline of Kraevoy et al. 2009 (hmm_correspondence.h).
enum class CorrespondenceMethod { Anchors, KraevoyHmm };
CorrespondenceMethod parseCorrespondenceMethod(const std::string& name); // "anchors", "kraevoy-hmm"
const char* correspondenceMethodName(CorrespondenceMethod method);
DeformationMethod parseDeformationMethod(const std::string& name); // "mvc", "lme", "arap"
const char* deformationMethodName(DeformationMethod method);

// LME with cotangent weights (negative ones clamped): the template pipeline's default.
inline LaplacianEditParams cotangentLaplacian() {
  LaplacianEditParams p;
  p.weights = LaplacianWeights::Cotangent;
  return p;
}

struct TemplateDeformationParams {
  DeformationMethod method = DeformationMethod::Lme;
  CorrespondenceMethod correspondenceMethod = CorrespondenceMethod::Anchors;
  // Region of interest: vertices within this geodesic (edge-path) distance of
  // a handle, as a fraction of the bounding-box diagonal; the rest stays fixed.
  // 0 = the whole components holding handles (ALGORITHMS.md, item 11).
  double roiRadius = 0.15;
  // The region grows from each handle by its own radius: roiFalloff times how
  // far the handle moves, between roiMinRadius and roiRadius (fractions of the
  // diagonal). A handle that barely moves (a stroke's end, where the sketch
  // meets the template) then frees only its neighbourhood: a hand hanging
  // beyond the end of an arm stroke stays put instead of swinging about the
  // pinned wrist. roiFalloff = 0: every handle gets roiRadius (the old region).
  double roiFalloff = 6.0;
  double roiMinRadius = 0.02;
  HandleTargets targets = HandleTargets::ContourOffset;
  CorrespondenceParams correspondence;
  HmmCorrespondenceParams hmm;  // the kraevoy-hmm baseline's matching
  int hmmIterations = 5;        // ... and its match-and-deform rounds (Kraevoy et al. 2009) at most,
  double hmmConvergedShare = 0.05; // until at most this share of the sketch points changed vertex
  LaplacianEditParams lme = cotangentLaplacian(); // uniform weights shear irregular meshes (toe slivers flip)
  MeanValueParams mvc;
  ArapParams arap;
  // The skeleton step's joint pairs proposed automatically (joint_pairing.h)
  // from the sketch skeleton instead of read from the session.
  bool automaticJoints = false;
};

// The parameters of the template pipeline's stages, declared once: each stage's
// filter publishes its schema (vtkSbContourCorrespondence, vtkSbHandleDeform and
// its three methods), `sketchbench deform` takes them as options and
// `sketchbench filters --markdown` writes docs/methods/ tables from them. The
// defaults are TemplateDeformationParams{}'s.
const ParamSchema<TemplateDeformationParams>& correspondenceSchema(); // thesis 3.3.4
const ParamSchema<TemplateDeformationParams>& deformationRegionSchema(); // the region of interest (ALGORITHMS.md item 11)
const ParamSchema<TemplateDeformationParams>& laplacianEditingSchema(); // LME, thesis 3.3.5.3
const ParamSchema<TemplateDeformationParams>& meanValueSchema();       // MVC, thesis 3.3.5.2
const ParamSchema<TemplateDeformationParams>& arapSchema();            // ARAP, Sorkine & Alexa 2007
// The schema of one method's solver: "lme", "mvc" or "arap".
const ParamSchema<TemplateDeformationParams>& deformationMethodSchema(DeformationMethod method);

struct TemplateDeformationResult {
  TriMesh mesh;
  Handles handles;
  int regionVertices = 0;
  double correspondenceMs = 0;
  double skeletonMs = 0;  // 0 when the session has no joint pairs (skeleton step not applied)
  bool skeletonApplied = false;
  double setupMs = 0;     // factorisation / encoding
  double solveMs = 0;
  double totalMs = 0;
};

// All curves' correspondences and their handles (one KD-tree for all curves).
Handles sessionHandles(const TriMesh& mesh, const Session& session, const CorrespondenceParams& params,
                       std::vector<CurveCorrespondence>* curves = nullptr,
                       HandleTargets targets = HandleTargets::ContourOffset);
// The baseline as Kraevoy et al. 2009 publish it: every stroke of a curve
// matched by the HMM (guided contours and anchors unused), alternated with an
// LME deformation towards the matched targets (params.lme and the region) for
// at most params.hmmIterations matchings, until at most params.hmmConvergedShare
// of the sketch points changed vertex from one matching to the next.
// The handles are the last matching's, on the template's own vertices.
struct HmmLoopStats {
  int iterations = 0;     // matchings run
  bool converged = false; // the last matching changed at most hmmConvergedShare of the sketch points' vertices
};
Handles sessionHandlesHmm(const TriMesh& mesh, const Session& session, const TemplateDeformationParams& params,
                          HmmLoopStats* stats = nullptr);

// The region of interest of TemplateDeformationParams (roiRadius, roiFalloff,
// roiMinRadius) for these handles: sorted vertex indices.
std::vector<int> deformationRegion(const TriMesh& mesh, const Handles& handles, double radius, double falloff, double minRadius);

// The skeleton step (3.3.5.1): the session's joint pairs ("BONE:head" or
// "BONE:tail" of the rig <-> a named sketch joint) align the rig in the view
// plane and skin the mesh (eq 3.9). Throws sb::Error when the session pairs
// joints the rig lacks or names missing sketch joints.
// The session's bone_scales thicken their bones about the rest axis first.
TriMesh skeletonDeform(const TriMesh& mesh, const Rig& rig, const Session& session);

// Scaling by `factor` across a bone's axis (through its head), its length kept.
Eigen::Affine3d boneThickening(const Bone& bone, double factor);

// The skeleton step's inputs made complete. `rig` is the template's own rig
// or null: then, when the step applies, the curve-skeleton rig of `mesh`
// (CGAL mean-curvature flow, automatic weights; skin_weights.h) is built into
// `rigOut`. With `automaticJoints` the session's joint pairs are replaced by
// the proposal of pairJoints. Returns false (nothing built) when the step
// does not apply: no joint pairs and not automatic.
bool prepareSkeletonStep(const TriMesh& mesh, const Rig* rig, bool automaticJoints, Session& session, Rig& rigOut);

// Throws sb::Error for bad sessions (see correspondCurves) or failed solves.
// With joint pairs (or automatic joints) the skeleton step comes first, on
// the given rig or the curve-skeleton one; the final deformation then starts
// from (and is set up on) the skinned mesh.
TemplateDeformationResult deformTemplate(const TriMesh& mesh, const Session& session, const TemplateDeformationParams& params,
                                         const Rig* rig = nullptr);

} // namespace sb
