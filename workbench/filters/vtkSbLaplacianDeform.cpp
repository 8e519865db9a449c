#include "workbench/filters/vtkSbLaplacianDeform.h"

#include "algorithms/deformation/template_deformation.h"

#include <vtkObjectFactory.h>

#include "algorithms/deformation/laplacian_editing.h"

vtkStandardNewMacro(vtkSbLaplacianDeform);

vtkSbLaplacianDeform::vtkSbLaplacianDeform() {
  this->CotangentWeights = sb::TemplateDeformationParams{}.lme.weights == sb::LaplacianWeights::Cotangent;
  this->Table
      .addBool("CotangentWeights", "Cotangent weights", this->CotangentWeights, "cotangent (normalised) instead of uniform Laplacian weights",
               [this] { return this->GetCotangentWeights(); }, [this](bool v) { this->SetCotangentWeights(v); })
      .addDouble("HandleWeight", "Handle weight", 1e-3, 1e6, 10.0, "", "w of eq 3.12 (soft handle constraints)",
                 [this] { return this->GetHandleWeight(); }, [this](double v) { this->SetHandleWeight(v); })
      .addInt("RotationIterations", "Rotation iterations", 0, 100, 0, "",
              "0 = plain LME; > 0 = rotation-invariant variant (local rotations re-fitted)",
              [this] { return static_cast<long long>(this->GetRotationIterations()); },
              [this](long long v) { this->SetRotationIterations(static_cast<int>(v)); });
}

vtkSbLaplacianDeform::~vtkSbLaplacianDeform() = default;

void vtkSbLaplacianDeform::Setup(const sb::TriMesh& mesh, const std::vector<int>& handles, const std::vector<int>& roi) {
  sb::LaplacianEditParams p;
  p.weights = this->CotangentWeights ? sb::LaplacianWeights::Cotangent : sb::LaplacianWeights::Uniform;
  p.handleWeight = this->HandleWeight;
  p.rotationIterations = this->RotationIterations;
  p.regionOfInterest = roi;
  auto editor = std::make_unique<sb::LaplacianEditor>(mesh, handles, p); // throws: the old editor stays
  this->Editor = std::move(editor);
}

Eigen::MatrixX3d vtkSbLaplacianDeform::Solve(const Eigen::MatrixX3d& targets) { return this->Editor->solve(targets); }
