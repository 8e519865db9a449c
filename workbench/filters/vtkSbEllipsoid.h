#pragma once
// vtkSbEllipsoid: the hybrid modeller's ellipsoid (thesis 4.3.1.2, eq 4.4;
// algorithms/primitives), a source: no input, the closed UV-sphere mesh of the
// semi-axes centred at Centre. Field data: "ms".
#include <vtkPolyDataAlgorithm.h>

#include "workbench/filters/property_table.h"

class vtkSbEllipsoid : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbEllipsoid* New();
  vtkTypeMacro(vtkSbEllipsoid, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Ellipsoid"; }

protected:
  vtkSbEllipsoid();
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSbEllipsoid(const vtkSbEllipsoid&) = delete;
  void operator=(const vtkSbEllipsoid&) = delete;
  double A = 1, B = 1, C = 1, Centre[3] = {0, 0, 0};
  int Rings = 16, Segments = 32;
  sb::PropertyTable Table;
};
