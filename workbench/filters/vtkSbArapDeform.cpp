#include "workbench/filters/vtkSbArapDeform.h"

#include <vtkObjectFactory.h>

#include "algorithms/deformation/arap.h"

vtkStandardNewMacro(vtkSbArapDeform);

vtkSbArapDeform::vtkSbArapDeform() {
  this->Table.addInt("Iterations", "ARAP iterations", 1, 100, 5, "", "local/global iterations per solve",
                     [this] { return static_cast<long long>(this->GetIterations()); },
                     [this](long long v) { this->SetIterations(static_cast<int>(v)); });
}

vtkSbArapDeform::~vtkSbArapDeform() = default;

void vtkSbArapDeform::Setup(const sb::TriMesh& mesh, const std::vector<int>& handles, const std::vector<int>& roi) {
  sb::ArapParams p;
  p.iterations = this->Iterations;
  p.regionOfInterest = roi;
  auto d = std::make_unique<sb::ArapDeformer>(mesh, handles, p);
  this->Deformer = std::move(d);
}

Eigen::MatrixX3d vtkSbArapDeform::Solve(const Eigen::MatrixX3d& targets) { return this->Deformer->solve(targets); }
