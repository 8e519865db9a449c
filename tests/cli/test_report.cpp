// End-to-end tests of sketchbench report (workbench/cli/commands/report.cpp): real processes, real files.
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
  // Sketch retrieval: the CGAL set's sketch-query table (the research sets join in full runs).
  EXPECT_EQ(j["sections"]["sketch_retrieval"]["tables"]["sketch_queries_cgal"]["rows"].size(), 24u);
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
  // Reliability: no SIGKILL during a save tore the project.
  const json& k = j["sections"]["reliability"]["tables"]["kill_during_save"]["rows"][0];
  EXPECT_EQ(k["failures"].get<long long>(), 0);
  EXPECT_EQ(k["intact"].get<long long>(), k["trials"].get<long long>());
}
