// End-to-end tests of sketchbench model (workbench/cli/commands/model.cpp): real processes, real files.
#include "tests/cli/cli_test_util.h"

#include <algorithm>

TEST(Cli, ModelFromTheSampleSketchFollowsItAndReplaysAsASession) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const std::string sketch = std::string(SB_SOURCE_DIR) + "/datasets/default/sample_sketch.json";
  const std::string out = dir.file("model.obj"), session = dir.file("session.json");
  const CliRun r = sketchbench("model --sketch " + sketch + " --template " + cgal("man.off") + " --method arap --out " + out +
                                   " --session-out " + session,
                               dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json m = json::parse(r.out);
  // The skeleton step poses and thickens the slim, wide-legged man towards the chunky sketch; the
  // final deformation brings the outline closer still.
  // (The man's curve skeleton differs from one fresh build of the rig cache to the next: CGAL's flow is not
  // deterministic, rig_cache.h. Seen over rebuilt rigs: IoU 0.44 placed, 0.55-0.64 after the skeleton step.)
  EXPECT_GT(m["iou_skeleton"].get<double>(), m["iou_placed"].get<double>() + 0.05) << r.out;
  // The silhouette warp widens the trunk and hips onto the drawn outline, with
  // their depth (seen: IoU 0.63 -> 0.84 on the cached rig).
  EXPECT_GT(m["warp_pairs"].get<int>(), 100) << r.out;
  EXPECT_GT(m["iou_warp"].get<double>(), m["iou_skeleton"].get<double>() + 0.1) << r.out;
  EXPECT_GT(m["iou_final"].get<double>(), 0.8) << r.out;
  EXPECT_LT(m["fit_mean_px"].get<double>(), m["fit_placed_mean_px"].get<double>()) << r.out;
  // The sample's long arms: the skeleton step lengthens the man's (seen: 1.31-1.34) so they hang to the
  // drawn hands; with the arms' reach and the legs turned about their hips the fit is 5.3 px and 12 faces
  // stay turned over (on 2026-12-18, before both: 9.9 px and 98).
  double longest = 0;
  for (const auto& l : m["limbs"]) longest = std::max(longest, l["length_factor"].get<double>());
  EXPECT_GT(longest, 1.15) << r.out;
  EXPECT_LT(m["fit_mean_px"].get<double>(), 10.0) << r.out;
  EXPECT_LT(m["flipped_faces"].get<int>(), 60) << r.out;
  EXPECT_GE(m["iou_final"].get<double>(), m["iou_skeleton"].get<double>() - 0.03) << r.out;
  EXPECT_GE(m["curves"].get<int>(), 1);
  EXPECT_GE(m["joint_pairs"].size(), 4u);
  EXPECT_EQ(m["skeleton"], "applied");
  // `sketchbench deform` replays the saved session into the same model.
  const std::string replay = dir.file("replay.obj");
  const CliRun d = sketchbench("deform --session " + session + " --template " + cgal("man.off") + " --method arap --out " + replay, dir);
  ASSERT_EQ(d.status, 0) << d.err;
  const sb::TriMesh a = sb::readMesh(out), b = sb::readMesh(replay);
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  EXPECT_LT((a.V - b.V).rowwise().norm().maxCoeff(), 1e-4 * sb::boundingBox(a).diagonal());
}

// The skeleton step's fold relaxation is a parameter of the model (the
// schema's FoldRelaxRounds) and travels in the session: the session written
// without it replays, without it, into the same model.
TEST(Cli, ModelKeepsItsFoldRelaxationInTheSessionItWrites) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const std::string sketch = std::string(SB_SOURCE_DIR) + "/datasets/default/sample_sketch.json";
  const std::string out = dir.file("model.obj"), session = dir.file("session.json");
  const CliRun r = sketchbench("model --sketch " + sketch + " --template " + cgal("man.off") + " --method lme --fold-relax-rounds 0 --out " + out +
                                   " --session-out " + session,
                               dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json s = json::parse(sb::readFile(session));
  ASSERT_TRUE(s.contains("fold_relax"));
  EXPECT_EQ(s["fold_relax"]["rounds"], 0);
  // (Measured 2026-12-25 on the cached rig: 18 faces turned over without the relaxation, 14 with it; not
  // asserted, as the man's curve skeleton differs from one fresh build of the rig cache to the next.)
  const std::string replay = dir.file("replay.obj");
  const CliRun d = sketchbench("deform --session " + session + " --template " + cgal("man.off") + " --method lme --out " + replay, dir);
  ASSERT_EQ(d.status, 0) << d.err;
  const sb::TriMesh a = sb::readMesh(out), b = sb::readMesh(replay);
  ASSERT_EQ(a.vertexCount(), b.vertexCount());
  EXPECT_LT((a.V - b.V).rowwise().norm().maxCoeff(), 1e-4 * sb::boundingBox(a).diagonal());
}

TEST(Cli, ModelFromASetSketchOfAnotherBodyGivesAFoldFreeCharacterOnItsOutline) {
  // A sketch of the set (datasets/sketch_set): a thin male MakeHuman body in
  // an A pose, arms raised and legs apart against the template's rest pose,
  // drawn in six wobbly strokes with gaps; the template is the average male.
  const std::string mh = std::string(SB_SOURCE_DIR) + "/../shared/datasets/makehuman-hm08";
  if (!fs::exists(mh)) GTEST_SKIP() << "MakeHuman hm08 data absent (../shared/datasets/makehuman-hm08)";
  sb::test::TempDir dir;
  const std::string sketch = std::string(SB_SOURCE_DIR) + "/datasets/sketch_set/mh5-male-minmuscle-minweight-A.json";
  const CliRun r = sketchbench("model --sketch " + sketch + " --template makehuman:male-averagemuscle-averageweight-rest@12000 --method lme --out " +
                                   dir.file("m.obj"),
                               dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json m = json::parse(r.out);
  // The skeleton step turns the arms and the legs (a segment already as drawn is left).
  EXPECT_GE(m["joint_pairs"].size(), 4u) << r.out;
  EXPECT_GT(m["iou_skeleton"].get<double>(), m["iou_placed"].get<double>() + 0.2) << r.out;
  // The model lies on the sketch and no face is turned over (the fold release takes the outline
  // of the fingers out of the matching where they folded).
  EXPECT_GT(m["iou_final"].get<double>(), 0.9) << r.out;
  EXPECT_LT(m["fit_mean_px"].get<double>(), 2.0) << r.out;
  EXPECT_EQ(m["flipped_faces"].get<int>(), 0) << r.out;
  EXPECT_TRUE(m["success"].get<bool>()) << r.out;
}

TEST(Cli, ModelRefusesSketchesThatEncloseNothingNamingTheStage) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  sb::Sketch one;
  sb::Stroke s;
  for (int i = 0; i < 50; ++i) s.points.push_back({Eigen::Vector2d(100 + 10 * i, 200 + 8 * i), 0.01 * i, 1.0});
  one.strokes = {s};
  sb::atomicWriteFile(dir.file("line.json"), sb::sketchToString(one));
  const CliRun r = sketchbench("model --sketch " + dir.file("line.json") + " --template " + cgal("man.off") + " --out " + dir.file("m.obj"), dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("model from sketch: sketch region"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("m.obj")));
}

TEST(Cli, ScenarioRunModelsTheChunkyManFromTheSampleSketch) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("scenario run chunky-man --out " + dir.file("out"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["system"], "template");
  EXPECT_EQ(j["user_actions"], 3); // two strokes and Model from sketch
  EXPECT_GT(j["sketch_overlap"].get<double>(), 0.8) << r.out;
  EXPECT_LT(j["fit_mean_px"].get<double>(), 10.0) << r.out;
  EXPECT_LT(j["flipped_faces"].get<int>(), 60) << r.out;
  // The model is the man's mesh, vertex for vertex; the front render shows a figure taller than wide (z up).
  const sb::TriMesh m = sb::readMesh(dir.file("out/character.obj"));
  EXPECT_EQ(m.vertexCount(), sb::readMesh(cgal("man.off")).vertexCount());
  const cv::Mat front = sb::readImage(dir.file("out/front.png"), sb::ImageReadMode::Gray8);
  std::vector<cv::Point> ink;
  cv::findNonZero(front < 200, ink);
  ASSERT_FALSE(ink.empty());
  const cv::Rect box = cv::boundingRect(ink);
  EXPECT_GT(box.height, 1.5 * box.width) << box;
}
