#include "algorithms/deformation/template_deformation.h"

#include <algorithm>
#include <map>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"
#include "algorithms/core/timer.h"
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

Handles sessionHandlesHmm(const TriMesh& mesh, const Session& session) {
  std::vector<int> vertices;
  std::vector<Eigen::Vector3d> targets;
  int merged = 0;
  for (const auto& c : session.curves) {
    const Handles h = hmmCorrespondence(mesh, session.camera,
                                        strokePolyline(session.sketch.strokes.at(static_cast<std::size_t>(c.sketchStroke))));
    merged += h.mergedPoints;
    for (std::size_t i = 0; i < h.vertices.size(); ++i) {
      vertices.push_back(h.vertices[i]);
      targets.push_back(h.targets.row(static_cast<Eigen::Index>(i)).transpose());
    }
  }
  Handles all = mergeHandleTargets(vertices, targets);
  all.mergedPoints += merged;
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
  std::vector<Eigen::Affine3d> transforms = alignBonesInView(rig.bones, session.camera, targets);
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
  return out;
}

bool prepareSkeletonStep(const TriMesh& mesh, const Rig* rig, bool automaticJoints, Session& session, Rig& rigOut) {
  if (session.jointPairs.empty() && session.boneScales.empty() && !automaticJoints) return false;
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
    r.skeletonMs = t.milliseconds();
    r.skeletonApplied = true;
  }
  const TriMesh& mesh = r.skeletonApplied ? skinned : input;
  t.restart();
  r.handles = params.correspondenceMethod == CorrespondenceMethod::Anchors
                  ? sessionHandles(mesh, session, params.correspondence, nullptr, params.targets)
                  : sessionHandlesHmm(mesh, session);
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

} // namespace sb
