// sketchbench filters [NAME] [--json | --markdown]: the filter registry
// (workbench/filters/filter_registry.h): every SketchBench VTK filter with
// its category, ports and parameters. --markdown writes the parameter tables
// of docs/methods/ (a test keeps them in step).
#include <cctype>
#include <iostream>

#include "workbench/cli/commands/common.h"
#include "workbench/cli/commands/schema_options.h"
#include "workbench/cli/commands/subcommand.h"
#include "workbench/filters/filter_registry.h"

namespace sb::cli {
namespace {

std::string portsText(const std::vector<sb::FilterPort>& ports) {
  std::string s;
  for (const auto& p : ports) s += (s.empty() ? "" : ", ") + p.dataType + (p.optional ? " (optional)" : "") + (p.repeatable ? " (repeatable)" : "");
  return s.empty() ? "none" : s;
}

std::string rangeText(const sb::PropertySpec& s) {
  switch (s.type) {
  case sb::PropertyType::Int:
  case sb::PropertyType::Double: return toString(s.min) + " to " + toString(s.max);
  case sb::PropertyType::Enum: {
    std::string c;
    for (const auto& ch : s.choices) c += (c.empty() ? "" : ", ") + ch;
    return c;
  }
  case sb::PropertyType::Bool: return "true, false";
  case sb::PropertyType::String: return "text";
  }
  return {};
}

ojson filterJson(const sb::FilterDescription& d) {
  ojson props = ojson::array();
  for (const auto& s : d.properties) {
    ojson p = {{"name", s.name}, {"label", s.label}, {"type", sb::paramTypeName(s.type)}, {"default", toString(s.defaultValue)},
               {"unit", s.unit}, {"doc", s.doc}, {"reference", s.reference}};
    if (s.type == sb::PropertyType::Int || s.type == sb::PropertyType::Double) p["range"] = {s.min, s.max};
    if (s.type == sb::PropertyType::Enum) p["choices"] = s.choices;
    props.push_back(p);
  }
  ojson in = ojson::array(), out = ojson::array();
  for (const auto& p : d.inputs) in.push_back({{"type", p.dataType}, {"optional", p.optional}, {"repeatable", p.repeatable}});
  for (const auto& p : d.outputs) out.push_back({{"type", p.dataType}});
  return {{"name", d.info->name}, {"label", d.displayName}, {"category", d.info->category}, {"doc", d.info->doc},
          {"inputs", in}, {"outputs", out}, {"properties", props}};
}

// A table cell: a '|' in the text (e.g. |u|^2) would end the cell.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string markdown(const sb::FilterDescription& d) {
  std::string doc = d.info->doc;
  if (!doc.empty()) doc[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(doc[0])));
  std::string s = "### " + d.displayName + " (`" + d.info->name + "`)\n\n" + doc + ". Inputs: " + portsText(d.inputs) +
                  "; outputs: " + portsText(d.outputs) + ".\n\n";
  if (d.properties.empty()) return s + "No parameters.\n";
  s += "| Property | Default | Range | Unit | What it does | Reference |\n|---|---|---|---|---|---|\n";
  for (const auto& p : d.properties)
    s += "| " + p.name + " | " + cell(toString(p.defaultValue)) + " | " + cell(rangeText(p)) + " | " + cell(p.unit) + " | " +
         cell(p.doc) + " | " + cell(p.reference) + " |\n";
  return s;
}

class FiltersCommand final : public Subcommand {
public:
  explicit FiltersCommand(CLI::App& app)
      : Subcommand(app.add_subcommand("filters", "list the SketchBench VTK filters: category, ports and parameters")) {
    sub_->add_option("NAME", name_, "only this filter (e.g. vtkSbShapeFromShading)");
    auto* json = sub_->add_flag("--json", json_, "as JSON");
    sub_->add_flag("--markdown", markdown_, "as the Markdown parameter tables of docs/methods/")->excludes(json);
  }

  int run(const RunContext&) override {
    std::vector<const sb::FilterInfo*> chosen;
    if (!name_.empty()) chosen.push_back(&sb::findFilter(name_));
    else
      for (const auto& f : sb::filterRegistry()) chosen.push_back(&f);
    if (json_) {
      ojson all = ojson::array();
      for (const auto* f : chosen) all.push_back(filterJson(sb::describeFilter(*f)));
      emit({{"filters", all}}, "");
    } else if (markdown_) {
      for (const auto* f : chosen) std::cout << markdown(sb::describeFilter(*f)) << "\n";
    } else {
      for (const auto* f : chosen) {
        const sb::FilterDescription d = sb::describeFilter(*f);
        std::cout << d.info->name << "  [" << d.info->category << "]  " << d.displayName << "\n  " << d.info->doc << "\n  in: "
                  << portsText(d.inputs) << "; out: " << portsText(d.outputs) << "\n";
        for (const auto& p : d.properties)
          std::cout << "    " << p.name << " = " << toString(p.defaultValue) << "  (" << rangeText(p) << ")  " << p.doc << "\n";
      }
    }
    return 0;
  }

private:
  std::string name_;
  bool json_ = false, markdown_ = false;
};

} // namespace

std::unique_ptr<Command> makeFiltersCommand(CLI::App& app) { return std::make_unique<FiltersCommand>(app); }

} // namespace sb::cli
