#include "algorithms/core/param_schema.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sb {

const char* paramTypeName(ParamType type) {
  switch (type) {
  case ParamType::Bool: return "bool";
  case ParamType::Int: return "int";
  case ParamType::Double: return "double";
  case ParamType::Enum: return "enum";
  case ParamType::String: return "string";
  }
  return "?";
}

std::string toString(const ParamValue& v) {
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

ParamValue checkedParamValue(const ParamSpec& s, const ParamValue& value) {
  auto bad = [&](const std::string& why) {
    throw Error(ErrorCode::InvalidArgument, "property " + s.name + ": " + why + (s.doc.empty() ? "" : " (" + s.doc + ")"));
  };
  ParamValue v = value;
  switch (s.type) {
  case ParamType::Bool:
    if (!std::holds_alternative<bool>(v)) bad("expects true or false");
    break;
  case ParamType::Int: {
    if (!std::holds_alternative<long long>(v)) bad("expects an integer");
    const auto x = std::get<long long>(v);
    if (x < s.min || x > s.max)
      bad(std::to_string(x) + " is outside [" + toString(static_cast<long long>(s.min)) + ", " +
          toString(static_cast<long long>(s.max)) + "]");
    break;
  }
  case ParamType::Double: {
    if (std::holds_alternative<long long>(v)) v = static_cast<double>(std::get<long long>(v));
    if (!std::holds_alternative<double>(v)) bad("expects a number");
    const double x = std::get<double>(v);
    if (!std::isfinite(x) || x < s.min || x > s.max) bad(toString(x) + " is outside [" + toString(s.min) + ", " + toString(s.max) + "]");
    break;
  }
  case ParamType::Enum: {
    if (!std::holds_alternative<std::string>(v)) bad("expects one of its choices");
    const auto& x = std::get<std::string>(v);
    if (std::find(s.choices.begin(), s.choices.end(), x) == s.choices.end()) {
      std::string c;
      for (const auto& ch : s.choices) c += (c.empty() ? "" : ", ") + ch;
      bad("'" + x + "' is not one of: " + c);
    }
    break;
  }
  case ParamType::String:
    if (!std::holds_alternative<std::string>(v)) bad("expects text");
    break;
  }
  return v;
}

ParamValue parseParamValue(const ParamSpec& s, const std::string& text) {
  auto bad = [&]() -> ParamValue {
    throw Error(ErrorCode::InvalidArgument, "property " + s.name + ": '" + text + "' is not a valid " + paramTypeName(s.type));
  };
  switch (s.type) {
  case ParamType::Bool:
    if (text == "true" || text == "1" || text == "on") return checkedParamValue(s, true);
    if (text == "false" || text == "0" || text == "off") return checkedParamValue(s, false);
    return bad();
  case ParamType::Int: {
    std::size_t used = 0;
    long long x = 0;
    try {
      x = std::stoll(text, &used);
    } catch (...) {
      return bad();
    }
    if (used != text.size()) return bad();
    return checkedParamValue(s, x);
  }
  case ParamType::Double: {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(text, &used);
    } catch (...) {
      return bad();
    }
    if (used != text.size()) return bad();
    return checkedParamValue(s, x);
  }
  case ParamType::Enum:
  case ParamType::String: return checkedParamValue(s, text);
  }
  return bad();
}

} // namespace sb
