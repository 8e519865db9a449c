#include "workbench/filters/vtkSbOccludingContours.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/core/error.h"
#include "workbench/filters/vtk_conversions.h"
#include "workbench/filters/pipeline_util.h"

vtkStandardNewMacro(vtkSbOccludingContours);

vtkSbOccludingContours::vtkSbOccludingContours() {
  this->SetNumberOfOutputPorts(2);
  const auto modified = [this] { this->Modified(); };
  this->Table.addSchema(sb::viewSpecSchema(), &this->View, modified).addSchema(sb::occludingContourSchema(), &this->Params, modified);
}

void vtkSbOccludingContours::SetCamera(const sb::Camera& camera) {
  this->Camera = std::make_unique<sb::Camera>(camera);
  this->Modified();
}

void vtkSbOccludingContours::ClearCamera() {
  this->Camera.reset();
  this->Modified();
}

void vtkSbOccludingContours::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Camera: " << (this->Camera ? "set" : "from view spec") << "\n";
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbOccludingContours::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* input = vtkPolyData::GetData(in[0]);
  vtkPolyData* lines = vtkPolyData::GetData(out, 0);
  vtkPolyData* band = vtkPolyData::GetData(out, 1);
  try {
    const sb::TriMesh mesh = sb::fromPolyData(input);
    const sb::Camera cam = this->Camera ? *this->Camera : sb::cameraForView(this->View, mesh, 1024);
    const sb::OccludingContours oc = sb::occludingContours(mesh, cam, this->Params);
    lines->ShallowCopy(sb::polylinesToPolyData(oc.curves));
    band->ShallowCopy(input);
    vtkNew<vtkDoubleArray> ndotv;
    ndotv->SetName("ndotv");
    vtkNew<vtkUnsignedCharArray> flag;
    flag->SetName("contour_band");
    ndotv->SetNumberOfTuples(mesh.vertexCount());
    flag->SetNumberOfTuples(mesh.vertexCount());
    flag->Fill(0);
    for (int v = 0; v < mesh.vertexCount(); ++v) ndotv->SetValue(v, oc.ndotv[v]);
    for (int v : oc.bandVertices) flag->SetValue(v, 1);
    band->GetPointData()->AddArray(ndotv);
    band->GetPointData()->AddArray(flag);
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
