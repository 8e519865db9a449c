#pragma once
// vtkSbMeshClean: validate + clean a mesh (algorithms/core/mesh_validation).
// The pattern every SketchBench filter follows: a vtkPolyDataAlgorithm whose
// parameters are VTK set/get macros *and* a PropertyTable, whose RequestData
// converts, calls the algorithm and converts back, and which reports what it
// did as field data ("clean.*" for the repairs, "validate.*" for the result).
#include <vtkPolyDataAlgorithm.h>

#include "workbench/filters/property_table.h"

class vtkSbMeshClean : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbMeshClean* New();
  vtkTypeMacro(vtkSbMeshClean, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Vertices closer than this fraction of the bounding-box diagonal merge (0 = exact duplicates only).
  vtkSetClampMacro(MergeTolerance, double, 0.0, 0.1);
  vtkGetMacro(MergeTolerance, double);
  // Drop the third and later faces of an edge shared by more than two.
  vtkSetMacro(RemoveNonManifoldFaces, bool);
  vtkGetMacro(RemoveNonManifoldFaces, bool);
  // Give every extra fan of a non-manifold vertex its own vertex.
  vtkSetMacro(SplitNonManifoldVertices, bool);
  vtkGetMacro(SplitNonManifoldVertices, bool);
  vtkSetMacro(RemoveUnreferencedVertices, bool);
  vtkGetMacro(RemoveUnreferencedVertices, bool);

  // The last run's outcome, one sentence per change / defect (empty before a run).
  const std::vector<std::string>& GetChanges() const { return this->Changes; }
  const std::vector<std::string>& GetRemainingProblems() const { return this->Remaining; }

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Mesh clean"; }

protected:
  vtkSbMeshClean();
  ~vtkSbMeshClean() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MergeTolerance = 0.0;
  bool RemoveNonManifoldFaces = true;
  bool SplitNonManifoldVertices = true;
  bool RemoveUnreferencedVertices = true;

private:
  vtkSbMeshClean(const vtkSbMeshClean&) = delete;
  void operator=(const vtkSbMeshClean&) = delete;
  sb::PropertyTable Table;
  std::vector<std::string> Changes, Remaining;
};
