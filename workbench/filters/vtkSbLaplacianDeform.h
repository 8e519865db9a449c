#pragma once
// vtkSbLaplacianDeform: Laplacian mesh editing (thesis 3.3.5.3, eq 3.12;
// algorithms/deformation/laplacian_editing) as a handle-deformation filter.
#include <memory>

#include "workbench/filters/vtkSbHandleDeform.h"

namespace sb {
class LaplacianEditor;
}

class vtkSbLaplacianDeform : public vtkSbHandleDeform {
public:
  static vtkSbLaplacianDeform* New();
  vtkTypeMacro(vtkSbLaplacianDeform, vtkSbHandleDeform);

  // sb::laplacianEditingSchema(): false = uniform weights; w of eq 3.12; > 0 = the rotation-invariant variant.
  sbPropertyMacro(CotangentWeights, bool);
  sbPropertyMacro(HandleWeight, double);
  sbPropertyMacro(RotationIterations, int);

  std::string displayName() const override { return "Laplacian editing (LME)"; }

protected:
  vtkSbLaplacianDeform();
  ~vtkSbLaplacianDeform() override;
  void Setup(const sb::TriMesh& mesh, const std::vector<int>& handles, const std::vector<int>& roi) override;
  Eigen::MatrixX3d Solve(const Eigen::MatrixX3d& targets) override;
  SolveStats Stats() const override;

private:
  std::unique_ptr<sb::LaplacianEditor> Editor;
};
