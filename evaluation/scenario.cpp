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
  if (s.system != "boxes" && s.system != "template")
    throw Error(ErrorCode::FileFormat, "scenario " + s.name + ": system '" + s.system + "' is not one this version runs (boxes, template)");
  if (!j.contains("steps") || !j["steps"].is_array() || j["steps"].empty()) throw Error(ErrorCode::FileFormat, "scenario " + s.name + " has no steps");
  std::set<std::string> parts;
  for (std::size_t i = 0; i < j["steps"].size(); ++i) {
    const nlohmann::json& st = j["steps"][i];
    if (!st.is_object()) bad(i, "is not an object");
    const std::string action = stringField(st, "action", i);
    const auto needPart = [&](const std::string& name) {
      if (!parts.count(name)) bad(i, "part '" + name + "' is not drawn before this step");
    };
    if ((s.system == "template") != (action == "model")) bad(i, "action '" + action + "' is not one of the " + s.system + " system's");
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
    } else {
      bad(i, "action '" + action + "' is not model, box, muscle, sculpt, pose or align");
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

Camera scenarioViewCamera(const ScenarioRun& run, double azimuthDeg, int size) {
  if (run.character.empty()) throw Error(ErrorCode::InvalidArgument, "the scenario built no character to view");
  const BoundingBox box = boundingBox(run.character);
  return cameraForView(ViewSpec{azimuthDeg, 0}, box.center(), 0.5 * box.diagonal(), size, run.frame);
}

ScenarioRun runScenario(const Scenario& scenario, const ProgressFn& progress, int stepLimit) {
  ScenarioRun run;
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
  std::vector<TriMesh> meshes;
  for (const auto& p : run.parts) {
    meshes.push_back(partMesh(p));
    const MeshReport rep = validateMesh(meshes.back());
    run.closedParts += rep.closed() && rep.manifold();
    run.roots += p.parent < 0;
  }
  run.character = concatenateMeshes(meshes);
  reportProgress(progress, 1.0, "scenario " + scenario.name + ": done");
  return run;
}

} // namespace sb
