// Report section "reliability": SIGKILL during the save of a large
// project, measured inside the report run (evaluation/crash_safety.h); and the
// figures of the runs too long for a report, read from the files they leave:
// fuzzing (build-fuzz/fuzz-log.tsv, written by ./run fuzz: summed per
// target) and the sharded 10,000-model index
// (reports/scale/scale.json, written by evaluation/scale/sharded_index.sh).
// The sanitizer runs (./run test --sanitize) are read from the log they leave
// (build-fuzz/sanitize-log.tsv): tests, failures and duration of each run.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <map>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "evaluation/crash_safety.h"
#include "evaluation/report.h"

namespace sb {

namespace {

// ./run fuzz's log summed per target (a line per run: time, target, seconds,
// executions, crash files new in that run, coverage in edges): runs, total
// seconds and executions, crashes found, the largest coverage reached.
std::optional<ResultsTable> fuzzTable(const std::filesystem::path& log) {
  std::ifstream in(log);
  if (!in) return std::nullopt;
  const auto num = [](const std::string& x) {
    try {
      return static_cast<long long>(std::stoll(x));
    } catch (const std::exception&) {
      return 0LL;
    }
  };
  struct Total {
    long long runs = 0, seconds = 0, executions = 0, crashes = 0, coverage = 0;
    std::string last;
  };
  std::map<std::string, Total> totals;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, '\t');) f.push_back(x);
    if (f.size() != 6) continue;
    Total& t = totals[f[1]];
    ++t.runs;
    t.seconds += num(f[2]);
    t.executions += num(f[3]);
    t.crashes += num(f[4]);
    t.coverage = std::max(t.coverage, num(f[5]));
    t.last = f[0];
  }
  if (totals.empty()) return std::nullopt;
  ResultsTable t;
  t.name = "fuzzing";
  t.title = "libFuzzer runs (./run fuzz NAME SECONDS; clang-14, ASan + UBSan), summed per target over every run in the log";
  t.source = log.string();
  t.addColumn("target").addColumn("runs").addColumn("seconds", "s").addColumn("executions").addColumn("crashes").addColumn("coverage_edges").addColumn("last_run");
  for (const auto& [target, x] : totals)
    t.addRow({{"target", target}, {"runs", x.runs}, {"seconds", x.seconds}, {"executions", x.executions}, {"crashes", x.crashes}, {"coverage_edges", x.coverage}, {"last_run", x.last}});
  return t;
}

// ./run test --sanitize's log: a line per complete run (time, tests, failed, seconds).
std::optional<ResultsTable> sanitizerTable(const std::filesystem::path& log) {
  std::ifstream in(log);
  if (!in) return std::nullopt;
  ResultsTable t;
  t.name = "sanitizers";
  t.title = "./run test --sanitize: the unit, CLI and fuzz-replay tests under ASan + UBSan (clang-14), each complete run";
  t.source = log.string();
  t.addColumn("run").addColumn("tests").addColumn("failed").addColumn("seconds", "s");
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, '\t');) f.push_back(x);
    if (f.size() != 4) continue;
    try {
      t.addRow({{"run", f[0]}, {"tests", std::stoll(f[1])}, {"failed", std::stoll(f[2])}, {"seconds", std::stoll(f[3])}});
    } catch (const std::exception&) {
      continue; // a damaged line: the others still count
    }
  }
  if (t.rows.empty()) return std::nullopt;
  return t;
}

std::optional<ResultsTable> scaleTable(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("models")) return std::nullopt;
  ResultsTable t;
  t.name = "scale_index";
  t.title = "Sharded retrieval index (evaluation/scale/sharded_index.sh: variants:N, GNU parallel, merge, query)";
  t.source = file.string();
  t.addColumn("models").addColumn("shards").addColumn("parallel_jobs").addColumn("build_s", "s").addColumn("models_per_s")
      .addColumn("merge_s", "s").addColumn("bytes_per_model", "B").addColumn("query_ms", "ms");
  t.addRow({{"models", j.value("models", 0LL)}, {"shards", j.value("shards", 0LL)}, {"parallel_jobs", j.value("parallel_jobs", 0LL)},
            {"build_s", j.value("build_s", 0.0)}, {"models_per_s", j.value("models_per_s", 0.0)}, {"merge_s", j.value("merge_s", 0.0)},
            {"bytes_per_model", j.value("bytes_per_model", 0LL)}, {"query_ms", j.value("query_ms_median", 0.0)}});
  return t;
}

// A JSON object written by a run outside the report (the GUI test's soak and
// autosave trials, evaluation/scale/large_mesh.sh); nullopt when absent or damaged.
std::optional<nlohmann::json> readFigures(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

// One row of `keys` (column name, unit) from a figures object; missing keys stay empty.
ResultsTable figuresTable(const std::string& name, const std::string& title, const std::filesystem::path& source,
                          const nlohmann::json& j, const std::vector<std::pair<std::string, std::string>>& keys) {
  ResultsTable t;
  t.name = name;
  t.title = title;
  t.source = source.string();
  std::map<std::string, Cell> row;
  for (const auto& [key, unit] : keys) {
    t.addColumn(key, unit);
    if (!j.contains(key)) continue;
    const nlohmann::json& v = j[key];
    if (v.is_number_integer()) row[key] = v.get<long long>();
    else if (v.is_number()) row[key] = v.get<double>();
    else if (v.is_boolean()) row[key] = std::string(v.get<bool>() ? "yes" : "no");
    else if (v.is_string()) row[key] = v.get<std::string>();
  }
  t.addRow(row);
  return t;
}

// The 1M+ triangle pipeline (evaluation/scale/large_mesh.sh): a row per step.
std::optional<ResultsTable> largeMeshTable(const std::filesystem::path& file) {
  const auto j = readFigures(file);
  if (!j || !j->contains("steps") || !(*j)["steps"].is_array()) return std::nullopt;
  ResultsTable t;
  t.name = "large_mesh";
  t.title = "One mesh of " + std::to_string(j->value("triangles", 0LL)) +
            " triangles (the CGAL man, Loop-subdivided) through LME, contours and export (evaluation/scale/large_mesh.sh)";
  t.source = file.string();
  t.addColumn("step").addColumn("wall_s", "s").addColumn("peak_rss_mb", "MiB").addColumn("detail");
  for (const auto& s : (*j)["steps"]) {
    if (!s.is_object()) continue;
    std::string detail;
    if (s.contains("setup_ms")) detail = "setup " + std::to_string(s.value("setup_ms", 0.0) / 1000.0).substr(0, 5) + " s, solve " +
                                         std::to_string(s.value("solve_ms", 0.0) / 1000.0).substr(0, 5) + " s, " +
                                         std::to_string(s.value("region_vertices", 0LL)) + " region vertices";
    if (s.contains("curves")) detail = std::to_string(s.value("curves", 0LL)) + " curves";
    if (s.contains("obj_mb")) detail = std::to_string(s.value("obj_mb", 0.0)).substr(0, 5) + " MB OBJ";
    t.addRow({{"step", s.value("step", std::string())}, {"wall_s", s.value("wall_s", 0.0)},
              {"peak_rss_mb", s.value("peak_rss_mb", 0.0)}, {"detail", detail}});
  }
  return t;
}

// docs/bad-input.md: the rows of the catalogue per class (its first column),
// each naming the test that covers it.
std::optional<ResultsTable> badInputTable(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::map<std::string, long long> rows, tested;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| ", 0) != 0) continue;
    const std::size_t end = line.find(" |", 2);
    if (end == std::string::npos) continue;
    const std::string cls = line.substr(2, end - 2);
    if (cls == "level" || cls.find("---") != std::string::npos) continue; // the header
    ++rows[cls];
    // The last cell names the test: `Suite.Name` (or a script) in backticks.
    const std::size_t last = line.find_last_of('|');
    const std::size_t before = last == 0 ? std::string::npos : line.find_last_of('|', last - 1);
    if (before != std::string::npos && line.find('`', before) < last) ++tested[cls];
  }
  if (rows.empty()) return std::nullopt;
  ResultsTable t;
  t.name = "bad_input";
  t.title = "Bad-input catalogue (docs/bad-input.md): rows per class, each with the test that covers it";
  t.source = file.string();
  t.addColumn("class").addColumn("rows").addColumn("rows_with_a_test");
  for (const auto& [cls, n] : rows) t.addRow({{"class", cls}, {"rows", n}, {"rows_with_a_test", tested[cls]}});
  return t;
}

} // namespace

SectionResult reliabilitySection(const ReportContext& ctx) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sketchbench-reliability-" + std::to_string(std::random_device{}()));
  fs::create_directories(dir);
  const int trials = ctx.quick ? 30 : 200;
  reportProgress(ctx.progress, 0.0, "reliability: kill during save");
  KillDuringSaveStats s;
  try {
    s = killDuringSaveTrials(dir.string(), trials, 3000, 2026);
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
  fs::remove_all(dir);
  ResultsTable t;
  t.name = "kill_during_save";
  t.title = "SIGKILL at a random moment while a large project is saved over and over (two versions alternating)";
  t.source = ctx.command.empty() ? "sketchbench report --section reliability" : ctx.command;
  t.addColumn("trials").addColumn("intact").addColumn("failures").addColumn("interrupted_saves").addColumn("project_mb", "MiB")
      .addColumn("ms_per_save", "ms");
  t.addRow({{"trials", static_cast<long long>(s.trials)},
            {"intact", static_cast<long long>(s.intact)},
            {"failures", static_cast<long long>(s.failures)},
            {"interrupted_saves", static_cast<long long>(s.interruptedSaves)},
            {"project_mb", s.projectMb},
            {"ms_per_save", s.meanSaveMs}});
  SectionResult r;
  r.summary = "Saves write a temporary file next to the project, fsync it, rename it over the project and fsync the folder "
              "(atomicWriteFile). A child process saves a 3,000-primitive project in a loop, alternating two versions, and is "
              "killed with SIGKILL after a random delay; the project must then load and be one of the two versions. "
              "Interrupted saves: kills that left the temporary file behind (the kill landed inside a write). Goal: 0 failures." +
              (s.firstFailure.empty() ? std::string() : " First failure: " + s.firstFailure + ".");
  r.tables = {t};
  const std::filesystem::path source(SB_SOURCE_DIR);
  if (auto f = fuzzTable(source / "build-fuzz" / "fuzz-log.tsv")) r.tables.push_back(*f);
  else r.summary += " No fuzzing log (build-fuzz/fuzz-log.tsv): run ./run fuzz NAME [SECONDS].";
  if (auto sz = sanitizerTable(source / "build-fuzz" / "sanitize-log.tsv")) r.tables.push_back(*sz);
  else r.summary += " No sanitizer run (build-fuzz/sanitize-log.tsv): run ./run test --sanitize.";
  if (auto b = badInputTable(source / "docs" / "bad-input.md")) r.tables.push_back(*b);
  // The GUI test records its trial figures in the build tree, never in the sources.
  const fs::path figures = fs::path(SB_BINARY_DIR) / "reports" / "reliability";
  if (auto j = readFigures(figures / "autosave_kill.json"))
    r.tables.push_back(figuresTable("autosave_kill", "SIGKILL of a workbench while it autosaves (GUI test autosaveSurvivesSigkillAndIsRecovered)",
                                    figures / "autosave_kill.json", *j,
                                    {{"trials", ""}, {"intact", ""}, {"failures", ""}, {"interrupted_saves", ""}, {"max_strokes", ""},
                                     {"autosave_mb", "MB"}, {"recorded", ""}}));
  else r.summary += " No autosave trial figures (" + (figures / "autosave_kill.json").string() + "): run the GUI test.";
  if (auto j = readFigures(figures / "soak.json"))
    r.tables.push_back(figuresTable("soak", "GUI soak: seeded random actions, then undo to the start (GUI test soakRandomActionsUndoToTheStart; SKETCHBENCH_SOAK_ACTIONS)",
                                    figures / "soak.json", *j,
                                    {{"actions", ""}, {"refused", ""}, {"saves", ""}, {"unions", ""}, {"rss_start_mib", "MiB"},
                                     {"rss_end_mib", "MiB"}, {"undo_to_start_exact", ""}, {"recorded", ""}}));
  else r.summary += " No soak figures (" + (figures / "soak.json").string() + "): run the GUI test.";
  if (auto lm = largeMeshTable(source / "reports" / "scale" / "large_mesh.json")) r.tables.push_back(*lm);
  else r.summary += " No large-mesh run (reports/scale/large_mesh.json): run evaluation/scale/large_mesh.sh.";
  if (auto sc = scaleTable(source / "reports" / "scale" / "scale.json")) r.tables.push_back(*sc);
  else r.summary += " No scale run (reports/scale/scale.json): run evaluation/scale/sharded_index.sh.";
  return r;
}

} // namespace sb
