#include "workbench/filters/vtkSbEllipsoid.h"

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

vtkStandardNewMacro(vtkSbEllipsoid);

vtkSbEllipsoid::vtkSbEllipsoid() {
  this->SetNumberOfInputPorts(0);
  const auto setter = [this](auto* field) {
    return [this, field](auto v) {
      *field = static_cast<std::remove_pointer_t<decltype(field)>>(v);
      this->Modified();
    };
  };
  const auto getter = [](auto* field) { return [field] { return *field; }; };
  this->Table
      .addDouble("A", "Semi-axis a (x)", 1e-6, 1e6, 1, "", "eq 4.4", getter(&this->A), setter(&this->A))
      .addDouble("B", "Semi-axis b (y)", 1e-6, 1e6, 1, "", "eq 4.4", getter(&this->B), setter(&this->B))
      .addDouble("C", "Semi-axis c (z)", 1e-6, 1e6, 1, "", "eq 4.4", getter(&this->C), setter(&this->C))
      .addDouble("CentreX", "Centre x", -1e6, 1e6, 0, "", "", getter(&this->Centre[0]), setter(&this->Centre[0]))
      .addDouble("CentreY", "Centre y", -1e6, 1e6, 0, "", "", getter(&this->Centre[1]), setter(&this->Centre[1]))
      .addDouble("CentreZ", "Centre z", -1e6, 1e6, 0, "", "", getter(&this->Centre[2]), setter(&this->Centre[2]))
      .addInt("Rings", "Rings", 2, 1024, 16, "", "latitude rings", [this] { return static_cast<long long>(this->Rings); },
              setter(&this->Rings))
      .addInt("Segments", "Segments", 3, 2048, 32, "", "meridians", [this] { return static_cast<long long>(this->Segments); },
              setter(&this->Segments));
}

void vtkSbEllipsoid::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Semi-axes: " << this->A << " " << this->B << " " << this->C << "\n";
}

int vtkSbEllipsoid::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    sb::Timer t;
    sb::TriMesh m = sb::ellipsoidMesh(Eigen::Vector3d(this->A, this->B, this->C), this->Rings, this->Segments);
    m.V.rowwise() += Eigen::RowVector3d(this->Centre[0], this->Centre[1], this->Centre[2]);
    output->ShallowCopy(sb::toPolyData(m));
    sb::addFieldValues(output, "ms", {t.milliseconds()});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
