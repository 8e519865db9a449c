#include "workbench/filters/property_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "algorithms/core/error.h"

namespace sb {

const char* propertyTypeName(PropertyType type) {
  switch (type) {
  case PropertyType::Bool: return "bool";
  case PropertyType::Int: return "int";
  case PropertyType::Double: return "double";
  case PropertyType::Enum: return "enum";
  case PropertyType::String: return "string";
  }
  return "?";
}

std::string toString(const PropertyValue& v) {
  struct {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(double d) const {
      std::ostringstream s;
      s << d;
      return s.str();
    }
    std::string operator()(const std::string& s) const { return s; }
  } visit;
  return std::visit(visit, v);
}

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
  PropertySpec s{name, label, PropertyType::Bool, 0, 1, def, {}, "", doc};
  return add(s, [get] { return PropertyValue(get()); }, [set](const PropertyValue& v) { set(std::get<bool>(v)); });
}

PropertyTable& PropertyTable::addInt(const std::string& name, const std::string& label, long long min, long long max,
                                     long long def, const std::string& unit, const std::string& doc,
                                     std::function<long long()> get, std::function<void(long long)> set) {
  PropertySpec s{name, label, PropertyType::Int, double(min), double(max), def, {}, unit, doc};
  return add(s, [get] { return PropertyValue(get()); }, [set](const PropertyValue& v) { set(std::get<long long>(v)); });
}

PropertyTable& PropertyTable::addDouble(const std::string& name, const std::string& label, double min, double max,
                                        double def, const std::string& unit, const std::string& doc,
                                        std::function<double()> get, std::function<void(double)> set) {
  PropertySpec s{name, label, PropertyType::Double, min, max, def, {}, unit, doc};
  return add(s, [get] { return PropertyValue(get()); }, [set](const PropertyValue& v) { set(std::get<double>(v)); });
}

PropertyTable& PropertyTable::addEnum(const std::string& name, const std::string& label, std::vector<std::string> choices,
                                      const std::string& def, const std::string& doc, std::function<std::string()> get,
                                      std::function<void(const std::string&)> set) {
  PropertySpec s{name, label, PropertyType::Enum, 0, double(choices.size()) - 1, def, std::move(choices), "", doc};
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
  const PropertySpec& s = specs_[i];
  auto bad = [&](const std::string& why) { throw Error(ErrorCode::InvalidArgument, "property " + name + ": " + why); };
  PropertyValue v = value;
  switch (s.type) {
  case PropertyType::Bool:
    if (!std::holds_alternative<bool>(v)) bad("expects true or false");
    break;
  case PropertyType::Int: {
    if (!std::holds_alternative<long long>(v)) bad("expects an integer");
    const auto x = std::get<long long>(v);
    if (x < s.min || x > s.max) bad(std::to_string(x) + " is outside [" + toString(static_cast<long long>(s.min)) + ", " +
                                    toString(static_cast<long long>(s.max)) + "]");
    break;
  }
  case PropertyType::Double: {
    if (std::holds_alternative<long long>(v)) v = static_cast<double>(std::get<long long>(v));
    if (!std::holds_alternative<double>(v)) bad("expects a number");
    const double x = std::get<double>(v);
    if (!std::isfinite(x) || x < s.min || x > s.max)
      bad(toString(x) + " is outside [" + toString(s.min) + ", " + toString(s.max) + "]");
    break;
  }
  case PropertyType::Enum: {
    if (!std::holds_alternative<std::string>(v)) bad("expects one of its choices");
    const auto& x = std::get<std::string>(v);
    if (std::find(s.choices.begin(), s.choices.end(), x) == s.choices.end()) {
      std::string c;
      for (const auto& ch : s.choices) c += (c.empty() ? "" : ", ") + ch;
      bad("'" + x + "' is not one of: " + c);
    }
    break;
  }
  case PropertyType::String:
    if (!std::holds_alternative<std::string>(v)) bad("expects text");
    break;
  }
  setters_[i](v);
}

void PropertyTable::setFromString(const std::string& name, const std::string& text) {
  const PropertySpec& s = spec(name);
  auto bad = [&] {
    throw Error(ErrorCode::InvalidArgument, "property " + name + ": '" + text + "' is not a valid " + propertyTypeName(s.type));
  };
  switch (s.type) {
  case PropertyType::Bool:
    if (text == "true" || text == "1" || text == "on") return set(name, true);
    if (text == "false" || text == "0" || text == "off") return set(name, false);
    bad();
    break;
  case PropertyType::Int: {
    std::size_t used = 0;
    long long x = 0;
    try {
      x = std::stoll(text, &used);
    } catch (...) {
      bad();
    }
    if (used != text.size()) bad();
    return set(name, x);
  }
  case PropertyType::Double: {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(text, &used);
    } catch (...) {
      bad();
    }
    if (used != text.size()) bad();
    return set(name, x);
  }
  case PropertyType::Enum:
  case PropertyType::String: return set(name, text);
  }
}

void PropertyTable::resetToDefaults() {
  for (const auto& s : specs_) set(s.name, s.defaultValue);
}

} // namespace sb
