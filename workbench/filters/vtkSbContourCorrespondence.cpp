#include "workbench/filters/vtkSbContourCorrespondence.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "algorithms/deformation/template_deformation.h"
#include "workbench/filters/vtk_conversions.h"
#include "workbench/filters/pipeline_util.h"

vtkStandardNewMacro(vtkSbContourCorrespondence);

vtkSbContourCorrespondence::vtkSbContourCorrespondence() {
  this->Table.addSchema(sb::correspondenceSchema(), &this->Params, [this] { this->Modified(); });
}

void vtkSbContourCorrespondence::SetParams(const sb::TemplateDeformationParams& params) {
  if (this->Table.changedBy([&] { this->Params = params; })) this->Modified();
}

void vtkSbContourCorrespondence::SetSession(const sb::Session& session) {
  this->Session = std::make_unique<sb::Session>(session);
  this->Modified();
}

void vtkSbContourCorrespondence::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Curves: " << (this->Session ? this->Session->curves.size() : 0) << "\n";
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbContourCorrespondence::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* input = vtkPolyData::GetData(in[0]);
  vtkPolyData* output = vtkPolyData::GetData(out);
  if (!this->Session)
    return sb::failRequest(this, sb::Error(sb::ErrorCode::InvalidArgument,
                                           "contour correspondence: no session (the sketch strokes and their guided contours) "
                                           "was given"));
  try {
    sb::Timer t;
    const sb::TriMesh mesh = sb::fromPolyData(input);
    sb::HmmLoopStats loop;
    const sb::Handles h = this->GetUseHmmBaseline()
                              ? sb::sessionHandlesHmm(mesh, *this->Session, this->Params, &loop)
                              : sb::sessionHandles(mesh, *this->Session, this->Params.correspondence, nullptr,
                                                   this->Params.targets);
    if (!this->GetUseHmmBaseline()) loop.iterations = 1; // one matching, no deformation in between
    const double ms = t.milliseconds();
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName("vertex_id");
    for (std::size_t i = 0; i < h.vertices.size(); ++i) {
      const auto r = h.targets.row(static_cast<Eigen::Index>(i));
      pts->InsertNextPoint(r(0), r(1), r(2));
      ids->InsertNextValue(h.vertices[i]);
    }
    output->SetPoints(pts);
    output->GetPointData()->AddArray(ids);
    vtkNew<vtkDoubleArray> msA;
    msA->SetName("correspondence_ms");
    msA->InsertNextValue(ms);
    output->GetFieldData()->AddArray(msA);
    vtkNew<vtkIntArray> merged;
    merged->SetName("merged_points");
    merged->InsertNextValue(h.mergedPoints);
    output->GetFieldData()->AddArray(merged);
    vtkNew<vtkIntArray> rounds;
    rounds->SetName("match_iterations");
    rounds->InsertNextValue(loop.iterations);
    output->GetFieldData()->AddArray(rounds);
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
