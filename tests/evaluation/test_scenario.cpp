// Scenarios (evaluation/scenario.h): the file's validation, a hand-made
// two-box scenario whose answer is known, and the shipped boxy figure run to
// its end (one tree of sixteen closed parts, five muscles, the arm raised).
#include <gtest/gtest.h>

#include <filesystem>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "algorithms/boxes/box_strokes.h"
#include "algorithms/core/error.h"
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
