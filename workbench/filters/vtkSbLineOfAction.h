#pragma once
// vtkSbLineOfAction: line-of-action posing of a chain of boxes (thesis
// 5.3.1.8-5.3.1.9; algorithms/boxes/line_of_action.h). Input 0: the chain's
// boxes, in order, each as the 8-vertex 12-triangle mesh of boxMesh (the
// output of vtkSbBoxInference, appended), view frame (pixels, y up). Input 1:
// the stroke as a line cell in view pixels (y down; the last line is used).
// Output: the posed boxes, same layout. Field data: "fit_err_px", "iterations".
#include <vtkPolyDataAlgorithm.h>

#include "algorithms/boxes/line_of_action.h"
#include "workbench/filters/property_table.h"

class vtkSbLineOfAction : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbLineOfAction* New();
  vtkTypeMacro(vtkSbLineOfAction, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Line of action"; }

protected:
  vtkSbLineOfAction();
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSbLineOfAction(const vtkSbLineOfAction&) = delete;
  void operator=(const vtkSbLineOfAction&) = delete;
  sb::LineOfActionParams Params; // behind the property table (sb::lineOfActionSchema())
  sb::PropertyTable Table;
};
