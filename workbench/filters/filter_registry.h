#pragma once
// The filter registry: every SketchBench VTK filter with its name, category,
// one-line description and a factory. Ports, their data types and the
// parameters are read from a fresh instance (FillInputPortInformation, the
// output's data type, the property table), never typed twice.
// `sketchbench filters` lists it.
#include <functional>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "workbench/filters/property_table.h"

class vtkAlgorithm;

namespace sb {

struct FilterInfo {
  std::string name;     // the class, e.g. "vtkSbShapeFromShading"
  std::string category; // e.g. "Hybrid modelling (thesis ch. 4)"
  std::string doc;      // one line
  std::function<vtkSmartPointer<vtkAlgorithm>()> create;
};

struct FilterPort {
  std::string dataType; // "vtkPolyData", "vtkImageData", ...
  bool optional = false;
  bool repeatable = false;
};

struct FilterDescription {
  const FilterInfo* info = nullptr;
  std::string displayName;
  std::vector<FilterPort> inputs, outputs;
  std::vector<PropertySpec> properties;
};

const std::vector<FilterInfo>& filterRegistry();
const FilterInfo& findFilter(const std::string& name); // throws sb::Error (InvalidArgument) naming the known filters
// The filter's property table (every SketchBench filter is a PropertyProvider).
PropertyProvider& propertiesOf(vtkAlgorithm* filter);
FilterDescription describeFilter(const FilterInfo& info);

} // namespace sb
