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
  this->Table
      .addDouble("Azimuth", "Azimuth", -360, 360, 0, "deg", "view azimuth about +Y (0 looks along -Z), when no camera is set",
                 [this] { return this->GetAzimuth(); }, [this](double v) { this->SetAzimuth(v); })
      .addDouble("Elevation", "Elevation", -90, 90, 0, "deg", "view elevation, when no camera is set",
                 [this] { return this->GetElevation(); }, [this](double v) { this->SetElevation(v); })
      .addDouble("BandThreshold", "Band |n.v|", 0, 1, 0.3, "", "eq 3.6: vertices with |n.v| below this form the guide band",
                 [this] { return this->GetBandThreshold(); }, [this](double v) { this->SetBandThreshold(v); });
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
    const sb::Camera cam = this->Camera ? *this->Camera : sb::cameraForView({this->Azimuth, this->Elevation}, mesh, 1024);
    sb::OccludingContourParams p;
    p.bandThreshold = this->BandThreshold;
    const sb::OccludingContours oc = sb::occludingContours(mesh, cam, p);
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
