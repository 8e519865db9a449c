#include "workbench/filters/vtkSbSkeletonDeform.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/deformation/template_deformation.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbSkeletonDeform);

vtkSbSkeletonDeform::vtkSbSkeletonDeform() = default;

void vtkSbSkeletonDeform::SetRig(const sb::Rig& rig) {
  this->Rig = std::make_unique<sb::Rig>(rig);
  this->Modified();
}

void vtkSbSkeletonDeform::SetSession(const sb::Session& session) {
  this->Session = std::make_unique<sb::Session>(session);
  this->Modified();
}

void vtkSbSkeletonDeform::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bones: " << (this->Rig ? this->Rig->bones.size() : 0) << "\n";
  os << indent << "Joint pairs: " << (this->Session ? this->Session->jointPairs.size() : 0) << "\n";
}

int vtkSbSkeletonDeform::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* input = vtkPolyData::GetData(in[0]);
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    const bool apply = this->Session && !this->Session->jointPairs.empty();
    sb::Timer t;
    if (apply) {
      if (!this->Rig)
        throw sb::Error(sb::ErrorCode::InvalidArgument,
                        "the session pairs joints but the template has no rig; use a MakeHuman template (makehuman:VARIANT)");
      output->ShallowCopy(sb::toPolyData(sb::skeletonDeform(sb::fromPolyData(input), *this->Rig, *this->Session)));
    } else {
      output->ShallowCopy(input);
    }
    auto add = [&](const char* name, double v) {
      vtkNew<vtkDoubleArray> a;
      a->SetName(name);
      a->InsertNextValue(v);
      output->GetFieldData()->AddArray(a);
    };
    add("skeleton_ms", t.milliseconds());
    add("skeleton_applied", apply ? 1 : 0);
  } catch (const sb::Error& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
