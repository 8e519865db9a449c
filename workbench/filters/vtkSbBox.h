#pragma once
// vtkSbBox: the hybrid modeller's cube/box primitive (thesis 4.3.1.2;
// algorithms/primitives), a source: the closed 12-triangle box of the edge
// lengths centred at Centre.
#include <vtkPolyDataAlgorithm.h>

#include "algorithms/primitives/primitives.h"
#include "workbench/filters/property_table.h"

class vtkSbBox : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbBox* New();
  vtkTypeMacro(vtkSbBox, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Box"; }

protected:
  vtkSbBox();
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSbBox(const vtkSbBox&) = delete;
  void operator=(const vtkSbBox&) = delete;
  sb::BoxPrimitiveParams Params; // behind the property table (sb::boxPrimitiveSchema())
  sb::PropertyTable Table;
};
