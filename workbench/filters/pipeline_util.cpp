#include "workbench/filters/pipeline_util.h"

#include <vtkAlgorithm.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkNew.h>

#include "algorithms/core/error.h"
#include "workbench/filters/property_table.h"
#include "workbench/filters/vtkSbArapDeform.h"
#include "workbench/filters/vtkSbLaplacianDeform.h"
#include "workbench/filters/vtkSbMeanValueDeform.h"

namespace sb {

void addFieldValues(vtkDataObject* data, const char* name, std::initializer_list<double> values) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  for (double v : values) a->InsertNextValue(v);
  data->GetFieldData()->AddArray(a);
}

namespace {
// Observes the errors of every filter upstream and of their executives (which
// report "returned failure" after a filter failed): observed errors are not
// printed by VTK's output window, they become the sb::Error.
void observeUpstream(vtkAlgorithm* a, vtkCallbackCommand* cb, std::vector<std::pair<vtkObject*, unsigned long>>& tags) {
  if (!a) return;
  for (const auto& t : tags)
    if (t.first == a) return;
  tags.emplace_back(a, a->AddObserver(vtkCommand::ErrorEvent, cb));
  tags.emplace_back(a->GetExecutive(), a->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, cb));
  for (int port = 0; port < a->GetNumberOfInputPorts(); ++port)
    for (int c = 0; c < a->GetNumberOfInputConnections(port); ++c)
      if (vtkAlgorithmOutput* in = a->GetInputConnection(port, c)) observeUpstream(in->GetProducer(), cb, tags);
}
} // namespace

ProgressFn filterProgress(vtkAlgorithm* filter) {
  return [filter](double fraction, const std::string& message) {
    filter->SetProgressText(message.c_str());
    filter->UpdateProgress(fraction);
    return filter->GetAbortExecute() == 0;
  };
}

void updateWithProgress(vtkAlgorithm* algorithm, const ProgressFn& progress, const std::string& what) {
  if (!progress) return updateOrThrow(algorithm, what);
  struct Watch {
    vtkAlgorithm* filter;
    const ProgressFn* progress;
    bool cancelled = false;
    static void onProgress(vtkObject*, unsigned long, void* self, void* callData) {
      auto* w = static_cast<Watch*>(self);
      const double f = callData ? *static_cast<double*>(callData) : 0.0;
      if (f <= 0.0 || f >= 1.0) return; // the executive's own start and end
      const char* text = w->filter->GetProgressText();
      bool go = true;
      try { // VTK calls this from inside the filter: nothing may throw through it
        go = (*w->progress)(f, text ? text : "running");
      } catch (...) {
        go = false;
      }
      if (!go) {
        w->cancelled = true;
        w->filter->SetAbortExecute(1);
      }
    }
  } watch{algorithm, &progress};
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&watch);
  cb->SetCallback(&Watch::onProgress);
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ProgressEvent, cb);
  try {
    updateOrThrow(algorithm, what);
  } catch (const Error&) {
    algorithm->RemoveObserver(tag);
    algorithm->SetAbortExecute(0);
    if (watch.cancelled) throw Error(ErrorCode::Cancelled, what + ": cancelled by the user");
    throw;
  }
  algorithm->RemoveObserver(tag);
  algorithm->SetAbortExecute(0);
  if (watch.cancelled) throw Error(ErrorCode::Cancelled, what + ": cancelled by the user");
}

int failRequest(vtkAlgorithm* filter, const Error& error) {
  if (auto* p = dynamic_cast<PropertyProvider*>(filter)) p->setLastFailure(error.code());
  vtkErrorWithObjectMacro(filter, << error.what());
  return 0;
}

namespace {
struct FirstFailure {
  std::string message;
  ErrorCode code = ErrorCode::NumericalFailure;
};

ErrorCode failureClass(vtkObject* caller, const std::string& message) {
  if (auto* p = dynamic_cast<PropertyProvider*>(caller)) return p->lastFailure();
  // The executive's "Input port 1 of algorithm vtkSbLaplacianDeform(0x...) has 0 connections but is not optional.":
  // a pipeline wired without a required input is the caller's mistake, not a numerical one.
  if (message.find("connections but is not optional") != std::string::npos) return ErrorCode::InvalidArgument;
  const std::string cls = caller ? caller->GetClassName() : "";
  return cls.find("Reader") != std::string::npos ? ErrorCode::FileFormat : ErrorCode::NumericalFailure;
}
} // namespace

void updateOrThrow(vtkAlgorithm* algorithm, const std::string& what) {
  FirstFailure failure;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&failure);
  cb->SetCallback([](vtkObject* caller, unsigned long, void* client, void* call) {
    auto* f = static_cast<FirstFailure*>(client);
    if (f->message.empty() && call) {
      std::string text = static_cast<const char*>(call);
      // VTK prefixes "ERROR: In file, line N\nvtkClass (0x...): " - keep the sentence.
      const auto colon = text.find("): ");
      if (colon != std::string::npos) text = text.substr(colon + 3);
      while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
      f->message = text;
      f->code = failureClass(caller, text);
    }
  });
  std::vector<std::pair<vtkObject*, unsigned long>> tags;
  observeUpstream(algorithm, cb, tags);
  algorithm->Update();
  for (const auto& [a, tag] : tags) a->RemoveObserver(tag);
  if (!failure.message.empty()) throw Error(failure.code, what + ": " + failure.message);
}

vtkSmartPointer<vtkSbHandleDeform> newHandleDeformFilter(const std::string& method) {
  if (method == "lme") return vtkSmartPointer<vtkSbLaplacianDeform>::New();
  if (method == "mvc") return vtkSmartPointer<vtkSbMeanValueDeform>::New();
  if (method == "arap") return vtkSmartPointer<vtkSbArapDeform>::New();
  throw Error(ErrorCode::InvalidArgument, "unknown deformation method '" + method + "' (mvc, lme or arap)");
}

} // namespace sb
