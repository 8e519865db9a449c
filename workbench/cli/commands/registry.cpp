#include <CLI/CLI.hpp>

#include "workbench/cli/commands/command.h"

namespace sb::cli {

CommandList registerCommands(CLI::App& app) {
  CommandList all;
  for (auto make : {makeGuiCommand, makeInfoCommand, makeConvertCommand, makeRenderCommand, makeContoursCommand, makeSessionCommand,
                    makeDeformCommand, makeSkeletonCommand, makeTemplatesCommand, makeSfsCommand, makeDetailCommand,
                    makePrimitivesCommand, makeReportCommand, makeBoxesCommand, makeBenchCommand, makeFiltersCommand, makeFilterCommand, makePipelineCommand, makeRetrievalCommands,
                    makeModelCommands, makeScenarioCommand})
    all.push_back(make(app));
  return all;
}

} // namespace sb::cli
