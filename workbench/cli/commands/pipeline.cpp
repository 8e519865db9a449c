// sketchbench pipeline run|show FILE: a saved pipeline graph (a pipeline JSON,
// workbench/project/pipeline_graph.h, or a project's filter chain) executed
// headless by the same PipelineRunner and filters as everywhere else; every
// filter node's every output written to --out.
#include <filesystem>
#include <iostream>
#include <optional>

#include <vtkAlgorithm.h>
#include <vtkDataObject.h>
#include <vtkImageData.h>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "workbench/project/pipeline_graph.h"
#include "workbench/project/project.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/data_io.h"
#include "workbench/filters/pipeline_runner.h"

namespace sb::cli {
namespace {

// A pipeline file, or a project's graph (`project` then holds the project, whose session its session filters read).
sb::PipelineGraph loadGraph(const std::string& file, std::optional<sb::Project>& project) {
  if (sb::fileExtension(file) == "sbproj") {
    project = sb::loadProject(file);
    return sb::pipelineOfProject(*project);
  }
  return sb::loadPipeline(file);
}

ojson graphJson(const sb::PipelineGraph& g) {
  ojson nodes = ojson::array();
  for (int i : g.order()) {
    const sb::PipelineNode& n = g.nodes[static_cast<std::size_t>(i)];
    ojson j = {{"id", n.id}};
    if (n.isSource()) j["file"] = n.file;
    else j["filter"] = n.filter;
    ojson in = ojson::array();
    for (const auto& port : n.inputs) {
      ojson links = ojson::array();
      for (const auto& l : port) links.push_back(l.node + ":" + std::to_string(l.port));
      in.push_back(links);
    }
    j["inputs"] = in;
    ojson props = ojson::object();
    for (const auto& [k, v] : n.properties) props[k] = v;
    j["properties"] = props;
    nodes.push_back(j);
  }
  return nodes;
}

class PipelineCommand final : public Command {
public:
  explicit PipelineCommand(CLI::App& app) {
    sub_ = app.add_subcommand("pipeline", "pipeline graphs: run a saved one headless, or show its nodes in order");
    sub_->require_subcommand(1);
    run_ = sub_->add_subcommand("run", "run a pipeline (.json) or a project's pipeline (.sbproj) and write every filter's outputs");
    run_->add_option("FILE", file_, "the pipeline JSON or the project")->required();
    run_->add_option("--out", outDir_, "write every output here: NODE.vtp / NODE.vti (port 0), NODE.PORT.vtp ... (other ports)");
    run_->add_option("--progress", progress_, "progress on stderr: bar (a bar on a terminal, lines otherwise), json (one object per update), none")
        ->check(CLI::IsMember({"bar", "json", "none"}));
    run_->add_option("--json", json_, "write the summary here instead of stdout");
    show_ = sub_->add_subcommand("show", "the pipeline's nodes in execution order with their inputs and properties");
    show_->add_option("FILE", file_, "the pipeline JSON or the project")->required();
  }
  bool parsed() const override { return sub_->parsed(); }

  int run(const RunContext&) override {
    std::optional<sb::Project> project;
    const sb::PipelineGraph graph = loadGraph(file_, project);
    if (show_->parsed()) {
      emit({{"pipeline", file_}, {"nodes", graphJson(graph)}}, "");
      return 0;
    }
    sb::PipelineRunner runner(graph, project ? &*project : nullptr); // everything checked before anything runs
    if (!outDir_.empty()) std::filesystem::create_directories(outDir_);
    const sb::ProgressFn progress = progress_ == "json" ? jsonProgress() : progress_ == "bar" ? stderrProgress() : interruptOnly();
    runner.run(progress);
    ojson nodes = ojson::array();
    for (int i : graph.order()) {
      const sb::PipelineNode& n = graph.nodes[static_cast<std::size_t>(i)];
      if (n.isSource()) continue;
      ojson outs = ojson::array();
      for (int p = 0; p < runner.outputPorts(n.id); ++p) {
        vtkDataObject* data = runner.output(n.id, p);
        std::string file;
        if (!outDir_.empty()) {
          const std::string ext = vtkImageData::SafeDownCast(data) ? ".vti" : ".vtp";
          file = (std::filesystem::path(outDir_) / (n.id + (p ? "." + std::to_string(p) : std::string()) + ext)).string();
          sb::writeDataFile(data, file);
        }
        ojson o = dataObjectJson(data, file);
        o["port"] = p;
        outs.push_back(o);
      }
      nodes.push_back({{"id", n.id}, {"filter", n.filter}, {"ms", runner.milliseconds(n.id)}, {"outputs", outs}});
    }
    emit({{"pipeline", file_}, {"nodes", nodes}}, json_);
    return 0;
  }

private:
  CLI::App *sub_ = nullptr, *run_ = nullptr, *show_ = nullptr;
  std::string file_, outDir_, json_, progress_ = "none";
};

} // namespace

std::unique_ptr<Command> makePipelineCommand(CLI::App& app) { return std::make_unique<PipelineCommand>(app); }

} // namespace sb::cli
