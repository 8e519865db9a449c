#include "algorithms/core/session.h"

#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/json_util.h"

namespace sb {

using nlohmann::json;

Polyline2 strokePolyline(const Stroke& stroke) {
  Polyline2 p;
  for (const auto& q : stroke.points) p.points.push_back(q.position);
  return p;
}

json curvesToJson(const std::vector<SessionCurve>& curves) {
  json out = json::array();
  for (const auto& c : curves) {
    json pts = json::array(), anchors = json::array();
    for (const auto& p : c.guidedContour.points) pts.push_back(toJson(Eigen::Vector3d(p)));
    for (const auto& [a, b] : c.anchors) anchors.push_back({a, b});
    out.push_back({{"sketch_stroke", c.sketchStroke}, {"guided_contour", pts}, {"anchors", anchors}});
  }
  return out;
}

json jointPairsToJson(const std::vector<JointPair>& pairs) {
  json out = json::array();
  for (const auto& jp : pairs) out.push_back({{"template_joint", jp.templateJoint}, {"sketch_joint", jp.sketchJoint}});
  return out;
}

std::vector<SessionCurve> curvesFromJson(const json& curves, const Sketch& sketch, const std::string& what) {
  if (!curves.is_array()) throw Error(ErrorCode::FileFormat, what + " must be an array");
  std::vector<SessionCurve> out;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const std::string where = what + "[" + std::to_string(i) + "]";
    SessionCurve c;
    c.sketchStroke = curves[i].at("sketch_stroke").get<int>();
    if (c.sketchStroke < 0 || c.sketchStroke >= static_cast<int>(sketch.strokes.size()))
      throw Error(ErrorCode::InvalidSketch, where + ": sketch_stroke " + std::to_string(c.sketchStroke) + " does not exist");
    for (const auto& p : curves[i].at("guided_contour")) c.guidedContour.points.push_back(vec3FromJson(p, where + ".guided_contour"));
    if (c.guidedContour.points.size() < 2) throw Error(ErrorCode::InvalidSketch, where + ": the guided contour has fewer than two points");
    for (const auto& a : curves[i].value("anchors", json::array())) {
      if (!a.is_array() || a.size() != 2) throw Error(ErrorCode::FileFormat, where + ": an anchor must be [stroke point, contour point]");
      const int sp = a[0].get<int>(), cp = a[1].get<int>();
      if (sp < 0 || sp >= static_cast<int>(sketch.strokes[static_cast<std::size_t>(c.sketchStroke)].points.size()) || cp < 0 ||
          cp >= static_cast<int>(c.guidedContour.points.size()))
        throw Error(ErrorCode::InvalidSketch, where + ": an anchor lies outside its curves");
      c.anchors.emplace_back(sp, cp);
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<JointPair> jointPairsFromJson(const json& pairs) {
  if (!pairs.is_array()) throw Error(ErrorCode::FileFormat, "joint_pairs must be an array");
  std::vector<JointPair> out;
  for (const auto& jp : pairs) out.push_back({jp.at("template_joint").get<std::string>(), jp.at("sketch_joint").get<std::string>()});
  return out;
}

json toJson(const Session& s) {
  json j = {{"format", "sketchbench-session"},  {"version", kSessionFormatVersion}, {"camera", toJson(s.camera)},
            {"sketch", toJson(s.sketch)},       {"curves", curvesToJson(s.curves)},
            {"joint_pairs", jointPairsToJson(s.jointPairs)}};
  if (!s.templateMesh.empty()) j["template"] = s.templateMesh;
  if (!s.boneScales.empty()) j["bone_scales"] = s.boneScales;
  if (!s.boneLengths.empty()) j["bone_lengths"] = s.boneLengths;
  if (s.foldRelaxRounds != Session{}.foldRelaxRounds || s.foldRelaxRings != Session{}.foldRelaxRings)
    j["fold_relax"] = {{"rounds", s.foldRelaxRounds}, {"rings", s.foldRelaxRings}};
  if (!s.warp.pairs.empty()) {
    json pairs = json::array();
    for (const WarpPair& p : s.warp.pairs) pairs.push_back({p.from.x(), p.from.y(), p.to.x(), p.to.y()});
    j["silhouette_warp"] = {{"grid_px", s.warp.field.gridPx},
                            {"pair_weight", s.warp.field.pairWeight},
                            {"depth_exponent", s.warp.field.depthExponent},
                            {"pairs", pairs}};
  }
  return j;
}

Session sessionFromJson(const json& j) {
  if (!j.is_object() || j.value("format", std::string()) != "sketchbench-session")
    throw Error(ErrorCode::FileFormat, "not a SketchBench session (missing \"format\": \"sketchbench-session\")");
  const int version = j.value("version", 0);
  if (version > kSessionFormatVersion)
    throw Error(ErrorCode::FileFormat, "session format version " + std::to_string(version) + " is newer than this SketchBench");
  if (version < 1) throw Error(ErrorCode::FileFormat, "session format version " + std::to_string(version) + " is unknown");
  try {
    Session s;
    s.templateMesh = j.value("template", std::string());
    s.camera = cameraFromJson(j.at("camera"));
    s.sketch = sketchFromJson(j.at("sketch"));
    const json& curves = j.at("curves");
    if (!curves.is_array() || curves.empty()) throw Error(ErrorCode::InvalidSketch, "the session has no curves");
    s.curves = curvesFromJson(curves, s.sketch, "session.curves");
    s.jointPairs = jointPairsFromJson(j.value("joint_pairs", json::array()));
    // Bone name -> factor maps (bone_scales: thickness; bone_lengths: length), validated alike.
    auto factors = [&](const char* key, std::map<std::string, double>& into) {
      if (!j.contains(key)) return;
      const json& bs = j.at(key);
      if (!bs.is_object()) throw Error(ErrorCode::FileFormat, std::string(key) + " must be an object of bone name -> factor");
      for (const auto& [name, v] : bs.items()) {
        if (!v.is_number()) throw Error(ErrorCode::FileFormat, std::string(key) + ": bone " + name + " has factor " + v.dump() + " (expected a number)");
        const double f = v.get<double>();
        if (!(f > 0.05 && f < 20)) throw Error(ErrorCode::FileFormat, std::string(key) + ": bone " + name + " has factor " + v.dump() + " (expected 0.05 to 20)");
        into[name] = f;
      }
    };
    factors("bone_scales", s.boneScales);
    factors("bone_lengths", s.boneLengths);
    if (j.contains("fold_relax")) { // the ranges of FoldRelaxRounds and FoldRelaxRings in modelFromSketchSchema
      const json& f = j.at("fold_relax");
      if (!f.is_object()) throw Error(ErrorCode::FileFormat, "fold_relax must be an object with rounds and rings");
      const auto count = [&](const char* key, int lo, int hi, int& into) {
        if (!f.contains(key)) return;
        if (!f.at(key).is_number_integer()) throw Error(ErrorCode::FileFormat, std::string("fold_relax.") + key + " is " + f.at(key).dump() + " (expected a whole number)");
        const int v = f.at(key).get<int>();
        if (v < lo || v > hi)
          throw Error(ErrorCode::FileFormat, std::string("fold_relax.") + key + " is " + std::to_string(v) + " (expected " + std::to_string(lo) + " to " + std::to_string(hi) + ")");
        into = v;
      };
      count("rounds", 0, 20, s.foldRelaxRounds);
      count("rings", 0, 10, s.foldRelaxRings);
    }
    if (j.contains("silhouette_warp")) {
      const json& w = j.at("silhouette_warp");
      if (!w.is_object()) throw Error(ErrorCode::FileFormat, "silhouette_warp must be an object with grid_px, depth_exponent and pairs");
      s.warp.field.gridPx = w.value("grid_px", s.warp.field.gridPx);
      s.warp.field.pairWeight = w.value("pair_weight", s.warp.field.pairWeight);
      s.warp.field.depthExponent = w.value("depth_exponent", s.warp.field.depthExponent);
      if (s.warp.field.gridPx < 1 || s.warp.field.gridPx > 64)
        throw Error(ErrorCode::FileFormat, "silhouette_warp.grid_px is " + std::to_string(s.warp.field.gridPx) + " (expected 1 to 64)");
      // The ranges of WarpGridPx, WarpPairWeight and WarpDepthExponent in modelFromSketchSchema.
      if (!(s.warp.field.pairWeight >= 1e-3 && s.warp.field.pairWeight <= 1e5))
        throw Error(ErrorCode::FileFormat, "silhouette_warp.pair_weight must be 0.001 to 100000");
      if (!(s.warp.field.depthExponent >= 0 && s.warp.field.depthExponent <= 4))
        throw Error(ErrorCode::FileFormat, "silhouette_warp.depth_exponent must be 0 to 4");
      const json& pairs = w.at("pairs");
      if (!pairs.is_array()) throw Error(ErrorCode::FileFormat, "silhouette_warp.pairs must be an array of [from x, from y, to x, to y]");
      for (const json& p : pairs) {
        if (!p.is_array() || p.size() != 4) throw Error(ErrorCode::FileFormat, "silhouette_warp.pairs: " + p.dump() + " is not [from x, from y, to x, to y]");
        WarpPair wp{{p[0].get<double>(), p[1].get<double>()}, {p[2].get<double>(), p[3].get<double>()}};
        if (!wp.from.allFinite() || !wp.to.allFinite()) throw Error(ErrorCode::FileFormat, "silhouette_warp.pairs: a pair is not finite");
        s.warp.pairs.push_back(wp);
      }
    }
    return s;
  } catch (const json::exception& e) {
    throw Error(ErrorCode::FileFormat, std::string("session JSON has a missing or mistyped field: ") + e.what());
  }
}

Session loadSession(const std::string& path) {
  try {
    return sessionFromJson(parseJson(readFile(path), "session file"));
  } catch (const Error& e) {
    throw Error(e.code(), path + ": " + e.what());
  }
}

void saveSession(const Session& s, const std::string& path) { atomicWriteFile(path, toJson(s).dump(1) + "\n"); }

} // namespace sb
