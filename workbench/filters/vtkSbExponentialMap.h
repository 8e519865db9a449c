#pragma once
// vtkSbExponentialMap: the discrete exponential map (Schmidt et al. 2006;
// thesis 4.3.2.2; algorithms/detail) around a seed vertex. Output: the input
// mesh with point arrays "dem_u", "dem_v" (NaN outside the disk),
// "dem_distance" (Dijkstra, -1 outside) and the (u, v) as texture
// coordinates. Field data: "rescaled", "mapped", "ms".
#include <vtkPolyDataAlgorithm.h>

#include "algorithms/detail/exponential_map.h"
#include "workbench/filters/property_table.h"

class vtkSbExponentialMap : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbExponentialMap* New();
  vtkTypeMacro(vtkSbExponentialMap, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Exponential map"; }

protected:
  vtkSbExponentialMap();
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSbExponentialMap(const vtkSbExponentialMap&) = delete;
  void operator=(const vtkSbExponentialMap&) = delete;
  sb::ExpMapOptions Params; // behind the property table (sb::exponentialMapSchema())
  sb::PropertyTable Table;
};
