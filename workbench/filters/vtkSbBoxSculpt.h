#pragma once
// vtkSbBoxSculpt: one sculpting operation of the muscle sculptor (thesis
// 5.3.2.2; algorithms/boxes/sculpt.h) as a filter. Input 0: a closed mesh in
// the view frame (pixel units, y up, z towards the viewer). Input 1: the
// stroke(s) as line cells in view pixels (y down): the last line is the
// stroke; with two lines, cut and break use the plane through both. Input 2
// (join only): the other closed piece. Operation is a property (cut, break,
// join, stretch, bend, extrude); Factor scales a stretch along the stroke's
// direction. Output: the result; a break gives both pieces with the cell
// array "piece" (0, 1). Field data: "volume", "ms".
#include <string>

#include <vtkPolyDataAlgorithm.h>

#include "algorithms/boxes/sculpt.h"

#include "workbench/filters/property_table.h"

class vtkSbBoxSculpt : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbBoxSculpt* New();
  vtkTypeMacro(vtkSbBoxSculpt, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Box sculpt"; }

protected:
  vtkSbBoxSculpt();
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSbBoxSculpt(const vtkSbBoxSculpt&) = delete;
  void operator=(const vtkSbBoxSculpt&) = delete;
  sb::SculptParams Params; // behind the property table (sb::sculptSchema())
  sb::PropertyTable Table;
};
