#include "workbench/filters/template_pipeline.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "algorithms/core/timer.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtkSbContourCorrespondence.h"
#include "workbench/filters/vtkSbHandleDeform.h"
#include "workbench/filters/vtkSbSkeletonDeform.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb {

namespace {
double field(vtkPolyData* pd, const char* name) {
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : 0.0;
}
} // namespace

TemplatePipelineRun runTemplatePipeline(const TriMesh& mesh, const Session& session, const TemplatePipelineOptions& options) {
  Timer total;
  vtkNew<vtkSbSkeletonDeform> skeleton;
  skeleton->SetInputData(toPolyData(mesh));
  skeleton->SetSession(session);
  if (options.rig) skeleton->SetRig(*options.rig);
  skeleton->SetAutomaticJoints(options.automaticJoints);
  vtkNew<vtkSbContourCorrespondence> corr;
  corr->SetInputConnection(skeleton->GetOutputPort());
  corr->SetSession(session);
  corr->SetParams(options.params);
  corr->properties().set("Method", options.correspondence);
  vtkSmartPointer<vtkSbHandleDeform> deform = newHandleDeformFilter(options.method);
  deform->SetInputConnection(0, skeleton->GetOutputPort());
  deform->SetInputConnection(1, corr->GetOutputPort());
  deform->SetParams(options.params);
  updateOrThrow(deform, options.what);

  TemplatePipelineRun r;
  r.totalMs = total.milliseconds();
  vtkPolyData* start = skeleton->GetOutput();
  vtkPolyData* handles = corr->GetOutput();
  vtkPolyData* result = deform->GetOutput();
  r.skeletonApplied = field(start, "skeleton_applied") > 0;
  r.skeletonMs = field(start, "skeleton_ms");
  r.rigBones = static_cast<int>(field(start, "rig_bones"));
  r.jointPairs = skeleton->GetUsedJointPairs();
  r.correspondenceMs = field(handles, "correspondence_ms");
  r.matchIterations = static_cast<int>(field(handles, "match_iterations"));
  r.setupMs = field(result, "setup_ms");
  r.solveMs = field(result, "solve_ms");
  r.regionVertices = static_cast<int>(field(result, "region_vertices"));
  r.unknowns = static_cast<int>(field(result, "unknowns"));
  r.iterations = static_cast<int>(field(result, "iterations"));
  r.lastStep = field(result, "last_step");
  r.handles.mergedPoints = static_cast<int>(field(handles, "merged_points"));
  vtkDataArray* ids = handles->GetPointData()->GetArray("vertex_id");
  r.handles.targets.resize(handles->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < handles->GetNumberOfPoints(); ++i) {
    r.handles.vertices.push_back(static_cast<int>(ids->GetTuple1(i)));
    double p[3];
    handles->GetPoint(i, p);
    r.handles.targets.row(i) << p[0], p[1], p[2];
  }
  r.handlesData = vtkSmartPointer<vtkPolyData>::New();
  r.handlesData->DeepCopy(handles);
  r.start = r.skeletonApplied ? fromPolyData(start) : mesh;
  r.mesh = fromPolyData(result);
  return r;
}

} // namespace sb
