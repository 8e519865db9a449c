#pragma once
// vtkSbGeneralizedCylinder: the hybrid modeller's generalized cylinder (thesis
// 4.3.1.1, eq 4.1-4.3; algorithms/primitives) from a stroke. Input: the stroke
// as a line cell in view pixels (y down; the last line is used). Output: the
// closed cylinder mesh (spine at depth 0). Field data: "rings", "ms".
#include <vtkPolyDataAlgorithm.h>

#include "algorithms/primitives/primitives.h"
#include "workbench/filters/property_table.h"

class vtkSbGeneralizedCylinder : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbGeneralizedCylinder* New();
  vtkTypeMacro(vtkSbGeneralizedCylinder, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Generalized cylinder"; }

protected:
  vtkSbGeneralizedCylinder();
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSbGeneralizedCylinder(const vtkSbGeneralizedCylinder&) = delete;
  void operator=(const vtkSbGeneralizedCylinder&) = delete;
  sb::CylinderStrokeParams Params; // behind the property table (sb::cylinderStrokeSchema())
  sb::PropertyTable Table;
};
