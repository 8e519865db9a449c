#pragma once
// Running VTK pipelines with SketchBench's error handling: a filter that
// fails reports through vtkErrorMacro; updateOrThrow() turns that message
// into an sb::Error so the CLI prints it and the GUI shows it.
#include <initializer_list>
#include <string>

#include <vtkSmartPointer.h>

#include "algorithms/core/progress.h"

class vtkAlgorithm;
class vtkDataObject;
class vtkSbHandleDeform;

namespace sb {

class Error;

// Updates `algorithm` (and everything upstream); throws sb::Error with the
// first error message of any filter of the pipeline and that filter's error
// class (a SketchBench filter's sb::Error keeps its code through failRequest;
// a failing VTK reader is a FileFormat error, any other VTK filter's failure
// a NumericalFailure).
void updateOrThrow(vtkAlgorithm* algorithm, const std::string& what);

// What a SketchBench filter's RequestData does with an sb::Error: records its
// class on the filter (PropertyProvider::lastFailure), reports the message
// through vtkErrorMacro and returns 0, the failed request.
int failRequest(vtkAlgorithm* filter, const Error& error);

// The ProgressFn a filter hands its algorithm (VTK's progress and abort, the
// way ParaView and 3D Slicer see them): each call sets the filter's progress
// text and fraction (UpdateProgress fires vtkCommand::ProgressEvent, which the
// pipeline runner, the CLI and the GUI observe) and returns false once an
// observer called SetAbortExecute(1), so the algorithm stops with
// ErrorCode::Cancelled and the request fails, its output left empty.
ProgressFn filterProgress(vtkAlgorithm* filter);

// updateOrThrow with `progress` told of the filter's own steps (its
// ProgressEvents with their text, fractions strictly between 0 and 1); when
// `progress` asks to stop, the filter is aborted (SetAbortExecute) and this
// throws ErrorCode::Cancelled, even from a filter that finished regardless.
void updateWithProgress(vtkAlgorithm* algorithm, const ProgressFn& progress, const std::string& what);

// Adds a named double array with these values to the data object's field
// data (how the filters report their figures: timings, residuals, counts).
void addFieldValues(vtkDataObject* data, const char* name, std::initializer_list<double> values);

// The deformation filter of a method name: "mvc", "lme" or "arap".
vtkSmartPointer<vtkSbHandleDeform> newHandleDeformFilter(const std::string& method);

} // namespace sb
