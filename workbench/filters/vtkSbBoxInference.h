#pragma once
// vtkSbBoxInference: the 3D box of a sketched 2D box (thesis 5.3.1;
// algorithms/boxes). Input: vtkPolyData whose points are the visible corners
// in view pixels (z ignored) with an integer point array "corner" holding the
// labels ('A'..'H', thesis Fig. 69). Output: the box as a closed triangle
// mesh in the view frame (pixel units, x right, y up, z towards the viewer),
// with field data "status" (0 ok, 1 underdetermined), "residual_px",
// "lengths" (3) and "rotation" (9, row-major). Properties: "Fit" (least
// squares over all corners, for sketched corners) and "Solution" (the
// answer or its Necker alternative).
#include <vtkPolyDataAlgorithm.h>

#include "workbench/filters/property_table.h"

class vtkSbBoxInference : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbBoxInference* New();
  vtkTypeMacro(vtkSbBoxInference, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetMacro(Fit, bool);
  vtkGetMacro(Fit, bool);
  vtkSetMacro(UseAlternative, bool);
  vtkGetMacro(UseAlternative, bool);

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Box inference"; }

protected:
  vtkSbBoxInference();
  ~vtkSbBoxInference() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool Fit = true;
  bool UseAlternative = false;

private:
  vtkSbBoxInference(const vtkSbBoxInference&) = delete;
  void operator=(const vtkSbBoxInference&) = delete;
  sb::PropertyTable Table;
};
