#include "workbench/filters/vtkSbGeneralizedCylinder.h"

#include <type_traits>

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/primitives/primitives.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbGeneralizedCylinder);

vtkSbGeneralizedCylinder::vtkSbGeneralizedCylinder() {
  const auto setter = [this](auto* field) {
    return [this, field](auto v) {
      *field = static_cast<std::remove_pointer_t<decltype(field)>>(v);
      this->Modified();
    };
  };
  this->Table
      .addDouble("Radius", "Radius", 0.01, 1e5, 10, "px", "the circular section's radius",
                 [this] { return this->Radius; }, setter(&this->Radius))
      .addInt("ControlPoints", "Spine control points", 4, 64, 4, "", "control points of the spine's least-squares B-spline",
              [this] { return static_cast<long long>(this->ControlPoints); }, setter(&this->ControlPoints))
      .addInt("Subdivisions", "Subdivision level", 0, 5, 3, "", "rings along the spine: (controls - 1) x 2^level + 1 (Fig. 52)",
              [this] { return static_cast<long long>(this->Subdivisions); }, setter(&this->Subdivisions))
      .addInt("SectionPoints", "Section points", 3, 256, 16, "", "vertices per cross-section",
              [this] { return static_cast<long long>(this->SectionPoints); }, setter(&this->SectionPoints));
}

void vtkSbGeneralizedCylinder::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << this->Radius << "\n" << indent << "Subdivisions: " << this->Subdivisions << "\n";
}

int vtkSbGeneralizedCylinder::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    const std::vector<sb::Polyline2> strokes = sb::polylines2FromPolyData(vtkPolyData::GetData(in[0]));
    if (strokes.empty()) throw sb::Error(sb::ErrorCode::InvalidSketch, "generalized cylinder: no stroke on the input");
    sb::GeneralizedCylinderParams p;
    p.subdivisions = this->Subdivisions;
    p.sectionPoints = this->SectionPoints;
    sb::Timer t;
    const sb::GeneralizedCylinder c = sb::cylinderFromStroke(strokes.back(), this->Radius, this->ControlPoints, p);
    output->ShallowCopy(sb::toPolyData(c.mesh));
    sb::addFieldValues(output, "rings", {static_cast<double>(c.spine.size())});
    sb::addFieldValues(output, "ms", {t.milliseconds()});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
