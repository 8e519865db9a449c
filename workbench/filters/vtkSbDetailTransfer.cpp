#include "workbench/filters/vtkSbDetailTransfer.h"

#include <type_traits>

#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/detail/detail_transfer.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbDetailTransfer);

vtkSbDetailTransfer::vtkSbDetailTransfer() {
  this->SetNumberOfInputPorts(2);
  this->Table.addSchema(sb::detailTransferSchema(), &this->Params, [this] { this->Modified(); });
}

void vtkSbDetailTransfer::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbDetailTransfer::FillInputPortInformation(int port, vtkInformation* info) {
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkSbDetailTransfer::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    vtkPolyData* targetData = vtkPolyData::GetData(in[0]);
    vtkPolyData* reliefData = vtkPolyData::GetData(in[1]);
    if (!targetData || !reliefData) throw sb::Error(sb::ErrorCode::InvalidArgument, "detail transfer: needs a target (port 0) and a relief (port 1)");
    const sb::TriMesh target = sb::fromPolyData(targetData);
    sb::DetailParams p = this->Params;
    if (vtkDataArray* painted = targetData->GetPointData()->GetArray("painted")) {
      if (painted->GetNumberOfTuples() != target.vertexCount())
        throw sb::Error(sb::ErrorCode::InvalidArgument, "detail transfer: the \"painted\" array needs one value per target point");
      p.painted.resize(target.vertexCount());
      for (int k = 0; k < target.vertexCount(); ++k) p.painted[k] = painted->GetTuple1(k) != 0;
    }
    const sb::DetailResult r = sb::transferDetail(target, sb::fromPolyData(reliefData), p);
    output->ShallowCopy(sb::toPolyData(r.mesh));
    sb::addFieldValues(output, "added_vertices", {static_cast<double>(r.addedVertices)});
    sb::addFieldValues(output, "displaced", {static_cast<double>(r.displaced)});
    sb::addFieldValues(output, "max_displacement", {r.maxDisplacement});
    sb::addFieldValues(output, "ms", {r.msRefine + r.msMap + r.msDisplace});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
