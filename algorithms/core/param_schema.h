#pragma once
// Parameter schemas: each method declares its parameters once, beside its
// Params struct: name, label, type, range or choices, unit, a one-line doc and
// the thesis or paper reference, bound to the struct's member. The default is
// the member's value in a default-constructed struct, so a schema cannot
// disagree with Params{}. The filters' property tables, the CLI options, the
// GUI property panels and the parameter tables of docs/methods/ are generated
// from the schema (ParaView's XML proxies and 3D Slicer's CLI module XML play
// this role there). No VTK, no Qt.
#include <functional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "algorithms/core/error.h"

namespace sb {

enum class ParamType { Bool, Int, Double, Enum, String };
const char* paramTypeName(ParamType type);

using ParamValue = std::variant<bool, long long, double, std::string>;
std::string toString(const ParamValue& value);

// A C++ value as the ParamValue of its type (int -> long long), and back:
// the VTK-style Set/Get of the filters go through these.
inline ParamValue paramValueOf(bool v) { return ParamValue(v); }
inline ParamValue paramValueOf(int v) { return ParamValue(static_cast<long long>(v)); }
inline ParamValue paramValueOf(long long v) { return ParamValue(v); }
inline ParamValue paramValueOf(double v) { return ParamValue(v); }
inline ParamValue paramValueOf(const std::string& v) { return ParamValue(v); }
inline ParamValue paramValueOf(const char* v) { return ParamValue(std::string(v)); }
template <class T> T paramValueAs(const ParamValue& v) {
  if constexpr (std::is_same_v<T, int>) return static_cast<int>(std::get<long long>(v));
  else return std::get<T>(v);
}

struct ParamSpec {
  std::string name;  // identifier, e.g. "MergeTolerance"
  std::string label; // shown in the GUI, e.g. "Merge tolerance"
  ParamType type = ParamType::Double;
  double min = 0, max = 0; // inclusive range (Int, Double)
  ParamValue defaultValue;
  std::vector<std::string> choices; // Enum only
  std::string unit;                 // e.g. "fraction of bbox diagonal"
  std::string doc;                  // one line
  std::string reference;            // thesis section / equation or paper, e.g. "thesis eq 4.6"
};

// Checks a value against a spec: its type (an Int is accepted for a Double)
// and its range or choices. Returns the value in the spec's type; throws
// sb::Error (InvalidArgument) naming the parameter and what it accepts.
ParamValue checkedParamValue(const ParamSpec& spec, const ParamValue& value);
// Parses text by the spec's type ("true", "3", "0.5", a choice), then checks it.
ParamValue parseParamValue(const ParamSpec& spec, const std::string& text);

template <class P> class ParamSchema {
public:
  using Get = std::function<ParamValue(const P&)>;
  using Set = std::function<void(P&, const ParamValue&)>;
  struct Field {
    ParamSpec spec;
    Get get;
    Set set;
  };

  ParamSchema(std::string method, std::string reference) : method_(std::move(method)), reference_(std::move(reference)) {}

  // Members reached through an accessor, so nested structs and vector
  // elements can be parameters: [](P& p) -> double& { return p.light.x(); }.
  ParamSchema& real(const std::string& name, const std::string& label, double& (*at)(P&), double min, double max,
                    const std::string& unit, const std::string& doc, const std::string& reference = {}) {
    return add({name, label, ParamType::Double, min, max, {}, {}, unit, doc, reference},
               [at](const P& p) { return ParamValue(at(const_cast<P&>(p))); },
               [at](P& p, const ParamValue& v) { at(p) = std::get<double>(v); });
  }
  ParamSchema& integer(const std::string& name, const std::string& label, int& (*at)(P&), int min, int max,
                       const std::string& unit, const std::string& doc, const std::string& reference = {}) {
    return add({name, label, ParamType::Int, double(min), double(max), {}, {}, unit, doc, reference},
               [at](const P& p) { return ParamValue(static_cast<long long>(at(const_cast<P&>(p)))); },
               [at](P& p, const ParamValue& v) { at(p) = static_cast<int>(std::get<long long>(v)); });
  }
  ParamSchema& flag(const std::string& name, const std::string& label, bool& (*at)(P&), const std::string& doc,
                    const std::string& reference = {}) {
    return add({name, label, ParamType::Bool, 0, 1, {}, {}, {}, doc, reference},
               [at](const P& p) { return ParamValue(at(const_cast<P&>(p))); },
               [at](P& p, const ParamValue& v) { at(p) = std::get<bool>(v); });
  }
  ParamSchema& choice(const std::string& name, const std::string& label, std::string& (*at)(P&), std::vector<std::string> choices,
                      const std::string& doc, const std::string& reference = {}) {
    const double last = double(choices.size()) - 1;
    return add({name, label, ParamType::Enum, 0, last, {}, std::move(choices), {}, doc, reference},
               [at](const P& p) { return ParamValue(at(const_cast<P&>(p))); },
               [at](P& p, const ParamValue& v) { at(p) = std::get<std::string>(v); });
  }

  // A member that is not a bool or a string, published as a flag or a choice
  // through a getter and a setter (an enum as its names: "anchors", "kraevoy-hmm").
  ParamSchema& flagOf(const std::string& name, const std::string& label, std::function<bool(const P&)> get,
                      std::function<void(P&, bool)> set, const std::string& doc, const std::string& reference = {}) {
    return add({name, label, ParamType::Bool, 0, 1, {}, {}, {}, doc, reference},
               [get](const P& p) { return ParamValue(get(p)); }, [set](P& p, const ParamValue& v) { set(p, std::get<bool>(v)); });
  }
  ParamSchema& choiceOf(const std::string& name, const std::string& label, std::vector<std::string> choices,
                        std::function<std::string(const P&)> get, std::function<void(P&, const std::string&)> set,
                        const std::string& doc, const std::string& reference = {}) {
    const double last = double(choices.size()) - 1;
    return add({name, label, ParamType::Enum, 0, last, {}, std::move(choices), {}, doc, reference},
               [get](const P& p) { return ParamValue(get(p)); },
               [set](P& p, const ParamValue& v) { set(p, std::get<std::string>(v)); });
  }

  const std::string& method() const { return method_; }
  const std::string& reference() const { return reference_; }
  const std::vector<Field>& fields() const { return fields_; }
  std::vector<ParamSpec> specs() const {
    std::vector<ParamSpec> out;
    for (const auto& f : fields_) out.push_back(f.spec);
    return out;
  }
  const Field& field(const std::string& name) const {
    for (const auto& f : fields_)
      if (f.spec.name == name) return f;
    std::string known;
    for (const auto& f : fields_) known += (known.empty() ? "" : ", ") + f.spec.name;
    throw Error(ErrorCode::InvalidArgument, method_ + ": no parameter '" + name + "' (parameters: " + known + ")");
  }
  ParamValue get(const P& params, const std::string& name) const { return field(name).get(params); }
  // Checks type and range; on an error `params` is unchanged.
  void set(P& params, const std::string& name, const ParamValue& value) const {
    const Field& f = field(name);
    f.set(params, checkedParamValue(f.spec, value));
  }
  void setFromString(P& params, const std::string& name, const std::string& text) const {
    const Field& f = field(name);
    f.set(params, parseParamValue(f.spec, text));
  }

private:
  ParamSchema& add(ParamSpec spec, Get get, Set set) {
    for (const auto& f : fields_)
      if (f.spec.name == spec.name) throw Error(ErrorCode::Internal, method_ + ": parameter '" + spec.name + "' declared twice");
    spec.defaultValue = get(P{});
    fields_.push_back({std::move(spec), std::move(get), std::move(set)});
    return *this;
  }

  std::string method_, reference_;
  std::vector<Field> fields_;
};

} // namespace sb
