#include "workbench/filters/property_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "algorithms/core/error.h"

namespace sb {

PropertyTable& PropertyTable::add(PropertySpec spec, Getter get, Setter set) {
  if (has(spec.name)) throw Error(ErrorCode::Internal, "property '" + spec.name + "' declared twice");
  if (spec.label.empty()) spec.label = spec.name;
  specs_.push_back(std::move(spec));
  getters_.push_back(std::move(get));
  setters_.push_back(std::move(set));
  return *this;
}

PropertyTable& PropertyTable::addBool(const std::string& name, const std::string& label, bool def, const std::string& doc,
                                      std::function<bool()> get, std::function<void(bool)> set) {
  PropertySpec s{name, label, PropertyType::Bool, 0, 1, def, {}, "", doc, {}};
  return add(s, [get] { return PropertyValue(get()); }, [set](const PropertyValue& v) { set(std::get<bool>(v)); });
}

PropertyTable& PropertyTable::addInt(const std::string& name, const std::string& label, long long min, long long max,
                                     long long def, const std::string& unit, const std::string& doc,
                                     std::function<long long()> get, std::function<void(long long)> set) {
  PropertySpec s{name, label, PropertyType::Int, double(min), double(max), def, {}, unit, doc, {}};
  return add(s, [get] { return PropertyValue(get()); }, [set](const PropertyValue& v) { set(std::get<long long>(v)); });
}

PropertyTable& PropertyTable::addDouble(const std::string& name, const std::string& label, double min, double max,
                                        double def, const std::string& unit, const std::string& doc,
                                        std::function<double()> get, std::function<void(double)> set) {
  PropertySpec s{name, label, PropertyType::Double, min, max, def, {}, unit, doc, {}};
  return add(s, [get] { return PropertyValue(get()); }, [set](const PropertyValue& v) { set(std::get<double>(v)); });
}

PropertyTable& PropertyTable::addEnum(const std::string& name, const std::string& label, std::vector<std::string> choices,
                                      const std::string& def, const std::string& doc, std::function<std::string()> get,
                                      std::function<void(const std::string&)> set) {
  PropertySpec s{name, label, PropertyType::Enum, 0, double(choices.size()) - 1, def, std::move(choices), "", doc, {}};
  return add(s, [get] { return PropertyValue(get()); },
             [set](const PropertyValue& v) { set(std::get<std::string>(v)); });
}

bool PropertyTable::has(const std::string& name) const {
  return std::any_of(specs_.begin(), specs_.end(), [&](const PropertySpec& s) { return s.name == name; });
}

std::size_t PropertyTable::indexOf(const std::string& name) const {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].name == name) return i;
  std::string known;
  for (const auto& s : specs_) known += (known.empty() ? "" : ", ") + s.name;
  throw Error(ErrorCode::InvalidArgument, "unknown property '" + name + "' (known: " + known + ")");
}

const PropertySpec& PropertyTable::spec(const std::string& name) const { return specs_[indexOf(name)]; }

PropertyValue PropertyTable::get(const std::string& name) const { return getters_[indexOf(name)](); }

void PropertyTable::set(const std::string& name, const PropertyValue& value) {
  const std::size_t i = indexOf(name);
  setters_[i](checkedParamValue(specs_[i], value));
}

void PropertyTable::setFromString(const std::string& name, const std::string& text) {
  const std::size_t i = indexOf(name);
  setters_[i](parseParamValue(specs_[i], text));
}

void PropertyTable::resetToDefaults() {
  for (const auto& s : specs_) set(s.name, s.defaultValue);
}

} // namespace sb
