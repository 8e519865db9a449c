#include "workbench/filters/vtkSbPrimitiveUnion.h"

#include <vtkAlgorithm.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/primitives/primitives.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbPrimitiveUnion);

vtkSbPrimitiveUnion::vtkSbPrimitiveUnion() = default;

int vtkSbPrimitiveUnion::FillInputPortInformation(int port, vtkInformation* info) {
  if (!this->Superclass::FillInputPortInformation(port, info)) return 0;
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

void vtkSbPrimitiveUnion::PrintSelf(ostream& os, vtkIndent indent) { this->Superclass::PrintSelf(os, indent); }

int vtkSbPrimitiveUnion::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    std::vector<sb::TriMesh> meshes;
    for (int k = 0; k < in[0]->GetNumberOfInformationObjects(); ++k) meshes.push_back(sb::fromPolyData(vtkPolyData::GetData(in[0], k)));
    if (meshes.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "primitive union: no input primitives");
    const sb::BaseMeshResult r = sb::unionMeshes(meshes, {}, sb::filterProgress(this));
    output->ShallowCopy(sb::toPolyData(r.mesh));
    sb::addFieldValues(output, "perturbed", {static_cast<double>(r.perturbed)});
    sb::addFieldValues(output, "ms", {r.ms});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
