#include "workbench/filters/vtkSbEllipsoid.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/primitives/primitives.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbEllipsoid);

vtkSbEllipsoid::vtkSbEllipsoid() {
  this->SetNumberOfInputPorts(0);
  this->Table.addSchema(sb::ellipsoidSchema(), &this->Params, [this] { this->Modified(); });
}

void vtkSbEllipsoid::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbEllipsoid::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    sb::Timer t;
    sb::TriMesh m = sb::ellipsoidMesh(this->Params.semiAxes, this->Params.rings, this->Params.segments);
    m.V.rowwise() += this->Params.centre.transpose();
    output->ShallowCopy(sb::toPolyData(m));
    sb::addFieldValues(output, "ms", {t.milliseconds()});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
