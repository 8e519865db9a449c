#pragma once
// Property tables (ARCHITECTURE.md, workbench/filters): each filter publishes
// its parameters as (name, type, range, default, unit, one-line doc), as
// ParaView's XML proxies and MeshLab's parameter lists do. The GUI builds its
// property panel from the table and the CLI/report can list and set them by
// name, so adding a filter never means writing a dialog by hand.
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "algorithms/core/error.h"
#include "algorithms/core/param_schema.h"

namespace sb {

struct Session;

// The property types and values are the parameter schemas' (param_schema.h).
using PropertyType = ParamType;
using PropertyValue = ParamValue;
using PropertySpec = ParamSpec;
inline const char* propertyTypeName(PropertyType type) { return paramTypeName(type); }

class PropertyTable {
public:
  using Getter = std::function<PropertyValue()>;
  using Setter = std::function<void(const PropertyValue&)>;

  PropertyTable& add(PropertySpec spec, Getter get, Setter set);
  PropertyTable& addBool(const std::string& name, const std::string& label, bool def, const std::string& doc,
                         std::function<bool()> get, std::function<void(bool)> set);
  PropertyTable& addInt(const std::string& name, const std::string& label, long long min, long long max, long long def,
                        const std::string& unit, const std::string& doc, std::function<long long()> get,
                        std::function<void(long long)> set);
  PropertyTable& addDouble(const std::string& name, const std::string& label, double min, double max, double def,
                           const std::string& unit, const std::string& doc, std::function<double()> get,
                           std::function<void(double)> set);
  PropertyTable& addEnum(const std::string& name, const std::string& label, std::vector<std::string> choices,
                         const std::string& def, const std::string& doc, std::function<std::string()> get,
                         std::function<void(const std::string&)> set);

  // Every parameter of a method's schema, bound to `params` (which must
  // outlive the table); `modified` runs after each successful set.
  template <class P> PropertyTable& addSchema(const ParamSchema<P>& schema, P* params, std::function<void()> modified = {}) {
    for (const auto& f : schema.fields())
      add(f.spec, [params, get = f.get] { return get(*params); },
          [params, set = f.set, modified](const PropertyValue& v) {
            set(*params, v);
            if (modified) modified();
          });
    return *this;
  }

  // Runs `assign` (which changes what the getters read, e.g. a whole Params
  // struct) and says whether any published value changed: a filter then
  // calls Modified() only for a change of its own part.
  template <class Fn> bool changedBy(Fn&& assign) {
    std::vector<std::string> before;
    for (const auto& s : specs_) before.push_back(toString(get(s.name)));
    assign();
    for (std::size_t i = 0; i < specs_.size(); ++i)
      if (toString(get(specs_[i].name)) != before[i]) return true;
    return false;
  }

  const std::vector<PropertySpec>& specs() const { return specs_; }
  bool has(const std::string& name) const;
  const PropertySpec& spec(const std::string& name) const; // throws sb::Error for unknown names

  PropertyValue get(const std::string& name) const;
  // Checks the type (an Int is accepted for a Double) and the range; throws
  // sb::Error (InvalidArgument) naming the property and its range, and then
  // changes nothing.
  void set(const std::string& name, const PropertyValue& value);
  // Parses text by the property's type ("true", "3", "0.5", a choice) and sets it.
  void setFromString(const std::string& name, const std::string& text);
  void resetToDefaults();

private:
  std::size_t indexOf(const std::string& name) const;
  std::vector<PropertySpec> specs_;
  std::vector<Getter> getters_;
  std::vector<Setter> setters_;
};

// VTK-style Set/Get of a parameter a filter publishes from its method's schema:
// Set goes through the property table (checked against the schema's range: an
// out-of-range value throws sb::Error and changes nothing; the filter is marked
// modified), Get reads it back. The value lives in the filter's Params struct.
#define sbPropertyMacro(name, type)                                                                               \
  void Set##name(type value) { this->properties().set(#name, sb::paramValueOf(value)); }                         \
  type Get##name() { return sb::paramValueAs<type>(this->properties().get(#name)); }

// Implemented by every SketchBench filter (beside its VTK base class).
class PropertyProvider {
public:
  virtual ~PropertyProvider() = default;
  virtual PropertyTable& properties() = 0;
  // A short name for the pipeline browser, e.g. "Mesh clean".
  virtual std::string displayName() const = 0;

  // The class of the filter's last failure (sb::failRequest sets it before
  // the filter reports the error), so that updateOrThrow() rethrows the
  // sb::Error with its own code: bad input stays bad input through a pipeline.
  ErrorCode lastFailure() const { return lastFailure_; }
  void setLastFailure(ErrorCode code) { lastFailure_ = code; }

private:
  ErrorCode lastFailure_ = ErrorCode::Internal;
};

// A filter that reads a template session (the sketch strokes, the guided
// contours, the joint pairs: algorithms/core/session.h) besides its input
// ports. `sketchbench filter --session FILE` and the pipelines give it one.
class SessionConsumer {
public:
  virtual ~SessionConsumer() = default;
  virtual void SetSession(const Session& session) = 0;
};

} // namespace sb
