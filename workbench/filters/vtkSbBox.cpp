#include "workbench/filters/vtkSbBox.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/primitives/primitives.h"
#include "workbench/filters/vtk_conversions.h"
#include "workbench/filters/pipeline_util.h"

vtkStandardNewMacro(vtkSbBox);

vtkSbBox::vtkSbBox() {
  this->SetNumberOfInputPorts(0);
  this->Table.addSchema(sb::boxPrimitiveSchema(), &this->Params, [this] { this->Modified(); });
}

void vtkSbBox::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbBox::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    output->ShallowCopy(sb::toPolyData(sb::boxPrimitive(this->Params.centre, this->Params.lengths)));
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
