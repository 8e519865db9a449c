#pragma once
// vtkSbSkeletonDeform: the skeleton step of template modelling (thesis
// 3.3.5.1, eq 3.9; algorithms/skeleton): the rig's bones aligned to the
// session's sketch joints in the view plane, the mesh skinned by linear blend
// skinning. Input and output: the template mesh (vtkPolyData). Without a rig
// the curve-skeleton rig of the input is built (CGAL mean-curvature flow,
// automatic weights; kept until the input changes). Property "Joints":
// "session" (the session's joint pairs) or "auto" (proposed from the sketch
// skeleton, joint_pairing.h). Without joint pairs and with "session" the mesh
// passes through unchanged. Field data: "skeleton_ms", "skeleton_applied",
// "rig_bones", "joint_pairs".
#include <memory>

#include <vtkPolyDataAlgorithm.h>

#include "algorithms/core/session.h"
#include "algorithms/skeleton/skeleton.h"
#include "algorithms/skeleton/joint_pairing.h"
#include "workbench/filters/property_table.h"

class vtkSbSkeletonDeform : public vtkPolyDataAlgorithm, public sb::PropertyProvider, public sb::SessionConsumer {
public:
  static vtkSbSkeletonDeform* New();
  vtkTypeMacro(vtkSbSkeletonDeform, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetRig(const sb::Rig& rig);
  void SetSession(const sb::Session& session) override;

  // sb::skeletonStepSchema(): "Joints" (session | auto).
  void SetAutomaticJoints(bool automatic) { this->Table.set("Joints", std::string(automatic ? "auto" : "session")); }
  bool GetAutomaticJoints() const { return this->Params.automaticJoints; }
  // After an update: the rig and the joint pairs the step used (null before).
  const sb::Rig* GetUsedRig() const { return this->Rig ? this->Rig.get() : this->BuiltRig.get(); }
  const std::vector<sb::JointPair>& GetUsedJointPairs() const { return this->UsedPairs; }

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Skeleton deformation (LBS)"; }

protected:
  vtkSbSkeletonDeform();
  ~vtkSbSkeletonDeform() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSbSkeletonDeform(const vtkSbSkeletonDeform&) = delete;
  void operator=(const vtkSbSkeletonDeform&) = delete;
  std::unique_ptr<sb::Rig> Rig;
  std::unique_ptr<sb::Session> Session;
  std::unique_ptr<sb::Rig> BuiltRig; // the curve-skeleton rig of the input at BuiltRigTime
  vtkMTimeType BuiltRigTime = 0;
  std::vector<sb::JointPair> UsedPairs;
  sb::SkeletonStepParams Params; // behind the property table
  sb::PropertyTable Table;
};
