#pragma once
// Running VTK pipelines with SketchBench's error handling: a filter that
// fails reports through vtkErrorMacro; updateOrThrow() turns that message
// into an sb::Error so the CLI prints it and the GUI shows it.
#include <initializer_list>
#include <string>

#include <vtkSmartPointer.h>

class vtkAlgorithm;
class vtkDataObject;
class vtkSbHandleDeform;

namespace sb {

// Updates `algorithm` (and everything upstream); throws sb::Error with the
// first error message of any filter of the pipeline.
void updateOrThrow(vtkAlgorithm* algorithm, const std::string& what);

// Adds a named double array with these values to the data object's field
// data (how the filters report their figures: timings, residuals, counts).
void addFieldValues(vtkDataObject* data, const char* name, std::initializer_list<double> values);

// The deformation filter of a method name: "mvc", "lme" or "arap".
vtkSmartPointer<vtkSbHandleDeform> newHandleDeformFilter(const std::string& method);

} // namespace sb
