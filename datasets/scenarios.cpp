#include "datasets/scenarios.h"

#include <filesystem>
#include <map>
#include <random>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/box_parts.h"
#include "algorithms/boxes/box_strokes.h"
#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/sketch.h"
#include "datasets/dataset_paths.h"
#include "datasets/box_drawings.h"
#include "datasets/sketch_set.h"

namespace fs = std::filesystem;

namespace sb {

namespace {

constexpr double kPi = 3.14159265358979323846;

nlohmann::json pointsJson(const std::vector<Eigen::Vector2d>& pts) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : pts) a.push_back({std::round(p.x() * 100) / 100, std::round(p.y() * 100) / 100});
  return a;
}

nlohmann::json polylineJson(const Polyline2& line) {
  return pointsJson(std::vector<Eigen::Vector2d>(line.points.begin(), line.points.end()));
}

// A straight stroke of points every 3 px through the given corners (view pixels).
std::vector<Eigen::Vector2d> strokeThrough(const std::vector<Eigen::Vector2d>& corners) {
  std::vector<Eigen::Vector2d> out{corners.front()};
  for (std::size_t k = 1; k < corners.size(); ++k) {
    const int n = std::max(1, static_cast<int>((corners[k] - corners[k - 1]).norm() / 3.0));
    for (int i = 1; i <= n; ++i) out.push_back(corners[k - 1] + (corners[k] - corners[k - 1]) * (i / static_cast<double>(n)));
  }
  return out;
}

// The boxy figure of thesis Figs. 65 and 81-82: sixteen boxes of a standing
// figure (pixel units, 1024 px canvas), turned 25 degrees and seen from 20
// degrees above so that every box shows three faces, each drawn as its nine
// visible edges by the seeded drawing generator; the parts are joined by
// adjacency as they are drawn, the right arm is raised by a line of action in
// the front view and the left leg stepped forward along a spline in the side view,
// five limbs are refined into muscles, and the head, a foot and a forearm are
// sculpted. The later steps' strokes are placed on the parts as the run infers
// them from the drawn strokes (inferred depth is the parents', not the truth's).
nlohmann::json boxyFigure() {
  struct Part {
    const char* name;
    Eigen::Vector3d centre, size; // figure frame: x to the figure's left, y up from the soles, z forwards
  };
  const std::vector<Part> parts = {
      {"pelvis", {0, 350, 0}, {140, 60, 84}},          {"abdomen", {0, 420, 0}, {120, 80, 80}},
      {"chest", {0, 520, 0}, {150, 120, 90}},          {"head", {0, 625, 0}, {70, 90, 76}},
      {"left thigh", {42, 250, 0}, {56, 140, 56}},     {"left shin", {42, 110, 0}, {48, 140, 48}},
      {"left foot", {42, 20, 18}, {48, 40, 92}},       {"right thigh", {-42, 250, 0}, {56, 140, 56}},
      {"right shin", {-42, 110, 0}, {48, 140, 48}},    {"right foot", {-42, 20, 18}, {48, 40, 92}},
      {"left upper arm", {106, 520, 0}, {42, 120, 44}}, {"left forearm", {106, 405, 0}, {38, 110, 42}},
      {"left hand", {106, 325, 0}, {32, 50, 42}},      {"right upper arm", {-106, 520, 0}, {42, 120, 44}},
      {"right forearm", {-106, 405, 0}, {38, 110, 42}}, {"right hand", {-106, 325, 0}, {32, 50, 42}}};
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(20 * kPi / 180, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(25 * kPi / 180, Eigen::Vector3d::UnitY())).toRotationMatrix();
  const Eigen::Vector3d base(512, -930, 0); // the soles' centre in the view frame (y up): pixel (512, 930)
  const auto view = [&](const Eigen::Vector3d& local) { return Eigen::Vector3d(base + turn * local); };
  
  BoxDrawingStyle style;
  style.wobblePx = 1.0;
  std::mt19937_64 rng(2026);
  nlohmann::json steps = nlohmann::json::array();
  // The parts as the scenario's run will infer and join them, for the later strokes.
  std::vector<BoxPart> inferred;
  std::map<std::string, int> index;
  for (const auto& p : parts) {
    BoxSolution b;
    b.rotation = turn;
    b.lengths = p.size;
    const Eigen::Vector3d f = view(p.centre - 0.5 * p.size);
    b.originPx = Eigen::Vector2d(f.x(), -f.y());
    const std::vector<Polyline2> drawn = drawBoxStrokes(b, style, rng);
    nlohmann::json strokes = nlohmann::json::array();
    std::vector<Polyline2> kept;
    for (const auto& st : drawn) {
      strokes.push_back(polylineJson(st));
      Polyline2 q; // as the file keeps them (0.01 px)
      for (const auto& pt : strokes.back()) q.points.emplace_back(pt[0].get<double>(), pt[1].get<double>());
      kept.push_back(q);
    }
    steps.push_back({{"action", "box"}, {"part", p.name}, {"view", "front"}, {"strokes", strokes}});
    BoxPart part;
    part.box = boxToWorld(boxFromStrokes(kept).box, BoxView::Front);
    inferred.push_back(part);
    connectPart(inferred, static_cast<int>(inferred.size()) - 1, BoxView::Front);
    index[p.name] = static_cast<int>(inferred.size()) - 1;
  }
  // A point of an inferred part, by its share along each of its edges (0..1), in a view's pixels.
  const auto at = [&](const std::string& name, const Eigen::Vector3d& share, BoxView v) {
    const BoxSolution& b = inferred[static_cast<std::size_t>(index.at(name))].box;
    const Eigen::Vector3d w = Eigen::Vector3d(b.originPx.x(), -b.originPx.y(), b.depth) + b.rotation * b.lengths.cwiseProduct(share);
    const Eigen::Vector3d q = boxViewRotation(v).transpose() * w;
    return Eigen::Vector2d(q.x(), -q.y());
  };
  // The inferred box's edge nearest a figure direction (0 x, 1 y, 2 z), and its sign.
  const auto axisAlong = [&](const std::string& name, int figureAxis) {
    const BoxSolution& b = inferred[static_cast<std::size_t>(index.at(name))].box;
    int best = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(b.rotation.col(i).dot(turn.col(figureAxis))) > std::abs(b.rotation.col(best).dot(turn.col(figureAxis)))) best = i;
    return std::make_pair(best, b.rotation.col(best).dot(turn.col(figureAxis)) > 0 ? 1.0 : -1.0);
  };
  // A point of a part by figure-frame shares (-0.5..0.5 about its centre along the figure's x, y, z).
  const auto figurePoint = [&](const std::string& name, const Eigen::Vector3d& figShare, BoxView v) {
    Eigen::Vector3d share = Eigen::Vector3d::Constant(0.5);
    for (int a = 0; a < 3; ++a) {
      const auto [axis, sign] = axisAlong(name, a);
      share(axis) = 0.5 + sign * figShare(a);
    }
    return at(name, share, v);
  };
  steps.push_back({{"action", "muscle"}, {"parts", {"left upper arm", "right upper arm", "left thigh", "right thigh", "left forearm"}}});
  // The head's top corner cut off (front view, across its top right), the left
  // forearm's muscle bent at the elbow, the left foot's front face extruded (side view).
  {
    const Eigen::Vector2d a = figurePoint("head", {-0.5, 0.2, 0.5}, BoxView::Front), b = figurePoint("head", {-0.1, 0.5, 0.5}, BoxView::Front);
    steps.push_back({{"action", "sculpt"}, {"op", "cut"}, {"part", "head"}, {"view", "front"},
                     {"stroke", pointsJson(strokeThrough({a + 0.6 * (a - b), b + 0.6 * (b - a)}))}});
    const Eigen::Vector2d top = figurePoint("left forearm", {0, 0.5, 0}, BoxView::Front), mid = figurePoint("left forearm", {0, 0, 0}, BoxView::Front);
    const Eigen::Vector2d end = mid + (mid - top).norm() * Eigen::Vector2d(std::sin(0.6), std::cos(0.6));
    steps.push_back({{"action", "sculpt"}, {"op", "bend"}, {"part", "left forearm"}, {"view", "front"},
                     {"stroke", pointsJson(strokeThrough({top, mid, end}))}});
    const Eigen::Vector2d face = figurePoint("left foot", {0, 0, 0.5}, BoxView::Side), back = figurePoint("left foot", {0, 0, 0}, BoxView::Side);
    steps.push_back({{"action", "sculpt"}, {"op", "extrude"}, {"part", "left foot"}, {"view", "side"},
                     {"stroke", pointsJson(strokeThrough({face, face + 0.5 * (face - back)}))}});
  }
  // The right arm raised sideways by 55 degrees: a line of action from the shoulder along the raised arm.
  {
    const Eigen::Vector2d shoulder = figurePoint("right upper arm", {0, 0.4, 0}, BoxView::Front);
    const double len = (figurePoint("right hand", {0, -0.5, 0}, BoxView::Front) - shoulder).norm();
    const double a = 55 * kPi / 180;
    steps.push_back({{"action", "pose"},
                     {"view", "front"},
                     {"note", "raise the right arm: a stroke from the shoulder out along the arm"},
                     {"stroke", pointsJson(strokeThrough({shoulder, shoulder + len * Eigen::Vector2d(-std::sin(a), std::cos(a))}))}});
  }
  // The left leg stepped forward in the side view: a stroke through the hip,
  // the knee swung 25 degrees forwards and the ankle below it; the foot follows.
  {
    const Eigen::Vector2d hip = figurePoint("left thigh", {0, 0.5, 0}, BoxView::Side);
    const double thigh = (figurePoint("left thigh", {0, -0.5, 0}, BoxView::Side) - hip).norm();
    const double shin = (figurePoint("left shin", {0, -0.5, 0}, BoxView::Side) - figurePoint("left shin", {0, 0.5, 0}, BoxView::Side)).norm();
    Eigen::Vector2d forward = figurePoint("left foot", {0, 0, 0.5}, BoxView::Side) - figurePoint("left foot", {0, 0, 0}, BoxView::Side);
    forward.y() = 0;
    forward.normalize();
    const double a = 25 * kPi / 180;
    const Eigen::Vector2d knee = hip + thigh * (std::cos(a) * Eigen::Vector2d(0, 1) + std::sin(a) * forward);
    const Eigen::Vector2d ankle = knee + shin * Eigen::Vector2d(0, 1);
    steps.push_back({{"action", "align"},
                     {"view", "side"},
                     {"parts", {"left thigh", "left shin"}},
                     {"note", "step the left leg forward: select thigh and shin, a stroke from the hip through the knee to the ankle in the side view"},
                     {"stroke", pointsJson(strokeThrough({hip, knee, ankle}))}});
  }
  return {{"format", "sketchbench-scenario"},
          {"version", 1},
          {"name", "boxy-figure"},
          {"title", "A boxy figure traced as strokes, joined, posed, refined into muscles and sculpted"},
          {"system", "boxes"},
          {"thesis_figures", "Figs. 65, 68, 81-82"},
          {"generator", "sketchbench scenario make boxy-figure (seed 2026, wobble 1 px)"},
          {"steps", steps}};
}

} // namespace

std::string shippedScenarioDir() { return (fs::path(SB_SOURCE_DIR) / "datasets" / "scenarios").string(); }

namespace {

// The default project's sample sketch (datasets/default/sample_sketch.json,
// make_sample_sketch.py) modelled on the CGAL man with LME: Template > Model
// from sketch on the project a user first opens.
nlohmann::json chunkyMan() {
  const std::string path = (fs::path(defaultProjectPath()).parent_path() / "sample_sketch.json").string();
  const Sketch sketch = sketchFromJson(nlohmann::json::parse(readFile(path)));
  nlohmann::json strokes = nlohmann::json::array();
  for (const auto& st : sketch.strokes) {
    std::vector<Eigen::Vector2d> pts;
    for (const auto& p : st.points) pts.push_back(p.position);
    strokes.push_back(pointsJson(pts));
  }
  return {{"format", "sketchbench-scenario"},
          {"version", 1},
          {"name", "chunky-man"},
          {"title", "A chunky character from the CGAL man: the default project's sample sketch (head, and body with arms and legs), "
                    "Template > Model from sketch with LME"},
          {"system", "template"},
          {"thesis_figures", "Fig. 16, Fig. 30"},
          {"generator", "sketchbench scenario make chunky-man (the strokes of datasets/default/sample_sketch.json)"},
          {"steps", nlohmann::json::array({{{"action", "model"}, {"template", "cgal:man.off"}, {"view", "0,0"}, {"method", "lme"}, {"strokes", strokes}}})}};
}

} // namespace

namespace {

// A closed stroke around an ellipse (centre, half width, half height), a point every 3 px.
std::vector<Eigen::Vector2d> ellipseStroke(const Eigen::Vector2d& c, double a, double b) {
  const int n = std::max(12, static_cast<int>(2 * kPi * std::max(a, b) / 3));
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k <= n; ++k) out.push_back(c + Eigen::Vector2d(a * std::cos(2 * kPi * k / n), b * std::sin(2 * kPi * k / n)));
  return out;
}

// A rectangle drawn as one stroke from its top-left corner.
std::vector<Eigen::Vector2d> rectangleStroke(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return strokeThrough({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}, lo});
}

// A whole figure of the hybrid modeller (thesis Figs. 39 and 46): a
// generalized-cylinder torso shaped by its sections, neck, arm and leg, an
// ellipsoid head and hand, a box shoe, the limbs mirrored across the torso's
// plane, the watertight union, and a relief by shape from shading laid on a
// painted region. Pixel units of the 1024 px front view, x = 512 the figure's
// plane of symmetry.
struct HybridFigure {
  const char* name;
  const char* title;
  const char* figures;
  double torsoTop, torsoBottom, torsoRadius;
  std::vector<Eigen::Vector3d> torsoSections; // (su, sv, 0) at the spine's four controls, top first
  Eigen::Vector2d headHalf;                   // the head's half width and height
  double neckRadius;
  double headTop;
  std::vector<Eigen::Vector2d> arm;           // the arm's stroke through its joints (shoulder first)
  double armRadius;
  std::vector<Eigen::Vector3d> armSections;
  std::vector<Eigen::Vector2d> leg;
  double legRadius;
  std::vector<Eigen::Vector3d> legSections;
  Eigen::Vector2d shoeLo, shoeHi;
  const char* pattern;
  Eigen::Vector2d reliefAt;                   // where the relief's region is painted
  double reliefRadius, reliefScale;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> extraEllipsoids; // (centre, half size): hair, a bun
};

nlohmann::json hybridFigure(const HybridFigure& f) {
  nlohmann::json steps = nlohmann::json::array();
  const auto cylinder = [&](const std::string& part, const std::vector<Eigen::Vector2d>& through, double radius, const std::vector<Eigen::Vector3d>& sections,
                            int level = 3) {
    steps.push_back({{"action", "primitive"}, {"part", part}, {"type", "cylinder"}, {"radius", radius}, {"level", level}, {"stroke", pointsJson(strokeThrough(through))}});
    for (std::size_t k = 0; k < sections.size(); ++k)
      steps.push_back({{"action", "section"}, {"part", part}, {"control", static_cast<int>(k)}, {"su", sections[k].x()}, {"sv", sections[k].y()}});
  };
  const auto ellipsoid = [&](const std::string& part, const Eigen::Vector2d& c, const Eigen::Vector2d& half) {
    steps.push_back({{"action", "primitive"}, {"part", part}, {"type", "ellipsoid"}, {"stroke", pointsJson(ellipseStroke(c, half.x(), half.y()))}});
  };
  cylinder("torso", {{512, f.torsoTop}, {512, f.torsoBottom}}, f.torsoRadius, f.torsoSections, 4); // finer rings where the detail goes
  const double neckTop = f.headTop + 1.6 * f.headHalf.y(), neckBottom = f.torsoTop + 10;
  cylinder("neck", {{512, neckTop}, {512, neckBottom}}, f.neckRadius, {});
  ellipsoid("head", {512, f.headTop + f.headHalf.y()}, f.headHalf);
  for (std::size_t k = 0; k < f.extraEllipsoids.size(); ++k) ellipsoid(k == 0 ? "hair" : "hair " + std::to_string(k + 1), f.extraEllipsoids[k].first, f.extraEllipsoids[k].second);
  cylinder("left arm", f.arm, f.armRadius, f.armSections);
  const Eigen::Vector2d wrist = f.arm.back(), dir = (f.arm.back() - f.arm[f.arm.size() - 2]).normalized();
  const Eigen::Vector2d handHalf(0.75 * f.armRadius, 1.2 * f.armRadius);
  ellipsoid("left hand", wrist + 0.9 * handHalf.y() * dir, handHalf);
  cylinder("left leg", f.leg, f.legRadius, f.legSections);
  steps.push_back({{"action", "primitive"}, {"part", "left shoe"}, {"type", "box"}, {"stroke", pointsJson(rectangleStroke(f.shoeLo, f.shoeHi))}});
  steps.push_back({{"action", "mirror"},
                   {"parts", {"left arm", "left hand", "left leg", "left shoe"}},
                   {"names", {"right arm", "right hand", "right leg", "right shoe"}}});
  steps.push_back({{"action", "union"}});
  steps.push_back({{"action", "relief"}, {"pattern", f.pattern}, {"size", 96}, {"light", {0.35, -0.35, 1.0}}, {"method", "height-lm"}, {"height_scale", 1.0}});
  // The region painted generously around where the relief goes, the relief's disk inside it.
  steps.push_back({{"action", "paint"}, {"at", {f.reliefAt.x(), f.reliefAt.y()}}, {"radius", 2.2 * f.reliefRadius}});
  steps.push_back({{"action", "transfer"}, {"radius", f.reliefRadius}, {"scale", f.reliefScale}});
  return {{"format", "sketchbench-scenario"},
          {"version", 1},
          {"name", f.name},
          {"title", f.title},
          {"system", "hybrid"},
          {"thesis_figures", f.figures},
          {"generator", std::string("sketchbench scenario make ") + f.name},
          {"steps", steps}};
}

nlohmann::json bodybuilder() {
  HybridFigure f;
  f.name = "bodybuilder";
  f.title = "A bodybuilder from primitives: cylinder torso, neck, arms and legs shaped by their sections, ellipsoid head and hands, "
            "box shoes, mirrored and unioned watertight, abdominals by shape from shading transferred onto the belly";
  f.figures = "Figs. 39, 47-50";
  f.torsoTop = 330, f.torsoBottom = 480, f.torsoRadius = 90;
  f.torsoSections = {{122, 62, 0}, {112, 60, 0}, {82, 52, 0}, {92, 54, 0}};
  f.headHalf = {40, 50};
  f.neckRadius = 26;
  f.headTop = 128;
  f.arm = {{606, 282}, {648, 400}, {668, 515}};
  f.armRadius = 30;
  f.armSections = {{36, 36, 0}, {38, 36, 0}, {28, 28, 0}, {22, 22, 0}};
  f.leg = {{562, 520}, {570, 700}, {576, 878}};
  f.legRadius = 44;
  f.legSections = {{48, 52, 0}, {42, 44, 0}, {38, 42, 0}, {28, 30, 0}}; // thighs meeting at the crotch, not merged into a web
  f.shoeLo = {540, 880}, f.shoeHi = {620, 922};
  f.pattern = "abdominals";
  f.reliefAt = {512, 425};
  f.reliefRadius = 62, f.reliefScale = 1.0;
  return hybridFigure(f);
}

nlohmann::json femaleFigure() {
  HybridFigure f;
  f.name = "female-figure";
  f.title = "A female character from primitives: an hourglass torso of sections, slender arms and long legs, ellipsoid head, hair "
            "and hands, box shoes, mirrored and unioned watertight, an emblem by shape from shading on the chest";
  f.figures = "Figs. 46, 47-50";
  f.torsoTop = 330, f.torsoBottom = 500, f.torsoRadius = 70;
  f.torsoSections = {{86, 50, 0}, {60, 40, 0}, {66, 42, 0}, {92, 52, 0}};
  f.headHalf = {34, 44};
  f.neckRadius = 16;
  f.headTop = 150;
  f.arm = {{578, 295}, {614, 410}, {632, 520}};
  f.armRadius = 20;
  f.armSections = {{22, 22, 0}, {19, 19, 0}, {16, 16, 0}, {14, 14, 0}};
  f.leg = {{556, 540}, {562, 730}, {566, 905}};
  f.legRadius = 36;
  f.legSections = {{42, 44, 0}, {32, 32, 0}, {30, 32, 0}, {20, 22, 0}};
  f.shoeLo = {538, 905}, f.shoeHi = {598, 935};
  f.pattern = "emblem";
  f.reliefAt = {512, 372};
  f.reliefRadius = 34, f.reliefScale = 1.0;
  f.extraEllipsoids = {{{512, 172}, {38, 34}}};
  return hybridFigure(f);
}

// A template scenario whose sketch is drawn, by the sketch set's seeded
// generator (datasets/sketch_set.h), from the CGAL man himself posed and
// proportioned otherwise (arms raised, legs apart, limbs thickened or
// lengthened): the outline in several strokes with gaps, over-sketched and
// wobbly, as a person traces a figure, then modelled on the man in his
// front view.
nlohmann::json templateFromRecipe(const char* name, const char* title, const char* figures, SketchRecipe recipe, const char* method) {
  recipe.name = name;
  recipe.source = recipe.templateSpec = "cgal:man.off";
  Camera camera;
  const TriMesh truth = posedTruth(recipe, &camera);
  const Sketch sketch = drawSketchOfTruth(truth, camera, recipe);
  nlohmann::json strokes = nlohmann::json::array();
  for (const auto& st : sketch.strokes) {
    std::vector<Eigen::Vector2d> pts;
    for (const auto& q : st.points) pts.push_back(q.position);
    strokes.push_back(pointsJson(pts));
  }
  return {{"format", "sketchbench-scenario"},
          {"version", 1},
          {"name", name},
          {"title", title},
          {"system", "template"},
          {"thesis_figures", figures},
          {"generator", std::string("sketchbench scenario make ") + name + " (the sketch set's drawing of the CGAL man posed, seed " +
                            std::to_string(recipe.seed) + ")"},
          {"steps", nlohmann::json::array({{{"action", "model"}, {"template", "cgal:man.off"}, {"view", "0,0"}, {"method", method}, {"strokes", strokes}}})}};
}

nlohmann::json strongman() {
  SketchRecipe r;
  r.armDeg = 35, r.legDeg = 10, r.thickness = 1.25;
  r.strokes = 5, r.gapPx = 8, r.wobblePx = 1.5, r.seed = 31;
  return templateFromRecipe("strongman", "A strongman from the CGAL man: a sketch of thick limbs, arms raised 35 degrees and legs apart, "
                                         "Template > Model from sketch with MVC",
                            "Figs. 16, 31", r, "mvc");
}

nlohmann::json longLegs() {
  SketchRecipe r;
  r.armDeg = 15, r.legDeg = 6, r.limbLength = 1.12, r.thickness = 0.9;
  r.strokes = 4, r.gapPx = 10, r.wobblePx = 1.5, r.seed = 47;
  return templateFromRecipe("long-limbs", "A slender figure from the CGAL man: a sketch of longer, thinner limbs, arms a little out, "
                                          "Template > Model from sketch with LME",
                            "Figs. 16, 32", r, "lme");
}

} // namespace

std::vector<std::string> scenarioGenerators() { return {"bodybuilder", "boxy-figure", "chunky-man", "female-figure", "long-limbs", "strongman"}; }

nlohmann::json makeScenario(const std::string& name) {
  if (name == "bodybuilder") return bodybuilder();
  if (name == "boxy-figure") return boxyFigure();
  if (name == "chunky-man") return chunkyMan();
  if (name == "female-figure") return femaleFigure();
  if (name == "long-limbs") return longLegs();
  if (name == "strongman") return strongman();
  throw Error(ErrorCode::InvalidArgument, "no scenario generator '" + name + "' (there is: bodybuilder, boxy-figure, chunky-man, female-figure, long-limbs, strongman)");
}

} // namespace sb
