// Report section "reliability" (issue 7): what the reliability work measures
// inside the report run itself. So far: SIGKILL during the save of a large
// project (evaluation/crash_safety.h). The sanitizer run (./run test
// --sanitize) reports through ctest, not here.
#include <filesystem>
#include <random>

#include "evaluation/crash_safety.h"
#include "evaluation/report.h"

namespace sb {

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
  return r;
}

} // namespace sb
