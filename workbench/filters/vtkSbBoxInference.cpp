#include "workbench/filters/vtkSbBoxInference.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/core/error.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbBoxInference);

vtkSbBoxInference::vtkSbBoxInference() {
  this->Table.addSchema(sb::boxInferenceSchema(), &this->Params, [this] { this->Modified(); });
  this->Table.addSchema(sb::boxStrokeSchema(), &this->StrokeParams, [this] { this->Modified(); });
}

void vtkSbBoxInference::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbBoxInference::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* input = vtkPolyData::GetData(in[0]);
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    vtkDataArray* labels = input->GetPointData()->GetArray("corner");
    if (!labels && input->GetNumberOfLines() > 0) return this->InferFromStrokes(input, output);
    if (!labels)
      throw sb::Error(sb::ErrorCode::InvalidArgument, "box inference: the input has neither a \"corner\" point array nor strokes (lines)");
    std::map<char, Eigen::Vector2d> corners;
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i) {
      double p[3];
      input->GetPoint(i, p);
      const char c = static_cast<char>(labels->GetTuple1(i));
      if (corners.count(c)) throw sb::Error(sb::ErrorCode::InvalidSketch, std::string("box corner ") + c + " is given twice");
      corners[c] = Eigen::Vector2d(p[0], p[1]);
    }
    sb::BoxStatus status = sb::BoxStatus::Ok;
    const sb::BoxSolution s = sb::inferBoxSolution(corners, this->Params, &status);
    output->ShallowCopy(sb::toPolyData(sb::boxMesh(s)));
    const auto add = [&](const char* name, std::initializer_list<double> values) { sb::addFieldValues(output, name, values); };
    const Eigen::Matrix3d& R = s.rotation;
    add("status", {status == sb::BoxStatus::Ok ? 0.0 : 1.0});
    add("residual_px", {s.residualPx});
    add("lengths", {s.lengths.x(), s.lengths.y(), s.lengths.z()});
    add("rotation", {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}

int vtkSbBoxInference::InferFromStrokes(vtkPolyData* input, vtkPolyData* output) {
  try {
    std::vector<sb::Polyline2> strokes;
    vtkCellArray* lines = input->GetLines();
    lines->InitTraversal();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    while (lines->GetNextCell(n, ids)) {
      sb::Polyline2 s;
      for (vtkIdType k = 0; k < n; ++k) {
        double p[3];
        input->GetPoint(ids[k], p);
        s.points.emplace_back(p[0], p[1]);
      }
      strokes.push_back(s);
    }
    const sb::BoxFromStrokes b = sb::boxFromStrokes(strokes, this->StrokeParams);
    const sb::BoxSolution& s = this->Params.useAlternative ? b.alternative : b.box;
    output->ShallowCopy(sb::toPolyData(sb::boxMesh(s)));
    const Eigen::Matrix3d& R = s.rotation;
    const auto add = [&](const char* name, std::initializer_list<double> values) { sb::addFieldValues(output, name, values); };
    add("status", {0.0});
    add("residual_px", {b.lineResidualPx});
    add("lengths", {s.lengths.x(), s.lengths.y(), s.lengths.z()});
    add("rotation", {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)});
    add("edges", {static_cast<double>(b.edges.size())});
    add("necker_ambiguous", {b.neckerAmbiguous ? 1.0 : 0.0});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
