#pragma once
// vtkSbEllipsoid: the hybrid modeller's ellipsoid (thesis 4.3.1.2, eq 4.4;
// algorithms/primitives), a source: no input, the closed UV-sphere mesh of the
// semi-axes centred at Centre. Field data: "ms".
#include <vtkPolyDataAlgorithm.h>

#include "algorithms/primitives/primitives.h"
#include "workbench/filters/property_table.h"

class vtkSbEllipsoid : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbEllipsoid* New();
  vtkTypeMacro(vtkSbEllipsoid, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Ellipsoid"; }
  // sb::ellipsoidSchema(): semi-axes, centre and the UV sphere's resolution.
  sbPropertyMacro(A, double);
  sbPropertyMacro(B, double);
  sbPropertyMacro(C, double);

protected:
  vtkSbEllipsoid();
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSbEllipsoid(const vtkSbEllipsoid&) = delete;
  void operator=(const vtkSbEllipsoid&) = delete;
  sb::EllipsoidParams Params; // behind the property table (sb::ellipsoidSchema())
  sb::PropertyTable Table;
};
