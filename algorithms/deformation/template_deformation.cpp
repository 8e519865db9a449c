#include "algorithms/deformation/template_deformation.h"

#include "algorithms/deformation/silhouette_warp.h"

#include <algorithm>
#include <map>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"
#include "algorithms/core/timer.h"
#include "algorithms/deformation/fold_relaxation.h"
#include "algorithms/skeleton/joint_pairing.h"
#include "algorithms/skeleton/skin_weights.h"

namespace sb {

DeformationMethod parseDeformationMethod(const std::string& name) {
  if (name == "mvc") return DeformationMethod::Mvc;
  if (name == "lme") return DeformationMethod::Lme;
  if (name == "arap") return DeformationMethod::Arap;
  throw Error(ErrorCode::InvalidArgument, "unknown deformation method '" + name + "' (mvc, lme or arap)");
}

const char* deformationMethodName(DeformationMethod m) {
  switch (m) {
  case DeformationMethod::Mvc: return "mvc";
  case DeformationMethod::Lme: return "lme";
  case DeformationMethod::Arap: return "arap";
  }
  return "?";
}

CorrespondenceMethod parseCorrespondenceMethod(const std::string& name) {
  if (name == "anchors") return CorrespondenceMethod::Anchors;
  if (name == "kraevoy-hmm") return CorrespondenceMethod::KraevoyHmm;
  throw Error(ErrorCode::InvalidArgument, "unknown correspondence method '" + name + "' (anchors or kraevoy-hmm)");
}

const char* correspondenceMethodName(CorrespondenceMethod m) {
  return m == CorrespondenceMethod::Anchors ? "anchors" : "kraevoy-hmm";
}

Handles sessionHandlesHmm(const TriMesh& mesh, const Session& session, const TemplateDeformationParams& params, HmmLoopStats* stats) {
  if (params.hmmIterations < 1) throw Error(ErrorCode::InvalidArgument, "the HMM correspondence needs at least one matching");
  // Kraevoy et al. 2009 alternate matching and deformation: each matching
  // sees the template as the previous deformation left it, closer to the
  // drawing, until the matched vertices stop changing.
  TriMesh current = mesh;
  Handles all;
  std::vector<int> previous; // the last matching's vertex per sketch point, all curves in order
  int iterations = 0;
  bool converged = false;
  while (true) {
    std::vector<int> vertices, path;
    std::vector<Eigen::Vector3d> targets;
    int merged = 0;
    for (const auto& c : session.curves) {
      HmmMatch match;
      const Handles h = hmmCorrespondence(current, session.camera,
                                          strokePolyline(session.sketch.strokes.at(static_cast<std::size_t>(c.sketchStroke))),
                                          params.hmm, &match);
      path.insert(path.end(), match.path.begin(), match.path.end());
      merged += h.mergedPoints;
      for (std::size_t i = 0; i < h.vertices.size(); ++i) {
        vertices.push_back(h.vertices[i]);
        targets.push_back(h.targets.row(static_cast<Eigen::Index>(i)).transpose());
      }
    }
    all = mergeHandleTargets(vertices, targets);
    all.mergedPoints += merged;
    ++iterations;
    if (previous.size() == path.size()) {
      std::size_t changed = 0;
      for (std::size_t i = 0; i < path.size(); ++i) changed += path[i] != previous[i] ? 1 : 0;
      converged = static_cast<double>(changed) <= params.hmmConvergedShare * static_cast<double>(path.size());
    }
    if (converged || iterations >= params.hmmIterations) break;
    previous = path;
    // The deformation step: LME (the pipeline's settings) on the region of these handles.
    LaplacianEditParams lp = params.lme;
    lp.regionOfInterest =
        params.roiRadius > 0 ? deformationRegion(mesh, all, params.roiRadius, params.roiFalloff, params.roiMinRadius) : std::vector<int>{};
    current.V = LaplacianEditor(mesh, all.vertices, lp).solve(all.targets);
    current.N.resize(0, 3);
  }
  if (stats) {
    stats->iterations = iterations;
    stats->converged = converged;
  }
  return all;
}

Handles sessionHandles(const TriMesh& mesh, const Session& session, const CorrespondenceParams& params,
                       std::vector<CurveCorrespondence>* curves, HandleTargets targets) {
  CurveCorrespondence all;
  for (std::size_t i = 0; i < session.curves.size(); ++i) {
    const SessionCurve& c = session.curves[i];
    if (c.sketchStroke < 0 || c.sketchStroke >= static_cast<int>(session.sketch.strokes.size()))
      throw Error(ErrorCode::InvalidSketch, "curve " + std::to_string(i) + " refers to a missing stroke");
    std::vector<AnchorPair> anchors;
    for (const auto& [s, k] : c.anchors) anchors.push_back({s, k});
    const CurveCorrespondence cc =
        correspondCurves(strokePolyline(session.sketch.strokes[static_cast<std::size_t>(c.sketchStroke)]), c.guidedContour,
                         anchors, params);
    all.curveStarts.push_back(static_cast<int>(all.sketch.points.size()));
    all.sketch.points.insert(all.sketch.points.end(), cc.sketch.points.begin(), cc.sketch.points.end());
    all.contour.points.insert(all.contour.points.end(), cc.contour.points.begin(), cc.contour.points.end());
    if (curves) curves->push_back(cc);
  }
  if (all.sketch.points.empty()) throw Error(ErrorCode::InvalidSketch, "the session has no curves to correspond");
  // A sketch mostly outside the session camera's image cannot be matched to what it shows.
  std::size_t outside = 0;
  const double w = session.camera.width, hgt = session.camera.height;
  for (const auto& p : all.sketch.points)
    outside += (p.x() < -0.25 * w || p.x() > 1.25 * w || p.y() < -0.25 * hgt || p.y() > 1.25 * hgt) ? 1 : 0;
  if (outside * 2 > all.sketch.points.size())
    throw Error(ErrorCode::InvalidSketch, std::to_string(outside) + " of " + std::to_string(all.sketch.points.size()) +
                                              " sketch points lie far outside the session's view");
  return handlesFromCorrespondence(mesh, all, session.camera, targets, params.offsetSmoothingPx);
}

std::vector<int> deformationRegion(const TriMesh& mesh, const Handles& handles, double radius, double falloff, double minRadius) {
  for (int v : handles.vertices)
    if (v < 0 || v >= mesh.vertexCount())
      throw Error(ErrorCode::InvalidArgument, "handle vertex " + std::to_string(v) + " is not a vertex of the mesh (" +
                                                  std::to_string(mesh.vertexCount()) + " vertices)");
  if (handles.targets.rows() != static_cast<Eigen::Index>(handles.vertices.size()))
    throw Error(ErrorCode::InvalidArgument, "the handles have " + std::to_string(handles.targets.rows()) + " targets for " +
                                                std::to_string(handles.vertices.size()) + " vertices");
  const double diag = boundingBox(mesh).diagonal();
  if (!(falloff > 0)) return geodesicRegion(mesh, handles.vertices, radius * diag);
  std::vector<double> radii(handles.vertices.size());
  for (std::size_t h = 0; h < handles.vertices.size(); ++h) {
    const double moved = (handles.targets.row(static_cast<Eigen::Index>(h)) - mesh.V.row(handles.vertices[h])).norm();
    radii[h] = std::clamp(falloff * moved, std::min(minRadius, radius) * diag, radius * diag);
  }
  return geodesicRegion(mesh, handles.vertices, radii);
}

Eigen::Affine3d boneThickening(const Bone& bone, double factor) {
  const Eigen::Vector3d axis = bone.tail - bone.head;
  Eigen::Matrix3d S = factor * Eigen::Matrix3d::Identity();
  if (axis.norm() > 0) {
    const Eigen::Vector3d a = axis.normalized();
    S += (1.0 - factor) * a * a.transpose(); // the axis keeps its length
  }
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.linear() = S;
  t.translation() = bone.head - S * bone.head;
  return t;
}

TriMesh skeletonDeform(const TriMesh& mesh, const Rig& rig, const Session& session) {
  if (rig.weights.rows() != mesh.vertexCount())
    throw Error(ErrorCode::InvalidArgument, "the rig's weights do not match the template's vertices");
  JointTargets targets;
  for (const auto& jp : session.jointPairs) {
    const auto it = std::find_if(session.sketch.joints.begin(), session.sketch.joints.end(),
                                 [&](const SketchPoint& p) { return p.name == jp.sketchJoint; });
    if (it == session.sketch.joints.end())
      throw Error(ErrorCode::InvalidSketch, "joint pair names sketch joint '" + jp.sketchJoint + "', which the sketch lacks");
    targets[jp.templateJoint] = it->position;
  }
  std::vector<Eigen::Affine3d> transforms = alignBonesInView(rig.bones, session.camera, targets, session.boneLengths);
  // Thickening about each bone's rest axis, applied before its pose (not inherited by children).
  for (const auto& [name, factor] : session.boneScales) {
    const auto it = std::find_if(rig.bones.begin(), rig.bones.end(), [&](const Bone& b) { return b.name == name; });
    if (it == rig.bones.end()) throw Error(ErrorCode::InvalidSketch, "bone_scales names bone '" + name + "', which the rig lacks");
    transforms[static_cast<std::size_t>(it - rig.bones.begin())] =
        transforms[static_cast<std::size_t>(it - rig.bones.begin())] * boneThickening(*it, factor);
  }
  TriMesh out = mesh;
  out.V = linearBlendSkinning(mesh.V, rig.weights, transforms);
  out.N.resize(0, 3);
  // The skin the blend turned over (a groin as the legs close, an armpit) is relaxed (fold_relaxation.h).
  FoldRelaxParams relax;
  relax.rounds = session.foldRelaxRounds;
  relax.rings = session.foldRelaxRings;
  relaxFolds(out, mesh, skinnedFrames(mesh, rig.weights, transforms), relax);
  return out;
}

bool prepareSkeletonStep(const TriMesh& mesh, const Rig* rig, bool automaticJoints, Session& session, Rig& rigOut) {
  if (session.jointPairs.empty() && session.boneScales.empty() && session.boneLengths.empty() && !automaticJoints) return false;
  if (!rig) rigOut = curveSkeletonRig(mesh);
  if (automaticJoints) session = withAutomaticJointPairs(session, rig ? rig->bones : rigOut.bones);
  return true;
}

TemplateDeformationResult deformTemplate(const TriMesh& input, const Session& session, const TemplateDeformationParams& params,
                                         const Rig* rig) {
  Timer total;
  TemplateDeformationResult r;
  Timer t;
  TriMesh skinned;
  Session paired = session;
  Rig built;
  if (prepareSkeletonStep(input, rig, params.automaticJoints, paired, built)) {
    skinned = skeletonDeform(input, rig ? *rig : built, paired);
    r.skeletonApplied = true;
  }
  // Model from sketch's silhouette warp, replayed from the session's pairs.
  if (!session.warp.pairs.empty()) {
    skinned = silhouetteWarp(r.skeletonApplied ? skinned : input, session.camera, session.warp.pairs, session.warp.field);
    r.skeletonApplied = true;
  }
  if (r.skeletonApplied) r.skeletonMs = t.milliseconds();
  const TriMesh& mesh = r.skeletonApplied ? skinned : input;
  t.restart();
  r.handles = params.correspondenceMethod == CorrespondenceMethod::Anchors
                  ? sessionHandles(mesh, session, params.correspondence, nullptr, params.targets)
                  : sessionHandlesHmm(mesh, session, params);
  r.correspondenceMs = t.milliseconds();
  if (r.handles.vertices.empty()) throw Error(ErrorCode::InvalidSketch, "the correspondence produced no handles");
  // The skeleton step (3.3.5.1) needs a template skeleton and joint pairs;
  // sessions without joint pairs go straight to the final deformation.
  r.mesh = mesh;
  t.restart();
  std::vector<int> roi;
  if (params.roiRadius > 0) roi = deformationRegion(mesh, r.handles, params.roiRadius, params.roiFalloff, params.roiMinRadius);
  const double roiMs = t.milliseconds();
  r.regionVertices = roi.empty() ? mesh.vertexCount() : static_cast<int>(roi.size());
  switch (params.method) {
  case DeformationMethod::Lme: {
    t.restart();
    LaplacianEditParams lp = params.lme;
    if (lp.regionOfInterest.empty()) lp.regionOfInterest = roi;
    LaplacianEditor ed(mesh, r.handles.vertices, lp);
    r.setupMs = t.milliseconds();
    t.restart();
    r.mesh.V = ed.solve(r.handles.targets);
    r.solveMs = t.milliseconds();
    break;
  }
  case DeformationMethod::Mvc: {
    t.restart();
    MeanValueParams mp = params.mvc;
    if (mp.regionOfInterest.empty()) mp.regionOfInterest = roi;
    MeanValueDeformer mvc(mesh, r.handles.vertices, mp);
    r.setupMs = t.milliseconds();
    t.restart();
    r.mesh.V = mvc.solve(r.handles.targets);
    r.solveMs = t.milliseconds();
    break;
  }
  case DeformationMethod::Arap: {
    t.restart();
    ArapParams ap = params.arap;
    if (ap.regionOfInterest.empty()) ap.regionOfInterest = roi;
    ArapDeformer arap(mesh, r.handles.vertices, ap);
    r.setupMs = t.milliseconds();
    t.restart();
    r.mesh.V = arap.solve(r.handles.targets);
    r.solveMs = t.milliseconds();
    break;
  }
  }
  r.setupMs += roiMs; // the region is part of the set-up
  r.mesh.N.resize(0, 3); // the rest normals no longer hold
  r.totalMs = total.milliseconds();
  return r;
}

// --- Parameter schemas --------------------------------------------------------

using TP = TemplateDeformationParams;

const ParamSchema<TP>& correspondenceSchema() {
  static const ParamSchema<TP> schema = [] {
    ParamSchema<TP> s("contour correspondence", "thesis 3.3.4, eq 3.7-3.8");
    s.choiceOf("Method", "Method", {"anchors", "kraevoy-hmm"},
               [](const TP& p) { return std::string(correspondenceMethodName(p.correspondenceMethod)); },
               [](TP& p, const std::string& v) { p.correspondenceMethod = parseCorrespondenceMethod(v); },
               "anchor-based resampling (thesis 3.3.4) or the anchor-free HMM baseline (Kraevoy 2009)", "thesis 3.3.4")
        .flagOf("ContourOffsetTargets", "Offset targets", [](const TP& p) { return p.targets == HandleTargets::ContourOffset; },
                [](TP& p, bool v) { p.targets = v ? HandleTargets::ContourOffset : HandleTargets::SketchPoint; },
                "move each handle by (sketch - contour point) instead of snapping it onto the sketch", "ALGORITHMS.md item 10")
        .integer("EvenRulePasses", "Even-rule passes", +[](TP& p) -> int& { return p.correspondence.evenRulePasses; }, 0, 20, "",
                 "applications of eq 3.8 after the point counts are equal", "thesis eq 3.8")
        .integer("MaxAnchors", "Anchor pairs at most", +[](TP& p) -> int& { return p.correspondence.maxAnchors; }, 0, 1000, "",
                 "a curve with more anchor pairs is refused (the thesis allows 10)", "thesis 3.3.4")
        .real("OffsetSmoothingPx", "Offset smoothing", +[](TP& p) -> double& { return p.correspondence.offsetSmoothingPx; }, 0, 1000,
              "px of sketch arc length", "Gaussian sigma of the handles' 2D offsets along the sketch; 0 = as drawn",
              "ALGORITHMS.md item 10")
        .integer("HmmIterations", "HMM match-and-deform rounds", +[](TP& p) -> int& { return p.hmmIterations; }, 1, 50, "",
                 "kraevoy-hmm: matchings at most, each after an LME step towards the previous one's targets", "Kraevoy et al. 2009")
        .real("HmmConvergedShare", "HMM converged share", +[](TP& p) -> double& { return p.hmmConvergedShare; }, 0, 1,
              "share of sketch points", "kraevoy-hmm: the rounds stop when at most this share of the sketch points changed vertex",
              "Kraevoy et al. 2009")
        .real("HmmBandThreshold", "HMM band", +[](TP& p) -> double& { return p.hmm.bandThreshold; }, 0.01, 1, "|n.v|",
              "kraevoy-hmm: the states are the vertices with |n.v| below this", "thesis eq 3.6");
    return s;
  }();
  return schema;
}

const ParamSchema<TP>& deformationRegionSchema() {
  static const ParamSchema<TP> schema = [] {
    ParamSchema<TP> s("deformation region", "ALGORITHMS.md item 11");
    s.real("RoiRadius", "Region radius", +[](TP& p) -> double& { return p.roiRadius; }, 0.0, 10.0, "fraction of bbox diagonal",
           "vertices within this geodesic distance of a handle move; 0 = whole components", "ALGORITHMS.md item 11")
        .real("RoiFalloff", "Region falloff", +[](TP& p) -> double& { return p.roiFalloff; }, 0.0, 1000.0, "x handle move",
              "each handle frees vertices within this multiple of its own move (between the minimum and the region radius); "
              "0 = the region radius for every handle", "ALGORITHMS.md item 11")
        .real("RoiMinRadius", "Region minimum radius", +[](TP& p) -> double& { return p.roiMinRadius; }, 0.0, 10.0,
              "fraction of bbox diagonal", "the smallest region around a handle that barely moves", "ALGORITHMS.md item 11");
    return s;
  }();
  return schema;
}

const ParamSchema<TP>& laplacianEditingSchema() {
  static const ParamSchema<TP> schema = [] {
    ParamSchema<TP> s("Laplacian mesh editing (LME)", "thesis 3.3.5.3, eq 3.12");
    s.flagOf("CotangentWeights", "Cotangent weights", [](const TP& p) { return p.lme.weights == LaplacianWeights::Cotangent; },
             [](TP& p, bool v) { p.lme.weights = v ? LaplacianWeights::Cotangent : LaplacianWeights::Uniform; },
             "cotangent (normalised, negative ones clamped) instead of uniform Laplacian weights", "thesis 3.3.5.3")
        .real("HandleWeight", "Handle weight", +[](TP& p) -> double& { return p.lme.handleWeight; }, 1e-3, 1e6, "",
              "w of eq 3.12 (soft handle constraints)", "thesis eq 3.12")
        .integer("RotationIterations", "Rotation iterations", +[](TP& p) -> int& { return p.lme.rotationIterations; }, 0, 100, "",
                 "0 = plain LME; > 0 = rotation-invariant variant (local rotations re-fitted)", "Sorkine et al. 2004");
    return s;
  }();
  return schema;
}

const ParamSchema<TP>& meanValueSchema() {
  static const ParamSchema<TP> schema = [] {
    ParamSchema<TP> s("mean-value encoding (MVC)", "thesis 3.3.5.2, eq 3.9-3.11");
    s.integer("Iterations", "Gauss-Newton iterations", +[](TP& p) -> int& { return p.mvc.iterations; }, 1, 100, "",
              "steps with lagged frames (thesis: at most 5)", "thesis 3.3.5.2")
        .flag("FixedHeight", "Fixed height", +[](TP& p) -> bool& { return p.mvc.fixedHeight; },
              "the thesis's reading: one height h_i for every vertex (does not reproduce the rest mesh)", "thesis eq 3.10")
        .real("FixedHeightValue", "Fixed height value", +[](TP& p) -> double& { return p.mvc.fixedHeightValue; }, 1e-6, 1e3,
              "mesh units", "the height h_i when Fixed height is on (thesis: 0.01)", "thesis eq 3.10")
        .real("Tolerance", "Step tolerance", +[](TP& p) -> double& { return p.mvc.tolerance; }, 0.0, 1.0, "fraction of bbox diagonal",
              "stop when the largest step is below this");
    return s;
  }();
  return schema;
}

const ParamSchema<TP>& arapSchema() {
  static const ParamSchema<TP> schema = [] {
    ParamSchema<TP> s("as-rigid-as-possible (ARAP)", "Sorkine & Alexa 2007 (CGAL Surface_mesh_deformation)");
    s.integer("Iterations", "ARAP iterations", +[](TP& p) -> int& { return p.arap.iterations; }, 1, 100, "",
              "local/global iterations per solve")
        .real("Tolerance", "Energy tolerance", +[](TP& p) -> double& { return p.arap.tolerance; }, 0.0, 1.0, "",
              "stop when the energy changes by less than this share");
    return s;
  }();
  return schema;
}

const ParamSchema<TP>& deformationMethodSchema(DeformationMethod method) {
  switch (method) {
  case DeformationMethod::Mvc: return meanValueSchema();
  case DeformationMethod::Lme: return laplacianEditingSchema();
  case DeformationMethod::Arap: return arapSchema();
  }
  throw Error(ErrorCode::Internal, "deformation: unknown method");
}

} // namespace sb
