// sketchbench: the command line of SketchBench. Each subcommand (one file
// under commands/) assembles the same pipeline the GUI uses; results are JSON
// on stdout or in --out; errors are one line on stderr and an exit status
// naming their class (exit_status.h: 2 bad argument, 3 file not found, ...),
// and CLI11's own codes (100 and above) for unparsable command lines.
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>
#include <vtkOutputWindow.h>

#include "algorithms/core/error.h"
#include "workbench/cli/commands/command.h"
#include "workbench/cli/exit_status.h"

namespace {

std::string commandLine(int argc, char** argv) {
  std::string s = "sketchbench";
  for (int i = 1; i < argc; ++i) s += std::string(" ") + argv[i];
  return s;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"SketchBench: sketch-based 3D character modelling workbench and benchmarks"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sketchbench 0.1.0");
  app.footer(sb::cli::exitStatusTable());
  const sb::cli::CommandList commands = sb::cli::registerCommands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  // VTK's own messages go to stderr as lines, never to a popup window.
  vtkOutputWindow::GetInstance()->SetDisplayModeToAlwaysStdErr();

  const sb::cli::RunContext ctx{argc, argv, commandLine(argc, argv)};
  try {
    for (const auto& c : commands)
      if (c->parsed()) return c->run(ctx);
  } catch (const sb::Error& e) {
    std::fprintf(stderr, "sketchbench: error: %s\n", e.what());
    return sb::cli::exitStatus(e.code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sketchbench: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
