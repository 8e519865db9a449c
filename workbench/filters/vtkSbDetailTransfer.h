#pragma once
// vtkSbDetailTransfer: a relief laid onto a target region (thesis 4.3.2.2,
// Fig. 48-50; algorithms/detail transferDetail). Port 0: the target mesh (a
// point array "painted", when present, limits the region); port 1: the
// relief mesh facing +z. Output: the refined, displaced target. Field data:
// "added_vertices", "displaced", "max_displacement", "ms".
#include <vtkPolyDataAlgorithm.h>

#include "algorithms/detail/detail_transfer.h"
#include "workbench/filters/property_table.h"

class vtkSbDetailTransfer : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbDetailTransfer* New();
  vtkTypeMacro(vtkSbDetailTransfer, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Detail transfer"; }

protected:
  vtkSbDetailTransfer();
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
private:
  vtkSbDetailTransfer(const vtkSbDetailTransfer&) = delete;
  void operator=(const vtkSbDetailTransfer&) = delete;
  sb::DetailParams Params; // behind the property table (sb::detailTransferSchema())
  sb::PropertyTable Table;
};
