#include "algorithms/core/sketch.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/json_util.h"

namespace sb {

using nlohmann::json;

double Stroke::length() const {
  double len = 0;
  for (std::size_t i = 1; i < points.size(); ++i) len += (points[i].position - points[i - 1].position).norm();
  return len;
}

bool Stroke::operator==(const Stroke& o) const {
  if (points.size() != o.points.size()) return false;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].position != o.points[i].position || points[i].time != o.points[i].time ||
        points[i].pressure != o.points[i].pressure)
      return false;
  return true;
}

namespace {

json pointsToJson(const std::vector<SketchPoint>& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back({{"name", p.name}, {"position", toJson(p.position)}});
  return a;
}

std::vector<SketchPoint> pointsFromJson(const json& j, const std::string& what) {
  std::vector<SketchPoint> pts;
  if (j.is_null()) return pts;
  if (!j.is_array()) throw Error(ErrorCode::FileFormat, "sketch." + what + " must be an array");
  for (std::size_t i = 0; i < j.size(); ++i) {
    SketchPoint p;
    p.name = j[i].value("name", what + std::to_string(i));
    p.position = vec2FromJson(j[i].at("position"), "sketch." + what + "[" + std::to_string(i) + "].position");
    pts.push_back(p);
  }
  return pts;
}

} // namespace

json toJson(const Sketch& s) {
  json strokes = json::array();
  for (const auto& st : s.strokes) {
    // Compact columns: [[x, y, t, p], ...]
    json pts = json::array();
    for (const auto& p : st.points) pts.push_back({p.position.x(), p.position.y(), p.time, p.pressure});
    strokes.push_back({{"points", pts}});
  }
  json j = {{"format", "sketchbench-sketch"},
            {"version", kSketchFormatVersion},
            {"canvas", {s.canvasWidth, s.canvasHeight}},
            {"strokes", strokes},
            {"anchors", pointsToJson(s.anchors)},
            {"joints", pointsToJson(s.joints)}};
  if (!s.referenceImage.empty()) j["reference_image"] = s.referenceImage;
  if (s.camera) j["camera"] = toJson(*s.camera);
  return j;
}

namespace {
Sketch sketchFromJsonUnchecked(const json& j) {
  if (!j.is_object() || j.value("format", std::string()) != "sketchbench-sketch")
    throw Error(ErrorCode::FileFormat, "not a SketchBench sketch (missing \"format\": \"sketchbench-sketch\")");
  const int version = j.value("version", 0);
  if (version > kSketchFormatVersion)
    throw Error(ErrorCode::FileFormat, "sketch format version " + std::to_string(version) +
                                           " is newer than this SketchBench (" + std::to_string(kSketchFormatVersion) +
                                           "); update SketchBench to open it");
  if (version < 1) throw Error(ErrorCode::FileFormat, "sketch format version " + std::to_string(version) + " is unknown");
  try {
    Sketch s;
    if (j.contains("canvas")) {
      const auto c = vec2FromJson(j["canvas"], "sketch.canvas");
      // Range first, then the conversion (a huge double cast to int is undefined: found by fuzzing, sketch).
      if (!(c.x() >= 1 && c.y() >= 1 && c.x() <= 65536 && c.y() <= 65536))
        throw Error(ErrorCode::FileFormat, "sketch.canvas must be two sizes in 1..65536");
      s.canvasWidth = static_cast<int>(c.x());
      s.canvasHeight = static_cast<int>(c.y());
    }
    const json& strokes = j.at("strokes");
    if (!strokes.is_array()) throw Error(ErrorCode::FileFormat, "sketch.strokes must be an array");
    for (std::size_t i = 0; i < strokes.size(); ++i) {
      const std::string where = "sketch.strokes[" + std::to_string(i) + "]";
      const json& pts = strokes[i].at("points");
      if (!pts.is_array()) throw Error(ErrorCode::FileFormat, where + ".points must be an array");
      Stroke st;
      st.points.reserve(pts.size());
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const json& p = pts[k];
        if (!p.is_array() || p.size() < 2 || p.size() > 4)
          throw Error(ErrorCode::FileFormat, where + " point " + std::to_string(k) + " must be [x, y, time, pressure]");
        StrokePoint sp;
        for (std::size_t c = 0; c < p.size(); ++c)
          if (!p[c].is_number() || !std::isfinite(p[c].get<double>()))
            throw Error(ErrorCode::FileFormat, where + " point " + std::to_string(k) + " has a non-finite value");
        sp.position = {p[0].get<double>(), p[1].get<double>()};
        sp.time = p.size() > 2 ? p[2].get<double>() : 0.0;
        sp.pressure = p.size() > 3 ? p[3].get<double>() : 1.0;
        if (sp.pressure < 0 || sp.pressure > 1)
          throw Error(ErrorCode::FileFormat, where + " point " + std::to_string(k) + " has pressure outside [0, 1]");
        if (!st.points.empty() && sp.time < st.points.back().time)
          throw Error(ErrorCode::FileFormat, where + " point " + std::to_string(k) + " goes back in time");
        st.points.push_back(sp);
      }
      s.strokes.push_back(std::move(st));
    }
    s.anchors = pointsFromJson(j.value("anchors", json()), "anchors");
    s.joints = pointsFromJson(j.value("joints", json()), "joints");
    s.referenceImage = j.value("reference_image", std::string());
    if (j.contains("camera")) s.camera = cameraFromJson(j["camera"]);
    return s;
  } catch (const json::exception& e) {
    throw Error(ErrorCode::FileFormat, std::string("sketch JSON has a missing or mistyped field: ") + e.what());
  }
}
} // namespace

Sketch sketchFromJson(const json& j) {
  try {
    return sketchFromJsonUnchecked(j);
  } catch (const json::exception& e) { // a field of the wrong type (found by fuzzing: sketch)
    throw Error(ErrorCode::FileFormat, std::string("sketch: unexpected layout: ") + e.what());
  }
}

std::string sketchToString(const Sketch& sketch) { return toJson(sketch).dump(1); }

Sketch sketchFromString(const std::string& text) { return sketchFromJson(parseJson(text, "sketch")); }

} // namespace sb
