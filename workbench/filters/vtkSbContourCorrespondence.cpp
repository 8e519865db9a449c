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
  this->Table
      .addInt("EvenRulePasses", "Even-rule passes", 0, 20, 1, "", "applications of eq 3.8 after the point counts are equal",
              [this] { return static_cast<long long>(this->GetEvenRulePasses()); },
              [this](long long v) { this->SetEvenRulePasses(static_cast<int>(v)); })
      .addBool("ContourOffsetTargets", "Offset targets", true,
               "move each handle by (sketch - contour point) instead of snapping it onto the sketch",
               [this] { return this->GetContourOffsetTargets(); }, [this](bool v) { this->SetContourOffsetTargets(v); })
      .addEnum("Method", "Method", {"anchors", "kraevoy-hmm"}, "anchors",
               "anchor-based resampling (thesis 3.3.4) or the anchor-free HMM baseline (Kraevoy 2009)",
               [this] { return std::string(this->GetUseHmmBaseline() ? "kraevoy-hmm" : "anchors"); },
               [this](const std::string& v) { this->SetUseHmmBaseline(v == "kraevoy-hmm"); });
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
    sb::CorrespondenceParams p;
    p.evenRulePasses = this->EvenRulePasses;
    const sb::Handles h = this->UseHmmBaseline
                              ? sb::sessionHandlesHmm(mesh, *this->Session)
                              : sb::sessionHandles(mesh, *this->Session, p, nullptr,
                                                   this->ContourOffsetTargets ? sb::HandleTargets::ContourOffset
                                                                              : sb::HandleTargets::SketchPoint);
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
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
