#include "workbench/filters/vtkSbLineOfAction.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include "algorithms/boxes/line_of_action.h"
#include "algorithms/core/error.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbLineOfAction);

vtkSbLineOfAction::vtkSbLineOfAction() {
  this->SetNumberOfInputPorts(2);
  this->Table.addSchema(sb::lineOfActionSchema(), &this->Params, [this] { this->Modified(); });
}

void vtkSbLineOfAction::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbLineOfAction::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    vtkPolyData* input = vtkPolyData::GetData(in[0]);
    if (!input) throw sb::Error(sb::ErrorCode::InvalidArgument, "line of action needs the boxes on input 0");
    const sb::TriMesh all = sb::fromPolyData(input);
    if (all.vertexCount() == 0 || all.vertexCount() % 8 != 0 || all.faceCount() != all.vertexCount() / 8 * 12)
      throw sb::Error(sb::ErrorCode::InvalidArgument, "line of action: the input is not a list of 8-corner boxes (" +
                                                          std::to_string(all.vertexCount()) + " points)");
    const std::vector<sb::Polyline2> strokes = sb::polylines2FromPolyData(vtkPolyData::GetData(in[1]));
    if (strokes.empty()) throw sb::Error(sb::ErrorCode::InvalidSketch, "line of action: no stroke on input 1");
    // Each box back from its corners: F = vertex 0, the x, y, z edges to vertices 1, 2, 4.
    std::vector<sb::BoxSolution> boxes;
    for (int b = 0; b < all.vertexCount() / 8; ++b) {
      const Eigen::Vector3d F = all.V.row(8 * b).transpose();
      sb::BoxSolution s;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d e = all.V.row(8 * b + (1 << k)).transpose() - F;
        s.lengths(k) = e.norm();
        if (!(s.lengths(k) > 0)) throw sb::Error(sb::ErrorCode::InvalidArgument, "line of action: box " + std::to_string(b) + " is flat");
        s.rotation.col(k) = e / s.lengths(k);
      }
      if (!(s.rotation.transpose() * s.rotation).isApprox(Eigen::Matrix3d::Identity(), 1e-6))
        throw sb::Error(sb::ErrorCode::InvalidArgument, "line of action: box " + std::to_string(b) + " is not a cuboid");
      s.originPx = Eigen::Vector2d(F.x(), -F.y());
      s.depth = F.z();
      boxes.push_back(s);
    }
    const sb::LineOfActionParams& params = this->Params;
    sb::LineOfActionResult r;
    const std::vector<sb::BoxSolution> posed = sb::poseBoxChain(boxes, strokes.back(), params, &r);
    sb::TriMesh result;
    result.V.resize(all.vertexCount(), 3);
    result.F.resize(all.faceCount(), 3);
    for (std::size_t b = 0; b < posed.size(); ++b) {
      const sb::TriMesh m = sb::boxMesh(posed[b]);
      result.V.middleRows(8 * static_cast<Eigen::Index>(b), 8) = m.V;
      result.F.middleRows(12 * static_cast<Eigen::Index>(b), 12) = m.F.array() + 8 * static_cast<int>(b);
    }
    output->ShallowCopy(sb::toPolyData(result));
    sb::addFieldValues(output, "fit_err_px", {r.fitErrorPx});
    sb::addFieldValues(output, "iterations", {static_cast<double>(r.iterations)});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
