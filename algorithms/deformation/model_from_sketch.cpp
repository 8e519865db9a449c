#include "algorithms/deformation/model_from_sketch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>

#include <opencv2/imgproc.hpp>

#include "algorithms/contours/silhouette.h"
#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/skeleton/skin_weights.h"

namespace sb {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Height, vertical centre and horizontal centroid of a region's pixels.
struct RegionFrame {
  double top = 0, bottom = 0, cx = 0;
  double height() const { return bottom - top; }
};

bool regionFrame(const cv::Mat& mask, RegionFrame& out) {
  std::vector<cv::Point> pts;
  cv::findNonZero(mask, pts);
  if (pts.empty()) return false;
  const cv::Rect box = cv::boundingRect(pts);
  double sx = 0;
  for (const auto& p : pts) sx += p.x + 0.5;
  out.top = box.y;
  out.bottom = box.y + box.height;
  out.cx = sx / static_cast<double>(pts.size());
  return box.height > 0;
}

Camera orthographicOf(const Camera& view) {
  Camera c = view;
  if (!c.orthographic) {
    const double dist = (view.focalPoint - view.position).norm();
    c.parallelScale = dist * std::tan(0.5 * view.viewAngleDeg * kPi / 180.0);
    c.orthographic = true;
  }
  return c;
}

// The region's borders (outer and holes) as closed strokes on the sketch's canvas.
Sketch regionOutlineSketch(const cv::Mat& region, const Sketch& like) {
  std::vector<std::vector<cv::Point>> chains;
  cv::findContours(region.clone(), chains, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
  Sketch out;
  out.canvasWidth = like.canvasWidth;
  out.canvasHeight = like.canvasHeight;
  for (const auto& c : chains) {
    if (c.size() < 3) continue;
    Stroke s;
    for (const auto& p : c) s.points.push_back({Eigen::Vector2d(p.x + 0.5, p.y + 0.5), 0.0, 1.0});
    s.points.push_back(s.points.front());
    out.strokes.push_back(std::move(s));
  }
  return out;
}

[[noreturn]] void stageError(const std::string& stage, const Error& e) {
  throw Error(e.code(), "model from sketch: " + stage + ": " + e.what());
}

// The width of `region` across a line: the run of inside pixels along
// `across` (unit) that holds `centre`, or failing that the nearest run within
// `searchPx` of it (a bone drawn a little beside its limb). 0 when none.
double regionRunAcross(const cv::Mat& region, const Eigen::Vector2d& centre, const Eigen::Vector2d& across, double searchPx) {
  auto inside = [&](double s) {
    const Eigen::Vector2d p = centre + s * across;
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    return x >= 0 && y >= 0 && x < region.cols && y < region.rows && region.at<std::uint8_t>(y, x) != 0;
  };
  double seed = std::numeric_limits<double>::quiet_NaN();
  for (double s = 0; s <= searchPx && std::isnan(seed); s += 0.5) {
    if (inside(s)) seed = s;
    else if (inside(-s)) seed = -s;
  }
  if (std::isnan(seed)) return 0.0;
  const double limit = std::max(region.cols, region.rows);
  double lo = seed, hi = seed;
  while (hi - seed < limit && inside(hi + 0.5)) hi += 0.5;
  while (seed - lo < limit && inside(lo - 0.5)) lo -= 0.5;
  return hi - lo + 0.5;
}

} // namespace

std::map<std::string, double> boneThicknessFromSketch(const TriMesh& mesh, const Rig& rig, const Session& session, const cv::Mat& region,
                                                      const ModelFromSketchParams& params) {
  JointTargets targets;
  for (const auto& jp : session.jointPairs)
    for (const auto& j : session.sketch.joints)
      if (j.name == jp.sketchJoint) targets[jp.templateJoint] = j.position;
  const std::vector<Eigen::Affine3d> T = alignBonesInView(rig.bones, session.camera, targets, session.boneLengths);
  Session posedOnly = session;
  posedOnly.boneScales.clear();
  const TriMesh posed = skeletonDeform(mesh, rig, posedOnly);
  if (region.empty() || region.cols != session.camera.width || region.rows != session.camera.height)
    throw Error(ErrorCode::Internal, "bone thickness: the sketch region and the camera differ in size");
  // Each vertex belongs to the bone that weighs most on it; its projection in the sketch's view.
  std::vector<std::vector<Eigen::Vector2d>> skinOf(rig.bones.size());
  for (int v = 0; v < posed.vertexCount(); ++v) {
    int best = -1;
    double w = 0.5; // a vertex shared about evenly lies in a joint: it says nothing about either bone's width
    for (SkinWeights::InnerIterator it(rig.weights, v); it; ++it)
      if (it.value() > w) w = it.value(), best = static_cast<int>(it.col());
    if (best >= 0) skinOf[static_cast<std::size_t>(best)].push_back(session.camera.project(posed.V.row(v).transpose()));
  }
  // Small bones (fingers, toes, a jaw) keep their size: the sketch's region says nothing reliable about them.
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (std::size_t b = 0; b < rig.bones.size(); ++b)
    for (const Eigen::Vector3d& q : {rig.bones[b].head, rig.bones[b].tail}) {
      const double y = session.camera.project(T[b] * q).y();
      lo = std::min(lo, y), hi = std::max(hi, y);
    }
  const double minLength = std::max(6.0, params.minThickenedBoneShare * (hi - lo));
  // Per bone, at five stations along it: the skin's width across the bone in
  // the image (the spread of its own vertices, so that a limb lying against
  // the body or another limb is not read as wide as both), against the
  // sketch region's run across the same line through the skin's middle.
  std::vector<double> scale(rig.bones.size(), 1.0);
  for (std::size_t b = 0; b < rig.bones.size(); ++b) {
    const Eigen::Vector2d h = session.camera.project(T[b] * rig.bones[b].head), t = session.camera.project(T[b] * rig.bones[b].tail);
    const double length = (t - h).norm();
    if (length < minLength) continue; // small, or seen end-on: no width across it in the image
    const Eigen::Vector2d along = (t - h) / length, across(-along.y(), along.x());
    std::vector<double> ratios;
    for (double f = 0.2; f <= 0.81; f += 0.15) {
      std::vector<double> offsets;
      for (const Eigen::Vector2d& p : skinOf[b])
        if (std::abs((p - h).dot(along) / length - f) < 0.075) offsets.push_back((p - h).dot(across));
      if (offsets.size() < 6) continue;
      std::sort(offsets.begin(), offsets.end());
      const double a = offsets[offsets.size() / 50], z = offsets[offsets.size() - 1 - offsets.size() / 50];
      const double skinWidth = z - a;
      if (skinWidth < 4.0) continue;
      const Eigen::Vector2d middle = h + f * (t - h) + 0.5 * (a + z) * across;
      const double drawn = regionRunAcross(region, middle, across, 0.5 * skinWidth);
      // A run wider than any thickening (parts drawn as one: Homer's legs
      // and belly) clamps at the largest; leaving such stations out measured
      // worse on the sketch set (the CGAL sketches' fit 8-16 -> 15-21 px).
      if (drawn >= 2.0) ratios.push_back(drawn / skinWidth);
    }
    if (ratios.size() < 3) continue;
    std::nth_element(ratios.begin(), ratios.begin() + static_cast<std::ptrdiff_t>(ratios.size() / 2), ratios.end());
    scale[b] = std::clamp(ratios[ratios.size() / 2], params.minThickening, params.maxThickening);
  }
  // Neighbouring bones blend in the skinning: a big step of scale between a
  // parent and a child folds the surface at their joint. Each scale is
  // averaged with its parent's and children's (twice).
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<double> sum(scale), count(scale.size(), 1.0);
    for (std::size_t b = 0; b < rig.bones.size(); ++b) {
      const int p = rig.bones[b].parent;
      if (p < 0) continue;
      sum[b] += scale[static_cast<std::size_t>(p)], count[b] += 1;
      sum[static_cast<std::size_t>(p)] += scale[b], count[static_cast<std::size_t>(p)] += 1;
    }
    for (std::size_t b = 0; b < scale.size(); ++b) scale[b] = sum[b] / count[b];
  }
  std::map<std::string, double> out;
  for (std::size_t b = 0; b < rig.bones.size(); ++b)
    if (std::abs(scale[b] - 1.0) > 0.02) out[rig.bones[b].name] = scale[b];
  return out;
}

Camera fitCameraToRegion(const TriMesh& mesh, const Camera& view, const cv::Mat& region) {
  const Camera ortho = orthographicOf(view);
  const cv::Mat depth = depthBuffer(mesh, ortho);
  RegionFrame t, s;
  if (!regionFrame(depth < std::numeric_limits<float>::infinity(), t))
    throw Error(ErrorCode::InvalidArgument, "the template does not show in its view");
  if (region.empty() || !regionFrame(region, s)) throw Error(ErrorCode::InvalidArgument, "the sketch region is empty");
  const double scale = s.height() / t.height();             // sketch px per template-view px
  const double ppw = 0.5 * ortho.height / ortho.parallelScale * scale; // sketch px per world unit
  Camera fit = ortho;
  fit.width = region.cols;
  fit.height = region.rows;
  fit.parallelScale = 0.5 * fit.height / ppw;
  const double z = (ortho.focalPoint - ortho.position).norm();
  const Eigen::Vector3d anchor = ortho.unproject(Eigen::Vector2d(t.cx, 0.5 * (t.top + t.bottom)), z);
  const Eigen::Vector2d shown = fit.project(anchor), wanted(s.cx, 0.5 * (s.top + s.bottom));
  const Eigen::Vector2d centre(0.5 * fit.width, 0.5 * fit.height);
  const Eigen::Vector3d shift = fit.unproject(centre + (shown - wanted), z) - fit.unproject(centre, z);
  fit.position += shift;
  fit.focalPoint += shift;
  return fit;
}

ModelFromSketchResult modelFromSketch(const TriMesh& mesh, const Rig* rig, const Camera& view, const Sketch& sketch,
                                      const ModelFromSketchParams& params, const ProgressFn& progress) {
  if (mesh.empty()) throw Error(ErrorCode::InvalidMesh, "model from sketch: the template mesh is empty");
  if (rig && rig->weights.rows() != mesh.vertexCount())
    throw Error(ErrorCode::InvalidArgument, "model from sketch: the rig's weights do not match the template's vertices");
  Timer total, t;
  ModelFromSketchResult r;
  r.viewCamera = view;

  reportProgress(progress, 0.0, "the sketch's region");
  try {
    r.region = sketchRegion(sketch);
  } catch (const Error& e) {
    stageError("sketch region", e);
  }
  r.regionMs = t.milliseconds();

  t.restart();
  Session session;
  session.sketch = sketch;
  session.sketch.joints.clear();
  session.sketch.anchors.clear();
  try {
    session.camera = fitCameraToRegion(mesh, view, r.region);
  } catch (const Error& e) {
    stageError("placement", e);
  }
  session.sketch.camera = session.camera;
  r.placementMs = t.milliseconds();

  // The skeleton step: pair the sketch skeleton's joints with the rig's, skin.
  r.skinned = mesh;
  if (params.skeletonStep) {
    reportProgress(progress, 0.15, "the template's rig");
    t.restart();
    try {
      r.rig = rig ? *rig : curveSkeletonRig(mesh, params.curveSkeleton);
    } catch (const Error& e) {
      stageError("template rig (curve skeleton)", e);
    }
    r.rigMs = t.milliseconds();
    reportProgress(progress, 0.35, "the skeleton step");
    t.restart();
    try {
      // The skeleton of the region the strokes enclose, its gaps already bridged.
      // Half widths of the sketch's region and of the template's projection, for the limbs' reach.
      cv::Mat toSketchBorder, toTemplateBorder;
      cv::distanceTransform(r.region, toSketchBorder, cv::DIST_L2, 3);
      cv::distanceTransform(depthBuffer(mesh, session.camera) < std::numeric_limits<float>::infinity(), toTemplateBorder, cv::DIST_L2, 3);
      auto radiusIn = [](const cv::Mat& dt) {
        return [&dt](const Eigen::Vector2d& p) {
          const int x = std::clamp(static_cast<int>(std::floor(p.x())), 0, dt.cols - 1), y = std::clamp(static_cast<int>(std::floor(p.y())), 0, dt.rows - 1);
          return static_cast<double>(dt.at<float>(y, x));
        };
      };
      const LimbRadii radii{radiusIn(toSketchBorder), radiusIn(toTemplateBorder)};
      r.limbs = pairLimbs(sketchSkeleton(regionOutlineSketch(r.region, sketch), params.sketchSkeleton), r.rig.bones, session.camera, params.pairing,
                          &radii);
      if (r.limbs.pairs.empty())
        throw Error(ErrorCode::InvalidSketch, "no limb of the sketch's skeleton pairs with a limb of the template's (draw the character in the template's view)");
      session.sketch.joints = r.limbs.sketchJoints;
      session.jointPairs = r.limbs.jointPairs;
      session.boneLengths = r.limbs.boneLengths;
      session.foldRelaxRounds = params.foldRelaxRounds;
      session.foldRelaxRings = params.foldRelaxRings;
      if (params.thickenBones) session.boneScales = boneThicknessFromSketch(mesh, r.rig, session, r.region, params);
      r.skinned = skeletonDeform(mesh, r.rig, session);
      // Thickening release: neighbouring bones thickened about different
      // axes (a clavicle's, an upper arm's) can turn the skin between them
      // over in the blend. The bones that carry the faces turned over against
      // the unthickened pose (weight over 0.1 at one of their corners) move halfway
      // back to their own size, with their parents and children, and the mesh
      // is skinned again.
      // Faces count against the posed, unthickened skin: folds of the pose
      // itself (a curve skeleton's shoulder) are not the thickening's to undo.
      Eigen::MatrixX3d rest;
      if (!session.boneScales.empty()) {
        Session posedOnly = session;
        posedOnly.boneScales.clear();
        rest = faceNormals(skeletonDeform(mesh, r.rig, posedOnly));
      }
      for (int round = 0; round < params.thickeningReleaseRounds && !session.boneScales.empty(); ++round) {
        std::set<int> hit;
        for (int f : turnedOverFaces(rest, faceNormals(r.skinned))) {
          for (int c = 0; c < 3; ++c)
            for (SkinWeights::InnerIterator it(r.rig.weights, mesh.F(f, c)); it; ++it)
              if (it.value() > 0.1) hit.insert(static_cast<int>(it.col()));
        }
        if (hit.empty()) break;
        std::set<int> release = hit;
        for (int b : hit) {
          if (r.rig.bones[static_cast<std::size_t>(b)].parent >= 0) release.insert(r.rig.bones[static_cast<std::size_t>(b)].parent);
          for (int c = 0; c < static_cast<int>(r.rig.bones.size()); ++c)
            if (r.rig.bones[static_cast<std::size_t>(c)].parent == b) release.insert(c);
        }
        bool changed = false;
        for (int b : release) {
          const auto it = session.boneScales.find(r.rig.bones[static_cast<std::size_t>(b)].name);
          if (it == session.boneScales.end()) continue;
          it->second = 1.0 + 0.5 * (it->second - 1.0);
          if (std::abs(it->second - 1.0) <= 0.02) session.boneScales.erase(it);
          changed = true;
        }
        if (!changed) break;
        r.skinned = skeletonDeform(mesh, r.rig, session);
        ++r.thickeningReleases;
      }
      r.skeletonApplied = true;
    } catch (const Error& e) {
      stageError("skeleton step", e);
    }
    r.skeletonMs = t.milliseconds();
  }

  // The silhouette warp: the skinned body onto the sketch's border.
  // A face counts as turned over by the warp or the final deformation when it
  // is turned over against the mesh they start from, or when it still faced
  // the template's way there and no longer does.
  const Eigen::MatrixX3d templateNormals = faceNormals(mesh);
  r.warped = r.skinned;
  if (params.silhouetteWarp) {
    reportProgress(progress, 0.45, "the silhouette warp");
    t.restart();
    try {
      SilhouetteWarpResult w = silhouetteWarpToRegion(r.skinned, session.camera, r.region, params.warp, &templateNormals);
      session.warp.field = params.warp.field;
      session.warp.pairs = std::move(w.pairs);
      r.warped = std::move(w.mesh);
      r.warpReleasedPairs = w.releasedPairs;
      if (w.flippedFaces > 0)
        r.messages.push_back("the silhouette warp turned " + std::to_string(w.flippedFaces) + " faces over after " +
                             std::to_string(w.rounds) + " fold release round(s)");
    } catch (const Error& e) {
      stageError("silhouette warp", e);
    }
    r.warpMs = t.milliseconds();
  }

  // Automatic guided contours on the aligned template, then the final
  // deformation, replayed from the session exactly as `sketchbench deform`
  // does; again with the outline near any fold left out (fold release).
  std::vector<OutlineLoop> outline;
  try {
    outline = projectedOutline(r.warped, session.camera, params.outline);
  } catch (const Error& e) {
    stageError("guided contours", e);
  }
  TemplateDeformationParams dp = params.deformation;
  dp.automaticJoints = false;
  const Eigen::MatrixX3d restNormals = faceNormals(r.warped);
  const double diagonal = (r.warped.V.colwise().maxCoeff() - r.warped.V.colwise().minCoeff()).norm();
  const Sketch sketchPlaced = session.sketch;
  TemplateDeformationResult d;
  for (int round = 0;; ++round) {
    reportProgress(progress, 0.5, "guided contours");
    t.restart();
    OutlineMatching matching;
    try {
      matching = matchStrokesToOutline(sketchPlaced, r.region, outline, params.matching);
    } catch (const Error& e) {
      if (round == 0) stageError("guided contours", e);
      break; // the release took every stretch: keep the previous round
    }
    const double contoursMs = t.milliseconds();
    reportProgress(progress, 0.65, std::string("the final deformation (") + deformationMethodName(params.deformation.method) + ")");
    // The skeleton step is done: deform the skinned mesh with the curves alone
    // (replaying the whole session from the template skins it identically).
    Session curvesOnly = session;
    curvesOnly.sketch = matching.sketch;
    curvesOnly.curves = matching.curves;
    curvesOnly.jointPairs.clear();
    curvesOnly.boneScales.clear();
    curvesOnly.boneLengths.clear();
    curvesOnly.warp = {};
    TemplateDeformationResult attempt;
    try {
      attempt = deformTemplate(r.warped, curvesOnly, dp);
    } catch (const Error& e) {
      if (round == 0) stageError(std::string("final deformation (") + deformationMethodName(dp.method) + ")", e);
      break;
    }
    session.sketch = matching.sketch;
    session.curves = matching.curves;
    r.matching = std::move(matching);
    r.contoursMs += contoursMs;
    // Stage times add up over the rounds: the user waits for all of them.
    r.correspondenceMs += attempt.correspondenceMs;
    r.setupMs += attempt.setupMs;
    r.solveMs += attempt.solveMs;
    d = std::move(attempt);
    r.foldRounds = round;
    // Faces the deformation turned over, and the outline samples near them.
    std::vector<Eigen::Vector3d> folds;
    for (int f : turnedOverFaces(restNormals, faceNormals(d.mesh), &templateNormals))
      folds.push_back((r.warped.V.row(r.warped.F(f, 0)) + r.warped.V.row(r.warped.F(f, 1)) + r.warped.V.row(r.warped.F(f, 2))).transpose() / 3.0);
    if (folds.empty() || round >= params.foldReleaseRounds) break;
    const double radius = params.foldReleaseRadius * (round + 1) * diagonal;
    int released = 0;
    for (OutlineLoop& loop : outline) {
      loop.excluded.resize(loop.pixels.size(), 0);
      for (std::size_t i = 0; i < loop.surface.size(); ++i) {
        if (loop.excluded[i]) continue;
        for (const Eigen::Vector3d& c : folds)
          if ((loop.surface[i] - c).squaredNorm() < radius * radius) {
            loop.excluded[i] = 1;
            ++released;
            break;
          }
      }
    }
    if (released == 0) break; // the folds lie away from every guided contour
    r.releasedSamples += released;
  }
  r.messages.insert(r.messages.end(), r.matching.messages.begin(), r.matching.messages.end());
  if (r.releasedSamples > 0)
    r.messages.push_back("the outline near " + std::string(r.foldRounds == 1 ? "a fold" : "folds") + " of the final deformation (" +
                         std::to_string(r.releasedSamples) + " outline samples) was left unmatched, the deformation run " +
                         std::to_string(r.foldRounds) + " more time(s)");
  r.mesh = std::move(d.mesh);
  r.handles = std::move(d.handles);
  r.regionVertices = d.regionVertices;
  r.session = std::move(session);
  r.totalMs = total.milliseconds();
  reportProgress(progress, 1.0, "done");
  return r;
}

const ParamSchema<ModelFromSketchParams>& modelFromSketchSchema() {
  using P = ModelFromSketchParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("model from sketch", "thesis 3.3 (online phase), ALGORITHMS.md chapter 3");
    s.choiceOf("Method", "Final deformation", {"mvc", "lme", "arap"},
               [](const P& p) { return std::string(deformationMethodName(p.deformation.method)); },
               [](P& p, const std::string& v) { p.deformation.method = parseDeformationMethod(v); },
               "the deformation onto the guided contours", "thesis 3.3.5")
        .flag("SkeletonStep", "Skeleton step", +[](P& p) -> bool& { return p.skeletonStep; },
              "pose and thicken the rig's limbs to the sketch skeleton before the contours", "thesis 3.3.5.1")
        .real("LimbMinTurnDeg", "Smallest limb turn", +[](P& p) -> double& { return p.pairing.minTurnDeg; }, 0, 90, "degrees",
              "limb segments turning less are left as they are")
        .real("LimbMaxCost", "Largest limb-pair cost", +[](P& p) -> double& { return p.pairing.maxCost; }, 0, 10, "",
              "limb pairs costing more (end distance / height + direction term) are not made")
        .real("LimbTwinDeg", "Twin limbs within", +[](P& p) -> double& { return p.pairing.twinLimbDeg; }, 0, 180, "degrees",
              "rig limbs leaving one junction this close in direction (a curve skeleton's legs) keep their first bone still and turn about its tail; 0: never")
        .real("LimbMaxLengthFactor", "Limb length factor at most", +[](P& p) -> double& { return p.pairing.maxLengthFactor; }, 1, 3, "x",
              "a limb is lengthened or shortened to the sketch limb's reach by at most this factor; 1 keeps the lengths")
        .flag("ThickenBones", "Thicken bones", +[](P& p) -> bool& { return p.thickenBones; },
              "scale each bone about its axis by the sketch region's width across it over its own skin's")
        .real("MinThickening", "Thickening at least", +[](P& p) -> double& { return p.minThickening; }, 0.1, 1, "x",
              "the smallest bone scale")
        .real("MaxThickening", "Thickening at most", +[](P& p) -> double& { return p.maxThickening; }, 1, 10, "x",
              "the largest bone scale")
        .real("MinThickenedBoneShare", "Shortest thickened bone", +[](P& p) -> double& { return p.minThickenedBoneShare; }, 0, 1,
              "share of the rig's image height", "shorter bones keep their size")
        .integer("ThickeningReleaseRounds", "Thickening release rounds", +[](P& p) -> int& { return p.thickeningReleaseRounds; }, 0,
                 20, "", "bones under skin the thickening turned over go halfway back, at most this often")
        .integer("FoldRelaxRounds", "Fold relaxation rounds", +[](P& p) -> int& { return p.foldRelaxRounds; }, 0, 20, "",
                 "the skeleton step rebuilds the skin its skinning turned over, growing the region a ring a round; 0 = no relaxation",
                 "beyond the thesis")
        .integer("FoldRelaxRings", "Fold relaxation rings", +[](P& p) -> int& { return p.foldRelaxRings; }, 0, 10, "",
                 "rings of vertices about the turned-over faces rebuilt in the first round")
        .integer("FoldReleaseRounds", "Fold release rounds", +[](P& p) -> int& { return p.foldReleaseRounds; }, 0, 20, "",
                 "final deformations run again without the outline near turned-over faces; 0 = no release")
        .real("FoldReleaseRadius", "Fold release radius", +[](P& p) -> double& { return p.foldReleaseRadius; }, 0, 1,
              "fraction of bbox diagonal", "the outline this close to a turned-over face leaves the matching (grows each round)")
        .flag("SilhouetteWarp", "Silhouette warp", +[](P& p) -> bool& { return p.silhouetteWarp; },
              "move the skinned body, with its depth, so that its outline lands on the sketch's border before the contours",
              "beyond the thesis")
        .real("WarpSampleStepPx", "Warp outline step", +[](P& p) -> double& { return p.warp.sampleStepPx; }, 1, 100, "px",
              "spacing of the outline samples paired with the sketch's border")
        .real("WarpMaxDistanceShare", "Warp reach", +[](P& p) -> double& { return p.warp.maxDistanceShare; }, 0, 1,
              "share of the sketch's height", "borders farther from the outline along its normal are not paired")
        .real("WarpMinNormalCos", "Warp border agreement", +[](P& p) -> double& { return p.warp.minNormalCos; }, -1, 1, "cos",
              "the sketch's border must face the outline's way")
        .integer("WarpGridPx", "Warp grid cell", +[](P& p) -> int& { return p.warp.field.gridPx; }, 1, 64, "px",
                 "cell size of the displacement field")
        .real("WarpPairWeight", "Warp pair weight", +[](P& p) -> double& { return p.warp.field.pairWeight; }, 1e-3, 1e5, "",
              "the pairs' weight against the field's smoothness")
        .real("WarpDepthExponent", "Depth follows width", +[](P& p) -> double& { return p.warp.field.depthExponent; }, 0, 4, "",
              "depth scaled by the field's area ratio to this power; 0 keeps the depth")
        .integer("WarpFoldReleaseRounds", "Warp fold release rounds", +[](P& p) -> int& { return p.warp.foldReleaseRounds; }, 0, 20, "",
                 "warps solved again without the pairs near faces they turned over; 0 = no release")
        .real("WarpFoldReleasePx", "Warp fold release radius", +[](P& p) -> double& { return p.warp.foldReleasePx; }, 0, 1000, "px",
              "pairs this close to a turned-over face are dropped (grows each round)")
        .real("WarpMaxStretch", "Warp stretch at most", +[](P& p) -> double& { return p.warp.maxStretch; }, 0, 100, "x half width",
              "a pair moves the outline by at most this times the part's half width there")
        .integer("SketchCloseRadiusPx", "Sketch gap closing", +[](P& p) -> int& { return p.sketchSkeleton.closeRadiusPx; }, 0, 100,
                 "px", "gaps between strokes up to about twice this are closed for the 2D skeleton")
        .real("SilhouetteTolPx", "Silhouette tolerance", +[](P& p) -> double& { return p.matching.silhouetteTolPx; }, 0, 1000, "px",
              "stroke points farther from the sketch region's border are interior lines")
        .real("MatchMaxDistancePx", "Match distance at most", +[](P& p) -> double& { return p.matching.maxDistancePx; }, 0, 10000,
              "px", "no outline match beyond this")
        .real("MatchJumpPx", "Match jump", +[](P& p) -> double& { return p.matching.jumpPx; }, 0, 10000, "px",
              "a match jumping this far along the outline cuts the stroke")
        .real("MatchMaxMeanDistancePx", "Match mean distance at most", +[](P& p) -> double& { return p.matching.maxMeanDistancePx; },
              0, 10000, "px", "matched pieces farther on average are dropped")
        .real("CornerDeg", "Corner angle", +[](P& p) -> double& { return p.matching.cornerDeg; }, 0, 180, "degrees",
              "outline corners sharper than this are anchor candidates", "thesis 3.3.4");
    return s;
  }();
  return schema;
}

} // namespace sb
