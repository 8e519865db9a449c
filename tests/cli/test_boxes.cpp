// End-to-end tests of sketchbench boxes (workbench/cli/commands/boxes.cpp): real processes, real files.
#include <random>

#include <nlohmann/json.hpp>

#include "algorithms/boxes/box_strokes.h"
#include "algorithms/core/sketch.h"
#include "datasets/box_drawings.h"
#include "tests/cli/cli_test_util.h"

namespace {
// Polylines as a sketch file, the workbench's own format.
std::string sketchText(const std::vector<sb::Polyline2>& lines) {
  sb::Sketch sk;
  for (const auto& l : lines) {
    sb::Stroke s;
    for (std::size_t k = 0; k < l.points.size(); ++k) s.points.push_back({l.points[k], 0.01 * static_cast<double>(k), 1.0});
    sk.strokes.push_back(s);
  }
  return sb::sketchToString(sk);
}
} // namespace

TEST(Cli, BoxesInferReadsABoxDrawnAsStrokes) {
  sb::test::TempDir dir;
  sb::BoxSolution truth;
  truth.rotation = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitY())).toRotationMatrix();
  truth.lengths = Eigen::Vector3d(120, 80, 100);
  truth.originPx = Eigen::Vector2d(400, 500);
  std::mt19937_64 rng(5);
  sb::BoxDrawingStyle style;
  style.wobblePx = 1.5;
  const CliRun r = sketchbench("boxes infer --strokes " + dir.write("box.json", sketchText(sb::drawBoxStrokes(truth, style, rng))), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["edges"].size(), 9u);
  EXPECT_EQ(j["corners"].size(), 7u);
  EXPECT_EQ(j["hidden"], "D");
  EXPECT_FALSE(j["necker_ambiguous"].get<bool>());
  EXPECT_LT(j["line_residual_px"].get<double>(), 1.5);
  // The Necker reversal is fitted to the same wobbly strokes: its own residual, not a blank.
  EXPECT_GT(j["alternative"]["residual"].get<double>(), 0.05);
  sb::BoxSolution got;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) got.rotation(row, col) = j["rotation"][row][col].get<double>();
  for (int i = 0; i < 3; ++i) got.lengths(i) = j["lengths"][i].get<double>();
  const sb::BoxComparison c = sb::compareBoxes(truth.rotation, truth.lengths, got);
  EXPECT_LT(c.rotationDeg, 5.0);
  EXPECT_LT(c.maxLengthError, 0.05);
  // A schema option reaches the reader: corners joined only 1 px apart leave the edges unjoined.
  const CliRun tight = sketchbench("boxes infer --join-px 1 --strokes " + dir.file("box.json"), dir);
  EXPECT_NE(tight.status, 0);
  // Not a box: a rectangle (two directions), and two boxes at once.
  const CliRun rect = sketchbench("boxes infer --strokes " +
                                      dir.write("rect.json", R"({"points": [[100, 100], [300, 100], [300, 200], [100, 200], [100, 100]]})"), dir);
  EXPECT_NE(rect.status, 0);
  EXPECT_NE(rect.err.find("only two directions"), std::string::npos) << rect.err;
  const CliRun none = sketchbench("boxes infer --corners " + dir.file("box.json") + " --strokes " + dir.file("box.json"), dir);
  EXPECT_NE(none.status, 0); // one or the other
}

TEST(Cli, BoxesInferGivesTheBoxItsAlternativeAndClearRefusals) {
  sb::test::TempDir dir;
  // A box 60 x 40 x 90 px turned by 0.6 rad about (1, 2, 0.5), corners in view pixels (D hidden).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  auto corners = sb::projectBox({300, 200}, R, {60, 40, 90});
  corners.erase('D');
  json cj;
  for (const auto& [c, p] : corners) cj["corners"][std::string(1, c)] = {p.x(), p.y()};
  const CliRun r = sketchbench("boxes infer --fit --corners " + dir.write("c.json", cj.dump()), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_NEAR(j["lengths"][0].get<double>(), 60, 1e-6);
  EXPECT_NEAR(j["lengths"][2].get<double>(), 90, 1e-6);
  EXPECT_NEAR(j["angle_deg"].get<double>(), 0.6 * 180 / M_PI, 1e-6);
  EXPECT_LT(j["residual"].get<double>(), 1e-6);
  EXPECT_TRUE(j["alternative"].contains("rotation"));
  EXPECT_NEAR(j["fit"]["lengths"][1].get<double>(), 40, 1e-4);
  // Refusals: exit non-zero with the reason.
  const CliRun flat = sketchbench("boxes infer --corners " +
                                      dir.write("f.json", R"({"corners":{"F":[0,0],"G":[30,0],"E":[0,-40],"B":[0,0]}})"), dir);
  EXPECT_NE(flat.status, 0);
  EXPECT_NE(flat.err.find("degenerate"), std::string::npos) << flat.err;
  const CliRun notBox = sketchbench("boxes infer --corners " +
                                        dir.write("n.json", R"({"corners":{"F":[0,0],"G":[100,0],"E":[10,-100],"B":[80,-20]}})"), dir);
  EXPECT_NE(notBox.status, 0);
  EXPECT_NE(notBox.err.find("not an orthographic box"), std::string::npos) << notBox.err;
  const CliRun label = sketchbench("boxes infer --corners " + dir.write("l.json", R"({"corners":{"Q":[0,0]}})"), dir);
  EXPECT_NE(label.status, 0);
  EXPECT_NE(label.err.find("l.json"), std::string::npos) << label.err;
  const CliRun few = sketchbench("boxes infer --corners " + dir.write("t.json", R"({"corners":{"F":[0,0],"G":[1,0]}})"), dir);
  EXPECT_NE(few.status, 0);
}

TEST(Cli, BoxesPoseTurnsAProjectsChainAlongAStroke) {
  sb::test::TempDir dir;
  sb::Project p;
  for (int i = 0; i < 3; ++i) {
    sb::ProjectBox b;
    b.lengths = Eigen::Vector3d(60, 20, 20);
    b.rotation = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    b.origin = Eigen::Vector2d(100 + 60 * i, 300);
    p.boxes.push_back(b);
  }
  sb::saveProject(p, dir.file("boxes.sbproj"));
  json stroke;
  for (int y = 300; y <= 480; y += 5) stroke["points"].push_back({100, y});
  const CliRun r = sketchbench("boxes pose --project " + dir.file("boxes.sbproj") + " --stroke " + dir.write("s.json", stroke.dump()) +
                                   " --out " + dir.file("posed.sbproj"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_LT(json::parse(r.out)["fit_err_px"].get<double>(), 1.0);
  const sb::Project q = sb::loadProject(dir.file("posed.sbproj"));
  ASSERT_EQ(q.boxes.size(), 3u);
  for (const auto& b : q.boxes) EXPECT_GT(std::abs(b.rotation.col(0).y()), 0.95); // the long edges now vertical
  // A project without boxes, or a stroke file that is not one, is refused with the reason.
  sb::saveProject(sb::Project{}, dir.file("empty.sbproj"));
  const CliRun none = sketchbench("boxes pose --project " + dir.file("empty.sbproj") + " --stroke " + dir.file("s.json") +
                                      " --out " + dir.file("x.sbproj"), dir);
  EXPECT_NE(none.status, 0);
  EXPECT_NE(none.err.find("no boxes"), std::string::npos) << none.err;
  const CliRun bad = sketchbench("boxes pose --project " + dir.file("boxes.sbproj") + " --stroke " + dir.write("b.json", "{\"x\":1}") +
                                     " --out " + dir.file("x.sbproj"), dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("b.json"), std::string::npos) << bad.err;
}

TEST(Cli, BoxesMuscleRetrievesAndFitsAMuscleIntoTheSketchedBox) {
  sb::test::TempDir dir;
  // A long, slim box: an arm muscle's proportions.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  auto corners = sb::projectBox({300, 300}, R, {110, 28, 24});
  corners.erase('D');
  json cj;
  for (const auto& [c, p] : corners) cj["corners"][std::string(1, c)] = {p.x(), p.y()};
  const std::string cfile = dir.write("c.json", cj.dump());
  const CliRun r = sketchbench("boxes muscle --corners " + cfile + " --top 3 --out " + dir.file("m.obj"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["matches"].size(), 3u);
  EXPECT_LE(j["matches"][0]["distance"].get<double>(), j["matches"][1]["distance"].get<double>());
  EXPECT_GT(j["triangles"].get<int>(), 100);
  EXPECT_TRUE(fs::exists(dir.file("m.obj")));
  const CliRun g = sketchbench("boxes muscle --corners " + cfile + " --group calves", dir);
  ASSERT_EQ(g.status, 0) << g.err;
  const json grouped = json::parse(g.out); // the loop must not run over a member of a temporary (ASan: use after free)
  for (const auto& m : grouped["matches"]) EXPECT_EQ(m["group"], "calves");
  const CliRun bad = sketchbench("boxes muscle --corners " + cfile + " --group wings", dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("wings"), std::string::npos) << bad.err;
}

TEST(Cli, BoxesSculptCutsBreaksAndStretchesAClosedMesh) {
  sb::test::TempDir dir;
  sb::BoxSolution b;
  b.lengths = Eigen::Vector3d(40, 20, 20);
  b.originPx = Eigen::Vector2d(100, 200); // view frame: x in [100, 140], y in [-200, -180]
  sb::writeMesh(sb::boxMesh(b), dir.file("box.obj"));
  json stroke;
  for (int y = 178; y <= 202; y += 2) stroke["points"].push_back({110, y}); // across the front face at x = 110
  const std::string s = dir.write("s.json", stroke.dump());
  const CliRun cut = sketchbench("boxes sculpt --mesh " + dir.file("box.obj") + " --op cut --stroke " + s + " --out " + dir.file("c.obj"), dir);
  ASSERT_EQ(cut.status, 0) << cut.err;
  const double v = json::parse(cut.out)["volume"].get<double>();
  // The stroke runs down the view (pixels y grow) over the front face: normal -y x z = -x, so the piece kept,
  // opposite the normal, is x > 110: 30 of the 40 px (30 x 20 x 20).
  EXPECT_NEAR(v, 12000, 1e-3);
  const CliRun brk = sketchbench("boxes sculpt --mesh " + dir.file("box.obj") + " --op break --stroke " + s + " --out " + dir.file("b.obj"), dir);
  ASSERT_EQ(brk.status, 0) << brk.err;
  const json bj = json::parse(brk.out);
  EXPECT_NEAR(bj["volume"].get<double>() + bj["volume_2"].get<double>(), 16000, 1e-3);
  EXPECT_TRUE(fs::exists(dir.file("b-2.obj")));
  const CliRun join = sketchbench("boxes sculpt --mesh " + dir.file("b.obj") + " --op join --with " + dir.file("b-2.obj") +
                                      " --out " + dir.file("j.obj"), dir);
  ASSERT_EQ(join.status, 0) << join.err;
  EXPECT_NEAR(json::parse(join.out)["volume"].get<double>(), 16000, 1e-3); // the pieces stitched back into the box
  EXPECT_NE(sketchbench("boxes sculpt --mesh " + dir.file("b.obj") + " --op join --out " + dir.file("x.obj"), dir).status, 0);
  const CliRun st = sketchbench("boxes sculpt --mesh " + dir.file("box.obj") + " --op stretch --factor 2 --stroke " + s + " --out " + dir.file("s.obj"), dir);
  ASSERT_EQ(st.status, 0) << st.err;
  EXPECT_NEAR(json::parse(st.out)["volume"].get<double>(), 32000, 1e-3);
  json away;
  away["points"] = {{0, 0}, {5, 5}};
  const CliRun miss = sketchbench("boxes sculpt --mesh " + dir.file("box.obj") + " --op cut --stroke " + dir.write("m.json", away.dump()) +
                                      " --out " + dir.file("x.obj"), dir);
  EXPECT_NE(miss.status, 0);
  EXPECT_NE(miss.err.find("does not cross"), std::string::npos) << miss.err;
}

TEST(Cli, BoxesProjectWorkflowConnectsPosesRefinesAndSculpts) {
  sb::test::TempDir dir;
  sb::Project p;
  const auto add = [&](Eigen::Vector3d lengths, Eigen::Vector2d origin, double depth) {
    sb::ProjectBox b;
    b.lengths = lengths;
    b.origin = origin;
    b.depth = depth;
    p.boxes.push_back(b);
  };
  add({40, 80, 30}, {200, -300}, 0);  // torso: x 200..240, y 300..380
  add({60, 14, 14}, {240, -350}, -30); // upper arm, touching it, at another depth
  add({50, 12, 12}, {300, -350}, 0);   // forearm
  sb::saveProject(p, dir.file("p.sbproj"));
  const CliRun con = sketchbench("boxes connect --project " + dir.file("p.sbproj") + " --out " + dir.file("c.sbproj"), dir);
  ASSERT_EQ(con.status, 0) << con.err;
  EXPECT_EQ(json::parse(con.out)["parents"], json::parse("[-1, 0, 1]"));
  const sb::Project c = sb::loadProject(dir.file("c.sbproj"));
  EXPECT_NEAR(c.boxes[1].depth + 7.0, 15.0, 1e-9); // centred on the torso's depth
  // Pose: a stroke from the upper arm out and up; the chain is arm -> forearm, the torso stays.
  const std::string s = dir.write("s.json", R"({"points": [[242, -356], [290, -330], [340, -300]]})");
  const CliRun pose = sketchbench("boxes pose --project " + dir.file("c.sbproj") + " --stroke " + s + " --out " + dir.file("posed.sbproj"), dir);
  ASSERT_EQ(pose.status, 0) << pose.err;
  EXPECT_EQ(json::parse(pose.out)["chain"], json::parse("[1, 2]"));
  const sb::Project posed = sb::loadProject(dir.file("posed.sbproj"));
  EXPECT_TRUE(posed.boxes[0].rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_FALSE(posed.boxes[2].rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-3));
  // A muscle for the upper arm, fitted by cage deformation and stored in the project.
  const CliRun mus = sketchbench("boxes muscle --project " + dir.file("c.sbproj") + " --target 1 --project-out " + dir.file("m.sbproj"), dir);
  ASSERT_EQ(mus.status, 0) << mus.err;
  const sb::Project m = sb::loadProject(dir.file("m.sbproj"));
  EXPECT_EQ(m.boxes[1].muscle, json::parse(mus.out)["muscle"].get<std::string>());
  EXPECT_GT(m.boxes[1].shape.faceCount(), 100);
  // Bend the upper arm box with a stroke with one corner: the volume stays (a prism on its axis).
  const std::string bend = dir.write("bend.json", R"({"points": [[245, -357], [270, -357], [300, -330]]})");
  const CliRun bent = sketchbench("boxes sculpt --project " + dir.file("c.sbproj") + " --target 1 --op bend --stroke " + bend + " --out " +
                                      dir.file("b.sbproj"), dir);
  ASSERT_EQ(bent.status, 0) << bent.err;
  const json bj = json::parse(bent.out);
  EXPECT_NEAR(bj["volume_after"].get<double>(), bj["volume_before"].get<double>(), 1e-6 * 11760);
  // Join the arm into the torso: one part fewer, the volumes add (they only touch).
  const CliRun join = sketchbench("boxes sculpt --project " + dir.file("c.sbproj") + " --target 0 --op join --with 1 --out " + dir.file("j.sbproj"), dir);
  ASSERT_EQ(join.status, 0) << join.err;
  EXPECT_EQ(json::parse(join.out)["boxes"].get<int>(), 2);
  EXPECT_NEAR(json::parse(join.out)["volume_after"].get<double>(), 96000 + 11760, 1e-6);
  // Extrude the forearm's end face (x = 350, seen edge-on) 31 px to the right: 12 x 12 x 31 more.
  const std::string out = dir.write("out.json", R"({"points": [[349, -356], [380, -356]]})");
  const CliRun ex = sketchbench("boxes sculpt --project " + dir.file("c.sbproj") + " --target 2 --op extrude --stroke " + out + " --out " +
                                    dir.file("e.sbproj"), dir);
  ASSERT_EQ(ex.status, 0) << ex.err;
  EXPECT_NEAR(json::parse(ex.out)["volume_after"].get<double>(), 7200 + 12 * 12 * 31, 1e-3);
  // In the side view the torso's +x face looks at the viewer: a stroke from its middle leaves no face outwards.
  const std::string side = dir.write("side.json", R"({"points": [[-15, -340], [-15, -300]]})");
  const CliRun exSide = sketchbench("boxes sculpt --project " + dir.file("c.sbproj") + " --target 0 --op extrude --view side --stroke " + side +
                                        " --out " + dir.file("x.sbproj"), dir);
  EXPECT_NE(exSide.status, 0);
  EXPECT_NE(exSide.err.find("outwards"), std::string::npos) << exSide.err;
  // Align the arm to a spline drawn in the side view.
  const CliRun al = sketchbench("boxes align --project " + dir.file("c.sbproj") + " --parts 1,2 --view side --stroke " + s + " --out " +
                                    dir.file("a.sbproj"), dir);
  ASSERT_EQ(al.status, 0) << al.err;
  // Refusals: a box that is not there, a join without --with.
  const CliRun bad = sketchbench("boxes sculpt --project " + dir.file("c.sbproj") + " --target 7 --op bend --stroke " + bend + " --out " +
                                     dir.file("x.sbproj"), dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("not a part"), std::string::npos) << bad.err;
  EXPECT_NE(sketchbench("boxes sculpt --project " + dir.file("c.sbproj") + " --target 0 --op join --out " + dir.file("x.sbproj"), dir).status, 0);
  EXPECT_FALSE(fs::exists(dir.file("x.sbproj")));
}

TEST(Cli, BoxesMuscleCanUseTheMakeHumanFittedDatabase) {
  const auto root = sb::datasetsRoot();
  const std::string mh = root ? *root + "/makehuman-hm08" : "";
  if (mh.empty() || !fs::exists(mh + "/base/hm08/base.obj")) GTEST_SKIP() << "MakeHuman hm08 data absent (../shared/datasets)";
  sb::test::TempDir dir;
  const std::string c = dir.write("c.json", R"({"corners": {"F": [200, 300], "G": [290, 330], "E": [190, 220], "B": [150, 320]}})");
  const CliRun r = sketchbench("boxes muscle --corners " + c + " --top 3 --makehuman " + mh + " --out " + dir.file("m.obj"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["database"].get<std::string>().rfind("makehuman:", 0), 0u);
  EXPECT_EQ(j["matches"].size(), 3u);
  EXPECT_TRUE(fs::exists(dir.file("m.obj")));
  const CliRun bad = sketchbench("boxes muscle --corners " + c + " --makehuman " + dir.file("nowhere"), dir);
  EXPECT_NE(bad.status, 0);
}

TEST(Cli, ScenarioRunReplaysTheBoxyFigureIntoFilesAndRenders) {
  sb::test::TempDir dir;
  const CliRun list = sketchbench("scenario list", dir);
  ASSERT_EQ(list.status, 0) << list.err;
  const json l = json::parse(list.out);
  std::vector<std::string> names, systems;
  for (const auto& row : l["scenarios"]) names.push_back(row["name"]), systems.push_back(row["system"]);
  EXPECT_EQ(names, (std::vector<std::string>{"bodybuilder", "boxy-figure", "chunky-man", "female-figure", "long-limbs", "strongman"})); // sorted by name
  EXPECT_EQ(systems, (std::vector<std::string>{"hybrid", "boxes", "template", "hybrid", "template", "template"}));
  const CliRun r = sketchbench("scenario run boxy-figure --out " + dir.file("out"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["parts"], 16);
  EXPECT_EQ(j["roots"], 1);
  EXPECT_EQ(j["closed_parts"], 16);
  EXPECT_EQ(j["muscles"], 5);
  EXPECT_GT(j["user_actions"].get<int>(), 100);
  EXPECT_EQ(j["steps"].size(), j["steps_run"].get<std::size_t>());
  for (const char* f : {"character.obj", "character.gltf", "front.png", "side.png", "scenario.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.file("out/" + std::string(f)))) << f;
  // The character's triangles come back from the OBJ.
  const sb::TriMesh m = sb::readMesh(dir.file("out/character.obj"));
  EXPECT_EQ(m.faceCount(), j["triangles"].get<int>());
  // The first steps only; an unknown scenario names the shipped ones.
  const CliRun part = sketchbench("scenario run boxy-figure --steps 3 --no-renders --out " + dir.file("three"), dir);
  ASSERT_EQ(part.status, 0) << part.err;
  EXPECT_EQ(json::parse(part.out)["parts"], 3);
  // The sixteen drawn boxes, joined by their meeting faces, union into one solid; the refined muscles then open joints.
  const CliRun boxes = sketchbench("scenario run boxy-figure --steps 16 --no-renders --out " + dir.file("sixteen"), dir);
  ASSERT_EQ(boxes.status, 0) << boxes.err;
  EXPECT_TRUE(json::parse(boxes.out)["unioned"].get<bool>());
  EXPECT_EQ(json::parse(boxes.out)["union_components"], 1);
  EXPECT_GT(j["union_components"].get<int>(), 1);
  const CliRun none = sketchbench("scenario run no-such --out " + dir.file("x"), dir);
  EXPECT_NE(none.status, 0);
  EXPECT_NE(none.err.find("boxy-figure"), std::string::npos) << none.err;
}
