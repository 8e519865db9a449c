#include "workbench/filters/vtkSbGeneralizedCylinder.h"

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
  this->Table.addSchema(sb::cylinderStrokeSchema(), &this->Params, [this] { this->Modified(); });
}

void vtkSbGeneralizedCylinder::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbGeneralizedCylinder::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    const std::vector<sb::Polyline2> strokes = sb::polylines2FromPolyData(vtkPolyData::GetData(in[0]));
    if (strokes.empty()) throw sb::Error(sb::ErrorCode::InvalidSketch, "generalized cylinder: no stroke on the input");
    sb::Timer t;
    const sb::GeneralizedCylinder c =
        sb::cylinderFromStroke(strokes.back(), this->Params.radius, this->Params.controlPoints, this->Params.cylinder);
    output->ShallowCopy(sb::toPolyData(c.mesh));
    sb::addFieldValues(output, "rings", {static_cast<double>(c.spine.size())});
    sb::addFieldValues(output, "ms", {t.milliseconds()});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
