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
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkSbHandleDeform::vtkSbHandleDeform() {
  this->SetNumberOfInputPorts(2);
  this->Table.addSchema(sb::deformationRegionSchema(), &this->Params, [this] { this->Modified(); });
}

void vtkSbHandleDeform::SetParams(const sb::TemplateDeformationParams& params) {
  // Only the published part is read, so only a change there marks the filter
  // modified (and costs a new factorisation).
  if (this->Table.changedBy([&] { this->Params = params; })) this->Modified();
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
      if (this->Params.roiRadius > 0) {
        sb::Handles h;
        h.vertices = handles;
        h.targets = targets;
        roi = sb::deformationRegion(mesh, h, this->Params.roiRadius, this->Params.roiFalloff, this->Params.roiMinRadius);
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
    const SolveStats stats = this->Stats();
    add("unknowns", stats.unknowns);
    add("iterations", stats.iterations);
    add("last_step", stats.lastStep);
    add("refactored", refactored ? 1 : 0);
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
