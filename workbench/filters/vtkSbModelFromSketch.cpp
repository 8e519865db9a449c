#include "workbench/filters/vtkSbModelFromSketch.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "workbench/filters/pipeline_util.h"
#include "algorithms/skeleton/skin_weights.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbModelFromSketch);

vtkSbModelFromSketch::vtkSbModelFromSketch() {
  this->SetNumberOfOutputPorts(2);
  const auto modified = [this] { this->Modified(); };
  this->Table.addSchema(sb::modelFromSketchSchema(), &this->Params, modified)
      .addSchema(sb::deformationRegionSchema(), &this->Params.deformation, modified);
}

vtkSbModelFromSketch::~vtkSbModelFromSketch() = default;

void vtkSbModelFromSketch::SetRig(const sb::Rig& rig) {
  this->Rig = std::make_unique<sb::Rig>(rig);
  this->Modified();
}

void vtkSbModelFromSketch::SetSession(const sb::Session& session) {
  this->Session = std::make_unique<sb::Session>(session);
  this->Modified();
}

void vtkSbModelFromSketch::SetParams(const sb::ModelFromSketchParams& params) {
  this->Params = params;
  this->Modified();
}

void vtkSbModelFromSketch::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Strokes: " << (this->Session ? this->Session->sketch.strokes.size() : 0) << "\n";
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbModelFromSketch::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* input = vtkPolyData::GetData(in[0]);
  vtkPolyData* model = vtkPolyData::GetData(out, 0);
  vtkPolyData* skinned = vtkPolyData::GetData(out, 1);
  this->Result.reset();
  if (!this->Session)
    return sb::failRequest(this, sb::Error(sb::ErrorCode::InvalidArgument,
                                           "model from sketch: no session (the sketch strokes and the view they show the template "
                                           "from) was given"));
  try {
    const sb::TriMesh mesh = sb::fromPolyData(input);
    if (!this->Rig && (!this->BuiltRig || this->BuiltRigTime < input->GetMTime())) {
      sb::reportProgress(sb::filterProgress(this), 0.0, "curve skeleton of the template");
      this->BuiltRig = std::make_unique<sb::Rig>(sb::curveSkeletonRig(mesh, this->Params.curveSkeleton));
      this->BuiltRigTime = input->GetMTime();
    }
    const sb::Rig& rig = this->Rig ? *this->Rig : *this->BuiltRig;
    auto r = std::make_unique<sb::ModelFromSketchResult>(
        sb::modelFromSketch(mesh, &rig, this->Session->camera, this->Session->sketch, this->Params, sb::filterProgress(this)));
    model->ShallowCopy(sb::toPolyData(r->mesh));
    skinned->ShallowCopy(sb::toPolyData(r->skinned));
    const auto add = [&](const char* name, double v) { sb::addFieldValues(model, name, {v}); };
    add("total_ms", r->totalMs);
    add("placement_ms", r->placementMs);
    add("skeleton_ms", r->skeletonMs);
    add("contours_ms", r->contoursMs);
    add("correspondence_ms", r->correspondenceMs);
    add("setup_ms", r->setupMs);
    add("solve_ms", r->solveMs);
    add("skeleton_applied", r->skeletonApplied ? 1 : 0);
    add("curves", static_cast<double>(r->session.curves.size()));
    add("joint_pairs", static_cast<double>(r->session.jointPairs.size()));
    add("fold_rounds", r->foldRounds);
    add("region_vertices", r->regionVertices);
    this->Result = std::move(r);
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
