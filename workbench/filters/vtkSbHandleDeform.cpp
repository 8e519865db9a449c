#include "workbench/filters/vtkSbHandleDeform.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"
#include "algorithms/core/timer.h"
#include "algorithms/deformation/template_deformation.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkSbHandleDeform::vtkSbHandleDeform() {
  this->SetNumberOfInputPorts(2);
  const sb::TemplateDeformationParams defaults; // one source for the region's defaults
  this->RoiRadius = defaults.roiRadius;
  this->RoiFalloff = defaults.roiFalloff;
  this->RoiMinRadius = defaults.roiMinRadius;
  this->Table.addDouble("RoiRadius", "Region radius", 0.0, 10.0, defaults.roiRadius, "fraction of bbox diagonal",
                        "vertices within this geodesic distance of a handle move; 0 = whole components",
                        [this] { return this->GetRoiRadius(); }, [this](double v) { this->SetRoiRadius(v); });
  this->Table.addDouble("RoiFalloff", "Region falloff", 0.0, 1000.0, defaults.roiFalloff, "x handle move",
                        "each handle frees vertices within this multiple of its own move (between the minimum and the "
                        "region radius); 0 = the region radius for every handle",
                        [this] { return this->GetRoiFalloff(); }, [this](double v) { this->SetRoiFalloff(v); });
  this->Table.addDouble("RoiMinRadius", "Region minimum radius", 0.0, 10.0, defaults.roiMinRadius, "fraction of bbox diagonal",
                        "the smallest region around a handle that barely moves",
                        [this] { return this->GetRoiMinRadius(); }, [this](double v) { this->SetRoiMinRadius(v); });
}

void vtkSbHandleDeform::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbHandleDeform::FillInputPortInformation(int port, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  (void)port;
  return 1;
}

int vtkSbHandleDeform::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* meshData = vtkPolyData::GetData(in[0]);
  vtkPolyData* handleData = vtkPolyData::GetData(in[1]);
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    if (!handleData || !handleData->GetPointData()->GetArray("vertex_id"))
      throw sb::Error(sb::ErrorCode::InvalidArgument, "port 1 needs handles with a \"vertex_id\" point array");
    vtkDataArray* ids = handleData->GetPointData()->GetArray("vertex_id");
    const vtkIdType n = handleData->GetNumberOfPoints();
    std::vector<int> handles(static_cast<std::size_t>(n));
    Eigen::MatrixX3d targets(n, 3);
    for (vtkIdType i = 0; i < n; ++i) {
      handles[static_cast<std::size_t>(i)] = static_cast<int>(ids->GetTuple1(i));
      double p[3];
      handleData->GetPoint(i, p);
      targets.row(i) << p[0], p[1], p[2];
    }
    if (handles.empty()) throw sb::Error(sb::ErrorCode::InvalidArgument, "no handles: the deformation needs at least one");
    bool refactored = false;
    double setupMs = 0;
    const sb::TriMesh mesh = sb::fromPolyData(meshData);
    if (this->SetupCount == 0 || meshData->GetMTime() != this->SetupMeshTime || handles != this->SetupHandles ||
        this->GetMTime() != this->SetupFilterTime) {
      sb::Timer t;
      std::vector<int> roi;
      if (this->RoiRadius > 0) {
        sb::Handles h;
        h.vertices = handles;
        h.targets = targets;
        roi = sb::deformationRegion(mesh, h, this->RoiRadius, this->RoiFalloff, this->RoiMinRadius);
      }
      this->RegionVertices = roi.empty() ? mesh.vertexCount() : static_cast<int>(roi.size());
      this->Setup(mesh, handles, roi);
      setupMs = t.milliseconds();
      this->SetupMeshTime = meshData->GetMTime();
      this->SetupFilterTime = this->GetMTime();
      this->SetupHandles = handles;
      ++this->SetupCount;
      refactored = true;
    }
    sb::Timer t;
    sb::TriMesh result = mesh;
    result.V = this->Solve(targets);
    result.N.resize(0, 3);
    const double solveMs = t.milliseconds();
    output->ShallowCopy(sb::toPolyData(result));
    const auto add = [&](const char* name, double v) { sb::addFieldValues(output, name, {v}); };
    add("setup_ms", setupMs);
    add("solve_ms", solveMs);
    add("region_vertices", this->RegionVertices);
    add("refactored", refactored ? 1 : 0);
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
