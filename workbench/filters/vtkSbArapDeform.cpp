#include "workbench/filters/vtkSbArapDeform.h"

#include <vtkObjectFactory.h>

#include "algorithms/deformation/arap.h"

vtkStandardNewMacro(vtkSbArapDeform);

vtkSbArapDeform::vtkSbArapDeform() {
  this->Table.addSchema(sb::arapSchema(), &this->Params, [this] { this->Modified(); });
}

vtkSbArapDeform::~vtkSbArapDeform() = default;

void vtkSbArapDeform::Setup(const sb::TriMesh& mesh, const std::vector<int>& handles, const std::vector<int>& roi) {
  sb::ArapParams p = this->Params.arap;
  p.regionOfInterest = roi;
  auto d = std::make_unique<sb::ArapDeformer>(mesh, handles, p);
  this->Deformer = std::move(d);
}

Eigen::MatrixX3d vtkSbArapDeform::Solve(const Eigen::MatrixX3d& targets) { return this->Deformer->solve(targets); }

vtkSbArapDeform::SolveStats vtkSbArapDeform::Stats() const {
  SolveStats s;
  if (this->Deformer) s.unknowns = this->Deformer->unknowns();
  s.iterations = this->Params.arap.iterations; // CGAL stops early at its tolerance without saying when
  return s;
}
