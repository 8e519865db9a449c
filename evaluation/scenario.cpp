#include "evaluation/scenario.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "algorithms/boxes/box_strokes.h"
#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/core/timer.h"
#include "algorithms/deformation/model_from_sketch.h"
#include "algorithms/core/mesh_topology.h"
#include "algorithms/core/surface_locator.h"
#include "algorithms/detail/detail_transfer.h"
#include "algorithms/primitives/primitive_editing.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "datasets/muscles.h"
#include "datasets/rig_cache.h"
#include "datasets/template_meshes.h"
#include "evaluation/deformation_metrics.h"
#include "evaluation/modelling_metrics.h"
#include "datasets/scenarios.h"

namespace fs = std::filesystem;

namespace sb {

namespace {

[[noreturn]] void bad(std::size_t step, const std::string& why) {
  throw Error(ErrorCode::FileFormat, "scenario step " + std::to_string(step + 1) + ": " + why);
}

Polyline2 polylineOf(const nlohmann::json& a, std::size_t step, const std::string& what) {
  if (!a.is_array()) bad(step, what + " is not a list of [x, y] points");
  Polyline2 p;
  for (const auto& q : a) {
    if (!q.is_array() || q.size() != 2 || !q[0].is_number() || !q[1].is_number()) bad(step, what + " has a point that is not [x, y]");
    p.points.emplace_back(q[0].get<double>(), q[1].get<double>());
    if (!p.points.back().allFinite()) bad(step, what + " has a point that is not finite");
  }
  if (p.points.size() < 2) bad(step, what + " has fewer than two points");
  return p;
}

std::string stringField(const nlohmann::json& j, const char* key, std::size_t step) {
  if (!j.contains(key) || !j[key].is_string()) bad(step, std::string("needs \"") + key + "\" (a string)");
  return j[key].get<std::string>();
}

BoxView viewOf(const nlohmann::json& j, std::size_t step) {
  try {
    return boxViewFromName(j.value("view", std::string("front")));
  } catch (const Error& e) {
    bad(step, e.what());
  }
}

double numberField(const nlohmann::json& j, const char* key, double fallback, std::size_t step) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) bad(step, std::string("\"") + key + "\" is not a number");
  const double v = j[key].get<double>();
  if (!std::isfinite(v)) bad(step, std::string("\"") + key + "\" is not finite");
  return v;
}

std::vector<std::string> namesField(const nlohmann::json& j, const char* key, std::size_t step) {
  if (!j.contains(key) || !j[key].is_array() || j[key].empty()) bad(step, std::string("needs \"") + key + "\" (a list of part names)");
  std::vector<std::string> out;
  for (const auto& p : j[key]) {
    if (!p.is_string()) bad(step, "a part is named by a string");
    out.push_back(p.get<std::string>());
  }
  return out;
}

// The relief step's photo and the light it was taken under (the shape from
// shading's light is set to match, as a user sets it for a photo).
Eigen::Vector3d lightOf(const nlohmann::json& a, std::size_t step) {
  Eigen::Vector3d light(0, 0, 1);
  if (a.contains("light")) {
    const auto& l = a["light"];
    if (!l.is_array() || l.size() != 3 || !l[0].is_number() || !l[1].is_number() || !l[2].is_number()) bad(step, "\"light\" is not [x, y, z]");
    light = Eigen::Vector3d(l[0].get<double>(), l[1].get<double>(), l[2].get<double>());
    if (!(light.z() > 0)) bad(step, "the light must come from the viewer's side (z > 0)");
  }
  return light;
}

} // namespace

Scenario scenarioFromJson(const nlohmann::json& j) {
  if (!j.is_object() || j.value("format", std::string()) != "sketchbench-scenario")
    throw Error(ErrorCode::FileFormat, "not a scenario (\"format\": \"sketchbench-scenario\")");
  if (j.value("version", 0) != 1) throw Error(ErrorCode::FileFormat, "scenario version " + j.value("version", nlohmann::json()).dump() + " is not 1");
  Scenario s;
  s.name = j.value("name", std::string());
  s.title = j.value("title", std::string());
  s.system = j.value("system", std::string());
  s.thesisFigures = j.value("thesis_figures", std::string());
  s.generator = j.value("generator", std::string());
  if (s.name.empty()) throw Error(ErrorCode::FileFormat, "the scenario has no name");
  if (s.system != "boxes" && s.system != "template" && s.system != "hybrid")
    throw Error(ErrorCode::FileFormat, "scenario " + s.name + ": system '" + s.system + "' is not one this version runs (boxes, hybrid, template)");
  if (!j.contains("steps") || !j["steps"].is_array() || j["steps"].empty()) throw Error(ErrorCode::FileFormat, "scenario " + s.name + " has no steps");
  std::set<std::string> parts;
  for (std::size_t i = 0; i < j["steps"].size(); ++i) {
    const nlohmann::json& st = j["steps"][i];
    if (!st.is_object()) bad(i, "is not an object");
    const std::string action = stringField(st, "action", i);
    const auto needPart = [&](const std::string& name) {
      if (!parts.count(name)) bad(i, "part '" + name + "' is not drawn before this step");
    };
    static const std::set<std::string> hybridActions = {"primitive", "section", "mirror", "union", "relief", "paint", "transfer"};
    const std::string actionSystem = action == "model" ? "template" : hybridActions.count(action) ? "hybrid" : "boxes";
    if (actionSystem != s.system) bad(i, "action '" + action + "' is not one of the " + s.system + " system's");
    if (action == "model") {
      stringField(st, "template", i);
      const std::string method = st.value("method", std::string("lme"));
      if (method != "lme" && method != "mvc" && method != "arap") bad(i, "method '" + method + "' is not lme, mvc or arap");
      try {
        parseViewSpec(st.value("view", std::string("0,0")));
      } catch (const Error& e) {
        bad(i, e.what());
      }
      if (!st.contains("strokes") || !st["strokes"].is_array() || st["strokes"].empty()) bad(i, "a model step needs the sketch's strokes");
      for (std::size_t k = 0; k < st["strokes"].size(); ++k) polylineOf(st["strokes"][k], i, "stroke " + std::to_string(k + 1));
    } else if (action == "box") {
      const std::string name = stringField(st, "part", i);
      if (parts.count(name)) bad(i, "part '" + name + "' is drawn twice");
      viewOf(st, i);
      if (!st.contains("strokes") || !st["strokes"].is_array() || st["strokes"].empty()) bad(i, "a box step needs its strokes");
      for (std::size_t k = 0; k < st["strokes"].size(); ++k) polylineOf(st["strokes"][k], i, "stroke " + std::to_string(k + 1));
      parts.insert(name);
    } else if (action == "muscle") {
      if (!st.contains("parts") || !st["parts"].is_array() || st["parts"].empty()) bad(i, "a muscle step needs \"parts\"");
      for (const auto& p : st["parts"]) {
        if (!p.is_string()) bad(i, "a part is named by a string");
        needPart(p.get<std::string>());
      }
    } else if (action == "sculpt") {
      const std::string op = stringField(st, "op", i);
      if (op != "cut" && op != "bend" && op != "extrude" && op != "stretch") bad(i, "sculpt op '" + op + "' is not cut, bend, extrude or stretch");
      needPart(stringField(st, "part", i));
      viewOf(st, i);
      polylineOf(st.value("stroke", nlohmann::json()), i, "the stroke");
    } else if (action == "pose" || action == "align") {
      viewOf(st, i);
      polylineOf(st.value("stroke", nlohmann::json()), i, "the stroke");
      if (action == "align") {
        if (!st.contains("parts") || !st["parts"].is_array() || st["parts"].size() < 1) bad(i, "an align step needs \"parts\" (a chain)");
        for (const auto& p : st["parts"]) {
          if (!p.is_string()) bad(i, "a part is named by a string");
          needPart(p.get<std::string>());
        }
      }
    } else if (action == "primitive") {
      const std::string name = stringField(st, "part", i);
      if (parts.count(name)) bad(i, "part '" + name + "' is drawn twice");
      const std::string type = stringField(st, "type", i);
      if (type != "cylinder" && type != "ellipsoid" && type != "box") bad(i, "primitive type '" + type + "' is not cylinder, ellipsoid or box");
      polylineOf(st.value("stroke", nlohmann::json()), i, "the stroke");
      if (!(numberField(st, "radius", CylinderStrokeParams{}.radius, i) > 0)) bad(i, "the radius must be positive");
      const double level = numberField(st, "level", GeneralizedCylinderParams{}.subdivisions, i);
      if (level < 0 || level > 5 || level != std::floor(level)) bad(i, "the subdivision level must be 0..5");
      parts.insert(name);
    } else if (action == "section") {
      needPart(stringField(st, "part", i));
      if (numberField(st, "control", -1, i) < -1) bad(i, "the control is -1 (every section) or a control point's index");
      if (!(numberField(st, "su", 0, i) > 0) || !(numberField(st, "sv", 0, i) > 0)) bad(i, "a section needs positive \"su\" and \"sv\"");
      numberField(st, "theta_deg", 0, i);
    } else if (action == "mirror") {
      const auto sel = namesField(st, "parts", i), names = namesField(st, "names", i);
      if (sel.size() != names.size()) bad(i, "a mirror step names each mirrored part's image (\"names\", one per part)");
      for (const auto& p : sel) needPart(p);
      for (const auto& n : names) {
        if (parts.count(n)) bad(i, "part '" + n + "' is drawn twice");
        parts.insert(n);
      }
    } else if (action == "union") {
      if (parts.empty()) bad(i, "a union needs primitives drawn before it");
    } else if (action == "relief") {
      const std::string pattern = stringField(st, "pattern", i);
      const auto known = patternHeightNames();
      if (std::find(known.begin(), known.end(), pattern) == known.end()) bad(i, "no relief pattern '" + pattern + "'");
      const double size = numberField(st, "size", 96, i);
      if (size < 16 || size > 1024) bad(i, "the photo's size must be 16..1024 px");
      lightOf(st, i);
      const std::string method = st.value("method", std::string("height-lm"));
      if (method != "yang-han" && method != "tsai-shah" && method != "height-lm") bad(i, "shape-from-shading method '" + method + "' is not yang-han, tsai-shah or height-lm");
      if (!(numberField(st, "height_scale", 1, i) != 0)) bad(i, "the height scale must not be 0");
    } else if (action == "paint") {
      polylineOf(nlohmann::json::array({st.value("at", nlohmann::json()), st.value("at", nlohmann::json())}), i, "\"at\"");
      if (!(numberField(st, "radius", 0, i) > 0)) bad(i, "a paint step needs a positive \"radius\"");
    } else if (action == "transfer") {
      if (!(numberField(st, "scale", 1, i) != 0)) bad(i, "the detail's scale must not be 0");
      if (st.contains("radius") && !(numberField(st, "radius", 0, i) > 0)) bad(i, "the detail's radius must be positive");
    } else {
      bad(i, "action '" + action + "' is not model, box, muscle, sculpt, pose, align, primitive, section, mirror, union, relief, paint or transfer");
    }
    s.steps.push_back({action, st});
  }
  return s;
}

Scenario loadScenario(const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(readFile(path), nullptr, false);
  if (j.is_discarded()) throw Error(ErrorCode::FileFormat, path + ": not valid JSON");
  try {
    return scenarioFromJson(j);
  } catch (const Error& e) {
    throw Error(e.code(), path + ": " + e.what());
  }
}

std::vector<std::string> shippedScenarioFiles() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(shippedScenarioDir(), ec))
    if (e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

Scenario findScenario(const std::string& nameOrPath) {
  if (fs::exists(nameOrPath) && fs::is_regular_file(nameOrPath)) return loadScenario(nameOrPath);
  std::string names;
  for (const auto& f : shippedScenarioFiles()) {
    if (fs::path(f).stem() == nameOrPath) return loadScenario(f);
    names += (names.empty() ? "" : ", ") + fs::path(f).stem().string();
  }
  throw Error(ErrorCode::FileNotFound, "no scenario '" + nameOrPath + "' (shipped: " + (names.empty() ? "none" : names) + ")");
}

ScenarioRelief scenarioRelief(const nlohmann::json& a) {
  ScenarioRelief r;
  cv::Mat mask;
  patternHeight(a.value("pattern", std::string()), a.value("size", 96), r.truth, mask);
  r.options.method = a.value("method", std::string("height-lm"));
  r.options.light = lightOf(a, 0).normalized();
  r.heightScale = a.value("height_scale", 1.0);
  const cv::Mat shading = renderShading(r.truth, r.options.reflectance());
  shading.convertTo(r.photo, CV_8U, 255.0);
  r.photo.setTo(1, (r.photo == 0) & (mask != 0)); // black is the background in a photo: keep the object above it
  r.photo.setTo(0, mask == 0);
  return r;
}

Camera scenarioViewCamera(const ScenarioRun& run, double azimuthDeg, int size) {
  if (run.character.empty()) throw Error(ErrorCode::InvalidArgument, "the scenario built no character to view");
  const BoundingBox box = boundingBox(run.character);
  return cameraForView(ViewSpec{azimuthDeg, 0}, box.center(), 0.5 * box.diagonal(), size, run.frame);
}

namespace {

// What the Hybrid workspace holds while a scenario builds a character (thesis chapter 4).
struct HybridState {
  std::map<std::string, int> index; // part name -> primitive
  TriMesh shown;                    // the base mesh once built, then detailed
  TriMesh relief;
  int seed = -1;                    // the painted region's centre
  std::vector<char> painted;
};

// One step of the hybrid modeller, as the Hybrid workspace's commands do it
// (workbench/app/hybrid_controller.cpp).
void runHybridStep(const ScenarioStep& step, std::size_t i, HybridState& h, ScenarioRun& run, ScenarioStepResult& r) {
  const nlohmann::json& a = step.args;
  std::vector<PrimitiveSpec>& prims = run.primitives;
  const auto primitiveNamed = [&](const std::string& name) -> PrimitiveSpec& { return prims[static_cast<std::size_t>(h.index.at(name))]; };
  if (step.action == "primitive") {
    // A primitive tool and its stroke: connected to the primitive its end touches (4.3.1.3).
    const std::string name = a["part"].get<std::string>(), type = a["type"].get<std::string>();
    const double radius = a.value("radius", CylinderStrokeParams{}.radius);
    std::vector<int> joined;
    prims.push_back(drawnPrimitive(type, polylineOf(a["stroke"], i, "the stroke"), radius, a.value("level", GeneralizedCylinderParams{}.subdivisions), prims, &joined));
    h.index[name] = static_cast<int>(prims.size()) - 1;
    run.partNames.push_back(name);
    std::string to;
    for (int j : joined) to += (to.empty() ? "" : ", ") + run.partNames[static_cast<std::size_t>(j)];
    r.userActions = 2; // the tool and the stroke
    r.summary = name + ": " + (type == "ellipsoid" ? "an " : "a ") + type + (to.empty() ? std::string() : ", connected to " + to);
  } else if (step.action == "section") {
    // The section editor: one control's ellipse (or every one).
    const int control = a.value("control", -1);
    const Eigen::Vector3d sec(a["su"].get<double>(), a["sv"].get<double>(), a.value("theta_deg", 0.0) * M_PI / 180);
    setPrimitiveSection(primitiveNamed(a["part"].get<std::string>()), control, sec);
    r.userActions = 2; // pick the control, set the section
    r.summary = a["part"].get<std::string>() + ": section " + (control < 0 ? std::string("of every control") : "at control " + std::to_string(control));
  } else if (step.action == "mirror") {
    // Select the parts, Hybrid > Mirror: across the symmetry plane of the first unselected primitive.
    std::vector<int> sel;
    for (const auto& n : a["parts"]) sel.push_back(h.index.at(n.get<std::string>()));
    const int plane = mirrorPlanePrimitive(prims, sel);
    const double x = primitiveCentre(prims[static_cast<std::size_t>(plane)]).x();
    for (std::size_t k = 0; k < sel.size(); ++k) {
      prims.push_back(mirrorPrimitive(prims[static_cast<std::size_t>(sel[k])], x));
      const std::string name = a["names"][k].get<std::string>();
      h.index[name] = static_cast<int>(prims.size()) - 1;
      run.partNames.push_back(name);
    }
    r.userActions = static_cast<int>(sel.size()) + 1;
    r.summary = std::to_string(sel.size()) + " parts mirrored across the plane of " + run.partNames[static_cast<std::size_t>(plane)];
  } else if (step.action == "union") {
    // Hybrid > Build base mesh: one watertight mesh (CGAL corefinement).
    const BaseMeshResult b = baseMesh(prims);
    h.shown = b.mesh;
    h.seed = -1;
    h.painted.clear();
    run.unioned = true;
    r.userActions = 1;
    r.summary = "the union of " + std::to_string(prims.size()) + " primitives, " + std::to_string(b.mesh.faceCount()) + " triangles";
  } else if (step.action == "relief") {
    // Hybrid > Open photo, Compute relief: the photo's height by shape from shading, as a mesh.
    const ScenarioRelief rel = scenarioRelief(a);
    const ShapeFromShadingOptions& options = rel.options;
    cv::Mat image; // as the workbench reads a photo: intensities / 255, the object where it is not black
    rel.photo.convertTo(image, CV_64F, 1.0 / 255);
    const cv::Mat mask = rel.photo > 0;
    const SfsResult sfs = shapeFromShading(image, mask, options);
    h.relief = reliefMesh(sfs.height, mask, rel.heightScale);
    const SfsErrors e = sfsErrors(sfs.height, rel.truth, mask);
    run.reliefNormalErrorDeg = e.normalDegMean;
    r.userActions = 3; // open the photo, choose the method, compute
    r.summary = a["pattern"].get<std::string>() + " (" + options.method + "): " + std::to_string(h.relief.faceCount()) + " triangles, normals " +
                std::to_string(e.normalDegMean).substr(0, 4) + " deg from the photo's own";
  } else if (step.action == "paint") {
    // Hybrid > Paint detail region, a click: a geodesic disk about the picked vertex; the first click is the relief's centre.
    if (h.shown.empty()) throw Error(ErrorCode::InvalidMesh, "there is no mesh to paint (build the base mesh first)");
    const Eigen::Vector2d at(a["at"][0].get<double>(), a["at"][1].get<double>());
    const int v = frontVertexAtPixel(h.shown, at);
    if (v < 0) throw Error(ErrorCode::InvalidArgument, "the click at (" + std::to_string(at.x()) + ", " + std::to_string(at.y()) + ") misses the mesh");
    if (static_cast<int>(h.painted.size()) != h.shown.vertexCount()) h.painted.assign(static_cast<std::size_t>(h.shown.vertexCount()), 0);
    if (h.seed < 0) h.seed = v;
    for (int u : geodesicRegion(h.shown, {v}, a["radius"].get<double>())) h.painted[static_cast<std::size_t>(u)] = 1;
    r.userActions = 1;
    r.summary = std::to_string(std::count(h.painted.begin(), h.painted.end(), 1)) + " vertices painted";
  } else if (step.action == "transfer") {
    // Hybrid > Transfer detail: the relief laid on the painted region by the exponential map (4.3.2.2).
    if (h.relief.empty()) throw Error(ErrorCode::InvalidArgument, "compute a relief first");
    if (h.seed < 0) throw Error(ErrorCode::InvalidArgument, "paint the region first");
    DetailParams p;
    p.seed = h.seed;
    p.painted = h.painted;
    p.radius = a.contains("radius") ? a["radius"].get<double>() : paintedRegionRadius(h.shown, h.seed, h.painted);
    p.scale = a.value("scale", 1.0);
    p.tangent = Eigen::Vector3d::UnitX(); // the photo upright as the front view shows the region: its columns along the view's x
    const DetailResult d = transferDetail(h.shown, h.relief, p);
    // Faces the relief turned over: their normal against the base surface's
    // where their centroid was (the closest point of the undetailed mesh).
    {
      const SurfaceLocator before(h.shown);
      const Eigen::MatrixX3d was = faceNormals(h.shown), now = faceNormals(d.mesh);
      for (int f = 0; f < d.mesh.faceCount(); ++f) {
        const Eigen::Vector3d c = (d.mesh.V.row(d.mesh.F(f, 0)) + d.mesh.V.row(d.mesh.F(f, 1)) + d.mesh.V.row(d.mesh.F(f, 2))).transpose() / 3.0;
        const SurfacePoint q = before.closest(c);
        if (now.row(f).dot(was.row(q.face)) < 0) ++run.flippedFaces;
      }
    }
    h.shown = d.mesh;
    h.seed = -1;
    h.painted.clear();
    run.detailed += d.displaced;
    r.userActions = 1;
    r.summary = std::to_string(d.addedVertices) + " vertices added, " + std::to_string(d.displaced) + " displaced (max " +
                std::to_string(d.maxDisplacement).substr(0, 4) + " px), " + std::to_string(run.flippedFaces) + " faces turned over";
  }
  if (!h.shown.empty()) run.character = h.shown;
}

} // namespace

ScenarioRun runScenario(const Scenario& scenario, const ProgressFn& progress, int stepLimit) {
  ScenarioRun run;
  HybridState hybrid;
  std::map<std::string, int> index;
  const std::vector<MuscleEntry>& db = defaultMuscleDatabase(); // as the workbench: MakeHuman's muscles when present
  const std::size_t steps = stepLimit > 0 ? std::min<std::size_t>(scenario.steps.size(), static_cast<std::size_t>(stepLimit)) : scenario.steps.size();
  for (std::size_t i = 0; i < steps; ++i) {
    const ScenarioStep& step = scenario.steps[i];
    const nlohmann::json& a = step.args;
    reportProgress(progress, static_cast<double>(i) / static_cast<double>(steps), "scenario " + scenario.name + ": step " + std::to_string(i + 1) + " (" + step.action + ")");
    ScenarioStepResult r;
    r.action = step.action;
    Timer timer;
    try {
      if (step.action == "model") {
        // Template > Model from sketch (thesis 3.2, Fig. 16) on the template, in its view.
        std::optional<Rig> rig;
        const std::string spec = a["template"].get<std::string>();
        const TriMesh mesh = loadTemplateMesh(spec, &rig);
        const ModelFrame frame = templateModelFrame(spec);
        const BoundingBox box = boundingBox(mesh);
        Sketch sketch;
        for (std::size_t k = 0; k < a["strokes"].size(); ++k) {
          Stroke stroke;
          const Polyline2 p = polylineOf(a["strokes"][k], i, "stroke");
          for (std::size_t q = 0; q < p.points.size(); ++q) stroke.points.push_back({p.points[q], 0.01 * static_cast<double>(q), 1.0});
          sketch.strokes.push_back(std::move(stroke));
        }
        const Camera view = cameraForView(parseViewSpec(a.value("view", std::string("0,0"))), box.center(), 0.5 * box.diagonal(), sketch.canvasWidth, frame);
        ModelFromSketchParams params;
        params.deformation.method = parseDeformationMethod(a.value("method", std::string("lme")));
        const Rig useRig = rig ? *rig : cachedCurveSkeletonRig(mesh, params.curveSkeleton);
        const ModelFromSketchResult m = modelFromSketch(mesh, &useRig, view, sketch, params);
        run.character = m.mesh;
        run.modelled = true;
        run.frame = frame;
        run.iou = sketchIoU(m.region, projectionMask(m.mesh, m.session.camera));
        run.fitMeanPx = summarizeFit(strokeToSilhouettePx(m.mesh, m.session.camera, sketch, &m.region)).meanPx;
        DeformationQuality damage;
        meshDamage(mesh, m.mesh, m.handles.vertices, {}, damage);
        run.flippedFaces = damage.flippedFaces;
        r.userActions = static_cast<int>(sketch.strokes.size()) + 1; // the strokes and the command
        r.summary = spec + ", " + a.value("method", std::string("lme")) + ": " + std::to_string(m.session.jointPairs.size()) + " joint pairs, " +
                    std::to_string(m.session.curves.size()) + " guided contours, overlap " + std::to_string(run.iou).substr(0, 5) + ", fit " +
                    std::to_string(run.fitMeanPx).substr(0, 4) + " px, " + std::to_string(run.flippedFaces) + " faces turned over";
      } else if (scenario.system == "hybrid") {
        runHybridStep(step, i, hybrid, run, r);
      } else if (const BoxView view = viewOf(a, i); step.action == "box") {
        std::vector<Polyline2> strokes;
        for (std::size_t k = 0; k < a["strokes"].size(); ++k) strokes.push_back(polylineOf(a["strokes"][k], i, "stroke"));
        const BoxFromStrokes b = boxFromStrokes(strokes);
        BoxPart part;
        part.box = boxToWorld(b.box, view);
        run.parts.push_back(part);
        const std::string name = a["part"].get<std::string>();
        run.partNames.push_back(name);
        index[name] = static_cast<int>(run.parts.size()) - 1;
        const int parent = connectPart(run.parts, index[name], view);
        r.userActions = static_cast<int>(strokes.size()) + 1; // the strokes and Finish box
        r.summary = name + ": " + std::to_string(b.edges.size()) + " edges, strokes " + std::to_string(b.lineResidualPx).substr(0, 4) +
                    " px off" + (parent >= 0 ? ", joined to " + run.partNames[static_cast<std::size_t>(parent)] : std::string(", a root"));
      } else if (step.action == "muscle") {
        std::string names;
        for (const auto& p : a["parts"]) {
          BoxPart& part = run.parts[static_cast<std::size_t>(index.at(p.get<std::string>()))];
          const auto matches = retrieveMuscles(db, part.box.lengths, "", 1);
          if (matches.empty()) throw Error(ErrorCode::InvalidArgument, "no muscle matches " + p.get<std::string>());
          const MuscleEntry& e = db[static_cast<std::size_t>(matches.front().entry)];
          part.shape = fitMuscleIntoBox(e, part.box);
          part.muscle = e.name;
          names += (names.empty() ? "" : ", ") + p.get<std::string>() + " <- " + e.name;
        }
        r.userActions = static_cast<int>(a["parts"].size()) + 1; // the selection clicks and the command
        r.summary = names;
      } else if (step.action == "sculpt") {
        SculptRequest rq;
        rq.op = sculptOpFromName(a["op"].get<std::string>());
        rq.target = index.at(a["part"].get<std::string>());
        rq.stroke = polylineOf(a["stroke"], i, "the stroke");
        rq.view = view;
        const SculptOutcome o = sculptParts(run.parts, rq);
        run.parts = o.parts;
        r.userActions = 3; // select the part, the tool, the stroke
        r.summary = a["part"].get<std::string>() + ": " + o.summary;
      } else if (step.action == "pose" || step.action == "align") {
        const Polyline2 stroke = polylineOf(a["stroke"], i, "the stroke");
        std::vector<int> chosen;
        if (step.action == "align")
          for (const auto& p : a["parts"]) chosen.push_back(index.at(p.get<std::string>()));
        const PoseOutcome o = step.action == "pose" ? poseParts(run.parts, stroke, view) : alignPartsToSpline(run.parts, chosen, stroke, view);
        std::string chain;
        for (int c : o.chain) chain += (chain.empty() ? "" : ", ") + run.partNames[static_cast<std::size_t>(c)];
        run.parts = o.parts;
        r.userActions = step.action == "pose" ? 2 : static_cast<int>(chosen.size()) + 2; // (the selection,) the stroke and the command
        r.summary = "posed " + chain + " (" + std::to_string(o.followers) + " following), fit " + std::to_string(o.fit.fitErrorPx).substr(0, 4) + " px";
      }
    } catch (const Error& e) {
      throw Error(e.code(), "scenario " + scenario.name + ", step " + std::to_string(i + 1) + " (" + step.action + "): " + e.what());
    }
    r.ms = timer.milliseconds();
    run.userActions += r.userActions;
    run.totalMs += r.ms;
    run.steps.push_back(r);
  }
  if (run.modelled) { // a template scenario: one closed character, or the template's own topology
    const MeshReport rep = validateMesh(run.character);
    run.closedParts = rep.closed() && rep.manifold();
    run.roots = 1;
    reportProgress(progress, 1.0, "scenario " + scenario.name + ": done");
    return run;
  }
  if (scenario.system == "hybrid") { // the base mesh (detailed), or the primitives so far
    if (!run.unioned) {
      std::vector<TriMesh> meshes;
      for (const auto& p : run.primitives) meshes.push_back(primitiveMesh(p));
      run.character = concatenateMeshes(meshes);
    }
    const MeshReport rep = validateMesh(run.character);
    run.closedParts = run.unioned && rep.closed() && rep.manifold();
    run.roots = run.unioned ? 1 : static_cast<int>(run.primitives.size());
    reportProgress(progress, 1.0, "scenario " + scenario.name + ": done");
    return run;
  }
  std::vector<TriMesh> meshes;
  for (const auto& p : run.parts) {
    meshes.push_back(partMesh(p));
    const MeshReport rep = validateMesh(meshes.back());
    run.closedParts += rep.closed() && rep.manifold();
    run.roots += p.parent < 0;
  }
  run.character = concatenateMeshes(meshes);
  // The parts' boolean union: one closed solid when every joint meets (thesis 5.3.1.8's joins).
  if (!meshes.empty()) {
    try {
      const BaseMeshResult u = unionMeshes(meshes);
      const MeshReport rep = validateMesh(u.mesh);
      run.unioned = rep.closed() && rep.manifold();
      run.unionComponents = rep.components;
    } catch (const Error& e) {
      run.unionFailure = e.what();
    }
  }
  reportProgress(progress, 1.0, "scenario " + scenario.name + ": done");
  return run;
}

} // namespace sb
