// End-to-end tests of sketchbench report (workbench/cli/commands/report.cpp): real processes, real files.
#include <map>
#include <set>

#include "tests/cli/cli_test_util.h"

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
  EXPECT_EQ(j["sections"]["sfs"]["charts"].size(), 6u);
  EXPECT_TRUE(fs::exists(dir.file("rep/sfs_previews.png")));
  // The gallery: every shipped scenario's character, replayed and rendered front and side.
  const json& g = j["sections"]["gallery"]["tables"]["scenarios"]["rows"];
  std::map<std::string, json> rows;
  for (const auto& row : g) rows[row["scenario"].get<std::string>()] = row;
  ASSERT_EQ(rows.count("boxy-figure"), 1u);
  EXPECT_EQ(rows["boxy-figure"]["roots"], 1);
  EXPECT_EQ(rows["boxy-figure"]["parts"], rows["boxy-figure"]["closed_parts"]);
  EXPECT_TRUE(fs::exists(dir.file("rep/gallery_boxy-figure.png")));
  // A hybrid character: its primitives unioned into one closed part, its relief's vertices counted.
  ASSERT_EQ(rows.count("bodybuilder"), 1u);
  EXPECT_EQ(rows["bodybuilder"]["parts"], 11);
  EXPECT_EQ(rows["bodybuilder"]["closed_parts"], 1);
  EXPECT_GT(rows["bodybuilder"]["detailed_vertices"].get<int>(), 1000);
  EXPECT_TRUE(fs::exists(dir.file("rep/gallery_bodybuilder.png")));
  // Sketch retrieval: the CGAL set's sketch-query table (the research sets join in full runs).
  // 2 sketch kinds x 34 settings (bench retrieval's table: Cli.BenchRetrievalMeasuresSketchLikeQueriesAndSweepsGalif).
  EXPECT_EQ(j["sections"]["sketch_retrieval"]["tables"]["sketch_queries_cgal"]["rows"].size(), 68u);
  // Modelling from a sketch: two CGAL sketches x three methods, the summary per method, the gallery.
  const json& ms = j["sections"]["modelling"]["tables"];
  EXPECT_EQ(ms["sketches"]["rows"].size(), 6u);
  EXPECT_EQ(ms["summary"]["rows"].size(), 3u);
  for (const auto& row : ms["sketches"]["rows"]) {
    if (row["error"].is_null()) {
      EXPECT_GT(row["iou_final"].get<double>(), 0.0) << row;
    }
  }
  EXPECT_TRUE(fs::exists(dir.file("rep/modelling_stages.png")));
  // Deformation: every session kind and the full-mesh rows, the region's size and the unknowns,
  // MVC to its tolerance beside the thesis's 5 iterations, correspondence = contour extraction + matching.
  const json& dt = j["sections"]["deformation"]["tables"]["timings"]["rows"];
  ASSERT_FALSE(dt.empty());
  std::set<std::string> kinds, methods;
  int fullRows = 0;
  for (const auto& row : dt) {
    kinds.insert(row["session"].get<std::string>());
    methods.insert(row["method"].get<std::string>());
    const long long region = row["region_vertices"].get<long long>(), unknowns = row["unknowns"].get<long long>();
    EXPECT_GT(unknowns, 0) << row;
    EXPECT_LE(unknowns, region) << row;
    EXPECT_NEAR(row["correspondence_ms"].get<double>(), row["contour_ms"].get<double>() + row["matching_ms"].get<double>(), 1e-6);
    if (row["region"] == "full") {
      ++fullRows;
      EXPECT_EQ(row["correspondence"], "anchors");
    }
    if (row["method"] == "mvc") {
      // Converged below the tolerance, or at the limit, or stopped where no step lowered the energy (then it says how far off).
      EXPECT_GE(row["iterations"].get<long long>(), 1) << row;
      EXPECT_GT(row["last_step"].get<double>(), 0.0) << row;
    }
    if (row["method"] == "mvc-5") {
      EXPECT_LE(row["iterations"].get<long long>(), 5) << row;
    }
    if (row["method"] == "lme") {
      EXPECT_EQ(row["iterations"], "direct") << row;
    }
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"bump-12px", "push-40px", "crossing-12px", "stretch-20pct"}));
  EXPECT_EQ(methods, (std::set<std::string>{"mvc", "mvc-5", "lme", "arap"}));
  EXPECT_GT(fullRows, 0);
  // The success rate per kind: every kind (and the shipped sessions) with every method.
  std::set<std::string> rated;
  for (const auto& row : j["sections"]["deformation"]["tables"]["plausible"]["rows"]) rated.insert(row["session"].get<std::string>());
  EXPECT_TRUE(rated.count("stretch-20pct") && rated.count("shipped")) << j["sections"]["deformation"]["tables"]["plausible"];
  // Reliability: no SIGKILL during a save tore the project.
  const json& k = j["sections"]["reliability"]["tables"]["kill_during_save"]["rows"][0];
  EXPECT_EQ(k["failures"].get<long long>(), 0);
  EXPECT_EQ(k["intact"].get<long long>(), k["trials"].get<long long>());
}
