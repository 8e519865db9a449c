#include "workbench/filters/vtkSbLaplacianDeform.h"

#include "algorithms/deformation/template_deformation.h"

#include <vtkObjectFactory.h>

#include "algorithms/deformation/laplacian_editing.h"

vtkStandardNewMacro(vtkSbLaplacianDeform);

vtkSbLaplacianDeform::vtkSbLaplacianDeform() {
  this->Table.addSchema(sb::laplacianEditingSchema(), &this->Params, [this] { this->Modified(); });
}

vtkSbLaplacianDeform::~vtkSbLaplacianDeform() = default;

void vtkSbLaplacianDeform::Setup(const sb::TriMesh& mesh, const std::vector<int>& handles, const std::vector<int>& roi) {
  sb::LaplacianEditParams p = this->Params.lme;
  p.regionOfInterest = roi;
  auto editor = std::make_unique<sb::LaplacianEditor>(mesh, handles, p); // throws: the old editor stays
  this->Editor = std::move(editor);
}

Eigen::MatrixX3d vtkSbLaplacianDeform::Solve(const Eigen::MatrixX3d& targets) { return this->Editor->solve(targets); }

vtkSbLaplacianDeform::SolveStats vtkSbLaplacianDeform::Stats() const {
  SolveStats s;
  if (this->Editor) s.unknowns = this->Editor->regionSize(); // soft handles: every region vertex is solved for
  if (this->Editor && this->Params.lme.rotationIterations > 0) s.iterations = this->Params.lme.rotationIterations;
  return s;
}
