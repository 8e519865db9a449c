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
  const char* axes[3] = {"X", "Y", "Z"};
  for (int k = 0; k < 3; ++k) {
    this->Table.addDouble(std::string("Length") + axes[k], std::string("Edge length ") + axes[k], 1e-6, 1e6, 1, "", "",
                          [this, k] { return this->Lengths[k]; }, [this, k](double v) { this->Lengths[k] = v, this->Modified(); });
    this->Table.addDouble(std::string("Centre") + axes[k], std::string("Centre ") + axes[k], -1e6, 1e6, 0, "", "",
                          [this, k] { return this->Centre[k]; }, [this, k](double v) { this->Centre[k] = v, this->Modified(); });
  }
}

void vtkSbBox::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lengths: " << this->Lengths[0] << " " << this->Lengths[1] << " " << this->Lengths[2] << "\n";
}

int vtkSbBox::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    output->ShallowCopy(sb::toPolyData(sb::boxPrimitive(Eigen::Vector3d(this->Centre[0], this->Centre[1], this->Centre[2]),
                                                        Eigen::Vector3d(this->Lengths[0], this->Lengths[1], this->Lengths[2]))));
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
