#pragma once
// vtkSbMeanValueDeform: mean-value encoding + Gauss-Newton (thesis 3.3.5.2,
// eq 3.10-3.11; algorithms/deformation/mean_value_encoding).
#include <memory>

#include "workbench/filters/vtkSbHandleDeform.h"

namespace sb {
class MeanValueDeformer;
}

class vtkSbMeanValueDeform : public vtkSbHandleDeform {
public:
  static vtkSbMeanValueDeform* New();
  vtkTypeMacro(vtkSbMeanValueDeform, vtkSbHandleDeform);

  // sb::meanValueSchema(): Gauss-Newton steps; the thesis's fixed height h_i for every vertex.
  sbPropertyMacro(Iterations, int);
  sbPropertyMacro(FixedHeight, bool);
  sbPropertyMacro(FixedHeightValue, double);
  sbPropertyMacro(Tolerance, double);

  std::string displayName() const override { return "Mean-value encoding (MVC)"; }

protected:
  vtkSbMeanValueDeform();
  ~vtkSbMeanValueDeform() override;
  void Setup(const sb::TriMesh& mesh, const std::vector<int>& handles, const std::vector<int>& roi) override;
  Eigen::MatrixX3d Solve(const Eigen::MatrixX3d& targets) override;
  SolveStats Stats() const override;

private:
  std::unique_ptr<sb::MeanValueDeformer> Deformer;
};
