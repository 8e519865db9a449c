#pragma once
// The subcommands of sketchbench, one file each under commands/: an options
// struct, its registration with CLI11 and its run. main.cpp only registers
// them (registerCommands), runs the one given and turns errors into exit
// statuses. A subcommand assembles what the workbench assembles: algorithms
// through the filters and pipelines, figures from evaluation/, pictures from
// the renderer; no algorithm or drawing code of its own.
#include <memory>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace sb::cli {

struct RunContext {
  int argc = 0;
  char** argv = nullptr;
  std::string commandLine; // "sketchbench ARGS...", for reports
};

class Command {
public:
  virtual ~Command() = default;
  virtual bool parsed() const = 0;           // this subcommand (or one of its own) was given
  virtual int run(const RunContext& ctx) = 0; // its exit status; throws sb::Error on bad input or failure
};

using CommandList = std::vector<std::unique_ptr<Command>>;

// Every subcommand, registered with `app` in the order --help lists them.
CommandList registerCommands(CLI::App& app);

// One factory per file.
std::unique_ptr<Command> makeGuiCommand(CLI::App& app);        // gui.cpp
std::unique_ptr<Command> makeInfoCommand(CLI::App& app);       // info.cpp
std::unique_ptr<Command> makeConvertCommand(CLI::App& app);    // convert.cpp
std::unique_ptr<Command> makeRenderCommand(CLI::App& app);     // render.cpp
std::unique_ptr<Command> makeContoursCommand(CLI::App& app);   // contours.cpp
std::unique_ptr<Command> makeSessionCommand(CLI::App& app);    // session.cpp
std::unique_ptr<Command> makeDeformCommand(CLI::App& app);     // deform.cpp
std::unique_ptr<Command> makeSkeletonCommand(CLI::App& app);   // skeleton.cpp
std::unique_ptr<Command> makeTemplatesCommand(CLI::App& app);  // templates.cpp
std::unique_ptr<Command> makeSfsCommand(CLI::App& app);        // sfs.cpp
std::unique_ptr<Command> makeDetailCommand(CLI::App& app);     // detail.cpp
std::unique_ptr<Command> makePrimitivesCommand(CLI::App& app); // primitives.cpp
std::unique_ptr<Command> makeReportCommand(CLI::App& app);     // report.cpp
std::unique_ptr<Command> makeBoxesCommand(CLI::App& app);      // boxes.cpp
std::unique_ptr<Command> makeBenchCommand(CLI::App& app);      // bench.cpp
std::unique_ptr<Command> makeFiltersCommand(CLI::App& app);    // filters.cpp
std::unique_ptr<Command> makeFilterCommand(CLI::App& app);     // filter.cpp
std::unique_ptr<Command> makePipelineCommand(CLI::App& app);   // pipeline.cpp: run, show
std::unique_ptr<Command> makeRetrievalCommands(CLI::App& app); // retrieval.cpp: index, retrieve, frames, views
std::unique_ptr<Command> makeModelCommands(CLI::App& app);     // model.cpp: model, sketchset
std::unique_ptr<Command> makeScenarioCommand(CLI::App& app);   // scenario.cpp: list, run, make

} // namespace sb::cli
