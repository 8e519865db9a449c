// sketchbench filter NAME --input FILE... --set Name=value... --out FILE...:
// one registered filter (workbench/filters/filter_registry.h) run headless on
// files. The inputs fill the filter's input ports in order (a repeatable port
// takes the rest); the outputs are written port by port; --session gives a
// template session to the filters that read one. The same filter objects as
// the workbench's pipelines, with their own property tables: what the GUI
// shows under a node is what --set takes.
#include <algorithm>
#include <iostream>

#include <vtkAlgorithm.h>
#include <vtkDataObject.h>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"
#include "algorithms/core/session.h"
#include "algorithms/core/timer.h"
#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/data_io.h"
#include "workbench/filters/filter_registry.h"
#include "workbench/filters/pipeline_util.h"

namespace sb::cli {
namespace {

std::string portList(const std::vector<sb::FilterPort>& ports) {
  std::string s;
  for (std::size_t i = 0; i < ports.size(); ++i)
    s += (i ? ", " : "") + std::to_string(i) + ": " + ports[i].dataType + (ports[i].optional ? " (optional)" : "") +
         (ports[i].repeatable ? " (one or more)" : "");
  return s.empty() ? "none" : s;
}

// Which --input goes to which port: one per port in order, a repeatable port
// taking all that remain, optional ports allowed to stay empty at the end.
std::vector<std::vector<std::string>> assignInputs(const sb::FilterDescription& d, const std::vector<std::string>& files) {
  std::vector<std::vector<std::string>> byPort(d.inputs.size());
  std::size_t next = 0;
  for (std::size_t p = 0; p < d.inputs.size(); ++p) {
    const sb::FilterPort& port = d.inputs[p];
    if (port.repeatable)
      while (next < files.size()) byPort[p].push_back(files[next++]);
    else if (next < files.size())
      byPort[p].push_back(files[next++]);
    if (byPort[p].empty() && !port.optional)
      throw sb::Error(sb::ErrorCode::InvalidArgument, d.info->name + " needs an --input for port " + std::to_string(p) + " (" +
                                                          port.dataType + "); its input ports: " + portList(d.inputs));
  }
  if (next < files.size())
    throw sb::Error(sb::ErrorCode::InvalidArgument, d.info->name + " takes " + std::to_string(next) + " --input file(s), " +
                                                        std::to_string(files.size()) + " were given; its input ports: " + portList(d.inputs));
  return byPort;
}

// The extensions a port's data can be written as (data_io.h), checked before the run.
void checkOutputFile(const std::string& dataType, const std::string& file) {
  const std::string ext = sb::fileExtension(file);
  const std::vector<std::string> ok = sb::writableExtensions(dataType);
  if (std::find(ok.begin(), ok.end(), ext) != ok.end()) return;
  std::string list;
  for (const auto& e : ok) list += (list.empty() ? "" : ", ") + e;
  throw sb::Error(sb::ErrorCode::InvalidArgument, "--out " + file + ": " + dataType + " is written as " + (list.empty() ? "nothing" : list));
}

class FilterCommand final : public Subcommand {
public:
  explicit FilterCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("filter", "run one SketchBench filter on files: inputs by port, properties by name "
                                                "(`sketchbench filters NAME` lists them)")) {
    sub_->add_option("NAME", name_, "the filter, e.g. vtkSbMeshClean")->required();
    sub_->add_option("--input,-i", inputs_,
                     "an input file per input port, in port order (poly data: vtp, obj, ply, stl, off; "
                     "images: vti, png, tif, pgm, jpg, gif)");
    sub_->add_option("--set", sets_, "Name=value: a property of the filter (repeatable)");
    sub_->add_option("--session", session_, "a template session JSON, for the filters that read one (contour correspondence, skeleton)");
    sub_->add_option("--out,-o", outs_, "an output file per output port, in port order (poly data: vtp, or obj/ply/stl/off for a "
                                        "triangle mesh; images: vti, or png/tif for the scalars)")
        ->required();
    sub_->add_option("--json", json_, "write the summary (properties, outputs, their field data) here instead of stdout");
  }

  int run(const RunContext&) override {
    const sb::FilterInfo& info = sb::findFilter(name_);
    const sb::FilterDescription d = sb::describeFilter(info);
    vtkSmartPointer<vtkAlgorithm> filter = info.create();
    sb::PropertyTable& table = sb::propertiesOf(filter).properties();

    // Everything the user typed is checked before a file is read.
    for (const std::string& s : sets_) {
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0)
        throw sb::Error(sb::ErrorCode::InvalidArgument, "--set '" + s + "': expected Name=value");
      table.setFromString(s.substr(0, eq), s.substr(eq + 1));
    }
    if (outs_.size() > d.outputs.size())
      throw sb::Error(sb::ErrorCode::InvalidArgument, name_ + " has " + std::to_string(d.outputs.size()) + " output port(s), " +
                                                          std::to_string(outs_.size()) + " --out files were given");
    for (std::size_t p = 0; p < outs_.size(); ++p) checkOutputFile(d.outputs[p].dataType, outs_[p]);
    auto* consumer = dynamic_cast<sb::SessionConsumer*>(filter.Get());
    if (!session_.empty() && !consumer)
      throw sb::Error(sb::ErrorCode::InvalidArgument, name_ + " reads no session; --session is for the filters that do");
    if (session_.empty() && consumer)
      throw sb::Error(sb::ErrorCode::InvalidArgument, name_ + " reads a template session (strokes, guided contours, joint pairs): give --session FILE");
    const auto byPort = assignInputs(d, inputs_);

    ojson inputs = ojson::array();
    for (std::size_t p = 0; p < byPort.size(); ++p)
      for (const std::string& file : byPort[p]) {
        vtkSmartPointer<vtkDataObject> data = sb::readDataFile(file, d.inputs[p].dataType);
        if (d.inputs[p].repeatable) filter->AddInputDataObject(static_cast<int>(p), data);
        else filter->SetInputDataObject(static_cast<int>(p), data);
        inputs.push_back({{"port", p}, {"file", file}});
      }
    if (consumer && !session_.empty()) consumer->SetSession(sb::loadSession(session_));

    sb::Timer timer;
    sb::updateOrThrow(filter, name_);
    const double ms = timer.milliseconds();

    ojson outputs = ojson::array();
    for (std::size_t p = 0; p < outs_.size(); ++p) {
      vtkDataObject* out = filter->GetOutputDataObject(static_cast<int>(p));
      sb::writeDataFile(out, outs_[p]);
      outputs.push_back(dataObjectJson(out, outs_[p]));
    }
    ojson props = ojson::object();
    for (const auto& s : table.specs()) props[s.name] = toString(table.get(s.name));
    emit({{"filter", name_}, {"label", d.displayName}, {"properties", props}, {"inputs", inputs}, {"outputs", outputs}, {"ms", ms}},
         json_);
    return 0;
  }

private:
  std::string name_, session_, json_;
  std::vector<std::string> inputs_, sets_, outs_;
};

} // namespace

std::unique_ptr<Command> makeFilterCommand(CLI::App& app) { return std::make_unique<FilterCommand>(app); }

} // namespace sb::cli
