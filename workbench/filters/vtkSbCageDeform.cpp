#include "workbench/filters/vtkSbCageDeform.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include "algorithms/deformation/cage_deformation.h"
#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbCageDeform);

vtkSbCageDeform::vtkSbCageDeform() { this->SetNumberOfInputPorts(3); }
vtkSbCageDeform::~vtkSbCageDeform() = default;

void vtkSbCageDeform::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Encodings: " << this->EncodeCount << "\n";
}

int vtkSbCageDeform::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* mesh = vtkPolyData::GetData(in[0]);
  vtkPolyData* rest = vtkPolyData::GetData(in[1]);
  vtkPolyData* moved = vtkPolyData::GetData(in[2]);
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    if (!mesh || !rest || !moved) throw sb::Error(sb::ErrorCode::InvalidArgument, "cage deformation needs a mesh, a rest cage and a deformed cage");
    sb::Timer t;
    const bool encode = !this->Deformer || this->EncodedMeshTime < mesh->GetMTime() || this->EncodedCageTime < rest->GetMTime();
    sb::TriMesh m = sb::fromPolyData(mesh);
    if (encode) {
      this->Deformer = std::make_unique<sb::CageDeformer>(sb::fromPolyData(rest), m.V);
      this->EncodedMeshTime = mesh->GetMTime();
      this->EncodedCageTime = rest->GetMTime();
      ++this->EncodeCount;
    }
    const double encodeMs = encode ? t.milliseconds() : 0.0;
    t.restart();
    m.V = this->Deformer->deform(sb::fromPolyData(moved).V);
    m.N.resize(0, 3);
    output->ShallowCopy(sb::toPolyData(m));
    const auto add = [&](const char* name, double v) { sb::addFieldValues(output, name, {v}); };
    add("encode_ms", encodeMs);
    add("deform_ms", t.milliseconds());
    add("encoded", encode ? 1 : 0);
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
