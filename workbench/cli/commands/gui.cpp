// sketchbench gui: the workbench (workbench/app).
#include <cstdio>

#include "workbench/app/gui_main.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/offscreen_renderer.h"

namespace sb::cli {
namespace {

class GuiCommand final : public Subcommand {
public:
  explicit GuiCommand(CLI::App& app) : Subcommand(app.add_subcommand("gui", "open the workbench (needs an X display)")) {
    sub_->add_option("--project", o_.project, "project file to open (default: the embedded default project)");
    sub_->add_option("--workspace", o_.workspace, "workspace to open: Template, Hybrid, Boxes or Retrieval (default: the last one)")
        ->transform(CLI::IsMember({"Template", "Hybrid", "Boxes", "Retrieval"}, CLI::ignore_case));
    sub_->add_option("--screenshot", o_.screenshot, "save a PNG of the whole window after loading, then quit");
    sub_->add_option("--quit-after", o_.quitAfterMs, "quit after MS milliseconds (with --screenshot: when to take it)");
    sub_->add_flag("--no-recover", o_.noRecover, "ignore an autosave left by a crashed session");
    sub_->add_flag("--recover", o_.recover, "open the autosave left by a crashed session without asking")->excludes("--no-recover");
  }

  int run(const RunContext& ctx) override {
    if (!sb::hasDisplay()) {
      std::fprintf(stderr, "sketchbench: error: the workbench needs an X display; run 'xvfb-run -a sketchbench gui' "
                           "or use 'sketchbench report' for headless work\n");
      return 1;
    }
    return sb::app::runGui(o_, ctx.argc, ctx.argv);
  }

private:
  sb::app::GuiOptions o_;
};

} // namespace

std::unique_ptr<Command> makeGuiCommand(CLI::App& app) { return std::make_unique<GuiCommand>(app); }

} // namespace sb::cli
