#pragma once
// Running VTK pipelines with SketchBench's error handling: a filter that
// fails reports through vtkErrorMacro; updateOrThrow() turns that message
// into an sb::Error so the CLI prints it and the GUI shows it.
#include <string>

#include <vtkSmartPointer.h>

class vtkAlgorithm;
class vtkSbHandleDeform;

namespace sb {

// Updates `algorithm` (and everything upstream); throws sb::Error with the
// first error message of any filter of the pipeline.
void updateOrThrow(vtkAlgorithm* algorithm, const std::string& what);

// The deformation filter of a method name: "mvc", "lme" or "arap".
vtkSmartPointer<vtkSbHandleDeform> newHandleDeformFilter(const std::string& method);

} // namespace sb
