#include "workbench/filters/vtkSbSuggestiveContours.h"

#include <vtkCellArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "algorithms/contours/suggestive_contours.h"
#include "algorithms/core/error.h"
#include "workbench/filters/vtk_conversions.h"
#include "workbench/filters/pipeline_util.h"

vtkStandardNewMacro(vtkSbSuggestiveContours);

vtkSbSuggestiveContours::vtkSbSuggestiveContours() {
  const auto modified = [this] { this->Modified(); };
  this->Table.addSchema(sb::viewSpecSchema(), &this->View, modified).addSchema(sb::suggestiveContourSchema(), &this->Params, modified);
}

vtkSbSuggestiveContours::~vtkSbSuggestiveContours() = default;

void vtkSbSuggestiveContours::SetCamera(const sb::Camera& camera) {
  this->Camera = std::make_unique<sb::Camera>(camera);
  this->Modified();
}

void vtkSbSuggestiveContours::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbSuggestiveContours::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* input = vtkPolyData::GetData(in[0]);
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    const sb::TriMesh mesh = sb::fromPolyData(input);
    if (!this->Cached || input->GetMTime() != this->CachedTime) {
      this->Cached = std::make_unique<sb::Curvatures>(sb::principalCurvatures(mesh));
      this->CachedTime = input->GetMTime();
    }
    const sb::Camera cam = this->Camera ? *this->Camera : sb::cameraForView(this->View, mesh, 1024);
    const sb::SuggestiveContours sc = sb::suggestiveContours(mesh, cam, *this->Cached, this->Params);
    output->ShallowCopy(sb::polylinesToPolyData(sc.curves));
    vtkNew<vtkIntArray> n;
    n->SetName("curves");
    n->InsertNextValue(static_cast<int>(sc.curves.size()));
    output->GetFieldData()->AddArray(n);
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
