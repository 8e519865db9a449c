// End-to-end tests of sketchbench bench (workbench/cli/commands/bench.cpp): real processes, real files.
#include <set>

#include "tests/cli/cli_test_util.h"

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
  // The fit is at the noise's limit (started at the true box it does no better by more than a few boxes),
  // and drawable boxes fare better than all of them.
  for (const auto& row : t)
    if (row["method"] == "least-squares" && row["noise_px"].get<double>() > 0) {
      EXPECT_LE(row["limit_success_rate"].get<double>() - row["success_rate"].get<double>(), 0.03) << row.dump();
      EXPECT_GE(row["drawable_success_rate"].get<double>(), row["success_rate"].get<double>()) << row.dump();
    }
  // Boxes drawn as strokes: three wobble levels and two corner-noise rows on the same drawable boxes.
  const json st = json::parse(r.out)["tables"]["strokes"]["rows"];
  ASSERT_EQ(st.size(), 5u);
  EXPECT_GE(st[0]["success_rate"].get<double>(), 0.9); // no wobble: only the drawable limit's few boxes fail
  EXPECT_GT(st[0]["success_rate"].get<double>(), st[2]["success_rate"].get<double>()); // more wobble, fewer boxes
  EXPECT_GT(st[1]["success_rate"].get<double>(), st[3]["success_rate"].get<double>()); // 1 px strokes beat 1 px corners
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
                          "normal_err_deg", "free_scale", "normal_err_free_deg", "ms"})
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
  EXPECT_EQ(tables["speed"]["rows"].size(), 6u);
  // height-lm reconstructs, the right way up (quick: 64 px; measured 2.5 degrees on the sphere), in every sweep of the light and noise.
  int lmRows = 0;
  for (const auto& row : tables["methods"]["rows"])
    if (row["method"] == "height-lm") {
      ++lmRows;
      EXPECT_GT(row["free_scale"].get<double>(), 0.0) << row["surface"];
      if (row["surface"] == "sphere") {
        EXPECT_LT(row["normal_err_deg"].get<double>(), 6.0);
      }
    }
  EXPECT_GE(lmRows, 2);
  // The alignment never flips an answer: Tsai-Shah's free scale is negative, and then its error is the free one's or worse.
  for (const auto& row : tables["methods"]["rows"])
    if (row["method"] == "tsai-shah" && row["free_scale"].get<double>() < 0) {
      EXPECT_GE(row["normal_err_deg"].get<double>(), row["normal_err_free_deg"].get<double>());
    }
  ASSERT_TRUE(tables.contains("sweep_noise"));
  std::set<std::string> noiseMethods;
  for (const auto& row : tables["sweep_noise"]["rows"]) noiseMethods.insert(row["method"].get<std::string>());
  EXPECT_EQ(noiseMethods, (std::set<std::string>{"yang-han", "tsai-shah", "height-lm"}));
}

// Determinism: two runs of the seeded descriptors on the embedded
// CGAL set (first 4 classes) give the same tables but for the timing columns.
// ESF is among them: PCL 1.13's own instance reseeds std::rand from the clock
// on every call (its FT read 0.603 and 0.623 in two runs of this quick set);
// esf_seeded.cpp runs PCL's code on a seeded stream.
TEST(Cli, BenchRetrievalRepeatsItsTablesButTheTimings) {
  sb::test::TempDir dir;
  const std::string command = "bench retrieval --no-cache --quick --dataset cgal --descriptor d2,vfh,esf,galif,d2+diffusion";
  const CliRun a = sketchbench(command, dir), b = sketchbench(command, dir);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto timing = [](const std::string& c) {
    return c.rfind("ms", 0) == 0 || (c.size() > 3 && c.compare(c.size() - 3, 3, "_ms") == 0) || c == "from_cache" || c == "within_target";
  };
  const json ta = json::parse(a.out)["tables"], tb = json::parse(b.out)["tables"];
  ASSERT_EQ(ta.size(), tb.size());
  int compared = 0;
  for (const auto& [name, table] : ta.items()) {
    ASSERT_TRUE(tb.contains(name)) << name;
    const json& rowsA = table["rows"];
    const json& rowsB = tb[name]["rows"];
    ASSERT_EQ(rowsA.size(), rowsB.size()) << name;
    for (std::size_t r = 0; r < rowsA.size(); ++r)
      for (const auto& [column, value] : rowsA[r].items()) {
        if (timing(column)) continue;
        EXPECT_EQ(value, rowsB[r][column]) << name << " row " << r << " column " << column;
        ++compared;
      }
  }
  EXPECT_GT(compared, 100); // summary, sketch queries, the diffusion sweep
}

// IDSC (Ling & Jacobs 2007) and the diffusion re-ranking on Kimia-99: the
// ranks table (measured: idsc 99 97 98 97 97 97 94 94 87 78, re-ranked 99 at
// every rank; Ling & Jacobs publish 99 99 99 98 98 97 97 98 94 79), the
// re-ranking's own time column, and re-ranking that gains correct matches
// over the ten ranks.
TEST(Cli, BenchRetrievalIdscAndDiffusionOnKimia99) {
  sb::test::TempDir dir;
  const auto root = sb::datasetsRoot();
  if (!root || !fs::exists(*root + "/kimia99")) GTEST_SKIP() << "Kimia-99 absent (../shared/datasets or SKETCHBENCH_DATASETS)";
  const CliRun r = sketchbench("bench retrieval --no-cache --dataset kimia99 --descriptor idsc,idsc+diffusion", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json tables = json::parse(r.out)["tables"];
  const json rows = tables["summary"]["rows"], ranks = tables["kimia99"]["rows"];
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(ranks.size(), 2u);
  EXPECT_EQ(rows[0]["rerank_ms"], "-");
  EXPECT_GT(rows[1]["rerank_ms"].get<double>(), 0.0);
  EXPECT_EQ(rows[1]["ms_per_query"], rows[0]["ms_per_query"]); // the base descriptor's distances, matched once
  int sums[2] = {0, 0};
  for (int v = 0; v < 2; ++v) {
    EXPECT_EQ(ranks[v]["descriptor"], v == 0 ? "idsc" : "idsc+diffusion");
    EXPECT_GE(ranks[v]["rank1"].get<int>(), 96);
    for (int k = 1; k <= 10; ++k) sums[v] += ranks[v]["rank" + std::to_string(k)].get<int>();
  }
  EXPECT_GE(sums[0], 900); // of 990 (measured 938)
  EXPECT_GT(sums[1], sums[0] + 20); // measured 990
  const CliRun unknown = sketchbench("bench retrieval --dataset kimia99 --descriptor idsc+bogus+diffusion", dir);
  EXPECT_NE(unknown.status, 0);
  EXPECT_NE(unknown.err.find("unknown shape-context option 'bogus'"), std::string::npos) << unknown.err;
}

// The tuning split and the shape-context parameters by name: the two halves of
// Kimia-99's 9 classes hold 5 x 11 and 4 x 11 shapes and are labelled as such;
// a descriptor with parameters in its name is its own row; the CGAL meshes
// halve by models; bad values, unknown keys, an unknown half and galif with a
// split are refused by name.
TEST(Cli, BenchRetrievalSplitsClassesAndTakesShapeContextParameters) {
  sb::test::TempDir dir;
  const auto root = sb::datasetsRoot();
  if (!root || !fs::exists(*root + "/kimia99")) GTEST_SKIP() << "Kimia-99 absent (../shared/datasets or SKETCHBENCH_DATASETS)";
  int queries[2] = {0, 0};
  double halfNn[2] = {0, 0}, halfDcg[2] = {0, 0};
  for (int h = 0; h < 2; ++h) {
    const std::string half = h == 0 ? "tuning" : "test";
    const CliRun r = sketchbench("bench retrieval --no-cache --dataset kimia99 --split " + half + " --descriptor sc+ordered,sc+ordered+shifts=1+skip=0.5,css+global=0.5", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const json rows = json::parse(r.out)["tables"]["summary"]["rows"];
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[2]["descriptor"], "css+global=0.5");
    queries[h] = rows[0]["queries"].get<int>();
    halfNn[h] = rows[0]["nn"].get<double>(), halfDcg[h] = rows[0]["dcg"].get<double>();
    EXPECT_NE(rows[0]["dataset"].get<std::string>().find(half + " half"), std::string::npos) << rows[0]["dataset"];
    EXPECT_EQ(rows[1]["descriptor"], "sc+ordered+shifts=1+skip=0.5");
    EXPECT_GE(rows[0]["nn"].get<double>(), 0.95);
  }
  EXPECT_EQ(queries[0], 55);
  EXPECT_EQ(queries[1], 44);
  // The whole set's run measures the same distances on each half: its tuning_split rows are the split runs' rows.
  const CliRun whole = sketchbench("bench retrieval --dataset kimia99 --descriptor sc+ordered", dir);
  ASSERT_EQ(whole.status, 0) << whole.err;
  const json split = json::parse(whole.out)["tables"]["tuning_split"]["rows"];
  ASSERT_EQ(split.size(), 2u);
  EXPECT_EQ(split[0]["half"], "tuning");
  EXPECT_EQ(split[0]["queries"].get<int>(), 55);
  EXPECT_EQ(split[1]["queries"].get<int>(), 44);
  for (int h = 0; h < 2; ++h) {
    EXPECT_DOUBLE_EQ(split[h]["nn"].get<double>(), halfNn[h]);
    EXPECT_DOUBLE_EQ(split[h]["dcg"].get<double>(), halfDcg[h]);
  }
  const CliRun bad = sketchbench("bench retrieval --dataset kimia99 --descriptor idsc+skip=-1", dir);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("skip must be a number in [0, 10], not '-1'"), std::string::npos) << bad.err;
  const CliRun key = sketchbench("bench retrieval --dataset kimia99 --descriptor idsc+bins=3", dir);
  EXPECT_NE(key.err.find("unknown shape-context parameter 'bins'"), std::string::npos) << key.err;
  const CliRun css = sketchbench("bench retrieval --dataset kimia99 --descriptor css+global=0.5+curl=2", dir);
  EXPECT_NE(css.err.find("unknown CSS parameter 'curl'"), std::string::npos) << css.err;
  const CliRun meshes = sketchbench("bench retrieval --dataset cgal --split test --descriptor d2,galif", dir);
  EXPECT_NE(meshes.status, 0);
  EXPECT_NE(meshes.err.find("not galif"), std::string::npos) << meshes.err;
  const CliRun shd = sketchbench("bench retrieval --dataset cgal --descriptor shd+radius=2", dir);
  EXPECT_NE(shd.err.find("unknown SHD parameter 'radius'"), std::string::npos) << shd.err;
  // A mesh collection halves by models within each class (meshSetHalf's unit test checks the partition).
  int models[3] = {0, 0, 0};
  const char* halves[3] = {"tuning", "test", "all"};
  for (int h = 0; h < 3; ++h) {
    const CliRun r = sketchbench(std::string("bench retrieval --no-cache --dataset cgal --split ") + halves[h] + " --descriptor shd+sigma=3,lfd+fields=2", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const json rows = json::parse(r.out)["tables"]["summary"]["rows"];
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0]["descriptor"], "shd+sigma=3");
    EXPECT_EQ(rows[1]["descriptor"], "lfd+fields=2");
    models[h] = rows[0]["queries"].get<int>();
    if (h < 2) {
      EXPECT_NE(rows[0]["dataset"].get<std::string>().find("models of each class"), std::string::npos) << rows[0]["dataset"];
    }
  }
  EXPECT_GT(models[1], 0); // queries: the models whose class has another member in the half
  EXPECT_LE(models[0] + models[1], models[2]);
  EXPECT_GE(models[0], models[1]);
  const CliRun name = sketchbench("bench retrieval --dataset kimia99 --split half", dir);
  EXPECT_NE(name.status, 0);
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

// With --galif-sweep the same run sweeps the vocabulary and
// the bandwidths around the defaults, each on the tuning half's and the test
// half's sketch-like queries; the default and the tuning half's best are
// marked; a sweep without galif is refused by name before anything runs.
TEST(Cli, BenchRetrievalMeasuresSketchLikeQueriesAndSweepsGalif) {
  SB_REQUIRE_CGAL();
  sb::test::TempDir dir;
  const CliRun r = sketchbench("bench retrieval --quick --no-cache --dataset cgal --descriptor galif --galif-sweep", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json t = json::parse(r.out)["tables"]["sketch_queries"];
  for (const char* col : {"index", "sketch", "layout_weight", "aspect_weight", "steep_view_weight", "queries", "p_at_1", "p_at_5", "nn", "ft", "dcg", "goal_p_at_1",
                          "held_out_p_at_1", "own_at_1", "own_median_rank", "human_at_1", "makehuman_human_at_1", "ms_median"})
    EXPECT_TRUE(t["columns"].contains(col)) << col;
  // 2 sketch kinds x (7 weight pairs on the full, the outline and the both-drawings
  // index with the better drawing, 7 with their mean + 3 layout weights x 2 steep-view weights)
  ASSERT_EQ(t["rows"].size(), 68u);
  int steep = 0;
  for (const auto& row : t["rows"])
    if (row["steep_view_weight"].get<double>() < 1.0) {
      ++steep;
      EXPECT_EQ(row["index"], "full+outline (mean)") << row;
    }
  EXPECT_EQ(steep, 12);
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
  const json sw = json::parse(r.out)["tables"]["galif_sweep"];
  ASSERT_EQ(sw["rows"].size(), 6u); // 3 vocabularies, 3 bandwidth settings
  int defaults = 0, best = 0;
  std::set<long long> words;
  for (const auto& row : sw["rows"]) {
    words.insert(row["vocabulary"].get<long long>());
    const std::string setting = row["setting"].get<std::string>();
    defaults += setting.find("default") != std::string::npos;
    best += setting.find("best on tuning") != std::string::npos;
    EXPECT_GT(row["tuning_queries"].get<long long>(), 0) << row;
    EXPECT_GT(row["test_queries"].get<long long>(), 0) << row;
    for (const char* m : {"tuning_p_at_1", "test_p_at_1", "tuning_dcg", "test_dcg"}) {
      EXPECT_GE(row[m].get<double>(), 0.0);
      EXPECT_LE(row[m].get<double>(), 1.0);
    }
  }
  EXPECT_EQ(defaults, 1);
  EXPECT_EQ(best, 1);
  EXPECT_EQ(words.size(), 3u);
  const CliRun refused = sketchbench("bench retrieval --quick --dataset cgal --descriptor d2 --galif-sweep", dir);
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("--galif-sweep"), std::string::npos) << refused.err;
}

// The default project's sample sketch (a standing figure, front view) against
// the default index of the CGAL set: GALIF alone ranks the edge-on turbine
// blade first; with the region layout a human template is among the first
// three (measured: homer 0.588, camel 0.586, triceratops: the camel's rear
// view encloses nearly the sample's region, so the test asks for the first
// three, not the first; docs/methods/sketch-retrieval.md).
