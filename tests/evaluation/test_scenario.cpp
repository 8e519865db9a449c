// Scenarios (evaluation/scenario.h): the file's validation, a hand-made
// two-box scenario whose answer is known, and the shipped boxy figure run to
// its end (one tree of sixteen closed parts, five muscles, the arm raised).
#include <gtest/gtest.h>

#include <filesystem>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "algorithms/boxes/box_strokes.h"
#include "algorithms/core/error.h"
#include "algorithms/core/surface_locator.h"
#include "datasets/box_drawings.h"
#include "datasets/scenarios.h"
#include "datasets/template_meshes.h"
#include "evaluation/scenario.h"

using namespace sb;
using nlohmann::json;

namespace {

// The nine visible edges of a box, exact, one stroke each, as scenario JSON.
json boxStrokes(const BoxSolution& box) {
  const auto c = projectBox(box.originPx, box.rotation, box.lengths);
  const char far = hiddenBoxCorner(box);
  json strokes = json::array();
  for (const auto& [a, b] : boxEdgeLabels()) {
    if (a == far || b == far) continue;
    json s = json::array();
    for (int k = 0; k <= 20; ++k) {
      const Eigen::Vector2d p = c.at(a) + (c.at(b) - c.at(a)) * (k / 20.0);
      s.push_back({p.x(), p.y()});
    }
    strokes.push_back(s);
  }
  return strokes;
}

BoxSolution turnedBox(const Eigen::Vector2d& origin, const Eigen::Vector3d& lengths) {
  BoxSolution b;
  b.rotation = (Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY())).toRotationMatrix();
  b.lengths = lengths;
  b.originPx = origin;
  return b;
}

json twoBoxScenario() {
  // A torso and, on top of it, a head: the head's F corner where the torso's E corner is.
  const BoxSolution torso = turnedBox({400, 600}, {120, 160, 80});
  const auto tc = projectBox(torso.originPx, torso.rotation, torso.lengths);
  const BoxSolution head = turnedBox(tc.at('E') + Eigen::Vector2d(10, 0), {60, 70, 60});
  json steps = json::array();
  steps.push_back({{"action", "box"}, {"part", "torso"}, {"view", "front"}, {"strokes", boxStrokes(torso)}});
  steps.push_back({{"action", "box"}, {"part", "head"}, {"view", "front"}, {"strokes", boxStrokes(head)}});
  steps.push_back({{"action", "muscle"}, {"parts", {"head"}}});
  return {{"format", "sketchbench-scenario"}, {"version", 1}, {"name", "two-boxes"}, {"system", "boxes"}, {"steps", steps}};
}

void expectRefused(json j, const std::string& words) {
  try {
    scenarioFromJson(j);
    FAIL() << "expected a refusal naming: " << words;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::FileFormat);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

} // namespace

TEST(Scenario, AHandMadeTwoBoxScenarioJoinsTheHeadToTheTorsoAndCountsTheActions) {
  const Scenario s = scenarioFromJson(twoBoxScenario());
  ASSERT_EQ(s.steps.size(), 3u);
  const ScenarioRun r = runScenario(s);
  ASSERT_EQ(r.parts.size(), 2u);
  EXPECT_EQ(r.parts[0].parent, -1);
  EXPECT_EQ(r.parts[1].parent, 0);
  EXPECT_EQ(r.roots, 1);
  EXPECT_EQ(r.closedParts, 2);
  EXPECT_FALSE(r.parts[1].muscle.empty());
  EXPECT_TRUE(r.parts[0].muscle.empty());
  // Nine strokes and Finish box per box; the head's selection and the command.
  EXPECT_EQ(r.userActions, 10 + 10 + 2);
  ASSERT_EQ(r.steps.size(), 3u);
  EXPECT_NE(r.steps[1].summary.find("joined to torso"), std::string::npos) << r.steps[1].summary;
  // The torso as drawn: its lengths up to relabelling.
  const BoxSolution torso = turnedBox({400, 600}, {120, 160, 80});
  EXPECT_LT(compareBoxes(torso.rotation, torso.lengths, r.parts[0].box).maxLengthError, 1e-3);
  // The first step alone: one box.
  EXPECT_EQ(runScenario(s, {}, 1).parts.size(), 1u);
}

TEST(Scenario, FilesThatAreNotScenariosAreRefusedNamingTheStep) {
  json j = twoBoxScenario();
  expectRefused(json::object(), "not a scenario");
  json v = j;
  v["version"] = 2;
  expectRefused(v, "version");
  json unknown = j;
  unknown["steps"][1]["action"] = "paint";
  expectRefused(unknown, "step 2: action 'paint'");
  json early = j;
  early["steps"][2]["parts"] = {"tail"};
  expectRefused(early, "step 3: part 'tail' is not drawn");
  json twice = j;
  twice["steps"][1]["part"] = "torso";
  expectRefused(twice, "drawn twice");
  json shortStroke = j;
  shortStroke["steps"][0]["strokes"][0] = json::array({json::array({1.0, 2.0})});
  expectRefused(shortStroke, "fewer than two points");
  json view = j;
  view["steps"][0]["view"] = "back";
  expectRefused(view, "unknown view 'back'");
  // A drawing that is not a box fails the run at its step, with the reader's reason.
  json rect = j;
  rect["steps"][1]["strokes"] = json::array({json::array({json::array({0, 0}), json::array({100, 0}), json::array({100, 50}),
                                                          json::array({0, 50}), json::array({0, 0})})});
  try {
    runScenario(scenarioFromJson(rect));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("step 2 (box)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("only two directions"), std::string::npos) << e.what();
  }
}

TEST(Scenario, TheShippedBoxyFigureIsOneTreeOfSixteenClosedPartsPosedAndRefined) {
  const Scenario s = findScenario("boxy-figure");
  const ScenarioRun r = runScenario(s);
  ASSERT_EQ(r.parts.size(), 16u);
  EXPECT_EQ(r.roots, 1);
  EXPECT_EQ(r.closedParts, 16);
  // The parts' boolean union is a closed manifold, in pieces: each refined
  // muscle touches its neighbours at most at a point, so it can split off
  // itself and the chain below it (2026-12-25: 6 pieces with MakeHuman's
  // muscles, 7 with the default database).
  EXPECT_TRUE(r.unionFailure.empty()) << r.unionFailure;
  EXPECT_TRUE(r.unioned);
  EXPECT_GE(r.unionComponents, 1);
  EXPECT_LE(r.unionComponents, 1 + 2 * 5);
  int muscles = 0;
  for (const auto& p : r.parts) muscles += !p.muscle.empty();
  EXPECT_EQ(muscles, 5);
  // The joints the drawing order and adjacency give: every limb hangs from its own chain.
  const auto parentOf = [&](const std::string& name) {
    const auto it = std::find(r.partNames.begin(), r.partNames.end(), name);
    const int parent = r.parts[static_cast<std::size_t>(it - r.partNames.begin())].parent;
    return parent < 0 ? std::string() : r.partNames[static_cast<std::size_t>(parent)];
  };
  EXPECT_EQ(parentOf("pelvis"), "");
  EXPECT_EQ(parentOf("head"), "chest");
  EXPECT_EQ(parentOf("left upper arm"), "chest");
  EXPECT_EQ(parentOf("right hand"), "right forearm");
  EXPECT_EQ(parentOf("left foot"), "left shin");
  EXPECT_EQ(parentOf("right thigh"), "pelvis");
  // The raised right arm: its hand well above the hanging left hand (y up, world).
  const auto centreY = [&](const std::string& name) {
    const auto it = std::find(r.partNames.begin(), r.partNames.end(), name);
    const BoxSolution& b = r.parts[static_cast<std::size_t>(it - r.partNames.begin())].box;
    return (Eigen::Vector3d(b.originPx.x(), -b.originPx.y(), b.depth) + b.rotation * (0.5 * b.lengths)).y();
  };
  EXPECT_GT(centreY("right hand"), centreY("left hand") + 30); // 50 px: raised 55 degrees, seen foreshortened from 20 above
  // Every step ran and said what it did; the shipped file is what its generator makes (to 0.05 px).
  ASSERT_EQ(r.steps.size(), s.steps.size());
  for (const auto& st : r.steps) EXPECT_FALSE(st.summary.empty()) << st.action;
  const Scenario made = scenarioFromJson(makeScenario("boxy-figure"));
  ASSERT_EQ(made.steps.size(), s.steps.size());
  for (std::size_t i = 0; i < s.steps.size(); ++i) {
    EXPECT_EQ(made.steps[i].action, s.steps[i].action) << i;
    const json& a = made.steps[i].args;
    const json& b = s.steps[i].args;
    if (!a.contains("stroke")) continue;
    ASSERT_EQ(a["stroke"].size(), b["stroke"].size()) << i;
    for (std::size_t k = 0; k < a["stroke"].size(); ++k)
      for (int c = 0; c < 2; ++c) EXPECT_NEAR(a["stroke"][k][c].get<double>(), b["stroke"][k][c].get<double>(), 0.05) << i;
  }
}

TEST(Scenario, TemplateScenariosCheckTheirModelStepAndKeepToTheirSystem) {
  json j = {{"format", "sketchbench-scenario"}, {"version", 1}, {"name", "t"}, {"system", "template"},
            {"steps", json::array({{{"action", "model"}, {"template", "cgal:man.off"}, {"method", "lme"},
                                    {"strokes", json::array({json::array({{10, 10}, {20, 20}})})}}})}};
  EXPECT_EQ(scenarioFromJson(j).steps.size(), 1u);
  auto refused = [](const json& bad, const std::string& words) {
    try {
      scenarioFromJson(bad);
      ADD_FAILURE() << "accepted: " << bad.dump();
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  json bad = j;
  bad["steps"][0]["method"] = "cage";
  refused(bad, "method 'cage'");
  bad = j;
  bad["steps"][0]["view"] = "sideways";
  refused(bad, "step 1");
  bad = j;
  bad["steps"][0].erase("strokes");
  refused(bad, "strokes");
  bad = j;
  bad["steps"][0].erase("template");
  refused(bad, "template");
  bad = j;
  bad["system"] = "boxes"; // a model step in a Sketch-to-Box scenario
  refused(bad, "not one of the boxes system's");
}

TEST(Scenario, TheShippedChunkyManIsTheSampleSketchModelledOnTheCgalMan) {
  if (!std::filesystem::exists(templateMeshPath("cgal:man.off"))) GTEST_SKIP() << "CGAL demo meshes absent (./run setup)";
  const Scenario s = findScenario("chunky-man");
  EXPECT_EQ(s.system, "template");
  const ScenarioRun r = runScenario(s);
  ASSERT_TRUE(r.modelled);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.userActions, 3); // two strokes and the command
  // The man follows the chunky sketch (2026-12-25: IoU 0.87, fit 5.6 px with LME on the cached rig).
  EXPECT_GT(r.iou, 0.8);
  EXPECT_LT(r.fitMeanPx, 10.0);
  // A few faces stay turned over, scattered over hands, head, shoulders, crotch and feet (2026-12-25: 14; 112 before the twin-leg rule).
  EXPECT_LT(r.flippedFaces, 60);
  EXPECT_EQ(r.character.vertexCount(), loadTemplateMesh("cgal:man.off").vertexCount());
  // Its front view looks along the man's front (his upright frame is z up).
  const Camera front = scenarioViewCamera(r, 0, 256);
  EXPECT_GT(std::abs(front.up.z()), 0.99);
  // The shipped file is what its generator makes.
  const Scenario made = scenarioFromJson(makeScenario("chunky-man"));
  ASSERT_EQ(made.steps.size(), 1u);
  EXPECT_EQ(made.steps[0].args, s.steps[0].args);
}

namespace {

// A hand-made hybrid scenario whose answer is known: a torso drawn as a
// vertical stroke, an arm whose stroke starts on its rim, the arm mirrored
// across the torso's plane, the union, and the emblem laid on the torso's front.
json threePrimitiveScenario() {
  json steps = json::array();
  const auto line = [](double x0, double y0, double x1, double y1) {
    json s = json::array();
    for (int k = 0; k <= 30; ++k) s.push_back({x0 + (x1 - x0) * k / 30.0, y0 + (y1 - y0) * k / 30.0});
    return s;
  };
  steps.push_back({{"action", "primitive"}, {"part", "torso"}, {"type", "cylinder"}, {"radius", 60}, {"level", 4}, {"stroke", line(512, 300, 512, 600)}});
  steps.push_back({{"action", "section"}, {"part", "torso"}, {"control", -1}, {"su", 70}, {"sv", 40}});
  steps.push_back({{"action", "primitive"}, {"part", "arm"}, {"type", "cylinder"}, {"radius", 15}, {"stroke", line(575, 400, 700, 400)}});
  steps.push_back({{"action", "mirror"}, {"parts", {"arm"}}, {"names", {"other arm"}}});
  steps.push_back({{"action", "union"}});
  steps.push_back({{"action", "relief"}, {"pattern", "emblem"}, {"size", 64}, {"light", {0.35, -0.35, 1.0}}});
  steps.push_back({{"action", "paint"}, {"at", {512, 480}}, {"radius", 60}});
  steps.push_back({{"action", "transfer"}, {"radius", 25}});
  return {{"format", "sketchbench-scenario"}, {"version", 1}, {"name", "three-primitives"}, {"system", "hybrid"}, {"steps", steps}};
}

} // namespace

TEST(Scenario, AHandMadeHybridScenarioBuildsOneWatertightSymmetricCharacterWithItsDetailInFront) {
  const ScenarioRun r = runScenario(scenarioFromJson(threePrimitiveScenario()));
  ASSERT_EQ(r.primitives.size(), 3u);
  EXPECT_EQ(r.partNames, (std::vector<std::string>{"torso", "arm", "other arm"}));
  EXPECT_TRUE(r.unioned);
  EXPECT_EQ(r.closedParts, 1); // the union is one closed manifold
  EXPECT_EQ(r.roots, 1);
  // The section: 70 across the stroke (x), 40 in depth (z).
  EXPECT_NEAR(r.primitives[0].sections[0].x(), 70.0, 1e-12);
  // The arm was drawn from the torso's rim (x 575 of 512 + 70 - 7): connected, its start pulled into the torso.
  EXPECT_LT(r.primitives[1].controls.front().x(), 575.0 - 1);
  EXPECT_NEAR(r.primitives[2].controls.front().x(), 1024.0 - r.primitives[1].controls.front().x(), 1e-9); // mirrored about x = 512
  const BoundingBox box = boundingBox(r.character);
  EXPECT_NEAR(box.min.x() + box.max.x(), 1024.0, 1.0);
  EXPECT_NEAR(box.max.x() - box.min.x(), 2 * (700 + 15 - 512), 2.0); // the arms' end caps reach their radius past the stroke
  // The emblem is on the front (z > 0) around the click at (512, 480), within its radius (plus the map's reach).
  EXPECT_GT(r.detailed, 100);
  EXPECT_EQ(r.flippedFaces, 0);
  EXPECT_GE(r.reliefNormalErrorDeg, 0.0);
  EXPECT_LT(r.reliefNormalErrorDeg, 30.0);
  const ScenarioRun base = runScenario(scenarioFromJson(threePrimitiveScenario()), {}, 5); // up to the union
  EXPECT_FALSE(base.character.empty());
  EXPECT_GT(r.character.vertexCount(), base.character.vertexCount()); // refined where the detail went
  // Every vertex off the base surface was moved by the relief: it lies in
  // front of the torso, over the disk of 25 px about the painted centre (plus
  // the map's stretch on the curved torso), and not far. (Measured against the
  // surface, not vertex by vertex: CGAL's union numbers its vertices in no
  // fixed order from one run to the next.)
  const SurfaceLocator onBase(base.character);
  int moved = 0;
  for (int v = 0; v < r.character.vertexCount(); ++v) {
    const SurfacePoint c = onBase.closest(r.character.V.row(v).transpose());
    if (c.distance < 1e-6) continue;
    ++moved;
    EXPECT_GT(c.point.z(), 0.0) << v;
    EXPECT_LT(std::hypot(c.point.x() - 512, c.point.y() + 480), 25.0 * 1.2) << v;
    EXPECT_LT(c.distance, 0.2 * 64) << v; // the emblem's ring is 0.08 of the photo's 64 px, scaled onto the disk
  }
  EXPECT_GT(moved, 100);
  ASSERT_EQ(r.steps.size(), 8u);
  EXPECT_EQ(r.userActions, 2 + 2 + 2 + 2 + 1 + 3 + 1 + 1);
  for (const auto& st : r.steps) EXPECT_FALSE(st.summary.empty()) << st.action;
}

TEST(Scenario, HybridScenariosCheckTheirStepsAndKeepToTheirSystem) {
  const json good = threePrimitiveScenario();
  EXPECT_EQ(scenarioFromJson(good).steps.size(), 8u);
  json bad = good;
  bad["steps"][0]["type"] = "cone";
  expectRefused(bad, "primitive type 'cone'");
  bad = good;
  bad["steps"][1]["part"] = "tail";
  expectRefused(bad, "part 'tail' is not drawn before this step");
  bad = good;
  bad["steps"][1]["su"] = -3;
  expectRefused(bad, "positive");
  bad = good;
  bad["steps"][3]["names"] = json::array();
  expectRefused(bad, "names");
  bad = good;
  bad["steps"][3]["names"] = {"torso"};
  expectRefused(bad, "drawn twice");
  bad = good;
  bad["steps"][5]["pattern"] = "dragon";
  expectRefused(bad, "no relief pattern 'dragon'");
  bad = good;
  bad["steps"][5]["light"] = {0, 0, -1};
  expectRefused(bad, "viewer's side");
  bad = good;
  bad["steps"][5]["method"] = "magic";
  expectRefused(bad, "method 'magic'");
  bad = good;
  bad["steps"][6].erase("radius");
  expectRefused(bad, "radius");
  bad = good;
  bad["steps"][0]["level"] = 9;
  expectRefused(bad, "level");
  bad = good;
  bad["system"] = "boxes"; // a primitive step in a Sketch-to-Box scenario
  expectRefused(bad, "not one of the boxes system's");
  // Steps that cannot run say which step and why.
  json miss = good;
  miss["steps"][6]["at"] = {20, 20}; // off the character
  try {
    runScenario(scenarioFromJson(miss));
    ADD_FAILURE() << "a click beside the character painted something";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("step 7 (paint)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("misses the mesh"), std::string::npos) << e.what();
  }
  json early = good;
  early["steps"].erase(4); // no union: nothing to paint on
  try {
    runScenario(scenarioFromJson(early));
    ADD_FAILURE() << "painted without a base mesh";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("build the base mesh first"), std::string::npos) << e.what();
  }
}

// The shipped hybrid characters (thesis Figs. 39 and 46): each one watertight
// union of its primitives, symmetric about the torso's plane, standing about
// 800 px tall, with its relief on the front of the torso; the files are what
// their generators make.
TEST(Scenario, TheShippedHybridCharactersAreWholeWatertightFiguresWithTheirDetail) {
  for (const std::string name : {"bodybuilder", "female-figure"}) {
    SCOPED_TRACE(name);
    const Scenario s = findScenario(name);
    EXPECT_EQ(s.system, "hybrid");
    const ScenarioRun r = runScenario(s);
    EXPECT_EQ(r.primitives.size(), name == "bodybuilder" ? 11u : 12u);
    EXPECT_EQ(r.closedParts, 1);
    EXPECT_EQ(r.roots, 1);
    const BoundingBox box = boundingBox(r.character);
    EXPECT_NEAR(0.5 * (box.min.x() + box.max.x()), 512.0, 2.0);
    EXPECT_GT(box.max.y() - box.min.y(), 750.0); // head to shoes
    EXPECT_LT(box.max.z() - box.min.z(), 0.5 * (box.max.x() - box.min.x())); // a figure, not a ball: shallower than wide
    EXPECT_GT(r.detailed, 1000);
    EXPECT_LT(r.reliefNormalErrorDeg, 25.0);
    // No face turned over by the relief (2026-12-25: 103 / 70 with 3 rounds of normal smoothing, 0 / 0 with 50).
    EXPECT_EQ(r.flippedFaces, 0);
    ASSERT_EQ(r.steps.size(), s.steps.size());
    EXPECT_EQ(scenarioFromJson(makeScenario(name)).steps.size(), s.steps.size());
    for (std::size_t i = 0; i < s.steps.size(); ++i) EXPECT_EQ(scenarioFromJson(makeScenario(name)).steps[i].args, s.steps[i].args) << i;
  }
}

// The two template scenarios whose sketches the sketch set's generator drew
// from the CGAL man posed and proportioned otherwise: modelled on the man,
// with MVC and with LME, they follow their sketches closely.
TEST(Scenario, TheStrongmanAndTheLongLimbedFigureModelIntoTheirSketches) {
  if (!std::filesystem::exists(templateMeshPath("cgal:man.off"))) GTEST_SKIP() << "CGAL demo meshes absent (./run setup)";
  for (const std::string name : {"strongman", "long-limbs"}) {
    SCOPED_TRACE(name);
    const Scenario s = findScenario(name);
    EXPECT_EQ(s.system, "template");
    EXPECT_EQ(s.steps.at(0).args["method"], name == "strongman" ? "mvc" : "lme");
    const ScenarioRun r = runScenario(s);
    ASSERT_TRUE(r.modelled);
    // 2026-12-25, on the rig this machine had cached: overlap 0.946 / 0.954, fit 1.30 / 1.00 px, 17 / 5 faces
    // turned over; on a clean clone's freshly built rig (CGAL's curve skeleton is not deterministic,
    // rig_cache.h): 0.942 / 0.935, 1.48 / 1.77 px, 218 / 10 faces.
    EXPECT_GT(r.iou, 0.9);
    EXPECT_LT(r.fitMeanPx, 3.0);
    EXPECT_LT(r.flippedFaces, 400);
    EXPECT_GE(s.steps[0].args["strokes"].size(), 4u); // an outline in several strokes, as a person draws it
    // (The shipped file is not compared with its generator: the generator poses the man with that same rig,
    // so a fresh rig traces a slightly different sketch. The file is the record.)
  }
}
