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
  this->Table
      .addDouble("Azimuth", "Azimuth", -360, 360, 0, "deg", "view azimuth when no camera is set",
                 [this] { return this->GetAzimuth(); }, [this](double v) { this->SetAzimuth(v); })
      .addDouble("Elevation", "Elevation", -90, 90, 0, "deg", "view elevation when no camera is set",
                 [this] { return this->GetElevation(); }, [this](double v) { this->SetElevation(v); })
      .addDouble("Threshold", "Derivative threshold", 0, 10, 0.05, "1/feature size^2",
                 "keep points where D_w kr exceeds this (DeCarlo 2004's fading threshold)",
                 [this] { return this->GetThreshold(); }, [this](double v) { this->SetThreshold(v); })
      .addDouble("FeatureSize", "Feature size", 1e-4, 1, 0.1, "fraction of bbox diagonal",
                 "the size of the features the threshold is relative to",
                 [this] { return this->GetFeatureSize(); }, [this](double v) { this->SetFeatureSize(v); });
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
    const sb::Camera cam = this->Camera ? *this->Camera : sb::cameraForView({this->Azimuth, this->Elevation}, mesh, 1024);
    sb::SuggestiveContourParams p;
    p.threshold = this->Threshold;
    p.featureSizeFraction = this->FeatureSize;
    const sb::SuggestiveContours sc = sb::suggestiveContours(mesh, cam, *this->Cached, p);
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
