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
  const auto setter = [this](auto* field) {
    return [this, field](auto v) {
      *field = static_cast<std::remove_pointer_t<decltype(field)>>(v);
      this->Modified();
    };
  };
  const auto getter = [](auto* field) { return [field] { return *field; }; };
  this->Table
      .addInt("Seed", "Seed vertex", 0, 1LL << 40, 0, "", "target vertex at the relief's centre",
              [this] { return static_cast<long long>(this->Seed); }, setter(&this->Seed))
      .addDouble("Radius", "Radius", 1e-9, 1e9, 1, "", "geodesic radius of the region", getter(&this->Radius), setter(&this->Radius))
      .addDouble("Scale", "Height scale", -1e6, 1e6, 1, "", "1: the relief's own proportions", getter(&this->Scale), setter(&this->Scale))
      .addDouble("Rotation", "Rotation", -360, 360, 0, "deg", "turn about the seed normal", getter(&this->Rotation), setter(&this->Rotation))
      .addBool("Tile", "Tile", false, "repeat the relief (Fig. 49)", getter(&this->Tile), setter(&this->Tile))
      .addDouble("TileSize", "Tile size", 0, 1e9, 0, "", "target units per tile (0: the radius)", getter(&this->TileSize), setter(&this->TileSize))
      .addDouble("Feather", "Feather", 0, 1, 0.1, "", "share of the radius over which the detail fades", getter(&this->Feather),
                 setter(&this->Feather))
      .addDouble("EdgeLength", "Refinement edge", -1, 1e9, 0, "", "0: one relief sample; negative: no refinement",
                 getter(&this->EdgeLength), setter(&this->EdgeLength));
}

void vtkSbDetailTransfer::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Seed: " << this->Seed << " Radius: " << this->Radius << "\n";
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
    sb::DetailParams p;
    p.seed = this->Seed;
    p.radius = this->Radius;
    p.scale = this->Scale;
    p.rotationDeg = this->Rotation;
    p.tile = this->Tile;
    p.tileSize = this->TileSize;
    p.feather = this->Feather;
    p.edgeLength = this->EdgeLength;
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
