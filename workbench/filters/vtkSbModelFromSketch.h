#pragma once
// vtkSbModelFromSketch: the thesis's whole online phase from one full-body
// sketch (thesis 3.3; algorithms/deformation/model_from_sketch.h) as one
// pipeline node: the template placed over the sketch region, the skeleton
// step (limbs posed and thickened to the sketch skeleton), guided contours
// matched automatically to the outline, then the final deformation.
// Input: the template (vtkPolyData). The session (SessionConsumer) gives the
// sketch strokes and, as its camera, the view the sketch shows the template
// from. Without a rig (SetRig) the input's curve-skeleton rig is built (CGAL
// mean-curvature flow; kept until the input changes). Output 0: the model;
// output 1: the template after the skeleton step. Field data of output 0:
// "total_ms" and the stages' times, "skeleton_applied", "curves",
// "joint_pairs", "fold_rounds", "region_vertices". Reports progress and stops
// on AbortExecute (filterProgress).
#include <memory>

#include <vtkPolyDataAlgorithm.h>

#include "algorithms/core/session.h"
#include "algorithms/deformation/model_from_sketch.h"
#include "workbench/filters/property_table.h"

class vtkSbModelFromSketch : public vtkPolyDataAlgorithm, public sb::PropertyProvider, public sb::SessionConsumer {
public:
  static vtkSbModelFromSketch* New();
  vtkTypeMacro(vtkSbModelFromSketch, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetRig(const sb::Rig& rig);
  void SetSession(const sb::Session& session) override;
  // sb::modelFromSketchSchema() and the deformation region's (sb::deformationRegionSchema()).
  void SetParams(const sb::ModelFromSketchParams& params);
  const sb::ModelFromSketchParams& GetParams() const { return this->Params; }
  // After an update: the session it built (replayable by the template pipeline), null before.
  const sb::Session* GetResultSession() const { return this->Result ? &this->Result->session : nullptr; }
  const sb::ModelFromSketchResult* GetResult() const { return this->Result.get(); }

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Model from sketch"; }

protected:
  vtkSbModelFromSketch();
  ~vtkSbModelFromSketch() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSbModelFromSketch(const vtkSbModelFromSketch&) = delete;
  void operator=(const vtkSbModelFromSketch&) = delete;
  sb::ModelFromSketchParams Params;
  std::unique_ptr<sb::Rig> Rig;
  std::unique_ptr<sb::Session> Session;
  std::unique_ptr<sb::Rig> BuiltRig; // the curve-skeleton rig of the input at BuiltRigTime
  vtkMTimeType BuiltRigTime = 0;
  std::unique_ptr<sb::ModelFromSketchResult> Result;
  sb::PropertyTable Table;
};
