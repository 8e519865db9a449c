#pragma once
// vtkSbPrimitiveUnion: one watertight base mesh from all primitives (thesis
// 4.3.1; CGAL corefinement through algorithms/primitives unionMeshes). Input
// port 0 is repeatable: one closed mesh per connection, in order. Fails the
// update naming the primitive that intersects itself or whose union fails.
// Field data: "perturbed" (unions retried with the 1e-5 rad turn), "ms".
#include <vtkPolyDataAlgorithm.h>

#include "workbench/filters/property_table.h"

class vtkSbPrimitiveUnion : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbPrimitiveUnion* New();
  vtkTypeMacro(vtkSbPrimitiveUnion, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Primitive union"; }

protected:
  vtkSbPrimitiveUnion();
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
private:
  vtkSbPrimitiveUnion(const vtkSbPrimitiveUnion&) = delete;
  void operator=(const vtkSbPrimitiveUnion&) = delete;

  sb::PropertyTable Table;
};
