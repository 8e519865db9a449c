#include "workbench/filters/vtkSbMeanValueDeform.h"

#include <vtkObjectFactory.h>

#include "algorithms/deformation/mean_value_encoding.h"

vtkStandardNewMacro(vtkSbMeanValueDeform);

vtkSbMeanValueDeform::vtkSbMeanValueDeform() {
  this->Table
      .addInt("Iterations", "Gauss-Newton iterations", 1, 100, 5, "", "steps with lagged frames (thesis: at most 5)",
              [this] { return static_cast<long long>(this->GetIterations()); },
              [this](long long v) { this->SetIterations(static_cast<int>(v)); })
      .addBool("FixedHeight", "Fixed height 0.01", false,
               "the thesis's h_i = 0.01 for every vertex (does not reproduce the rest mesh)",
               [this] { return this->GetFixedHeight(); }, [this](bool v) { this->SetFixedHeight(v); });
}

vtkSbMeanValueDeform::~vtkSbMeanValueDeform() = default;

void vtkSbMeanValueDeform::Setup(const sb::TriMesh& mesh, const std::vector<int>& handles, const std::vector<int>& roi) {
  sb::MeanValueParams p;
  p.iterations = this->Iterations;
  p.fixedHeight = this->FixedHeight;
  p.regionOfInterest = roi;
  auto d = std::make_unique<sb::MeanValueDeformer>(mesh, handles, p);
  this->Deformer = std::move(d);
}

Eigen::MatrixX3d vtkSbMeanValueDeform::Solve(const Eigen::MatrixX3d& targets) { return this->Deformer->solve(targets); }
