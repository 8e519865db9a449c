// sketchbench report: every benchmark section into one report folder (HTML, JSON, CSV, charts).
#include <cstdio>
#include <filesystem>

#include "evaluation/report.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/offscreen_renderer.h"

namespace fs = std::filesystem;

namespace sb::cli {
namespace {

class ReportCommand final : public Subcommand {
public:
  explicit ReportCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("report", "run the benchmarks and write the report (needs an X display for charts)")) {
    sub_->add_option("--out", o_.outDir, "report folder");
    sub_->add_flag("--quick", o_.quick, "fewer meshes and repeats (CI-sized)");
    sub_->add_option("--section", o_.only,
                     "only these sections (repeatable): environment, mesh_io, deformation, boxes, sfs, retrieval, "
                     "sketch_retrieval, modelling, reliability");
    sub_->add_option("--dataset", o_.dataset, "data set for the sections that read meshes (default: cgal)");
  }

  int run(const RunContext& ctx) override {
    sb::requireDisplay("sketchbench report (its charts)");
    o_.command = ctx.commandLine;
    const sb::ReportOutcome r = sb::writeReport(o_, stderrProgress());
    ojson failed = ojson::array();
    for (const auto& f : r.failedSections) failed.push_back(f);
    emit({{"out", fs::absolute(o_.outDir).string()}, {"files", r.files}, {"failed_sections", failed}}, "");
    for (const auto& f : r.failedSections) std::fprintf(stderr, "sketchbench: error: section %s\n", f.c_str());
    return r.failedSections.empty() ? 0 : 1;
  }

private:
  sb::ReportOptions o_;
};

} // namespace

std::unique_ptr<Command> makeReportCommand(CLI::App& app) { return std::make_unique<ReportCommand>(app); }

} // namespace sb::cli
