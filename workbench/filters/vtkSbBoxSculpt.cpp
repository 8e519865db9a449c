#include "workbench/filters/vtkSbBoxSculpt.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbBoxSculpt);

vtkSbBoxSculpt::vtkSbBoxSculpt() {
  this->SetNumberOfInputPorts(3);
  this->Table.addSchema(sb::sculptSchema(), &this->Params, [this] { this->Modified(); });
}

void vtkSbBoxSculpt::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbBoxSculpt::FillInputPortInformation(int port, vtkInformation* info) {
  this->Superclass::FillInputPortInformation(port, info);
  if (port > 0) info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkSbBoxSculpt::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    vtkPolyData* input = vtkPolyData::GetData(in[0]);
    if (!input) throw sb::Error(sb::ErrorCode::InvalidArgument, "box sculpt needs a mesh on input 0");
    const sb::TriMesh mesh = sb::fromPolyData(input);
    const std::vector<sb::Polyline2> strokes = sb::polylines2FromPolyData(vtkPolyData::GetData(in[1]));
    const std::string& op = this->Params.operation;
    if (op != "join" && strokes.empty()) throw sb::Error(sb::ErrorCode::InvalidSketch, "box sculpt (" + op + "): no stroke on input 1");
    sb::Timer t;
    sb::TriMesh result;
    vtkSmartPointer<vtkIntArray> piece;
    if (op == "join") {
      vtkPolyData* other = vtkPolyData::GetData(in[2]);
      if (!other) throw sb::Error(sb::ErrorCode::InvalidArgument, "box sculpt (join): the other piece goes on input 2");
      result = sb::joinMeshes(mesh, sb::fromPolyData(other));
    } else if (op == "stretch") {
      const sb::Polyline2& s = strokes.back();
      if (s.points.size() < 2) throw sb::Error(sb::ErrorCode::InvalidSketch, "box sculpt (stretch): the stroke needs two points");
      const Eigen::Vector2d d = s.points.back() - s.points.front();
      result = sb::stretchMesh(mesh, Eigen::Vector3d(d.x(), -d.y(), 0.0), this->Params.factor);
    } else if (op == "bend") {
      result = sb::bendMesh(mesh, strokes.back()).mesh;
    } else if (op == "extrude") {
      result = sb::extrudeFace(mesh, strokes.back()).mesh;
    } else {
      const sb::CutPlane plane = strokes.size() >= 2 ? sb::cutPlaneFromTwoStrokes(mesh, strokes[strokes.size() - 2], strokes.back())
                                                     : sb::cutPlaneFromStroke(mesh, strokes.back());
      if (op == "cut") {
        result = sb::cutMesh(mesh, plane);
      } else {
        const auto [a, b] = sb::breakMesh(mesh, plane);
        result = a;
        result.V.conservativeResize(a.vertexCount() + b.vertexCount(), 3);
        result.V.bottomRows(b.vertexCount()) = b.V;
        result.F.conservativeResize(a.faceCount() + b.faceCount(), 3);
        result.F.bottomRows(b.faceCount()) = b.F.array() + a.vertexCount();
        piece = vtkSmartPointer<vtkIntArray>::New();
        piece->SetName("piece");
        for (int f = 0; f < result.faceCount(); ++f) piece->InsertNextValue(f < a.faceCount() ? 0 : 1);
      }
    }
    const double ms = t.milliseconds();
    output->ShallowCopy(sb::toPolyData(result));
    if (piece) output->GetCellData()->AddArray(piece);
    sb::addFieldValues(output, "volume", {sb::meshVolume(result)});
    sb::addFieldValues(output, "ms", {ms});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
