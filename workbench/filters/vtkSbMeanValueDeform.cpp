#include "workbench/filters/vtkSbMeanValueDeform.h"

#include <vtkObjectFactory.h>

#include "algorithms/deformation/mean_value_encoding.h"

vtkStandardNewMacro(vtkSbMeanValueDeform);

vtkSbMeanValueDeform::vtkSbMeanValueDeform() {
  this->Table.addSchema(sb::meanValueSchema(), &this->Params, [this] { this->Modified(); });
}

vtkSbMeanValueDeform::~vtkSbMeanValueDeform() = default;

void vtkSbMeanValueDeform::Setup(const sb::TriMesh& mesh, const std::vector<int>& handles, const std::vector<int>& roi) {
  sb::MeanValueParams p = this->Params.mvc;
  p.regionOfInterest = roi;
  auto d = std::make_unique<sb::MeanValueDeformer>(mesh, handles, p);
  this->Deformer = std::move(d);
}

Eigen::MatrixX3d vtkSbMeanValueDeform::Solve(const Eigen::MatrixX3d& targets) { return this->Deformer->solve(targets); }

vtkSbMeanValueDeform::SolveStats vtkSbMeanValueDeform::Stats() const {
  SolveStats s;
  if (!this->Deformer) return s;
  s.unknowns = this->Deformer->unknowns();
  s.iterations = this->Deformer->iterationsRun();
  s.lastStep = this->Deformer->lastStepShare();
  return s;
}
