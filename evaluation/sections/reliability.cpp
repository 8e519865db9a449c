// Report section "reliability" (issue 7): SIGKILL during the save of a large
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
  if (auto sc = scaleTable(source / "reports" / "scale" / "scale.json")) r.tables.push_back(*sc);
  else r.summary += " No scale run (reports/scale/scale.json): run evaluation/scale/sharded_index.sh.";
  return r;
}

} // namespace sb
