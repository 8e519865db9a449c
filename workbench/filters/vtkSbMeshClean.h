#pragma once
// vtkSbMeshClean: validate + clean a mesh (algorithms/core/mesh_validation).
// The pattern every SketchBench filter follows: a vtkPolyDataAlgorithm whose
// parameters are VTK set/get macros *and* a PropertyTable, whose RequestData
// converts, calls the algorithm and converts back, and which reports what it
// did as field data ("clean.*" for the repairs, "validate.*" for the result).
#include <vtkPolyDataAlgorithm.h>

#include "algorithms/core/mesh_validation.h"
#include "workbench/filters/property_table.h"

class vtkSbMeshClean : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbMeshClean* New();
  vtkTypeMacro(vtkSbMeshClean, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // sb::cleanSchema(): vertices closer than this fraction of the bounding-box
  // diagonal merge (0 = exact duplicates only); the third and later faces of an
  // edge shared by more than two are dropped; every extra fan of a non-manifold
  // vertex gets its own vertex; unused vertices go.
  sbPropertyMacro(MergeTolerance, double);
  sbPropertyMacro(DegenerateAreaTolerance, double);
  sbPropertyMacro(RemoveNonManifoldFaces, bool);
  sbPropertyMacro(SplitNonManifoldVertices, bool);
  sbPropertyMacro(RemoveUnreferencedVertices, bool);

  // The last run's outcome, one sentence per change / defect (empty before a run).
  const std::vector<std::string>& GetChanges() const { return this->Changes; }
  const std::vector<std::string>& GetRemainingProblems() const { return this->Remaining; }

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Mesh clean"; }

protected:
  vtkSbMeshClean();
  ~vtkSbMeshClean() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  sb::CleanParams Params; // behind the property table (sb::cleanSchema())

private:
  vtkSbMeshClean(const vtkSbMeshClean&) = delete;
  void operator=(const vtkSbMeshClean&) = delete;
  sb::PropertyTable Table;
  std::vector<std::string> Changes, Remaining;
};
