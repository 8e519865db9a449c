#include "workbench/filters/vtkSbExponentialMap.h"

#include <cmath>

#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/detail/exponential_map.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbExponentialMap);

vtkSbExponentialMap::vtkSbExponentialMap() {
  this->Table.addSchema(sb::exponentialMapSchema(), &this->Params, [this] { this->Modified(); });
}

void vtkSbExponentialMap::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbExponentialMap::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    vtkPolyData* input = vtkPolyData::GetData(in[0]);
    const sb::TriMesh mesh = sb::fromPolyData(input);
    sb::Timer t;
    const sb::ExponentialMap m = sb::discreteExponentialMap(mesh, this->Params.seed, this->Params.map);
    const double ms = t.milliseconds();
    output->ShallowCopy(sb::toPolyData(mesh));
    vtkNew<vtkDoubleArray> u, v, d;
    vtkNew<vtkFloatArray> tc;
    u->SetName("dem_u");
    v->SetName("dem_v");
    d->SetName("dem_distance");
    tc->SetName("dem_uv");
    tc->SetNumberOfComponents(2);
    for (int k = 0; k < mesh.vertexCount(); ++k) {
      u->InsertNextValue(m.uv(k, 0));
      v->InsertNextValue(m.uv(k, 1));
      d->InsertNextValue(m.contains(k) ? m.distance[k] : -1.0);
      const float uv[2] = {m.contains(k) ? static_cast<float>(m.uv(k, 0)) : 0.f, m.contains(k) ? static_cast<float>(m.uv(k, 1)) : 0.f};
      tc->InsertNextTypedTuple(uv);
    }
    output->GetPointData()->AddArray(u);
    output->GetPointData()->AddArray(v);
    output->GetPointData()->AddArray(d);
    output->GetPointData()->SetTCoords(tc);
    sb::addFieldValues(output, "rescaled", {static_cast<double>(m.rescaled)});
    sb::addFieldValues(output, "mapped", {static_cast<double>(m.order.size())});
    sb::addFieldValues(output, "ms", {ms});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
