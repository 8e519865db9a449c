// Results tables, the benchmark harness, mesh quality and chart rendering.
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "evaluation/benchmark.h"
#include "evaluation/charts.h"
#include "evaluation/mesh_quality.h"
#include "evaluation/reference_results.h"
#include "evaluation/report.h"
#include "evaluation/results_table.h"
#include "workbench/filters/image_io.h"
#include "tests/test_util.h"

using namespace sb;

namespace {
ResultsTable sampleTable() {
  ResultsTable t;
  t.name = "timings";
  t.title = "Timings";
  t.source = "sketchbench bench test";
  t.addColumn("mesh").addColumn("method").addColumn("ms", "ms");
  t.addRow({{"mesh", std::string("man")}, {"method", std::string("lme")}, {"ms", 12.5}});
  t.addRow({{"mesh", std::string("man, big")}, {"method", std::string("mvc")}, {"ms", 20LL}});
  return t;
}
} // namespace

TEST(ResultsTable, JsonKeepsColumnOrderUnitsAndSource) {
  const auto j = nlohmann::ordered_json::parse(sampleTable().toJsonText());
  std::vector<std::string> cols;
  for (auto& [k, v] : j["columns"].items()) cols.push_back(k);
  EXPECT_EQ(cols, (std::vector<std::string>{"mesh", "method", "ms"}));
  EXPECT_EQ(j["columns"]["ms"], "ms");
  EXPECT_EQ(j["rows"][0]["ms"], 12.5);
  EXPECT_EQ(j["rows"][1]["ms"], 20);
  EXPECT_EQ(j["source"], "sketchbench bench test");
}

TEST(ResultsTable, CsvQuotesAndUnits) {
  EXPECT_EQ(sampleTable().toCsv(), "mesh,method,ms [ms]\nman,lme,12.5\n\"man, big\",mvc,20\n");
}

TEST(ResultsTable, UnknownColumnsAndNonNumbersAreErrors) {
  ResultsTable t = sampleTable();
  EXPECT_THROW(t.addRow({{"nope", 1.0}}), Error);
  EXPECT_THROW(t.number(0, "mesh"), Error);
  EXPECT_DOUBLE_EQ(t.number(1, "ms"), 20.0);
  t.addRow({{"mesh", std::string("m")}}); // missing cells are null
  EXPECT_EQ(cellToString(t.at(2, "ms")), "");
}

TEST(Benchmark, MedianMinMax) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(median({4, 1, 2, 3}), 2.5);
  EXPECT_THROW(median({}), Error);
  int calls = 0;
  const TimingStats s = measure([&] { ++calls; }, 5, 2);
  EXPECT_EQ(calls, 7);
  EXPECT_EQ(s.samplesMs.size(), 5u);
  EXPECT_LE(s.minMs, s.medianMs);
  EXPECT_LE(s.medianMs, s.maxMs);
  EXPECT_GT(peakMemoryMb(), 1.0);
}

TEST(MeshQuality, RightIsoscelesTrianglesHave45Degrees) {
  const TriMesh sq = test::unitSquare();
  const auto a = minAnglesDeg(sq);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_NEAR(a[0], 45.0, 1e-9);
  const MeshQuality q = meshQuality(sq, "square");
  // 45 degrees falls in the 45-50 bin (index 9) and holds 100% of the triangles.
  EXPECT_DOUBLE_EQ(q.minAngleHistogram.series[0].y[9], 100.0);
  EXPECT_EQ(q.summary.rows.size(), 9u);
}

TEST(Charts, BarChartFromTableGroupsBySeries) {
  const ChartSpec c = barChartFromTable(sampleTable(), "mesh", "method", "ms", "t");
  EXPECT_EQ(c.categories, (std::vector<std::string>{"man", "man, big"}));
  ASSERT_EQ(c.series.size(), 2u);
  EXPECT_EQ(c.series[0].y, (std::vector<double>{12.5, 0}));
  EXPECT_EQ(c.series[1].y, (std::vector<double>{0, 20}));
  ChartSpec bad;
  EXPECT_THROW(validateChart(bad), Error);
  bad.series.push_back({"s", {1, 2}, {1}, {}});
  EXPECT_THROW(validateChart(bad), Error);
}

TEST(Charts, EveryChartTypeRendersToAPng) {
  SB_REQUIRE_DISPLAY();
  test::TempDir dir;
  std::vector<ChartSpec> specs(4);
  specs[0].type = ChartType::Line;
  specs[0].series.push_back({"a", {0, 1, 2}, {1, 3, 2}, {}});
  specs[1] = barChartFromTable(sampleTable(), "mesh", "method", "ms", "bars");
  specs[2].type = ChartType::Scatter;
  specs[2].series.push_back({"pts", {0, 1, 2}, {1, 2, 3}, {0.1, 0.2, 0.3}});
  specs[3].type = ChartType::HeatMap;
  specs[3].heat = Eigen::MatrixXd::Random(4, 5);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::string p = dir.file("c" + std::to_string(i) + ".png");
    renderChartPng(specs[i], p, 400, 300);
    const cv::Mat img = readImage(p, ImageReadMode::Gray8);
    EXPECT_EQ(img.cols, 400);
    EXPECT_EQ(img.rows, 300);
    cv::Scalar mean, sd;
    cv::meanStdDev(img, mean, sd);
    EXPECT_GT(sd[0], 5.0) << "chart " << i << " is blank";
  }
}

TEST(Charts, StackedBarsPutEachSeriesOnTopOfThePrevious) {
  SB_REQUIRE_DISPLAY();
  test::TempDir dir;
  ChartSpec c;
  c.type = ChartType::Bar;
  c.stacked = true;
  c.categories = {"a", "b"};
  c.series.push_back({"base", {0, 1}, {20, 20}, {}});
  c.series.push_back({"top", {0, 1}, {10, 10}, {}});
  const std::string p = dir.file("stacked.png");
  renderChartPng(c, p, 400, 300);
  cv::Mat img = readImage(p, ImageReadMode::Color8);
  // The topmost row of each series' colour (palette: blue, then orange). Side
  // by side the orange bars (10) would end below the blue ones (20); stacked
  // they end above them, at 30.
  auto topRow = [&](int b, int g, int r) {
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols * 3 / 4; ++x) { // the legend sits on the right
        const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
        if (std::abs(v[0] - b) < 8 && std::abs(v[1] - g) < 8 && std::abs(v[2] - r) < 8) return y;
      }
    return img.rows;
  };
  const int blue = topRow(178, 114, 0), orange = topRow(0, 159, 230);
  ASSERT_LT(blue, img.rows);
  ASSERT_LT(orange, img.rows);
  EXPECT_LT(orange, blue);
  // The legend (top right) sits above the bars, in the head room the y axis leaves it: its orange
  // swatch is the topmost orange of the right quarter, well above the bars' top.
  int swatch = img.rows;
  for (int y = 0; y < img.rows && swatch == img.rows; ++y)
    for (int x = img.cols * 3 / 4; x < img.cols; ++x) {
      const cv::Vec3b v = img.at<cv::Vec3b>(y, x);
      if (std::abs(v[0] - 0) < 8 && std::abs(v[1] - 159) < 8 && std::abs(v[2] - 230) < 8) {
        swatch = y;
        break;
      }
    }
  EXPECT_LT(swatch, orange - 5);
  // The same series side by side: the orange bars end lower.
  c.stacked = false;
  renderChartPng(c, p, 400, 300);
  img = readImage(p, ImageReadMode::Color8);
  EXPECT_GT(topRow(0, 159, 230), topRow(178, 114, 0));
  c.stacked = true;
  ChartSpec bad = c;
  bad.series[1].x = {0, 2};
  EXPECT_THROW(validateChart(bad), Error);
}

TEST(Report, EnvironmentSectionWritesAllFiles) {
  SB_REQUIRE_DISPLAY();
  test::TempDir dir;
  ReportOptions o;
  o.outDir = dir.file("r");
  o.only = {"environment"};
  o.command = "test";
  const ReportOutcome out = writeReport(o);
  EXPECT_TRUE(out.failedSections.empty());
  for (const char* f : {"index.html", "report.md", "results.json", "environment_machine.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("r/") + f))) << f;
  const auto j = nlohmann::json::parse(readFile(dir.file("r/results.json")));
  EXPECT_TRUE(j["sections"]["environment"]["tables"]["machine"]["rows"].size() >= 10);
  EXPECT_EQ(j["sections"]["environment"]["tables"]["machine"]["columns"]["value"], "");
  // Its provenance, and no reference beside it when the folder holds none for the section.
  EXPECT_FALSE(j["meta"]["commit"].get<std::string>().empty());
  EXPECT_NE(j["meta"]["machine"].get<std::string>().find("cores"), std::string::npos);
  o.only = {"nope"};
  EXPECT_THROW(writeReport(o), Error);
}

// A committed reference run is shown beside this run's tables, labelled, and
// kept apart in results.json ("reference", with its date, commit and machine).
TEST(Report, ShowsTheReferenceRunBesideThisRun) {
  SB_REQUIRE_DISPLAY();
  test::TempDir dir;
  std::filesystem::create_directories(dir.file("ref"));
  atomicWriteFile(dir.file("ref/environment.json"),
                  R"({"meta": {"date": "2026-12-01 10:00 UTC", "commit": "f00ba12", "machine": "the reference box", "command": "sketchbench report --out r"},
                      "sections": {"environment": {"tables": {"machine": {"title": "Machine and libraries", "columns": {"item": "", "value": ""},
                                                                          "rows": [{"item": "cpu", "value": "a reference cpu"}], "source": "s"}}}}})");
  setenv("SKETCHBENCH_REFERENCE_DIR", dir.file("ref").c_str(), 1);
  ReportOptions o;
  o.outDir = dir.file("r");
  o.only = {"environment"};
  o.command = "test";
  const ReportOutcome out = writeReport(o);
  unsetenv("SKETCHBENCH_REFERENCE_DIR");
  EXPECT_TRUE(out.failedSections.empty());
  const auto j = nlohmann::json::parse(readFile(dir.file("r/results.json")));
  const auto& ref = j["sections"]["environment"]["reference"];
  ASSERT_EQ(ref.size(), 1u);
  EXPECT_EQ(ref[0]["commit"], "f00ba12");
  EXPECT_EQ(ref[0]["tables"]["machine"]["rows"][0]["value"], "a reference cpu");
  EXPECT_NE(j["sections"]["environment"]["tables"]["machine"]["rows"][0]["value"], "a reference cpu"); // this run's own
  const std::string md = readFile(dir.file("r/report.md"));
  EXPECT_NE(md.find("Machine and libraries (this run)"), std::string::npos);
  EXPECT_NE(md.find("Reference results, not this run"), std::string::npos);
  EXPECT_NE(md.find("commit f00ba12, the reference box"), std::string::npos);
}

// A table read back from its JSON is the table (committed
// reference results are read this way); what is not a table is named.
TEST(ResultsTable, ReadsBackItsJson) {
  ResultsTable t;
  t.name = "timings";
  t.title = "Times";
  t.source = "sketchbench bench x";
  t.addColumn("mesh").addColumn("ms", "ms").addColumn("n");
  t.addRow({{"mesh", std::string("man")}, {"ms", 1.5}, {"n", 3LL}});
  t.addRow({{"mesh", std::string("homer")}});
  const ResultsTable back = ResultsTable::fromJsonText("timings", t.toJsonText());
  EXPECT_EQ(back.title, "Times");
  EXPECT_EQ(back.source, "sketchbench bench x");
  ASSERT_EQ(back.columns.size(), 3u);
  EXPECT_EQ(back.columns[1].unit, "ms");
  EXPECT_EQ(back.toJsonText(), t.toJsonText());
  EXPECT_EQ(std::get<long long>(back.at(0, "n")), 3);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(back.at(1, "ms")));
  test::expectError(ErrorCode::FileFormat, [] { ResultsTable::fromJsonText("t", "[1, 2"); }, "not JSON");
  test::expectError(ErrorCode::FileFormat, [] { ResultsTable::fromJsonText("t", "{\"rows\": []}"); }, "columns");
  test::expectError(ErrorCode::FileFormat, [] { ResultsTable::fromJsonText("t", "{\"columns\": {\"a\": \"\"}, \"rows\": [{\"b\": 1}]}"); },
                    "undeclared column 'b'");
}

// The reference folder: every results.json in it, with its provenance; a file
// that is not one is skipped and named; an absent folder has none.
TEST(ReferenceResults, LoadsEveryRunWithItsProvenanceAndNamesBadFiles) {
  test::TempDir dir;
  const std::string good = R"({"meta": {"date": "2026-12-18 19:00 UTC", "commit": "abc1234", "machine": "2 cores", "command": "sketchbench bench deformation --out x", "quick": false},
    "sections": {"deformation": {"title": "Deformation", "tables": {"timings": {"title": "T", "columns": {"ms": "ms"}, "rows": [{"ms": 2.5}], "source": "s"}}},
                 "boxes": {"title": "Boxes", "error": "failed"}}})";
  atomicWriteFile(dir.file("deformation.json"), good);
  atomicWriteFile(dir.file("broken.json"), "{\"meta\": {}}");
  atomicWriteFile(dir.file("notes.txt"), "not read");
  std::vector<std::string> problems;
  const std::vector<ReferenceRun> runs = loadReferenceRuns(dir.path(), &problems);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].file, "deformation.json");
  EXPECT_EQ(runs[0].commit, "abc1234");
  ASSERT_TRUE(runs[0].section("deformation"));
  EXPECT_EQ(runs[0].section("deformation")->at(0).number(0, "ms"), 2.5);
  EXPECT_EQ(runs[0].section("boxes"), nullptr); // a failed section has no tables
  EXPECT_NE(referenceLabel(runs[0]).find("commit abc1234"), std::string::npos);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("broken.json"), std::string::npos);
  EXPECT_TRUE(loadReferenceRuns(dir.file("absent")).empty());
  // Beside this run: a reference table equal to this run's of its name (published constants) is not shown again.
  ResultsTable constants = runs[0].section("deformation")->at(0), changed = constants, other = constants;
  std::get<double>(changed.rows[0][0]) = 3.0;
  other.name = "other";
  const auto shown = referenceTablesToShow({constants}, {constants, other});
  ASSERT_EQ(shown.size(), 1u);
  EXPECT_EQ(shown[0].name, "other");
  EXPECT_EQ(referenceTablesToShow({changed}, {constants}).size(), 1u);
}
