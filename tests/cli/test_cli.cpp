// End-to-end tests of the sketchbench command: real processes, real files.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sys/wait.h>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/project.h"
#include "algorithms/core/session.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "datasets/dataset_paths.h"
#include "datasets/model_collection.h"
#include "datasets/makehuman.h"
#include "workbench/filters/image_io.h"
#include "workbench/filters/mesh_io.h"
#include "workbench/filters/mesh_io.h"
#include "algorithms/core/mesh_validation.h"
#include "tests/test_util.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct CliRun {
  int status = -1;
  std::string out, err;
};

// Runs sketchbench with `args` (a fixed, test-controlled string), capturing stdout and stderr.
CliRun sketchbench(const std::string& args, const sb::test::TempDir& dir) {
  const std::string errFile = dir.file("stderr.txt");
  const std::string cmd = std::string(SB_CLI) + " " + args + " 2>" + errFile;
  CliRun r;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe.get())) > 0) r.out.append(buf.data(), n);
  const int st = pclose(pipe.release());
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.err = sb::readFile(errFile);
  return r;
}

std::string cgal(const std::string& name) { return std::string(SB_SOURCE_DIR) + "/datasets/cache/cgal/" + name; }

#define SB_REQUIRE_CGAL() \
  if (!fs::exists(cgal("man.off"))) GTEST_SKIP() << "CGAL demo meshes absent: run ./run setup"

} // namespace

TEST(Cli, HelpListsTheSubcommands) {
  sb::test::TempDir dir;
  const CliRun r = sketchbench("--help", dir);
  EXPECT_EQ(r.status, 0);
  for (const char* sub : {"gui", "info", "convert", "render", "report", "bench"})
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
  EXPECT_EQ(sketchbench("render --help", dir).status, 0);
}

TEST(Cli, InfoOnTheCgalMan) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("info " + cgal("man.off"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["vertices"], 17495);
  EXPECT_EQ(j["triangles"], 34986);
  EXPECT_EQ(j["manifold"], true);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["components"], 1);
  EXPECT_NEAR(j["bounding_box"]["max"][2].get<double>(), 0.5, 1e-6);
}

TEST(Cli, InfoReportsTheOpenMannequin) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("info " + cgal("mannequin-devil.off"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["boundary_edges"], 64); // PLATFORM.md, Data facts
  EXPECT_EQ(j["closed"], false);
  EXPECT_GE(j["boundary_loops"].get<int>(), 1);
}

TEST(Cli, ConvertWithCleanMergesASoup) {
  sb::test::TempDir dir;
  const std::string in = dir.write("soup.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 4 5 6\n");
  const CliRun r = sketchbench("convert " + in + " " + dir.file("out.ply") + " --clean", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["vertices"], 4);
  EXPECT_EQ(j["changes"].size(), 1u);
  const CliRun info = sketchbench("info " + dir.file("out.ply"), dir);
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(json::parse(info.out)["boundary_loops"], 1);
}

// --loop N: a closed tetrahedron (4 faces, 4 vertices) after two Loop steps has
// 4 * 4^2 = 64 faces and V = E - F + 2 = 96 - 64 + 2 = 34 vertices, still closed.
TEST(Cli, ConvertLoopSubdivides) {
  sb::test::TempDir dir;
  const std::string in = dir.write("tetra.off", "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const CliRun r = sketchbench("convert " + in + " " + dir.file("fine.obj") + " --loop 2", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["triangles"], 64);
  EXPECT_EQ(j["vertices"], 34);
  EXPECT_EQ(j["loop_steps"], 2);
  const CliRun info = sketchbench("info " + dir.file("fine.obj"), dir);
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_EQ(json::parse(info.out)["closed"], true);
  EXPECT_NE(sketchbench("convert " + in + " " + dir.file("x.obj") + " --loop 9", dir).status, 0); // beyond 6: refused
}

TEST(Cli, ErrorsAreOneLineOnStderrWithNonZeroExit) {
  sb::test::TempDir dir;
  const CliRun missing = sketchbench("info " + dir.file("missing.obj"), dir);
  EXPECT_NE(missing.status, 0);
  EXPECT_TRUE(missing.out.empty());
  EXPECT_NE(missing.err.find("sketchbench: error: file not found"), std::string::npos) << missing.err;
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1);
  const CliRun broken = sketchbench("info " + dir.write("b.off", "OFF\n3 1 0\n0 0 0\n"), dir);
  EXPECT_NE(broken.status, 0);
  EXPECT_NE(broken.err.find("b.off"), std::string::npos);
  const CliRun usage = sketchbench("render", dir);
  EXPECT_NE(usage.status, 0);
  const CliRun badView = sketchbench("render " + dir.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n") +
                                      " --view 10 --out " + dir.file("x.png"),
                                  dir);
  EXPECT_NE(badView.status, 0);
}

TEST(Cli, RenderWritesAPngOfTheRequestedSize) {
  SB_REQUIRE_DISPLAY();
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("render " + cgal("man.off") + " --view 0,-90 --size 200 --style lines --out " + dir.file("m.png"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string png = sb::readFile(dir.file("m.png"));
  ASSERT_GT(png.size(), 100u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(json::parse(r.out)["size"], 200);
}

TEST(Cli, RenderWithoutDisplaySaysHowToRunIt) {
  // The display is checked before the mesh is read, so no files are needed.
  const std::string cmd = std::string("env -u DISPLAY ") + SB_CLI + " render x.obj --out y.png 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof(buf), pipe.get())) out += buf;
  EXPECT_NE(out.find("xvfb-run"), std::string::npos) << out;
  EXPECT_NE(pclose(pipe.release()), 0);
}

TEST(Cli, QuickReportWritesHtmlJsonAndCharts) {
  SB_REQUIRE_DISPLAY();
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("report --quick --out " + dir.file("rep"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"index.html", "report.md", "results.json", "mesh_io_read.png", "mesh_io_write.png",
                        "mesh_io_throughput.csv", "environment_machine.csv"})
    EXPECT_TRUE(fs::exists(dir.file(std::string("rep/") + f))) << f;
  const json j = json::parse(sb::readFile(dir.file("rep/results.json")));
  const json& t = j["sections"]["mesh_io"]["tables"]["throughput"];
  EXPECT_EQ(t["columns"]["mb_per_s"], "MB/s");
  EXPECT_EQ(t["rows"].size(), 2u * 5u * 2u); // 2 meshes x 5 formats x read/write
  for (const auto& row : t["rows"]) EXPECT_GT(row["mb_per_s"].get<double>(), 0.0);
  EXPECT_FALSE(j["sections"]["environment"]["tables"]["machine"]["rows"].empty());
  EXPECT_EQ(j["sections"]["mesh_io"]["charts"].size(), 2u);
  // The hybrid modeller's section: its tables, 4 sweep charts and the preview grid.
  EXPECT_TRUE(j["sections"]["sfs"]["tables"].contains("sweep_light"));
  EXPECT_EQ(j["sections"]["sfs"]["charts"].size(), 5u);
  EXPECT_TRUE(fs::exists(dir.file("rep/sfs_previews.png")));
  // Sketch retrieval (issue 24): the CGAL set's sketch-query table (the research sets join in full runs).
  EXPECT_EQ(j["sections"]["sketch_retrieval"]["tables"]["sketch_queries_cgal"]["rows"].size(), 24u);
  // Modelling from a sketch (issue 19): two CGAL sketches x three methods, the summary per method, the gallery.
  const json& ms = j["sections"]["modelling"]["tables"];
  EXPECT_EQ(ms["sketches"]["rows"].size(), 6u);
  EXPECT_EQ(ms["summary"]["rows"].size(), 3u);
  for (const auto& row : ms["sketches"]["rows"]) {
    if (row["error"].is_null()) {
      EXPECT_GT(row["iou_final"].get<double>(), 0.0) << row;
    }
  }
  EXPECT_TRUE(fs::exists(dir.file("rep/modelling_stages.png")));
  // Reliability: no SIGKILL during a save tore the project.
  const json& k = j["sections"]["reliability"]["tables"]["kill_during_save"]["rows"][0];
  EXPECT_EQ(k["failures"].get<long long>(), 0);
  EXPECT_EQ(k["intact"].get<long long>(), k["trials"].get<long long>());
}

TEST(Cli, BenchIoOnAResearchDatasetOrAClearError) {
  sb::test::TempDir dir;
  const CliRun bad = sketchbench("bench io --dataset nope", dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("unknown data set 'nope'"), std::string::npos) << bad.err;
  const std::string psb = std::string(SB_SOURCE_DIR) + "/../shared/datasets/psb-dev";
  if (!fs::exists(psb)) GTEST_SKIP() << "PSB subset absent (../shared/datasets/psb-dev)";
  const CliRun r = sketchbench("bench io --dataset psb:" + psb, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const json& rows = j["tables"]["throughput"]["rows"];
  EXPECT_EQ(rows.size(), 6u * 5u * 2u); // 6 meshes x 5 formats x read/write
  EXPECT_NE(rows[0]["mesh"].get<std::string>().find(".obj"), std::string::npos);
}

TEST(Cli, ContoursOfTheManAsJsonAndPng) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("contours cgal:man.off --view 0,-90 --out " + dir.file("c.json"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(sb::readFile(dir.file("c.json")));
  ASSERT_GT(j["curves"].size(), 5u);
  EXPECT_GT(j["band_vertices"].get<int>(), 1000);
  for (const auto& c : j["curves"]) EXPECT_EQ(c["points"].size(), c["pixels"].size());
  const CliRun png = sketchbench("contours cgal:man.off --view 0,-90 --size 256 --out " + dir.file("c.png"), dir);
  ASSERT_EQ(png.status, 0) << png.err;
  EXPECT_EQ(sb::readFile(dir.file("c.png")).substr(1, 3), "PNG");
  EXPECT_NE(sketchbench("contours cgal:man.off --out " + dir.file("c.txt"), dir).status, 0);
  const CliRun sug = sketchbench("contours cgal:man.off --view 0,-90 --suggestive --out " + dir.file("s.json"), dir);
  ASSERT_EQ(sug.status, 0) << sug.err;
  EXPECT_GT(json::parse(sb::readFile(dir.file("s.json")))["suggestive"].size(), 10u);
}

TEST(Cli, DeformEveryShippedSessionWithEveryMethodIsPlausible) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  int sessions = 0;
  for (const auto& e : fs::directory_iterator(std::string(SB_SOURCE_DIR) + "/datasets/sessions")) {
    if (e.path().extension() != ".json") continue;
    ++sessions;
    for (const char* method : {"mvc", "lme", "arap"}) {
      const std::string out = dir.file(e.path().stem().string() + "_" + method + ".obj");
      const CliRun r = sketchbench("deform --session " + e.path().string() + " --method " + method + " --out " + out, dir);
      ASSERT_EQ(r.status, 0) << e.path() << " " << method << ": " << r.err;
      const json m = json::parse(r.out);
      // A result that looks right (issue "Deformations that look right"): a sub-pixel fit, no face turned
      // over, nothing far from the handles moved.
      EXPECT_LT(m["fit_mean_px"].get<double>(), 1.0) << e.path() << " " << method;
      EXPECT_EQ(m["flipped_faces"].get<int>(), 0) << e.path() << " " << method;
      EXPECT_EQ(m["far_moved"].get<int>(), 0) << e.path() << " " << method;
      EXPECT_GT(m["far_vertices"].get<int>(), 0) << e.path() << " " << method;
      EXPECT_TRUE(m["plausible"].get<bool>()) << e.path() << " " << method;
      EXPECT_GT(m["handles"].get<int>(), 10);
      EXPECT_TRUE(fs::exists(out));
    }
  }
  EXPECT_GE(sessions, 3);
}

TEST(Cli, SessionSynthThenDeformAndBadSessions) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun s = sketchbench("session synth --template cgal:homer.off --view 0,0 --out " + dir.file("s.json"), dir);
  ASSERT_EQ(s.status, 0) << s.err;
  const CliRun d = sketchbench("deform --session " + dir.file("s.json") + " --method lme --out " + dir.file("d.ply") +
                                   " --metrics " + dir.file("m.json"),
                               dir);
  ASSERT_EQ(d.status, 0) << d.err;
  const json m = json::parse(sb::readFile(dir.file("m.json")));
  EXPECT_GT(m["setup_ms"].get<double>(), 0.0);
  EXPECT_EQ(m["skeleton"], "not applied (no joint pairs)");
  const CliRun bad = sketchbench("deform --session " + dir.write("b.json", "{\"format\":\"sketchbench-session\",\"version\":1}") +
                                     " --template cgal:homer.off --out " + dir.file("x.obj"),
                                 dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("b.json"), std::string::npos) << bad.err;
  EXPECT_NE(sketchbench("deform --session " + dir.file("s.json") + " --method xyz --out " + dir.file("x.obj"), dir).status, 0);
}

TEST(Cli, MakeHumanTemplatesAreGeneratedAndDeformable) {
  const std::string mh = std::string(SB_SOURCE_DIR) + "/../shared/datasets/makehuman-hm08";
  if (!fs::exists(mh)) GTEST_SKIP() << "MakeHuman hm08 data absent (../shared/datasets/makehuman-hm08)";
  sb::test::TempDir dir;
  const CliRun r = sketchbench("templates --quick --dataset makehuman:" + mh + " --out " + dir.file("mh"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json list = json::parse(sb::readFile(dir.file("mh/templates.json")))["templates"];
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0]["triangles"], 26756);
  const std::string obj = list[1]["file"].get<std::string>();
  ASSERT_EQ(sketchbench("session synth --template " + obj + " --view 0,0 --out " + dir.file("s.json"), dir).status, 0);
  const CliRun d = sketchbench("deform --session " + dir.file("s.json") + " --method mvc --out " + dir.file("d.obj"), dir);
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_LT(json::parse(d.out)["fit_mean_px"].get<double>(), 2.0);

  // The skeleton step: pair the left forearm's tail with a sketch joint a little below it.
  const sb::HumanTemplate h = sb::makeHumanTemplate(sb::loadMakeHuman(mh), sb::parseHumanVariant("male-maxmuscle-averageweight-T"));
  sb::Session s = sb::loadSession(dir.file("s.json"));
  Eigen::Vector3d tail = Eigen::Vector3d::Zero();
  for (const auto& b : h.bones)
    if (b.name == "lowerarm01.L") tail = b.tail;
  s.sketch.joints.push_back({"hand", s.camera.project(tail) + Eigen::Vector2d(0, 25)});
  s.jointPairs.push_back({"lowerarm01.L:tail", "hand"});
  sb::saveSession(s, dir.file("sj.json"));
  const CliRun k = sketchbench("deform --session " + dir.file("sj.json") + " --template makehuman:male-maxmuscle-averageweight-T"
                               " --method lme --out " + dir.file("k.obj"), dir);
  ASSERT_EQ(k.status, 0) << k.err;
  const json km = json::parse(k.out);
  EXPECT_EQ(km["skeleton"].get<std::string>().rfind("applied", 0), 0u) << km["skeleton"];
  EXPECT_GT(km["skeleton_ms"].get<double>(), 0.0);
  // The OBJ has no rig: the curve skeleton is tried and refused with the reason (the body mesh is open), or
  // the MakeHuman joint name is unknown to it.
  const CliRun norig = sketchbench("deform --session " + dir.file("sj.json") + " --template " + obj + " --out " + dir.file("n.obj"), dir);
  EXPECT_NE(norig.status, 0);
  EXPECT_NE(norig.err.find("skeleton"), std::string::npos) << norig.err;
}

TEST(Cli, AutomaticJointPairsOnACurveSkeleton) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  // The man's whole front contour as the sketch: it encloses a region, so the sketch has a skeleton.
  ASSERT_EQ(sketchbench("session synth --template cgal:man.off --view 0,-90 --longest-chain --fraction 1 --amplitude 0 --out " + dir.file("s.json"), dir).status, 0);
  const CliRun d = sketchbench("deform --session " + dir.file("s.json") + " --joints auto --method lme --out " + dir.file("d.obj"), dir);
  ASSERT_EQ(d.status, 0) << d.err;
  const json m = json::parse(d.out);
  EXPECT_NE(m["skeleton"].get<std::string>().find("curve-skeleton bones"), std::string::npos) << m["skeleton"];
  EXPECT_GE(m["joint_pairs"].size(), 3u) << m["joint_pairs"];
  for (const auto& jp : m["joint_pairs"]) EXPECT_EQ(jp["sketch"].get<std::string>()[0], 's');
  // A sketch without an enclosed region has no skeleton to pair: the reason is given.
  const std::string part = std::string(SB_SOURCE_DIR) + "/datasets/sessions/man_front_legs.json";
  const CliRun bad = sketchbench("deform --session " + part + " --joints auto --out " + dir.file("x.obj"), dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("enclose no region"), std::string::npos) << bad.err;
}

TEST(Cli, SkeletonOfTheSampleSketch) {
  sb::test::TempDir dir;
  const std::string sketch = std::string(SB_SOURCE_DIR) + "/datasets/default/sample_sketch.json";
  const CliRun r = sketchbench("skeleton " + sketch + " --out " + dir.file("k.json"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(sb::readFile(dir.file("k.json")));
  int ends = 0;
  for (const auto& jt : j["joints"]) ends += jt["degree"] == 1 ? 1 : 0;
  EXPECT_GE(ends, 4) << "head, hands and feet are skeleton ends";
  ASSERT_EQ(sketchbench("skeleton " + sketch + " --out " + dir.file("k.png"), dir).status, 0);
  const CliRun bad = sketchbench("skeleton " + dir.write("s.json", R"({"format":"sketchbench-sketch","version":1,"strokes":[]})") +
                                     " --out " + dir.file("x.json"), dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("no strokes"), std::string::npos) << bad.err;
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

TEST(Cli, BenchBoxesReportsAccuracyAgainstNoise) {
  sb::test::TempDir dir;
  const CliRun r = sketchbench("bench boxes --quick", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json t = json::parse(r.out)["tables"]["inference"]["rows"];
  ASSERT_EQ(t.size(), 10u); // 5 noise levels x 2 methods
  for (const auto& row : t) {
    if (row["noise_px"].get<double>() == 0.0) {
      EXPECT_EQ(row["success_rate"].get<double>(), 1.0);
      EXPECT_LT(row["rot_err_deg_median"].get<double>(), 1e-6); // exact without noise
    }
  }
  // More noise, larger error (closed form).
  EXPECT_GT(t[8]["rot_err_deg_median"].get<double>(), t[2]["rot_err_deg_median"].get<double>());
}

// bench sfs: the tables the report needs, with the columns EVALUATION.md names;
// checks of content that follow from the methods (not timings).
TEST(Cli, BenchSfsWritesTheMethodAndSweepTables) {
  sb::test::TempDir dir;
  const CliRun r = sketchbench("bench sfs --quick", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json tables = json::parse(r.out)["tables"];
  for (const char* name : {"methods", "sweep_mu", "sweep_iterations", "sweep_omega", "sweep_light", "speed"})
    ASSERT_TRUE(tables.contains(name)) << name;
  for (const char* col : {"surface", "method", "iterations", "mu", "omega", "depth_err_mean", "depth_err_std", "grad_err",
                          "normal_err_deg", "ms"})
    EXPECT_TRUE(tables["methods"]["columns"].contains(col)) << col;
  EXPECT_GE(tables["methods"]["rows"].size(), 8u); // sphere and vase (and the head where CGAL's meshes are), 4 runs each
  // Larger steps lower the image energy more (the energy ratio falls along the mu sweep).
  const json mu = tables["sweep_mu"]["rows"];
  ASSERT_EQ(mu.size(), 7u);
  EXPECT_LT(mu.back()["energy_ratio"].get<double>(), mu.front()["energy_ratio"].get<double>());
  // Tsai-Shah cannot move under frontal light: at slant 0 its energy ratio is 1.
  for (const auto& row : tables["sweep_light"]["rows"])
    if (row["method"] == "tsai-shah" && row["slant_deg"].get<double>() == 0.0) {
      EXPECT_NEAR(row["energy_ratio"].get<double>(), 1.0, 1e-12);
    }
  EXPECT_EQ(tables["speed"]["rows"].size(), 5u);
}

// bench retrieval on the first 10 MPEG-7 classes: the summary table's columns,
// a valid PR curve, and measures a working descriptor reaches on well-separated
// classes (measured: Zernike bull's-eye 90.7 %, NN 0.975; bounds 75 % and 0.85).
TEST(Cli, BenchRetrievalScoresDescriptorsOnMpeg7) {
  sb::test::TempDir dir;
  const auto root = sb::datasetsRoot();
  if (!root || !fs::exists(*root + "/mpeg7-ce-shape1")) GTEST_SKIP() << "MPEG-7 absent (../shared/datasets or SKETCHBENCH_DATASETS)";
  const CliRun r = sketchbench("bench retrieval --no-cache --quick --descriptor fd,zernike,css,sift-bof", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json t = json::parse(r.out)["tables"]["summary"];
  for (const char* col : {"dataset", "descriptor", "queries", "nn", "ft", "st", "e", "dcg", "map", "bullseye", "ms_per_query",
                          "ms_per_descriptor"})
    EXPECT_TRUE(t["columns"].contains(col)) << col;
  ASSERT_EQ(t["rows"].size(), 4u);
  for (const auto& row : t["rows"]) {
    EXPECT_EQ(row["queries"].get<int>(), 200);
    // Measured on these 10 classes: fd 83, zernike 90.7, css 85, sift-bof 75 % bull's-eye; NN 0.93-0.99.
    EXPECT_GT(row["bullseye"].get<double>(), 60.0) << row["descriptor"];
    EXPECT_GT(row["nn"].get<double>(), 0.8) << row["descriptor"];
    EXPECT_LE(row["ft"].get<double>(), row["st"].get<double>()); // the second tier holds the first
  }
  EXPECT_EQ(t["rows"][1]["published_bullseye"].get<double>(), 70.22);
  EXPECT_EQ(t["rows"][2]["published_bullseye"].get<double>(), 75.44);
  if (fs::exists(*root + "/kimia99")) { // shape context with matching on Kimia-99: the ranks table
    const CliRun k = sketchbench("bench retrieval --no-cache --dataset kimia99 --descriptor sc,sc+ordered+mirror", dir);
    ASSERT_EQ(k.status, 0) << k.err;
    const json tables = json::parse(k.out)["tables"];
    ASSERT_EQ(tables["kimia99"]["rows"].size(), 2u);
    for (int v = 0; v < 2; ++v) {
      const json row = tables["kimia99"]["rows"][v];
      EXPECT_EQ(row["descriptor"], v == 0 ? "sc" : "sc+ordered+mirror");
      EXPECT_GE(row["rank1"].get<int>(), 90); // of 99 (measured 99 both; Belongie et al. report 97)
      EXPECT_LE(row["rank10"].get<int>(), row["rank1"].get<int>());
    }
    const CliRun unknown = sketchbench("bench retrieval --dataset kimia99 --descriptor sc+bogus", dir);
    EXPECT_NE(unknown.status, 0);
    EXPECT_NE(unknown.err.find("unknown shape-context option 'bogus'"), std::string::npos) << unknown.err;
  }
  if (fs::exists(*root + "/psb-dev")) { // the PSB subset, first 4 classes: 3D descriptors and synthetic sketch queries
    const CliRun p = sketchbench("bench retrieval --no-cache --quick --dataset psb --descriptor d2,lfd,galif,spectrum,esf,vfh", dir);
    ASSERT_EQ(p.status, 0) << p.err;
    const json rows = json::parse(p.out)["tables"]["summary"]["rows"];
    ASSERT_EQ(rows.size(), 6u);
    for (const auto& row : rows) {
      EXPECT_GT(row["queries"].get<int>(), 10);
      EXPECT_GT(row["nn"].get<double>(), 0.25) << row["descriptor"]; // above the 1/4 of chance among 4 classes (measured 0.4-0.9)
    }
    EXPECT_EQ(rows[1]["published_nn"].get<double>(), 0.657);
  }
  const CliRun bad = sketchbench("bench retrieval --quick --descriptor esf", dir); // a 3D descriptor on silhouettes
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("does not apply"), std::string::npos) << bad.err;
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
  EXPECT_TRUE(std::abs(v - 4000) < 1e-3 || std::abs(v - 12000) < 1e-3) << v; // 10 or 30 of the 40 px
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

TEST(Cli, PrimitivesBuildsTheWatertightBaseMeshOfAProject) {
  sb::test::TempDir dir;
  const std::string p = dir.write("p.sbproj", R"({"format": "sketchbench-project", "version": 1, "primitives": [
    {"type": "cylinder", "controls": [[0, 0, 0], [0, 10, 0], [0, 20, 0], [0, 30, 0]], "sections": [[6, 4, 0]], "subdivisions": 2},
    {"type": "ellipsoid", "centre": [0, 37, 0], "size": [4, 5, 4]},
    {"type": "box", "centre": [0.2, -8, 1.1], "size": [5, 8, 6]}]})");
  const CliRun r = sketchbench("primitives --project " + p + " --out " + dir.file("base.obj"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["closed"].get<bool>());
  EXPECT_EQ(j["primitives"].get<int>(), 3);
  EXPECT_TRUE(fs::exists(dir.file("base.obj")));
  const CliRun none = sketchbench("primitives --project " + dir.write("e.sbproj", R"({"format": "sketchbench-project", "version": 1})") +
                                      " --out " + dir.file("x.obj"), dir);
  EXPECT_NE(none.status, 0);
  EXPECT_NE(none.err.find("no primitives"), std::string::npos) << none.err;
  EXPECT_FALSE(fs::exists(dir.file("x.obj")));
}

// sfs --mesh then detail: the relief of a shaded sphere pressed onto CGAL's
// sphere around a vertex; the region is refined and pushed outwards.
TEST(Cli, DetailTransfersAReliefOntoAMesh) {
  sb::test::TempDir dir;
  cv::Mat z, m;
  sb::sphereHeight(24, 8, z, m);
  m.setTo(255);
  sb::writeMesh(sb::reliefMesh(z, m), dir.file("relief.obj"));
  const sb::TriMesh target = sb::ellipsoidMesh(Eigen::Vector3d(1, 1, 1), 24, 48);
  sb::writeMesh(target, dir.file("target.obj"));
  const CliRun r = sketchbench("detail --target " + dir.file("target.obj") + " --relief " + dir.file("relief.obj") +
                                   " --seed 300 --radius 0.6 --out " + dir.file("out.obj"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_GT(j["added_vertices"].get<int>(), 100);
  EXPECT_GT(j["displaced"].get<int>(), 50);
  const sb::TriMesh out = sb::readMesh(dir.file("out.obj"));
  EXPECT_EQ(out.vertexCount(), j["vertices"].get<int>());
  EXPECT_NEAR(out.V.row(300).norm(), 1.0 + j["max_displacement"].get<double>(), 0.05); // the seed rises most, outwards
  EXPECT_GT(j["max_displacement"].get<double>(), 0.2);
  const CliRun bad = sketchbench("detail --target " + dir.file("target.obj") + " --relief " + dir.file("relief.obj") +
                                     " --seed 99999 --radius 0.6 --out " + dir.file("no.obj"), dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("out of range"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir.file("no.obj")));
}

TEST(Cli, SfsTurnsAShadedImageIntoAHeightMapPreviewAndRelief) {
  sb::test::TempDir dir;
  cv::Mat z, m;
  sb::sphereHeight(48, 20, z, m);
  const sb::Reflectance R = sb::Reflectance::fromLight(Eigen::Vector3d(0.3, 0.2, 1.0));
  cv::Mat img8;
  cv::Mat shaded = sb::renderShading(z, R);
  shaded.setTo(0, m == 0);
  shaded.convertTo(img8, CV_8U, 255.0);
  img8.setTo(1, (img8 == 0) & (m != 0)); // keep the object's pixels non-zero: the default mask
  sb::writeImage(dir.file("sphere.png"), img8);
  const CliRun r = sketchbench("sfs " + dir.file("sphere.png") + " --light 0.3,0.2,1 --iterations 20 --out " + dir.file("h.tiff") +
                                   " --preview " + dir.file("h.png") + " --mesh " + dir.file("relief.obj"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_LT(j["energy_last"].get<double>(), j["energy_first"].get<double>());
  EXPECT_EQ(j["pixels"].get<int>(), cv::countNonZero(m));
  const cv::Mat h = sb::readImage(dir.file("h.tiff"));
  EXPECT_EQ(h.type(), CV_32F);
  EXPECT_EQ(h.rows, 48);
  EXPECT_TRUE(fs::exists(dir.file("h.png")));
  EXPECT_GT(j["mesh_triangles"].get<int>(), 1000);
  const CliRun ts = sketchbench("sfs " + dir.file("sphere.png") + " --method tsai-shah --light 0.3,0.2,1 --out " + dir.file("t.tiff"), dir);
  ASSERT_EQ(ts.status, 0) << ts.err;
  const json jt = json::parse(ts.out);
  EXPECT_EQ(jt["iterations"].get<int>(), 2); // the method's own default
  EXPECT_LT(jt["energy_last"].get<double>(), jt["energy_first"].get<double>());
  EXPECT_EQ(sb::readImage(dir.file("t.tiff")).rows, 48);
  const CliRun dec = sketchbench("sfs " + dir.file("sphere.png") + " --light 0.3,0.2,1 --out " + dir.file("d.tiff") + " --mesh " +
                                     dir.file("small.obj") + " --mesh-triangles 400", dir);
  ASSERT_EQ(dec.status, 0) << dec.err;
  const int small = json::parse(dec.out)["mesh_triangles"].get<int>();
  EXPECT_LE(small, 440); // about the target (quadric decimation stops near it)
  EXPECT_GE(small, 300);
  EXPECT_EQ(sb::validateMesh(sb::readMesh(dir.file("small.obj"))).boundaryLoops, 1); // still one open sheet
  const CliRun bad = sketchbench("sfs " + dir.write("x.png", "not an image") + " --out " + dir.file("y.tiff"), dir);
  EXPECT_NE(bad.status, 0);
  const CliRun from = sketchbench("sfs " + dir.file("sphere.png") + " --light 0,0,-1 --out " + dir.file("y.tiff"), dir);
  EXPECT_NE(from.status, 0);
  EXPECT_NE(from.err.find("viewer"), std::string::npos) << from.err;
  EXPECT_FALSE(fs::exists(dir.file("y.tiff")));
}

// The retrieval index end to end on the embedded CGAL set: two shards built
// separately (as a batch scheduler would), merged, and queried with a view of
// one of the models; then the refusals.
TEST(Cli, IndexShardsMergeAndRetrieveTheSketchedModel) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const std::string common = "index build --dataset cgal --max-classes 2 --elevations 15 --azimuths 4 --size 128 --vocabulary 40 --training-models 4";
  const CliRun a = sketchbench(common + " --shard 0/2 --out " + dir.file("a.sbidx"), dir);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.err.find("describing models"), std::string::npos); // progress on stderr
  const CliRun b = sketchbench(common + " --shard 1/2 --out " + dir.file("b.sbidx"), dir);
  ASSERT_EQ(b.status, 0) << b.err;
  const int na = json::parse(a.out)["models"].get<int>(), nb = json::parse(b.out)["models"].get<int>();
  EXPECT_GT(na, 0);
  EXPECT_GT(nb, 0);
  const CliRun m = sketchbench("index merge " + dir.file("b.sbidx") + " " + dir.file("a.sbidx") + " --out " + dir.file("m.sbidx"), dir);
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(json::parse(m.out)["models"].get<int>(), na + nb);
  EXPECT_EQ(json::parse(m.out)["shard"], "0/1");

  const CliRun v = sketchbench("views --mesh cgal:homer.off --elevations 15 --azimuths 4 --size 128 --out " + dir.file("views"), dir);
  ASSERT_EQ(v.status, 0) << v.err;
  ASSERT_TRUE(fs::exists(dir.file("views/view01.png")));
  EXPECT_EQ(json::parse(sb::readFile(dir.file("views/cameras.json")))["views"].size(), 4u);
  const CliRun r = sketchbench("retrieve --index " + dir.file("m.sbidx") + " --sketch " + dir.file("views/view01.png") + " --top 3", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json res = json::parse(r.out)["results"];
  ASSERT_EQ(res.size(), 3u);
  EXPECT_EQ(res[0]["model"], "homer");
  EXPECT_EQ(res[0]["class"], "humans");
  EXPECT_EQ(res[0]["view"].get<int>(), 1);
  EXPECT_GT(res[0]["score"].get<double>(), 0.9);
  EXPECT_GE(res[0]["score"].get<double>(), res[1]["score"].get<double>());
  EXPECT_TRUE(res[0]["camera"].contains("position"));

  // Refusals: a missing shard, a foreign file, a blank sketch.
  const CliRun half = sketchbench("index merge " + dir.file("a.sbidx") + " --out " + dir.file("h.sbidx"), dir);
  EXPECT_NE(half.status, 0);
  EXPECT_NE(half.err.find("shards missing"), std::string::npos) << half.err;
  const CliRun foreign = sketchbench("retrieve --index " + dir.file("views/cameras.json") + " --sketch " + dir.file("views/view01.png"), dir);
  EXPECT_NE(foreign.status, 0);
  EXPECT_NE(foreign.err.find("not a SketchBench retrieval index"), std::string::npos) << foreign.err;
  sb::atomicWriteFile(dir.file("blank.json"), "{\"format_version\": 1, \"strokes\": []}");
  const CliRun blank = sketchbench("retrieve --index " + dir.file("m.sbidx") + " --sketch " + dir.file("blank.json"), dir);
  EXPECT_NE(blank.status, 0);
  EXPECT_EQ(std::count(blank.err.begin(), blank.err.end(), '\n'), 1) << blank.err;
}

// The sketch_queries table on a quick run (issue 24): both indices, both
// sketch kinds, every weight pair; measured on this run (seeded): outline
// sketches against the full index reach P@1 0.63 with GALIF alone and 0.84
// with the region layout (0.75).
TEST(Cli, BenchRetrievalMeasuresSketchLikeQueries) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("bench retrieval --quick --no-cache --dataset cgal --descriptor galif", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json t = json::parse(r.out)["tables"]["sketch_queries"];
  for (const char* col : {"index", "sketch", "layout_weight", "aspect_weight", "queries", "p_at_1", "p_at_5", "nn", "ft", "dcg", "goal_p_at_1",
                          "held_out_p_at_1", "own_at_1", "own_median_rank", "human_at_1", "makehuman_human_at_1", "ms_median"})
    EXPECT_TRUE(t["columns"].contains(col)) << col;
  ASSERT_EQ(t["rows"].size(), 24u); // 2 indices x 2 sketch kinds x 6 weight pairs
  double plain = -1, laid = -1;
  for (const auto& row : t["rows"]) {
    EXPECT_GT(row["queries"].get<int>(), 10);
    for (const char* m : {"p_at_1", "p_at_5", "held_out_p_at_1", "own_at_1"}) {
      EXPECT_GE(row[m].get<double>(), 0.0);
      EXPECT_LE(row[m].get<double>(), 1.0);
    }
    EXPECT_LE(row["held_out_p_at_1"].get<double>(), row["p_at_1"].get<double>() + 1e-12); // holding the own model out cannot help
    if (row["index"] == "full" && row["sketch"] == "outline" && row["aspect_weight"].get<double>() == 0.0) {
      if (row["layout_weight"].get<double>() == 0.0) plain = row["p_at_1"].get<double>();
      if (row["layout_weight"].get<double>() == 0.75) laid = row["p_at_1"].get<double>();
    }
  }
  ASSERT_GE(plain, 0.0);
  EXPECT_GT(laid, plain + 0.1);
}

// The default project's sample sketch (a standing figure, front view) against
// the default index of the CGAL set: GALIF alone ranks the edge-on turbine
// blade first; with the region layout a human template is among the first
// three (measured: homer 0.588, camel 0.586, triceratops: the camel's rear
// view encloses nearly the sample's region, so the test asks for the first
// three, not the first; docs/methods/sketch-retrieval.md).
TEST(Cli, SampleSketchRetrievesAHumanTemplateAmongTheFirstFromTheCgalIndex) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun b = sketchbench("index build --dataset cgal --out " + dir.file("cgal.sbidx"), dir);
  ASSERT_EQ(b.status, 0) << b.err;
  const std::string sketch = std::string(SB_SOURCE_DIR) + "/datasets/default/sample_sketch.json";
  const CliRun plain = sketchbench("retrieve --index " + dir.file("cgal.sbidx") + " --sketch " + sketch + " --top 3 --layout-weight 0", dir);
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_NE(json::parse(plain.out)["results"][0]["class"], "humans");
  const CliRun r = sketchbench("retrieve --index " + dir.file("cgal.sbidx") + " --sketch " + sketch + " --top 3 --query-png " + dir.file("q.png"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json res = json::parse(r.out)["results"];
  ASSERT_EQ(res.size(), 3u);
  bool human = false;
  for (const auto& h : res) {
    human = human || h["class"] == "humans";
    EXPECT_GE(h["layout"].get<double>(), 0.0);
    EXPECT_NEAR(h["score"].get<double>(), 0.25 * h["galif"].get<double>() + 0.75 * h["layout"].get<double>(), 1e-9);
  }
  EXPECT_TRUE(human) << r.out;
  const cv::Mat q = sb::readImage(dir.file("q.png"), sb::ImageReadMode::Gray8);
  EXPECT_EQ(q.cols, 2 * q.rows); // the drawing beside its region
}

// Estimated upright frames (issue 24) against the CGAL set's table: measured
// 10 of its 13 humans and quadrupeds agree (the man's +Z among them); the
// estimates are written as a frames file that collections read back.
TEST(Cli, FramesEstimatesUprightFramesAndWritesAFramesFile) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("frames --dataset cgal --max-classes 2 --out " + dir.file("frames.json"), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["models"].get<int>(), 13);
  EXPECT_GE(j["up_agrees"].get<int>(), 9);
  bool man = false;
  for (const auto& m : j["model_list"])
    if (m["name"] == "man") man = m["estimated_up"] == "+Z" && m["up_agrees"].get<bool>();
  EXPECT_TRUE(man);
  const auto frames = sb::readModelFrames(dir.file("frames.json"));
  ASSERT_EQ(frames.size(), 13u);
  EXPECT_LT((frames.at("man").up - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  EXPECT_NE(sketchbench("frames --dataset nowhere:/none", dir).status, 0);
}

TEST(Cli, ViewsOfTheZUpManAreUpright) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun v = sketchbench("views --mesh cgal:man.off --elevations 15 --azimuths 4 --size 128 --no-suggestive --out " + dir.file("v"), dir);
  ASSERT_EQ(v.status, 0) << v.err;
  const json cams = json::parse(sb::readFile(dir.file("v/cameras.json")));
  EXPECT_EQ(cams["up"], json::array({0.0, 0.0, 1.0})); // from datasets/default/cgal_frames.json
  for (int k = 0; k < 4; ++k) {
    const cv::Mat d = sb::readImage(dir.file("v/view0" + std::to_string(k) + ".png"), sb::ImageReadMode::Gray8);
    std::vector<cv::Point> ink;
    cv::findNonZero(d < 128, ink);
    ASSERT_FALSE(ink.empty());
    EXPECT_GT(cv::boundingRect(ink).height, 1.5 * cv::boundingRect(ink).width) << "view " << k << " is not upright";
  }
  // --up/--front override the data set's convention (here: lying down again).
  const CliRun lying = sketchbench("views --mesh cgal:man.off --elevations 15 --azimuths 1 --size 128 --no-suggestive --up +Y --front +Z --out " +
                                       dir.file("l"), dir);
  ASSERT_EQ(lying.status, 0) << lying.err;
  EXPECT_NE(sketchbench("views --mesh cgal:man.off --up +Q --front +Z --out " + dir.file("x"), dir).status, 0);
}

// Issue 19: the whole online phase from the shipped full-body sketch, end to end.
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
  EXPECT_GT(m["iou_final"].get<double>(), 0.5) << r.out;
  EXPECT_LT(m["fit_mean_px"].get<double>(), m["fit_placed_mean_px"].get<double>()) << r.out;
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
