#pragma once
// Command-line options generated from a method's parameter schema
// (algorithms/core/param_schema.h): one --kebab-case option per parameter
// (LightX -> --light-x), its help from the schema's label, doc, default,
// range and reference. The values are applied after parsing, through the
// schema's checks, so a bad value is an sb::Error naming the parameter.
#include <cctype>
#include <map>
#include <set>
#include <string>

#include <CLI/CLI.hpp>

#include "algorithms/core/param_schema.h"

namespace sb::cli {

// "TsaiShahIterations" -> "tsai-shah-iterations".
inline std::string optionName(const std::string& name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (std::isupper(c) && i > 0) out += '-';
    out += static_cast<char>(std::tolower(c));
  }
  return out;
}

inline std::string optionHelp(const ParamSpec& s) {
  std::string h = s.doc.empty() ? s.label : s.doc;
  h += " [default " + toString(s.defaultValue);
  if (s.type == ParamType::Int || s.type == ParamType::Double) h += "; " + toString(s.min) + " to " + toString(s.max);
  if (s.type == ParamType::Enum) {
    std::string c;
    for (const auto& ch : s.choices) c += (c.empty() ? "" : ", ") + ch;
    h += "; " + c;
  }
  if (!s.unit.empty()) h += "; " + s.unit;
  h += "]";
  if (!s.reference.empty()) h += " (" + s.reference + ")";
  return h;
}

// The options of `schema` on `sub`; apply() sets the given ones on a Params.
template <class P> class SchemaOptions {
public:
  // `prefix` tells apart methods whose parameters share a name ("lme-" gives
  // --lme-handle-weight); `skip` leaves out parameters the command already has
  // an option for. `group` heads the options in --help.
  SchemaOptions(CLI::App* sub, const ParamSchema<P>& schema, const std::string& prefix = {},
                const std::set<std::string>& skip = {}, const std::string& group = "Options")
      : schema_(schema) {
    for (const auto& f : schema.fields()) {
      const std::string name = f.spec.name;
      if (skip.count(name)) continue;
      sub->add_option_function<std::string>(
             "--" + prefix + optionName(name), [this, name](const std::string& v) { given_[name] = v; }, optionHelp(f.spec))
          ->group(group);
    }
  }
  // As if the user gave NAME=TEXT (shorthands such as --light X,Y,Z).
  void give(const std::string& name, const std::string& text) { given_[name] = text; }
  bool given(const std::string& name) const { return given_.count(name) > 0; }
  void apply(P& params) const {
    for (const auto& [name, text] : given_) schema_.setFromString(params, name, text);
  }

private:
  const ParamSchema<P>& schema_;
  std::map<std::string, std::string> given_;
};

} // namespace sb::cli
