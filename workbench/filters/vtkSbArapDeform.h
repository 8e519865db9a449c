#pragma once
// vtkSbArapDeform: as-rigid-as-possible deformation through CGAL
// (algorithms/deformation/arap), the comparison method.
#include <memory>

#include "workbench/filters/vtkSbHandleDeform.h"

namespace sb {
class ArapDeformer;
}

class vtkSbArapDeform : public vtkSbHandleDeform {
public:
  static vtkSbArapDeform* New();
  vtkTypeMacro(vtkSbArapDeform, vtkSbHandleDeform);

  // sb::arapSchema(): local/global iterations per solve, CGAL's energy tolerance.
  sbPropertyMacro(Iterations, int);
  sbPropertyMacro(Tolerance, double);

  std::string displayName() const override { return "As-rigid-as-possible (CGAL ARAP)"; }

protected:
  vtkSbArapDeform();
  ~vtkSbArapDeform() override;
  void Setup(const sb::TriMesh& mesh, const std::vector<int>& handles, const std::vector<int>& roi) override;
  Eigen::MatrixX3d Solve(const Eigen::MatrixX3d& targets) override;
  SolveStats Stats() const override;

private:
  std::unique_ptr<sb::ArapDeformer> Deformer;
};
