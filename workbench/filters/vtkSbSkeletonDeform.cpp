#include "workbench/filters/vtkSbSkeletonDeform.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/deformation/silhouette_warp.h"
#include "algorithms/deformation/template_deformation.h"
#include "algorithms/skeleton/joint_pairing.h"
#include "algorithms/skeleton/skin_weights.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/template_pipeline.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbSkeletonDeform);

vtkSbSkeletonDeform::vtkSbSkeletonDeform() {
  this->Table.addSchema(sb::skeletonStepSchema(), &this->Params, [this] { this->Modified(); });
}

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
    sb::Timer t;
    this->UsedPairs.clear();
    // The skeleton step: skinning for joint pairs and bone scales, then model
    // from sketch's silhouette warp when the session keeps its pairs.
    const bool skin = this->Session && sb::skeletonStepSkins(*this->Session, this->Params.automaticJoints);
    const bool warp = this->Session && !this->Session->warp.pairs.empty();
    const bool apply = skin || warp;
    if (apply) {
      sb::TriMesh mesh = sb::fromPolyData(input);
      if (skin) {
        if (!this->Rig && (!this->BuiltRig || this->BuiltRigTime < input->GetMTime())) {
          this->BuiltRig = std::make_unique<sb::Rig>(sb::curveSkeletonRig(mesh));
          this->BuiltRigTime = input->GetMTime();
        }
        sb::Session session = *this->Session;
        if (this->Params.automaticJoints) session = sb::withAutomaticJointPairs(session, this->GetUsedRig()->bones);
        this->UsedPairs = session.jointPairs;
        mesh = sb::skeletonDeform(mesh, *this->GetUsedRig(), session);
      }
      if (warp) mesh = sb::silhouetteWarp(mesh, this->Session->camera, this->Session->warp.pairs, this->Session->warp.field);
      output->ShallowCopy(sb::toPolyData(mesh));
    } else {
      output->ShallowCopy(input);
    }
    const auto add = [&](const char* name, double v) { sb::addFieldValues(output, name, {v}); };
    add("skeleton_ms", t.milliseconds());
    add("skeleton_applied", apply ? 1 : 0);
    add("rig_bones", skin ? static_cast<double>(this->GetUsedRig()->bones.size()) : 0.0);
    add("joint_pairs", static_cast<double>(this->UsedPairs.size()));
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
