#include "workbench/filters/vtkSbReliefMesh.h"

#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>

#include "algorithms/core/error.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "workbench/filters/vtk_conversions.h"
#include "workbench/filters/pipeline_util.h"

vtkStandardNewMacro(vtkSbReliefMesh);

vtkSbReliefMesh::vtkSbReliefMesh() {
  this->Table.addSchema(sb::reliefMeshSchema(), &this->Params, [this] { this->Modified(); });
}

void vtkSbReliefMesh::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs()) os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

int vtkSbReliefMesh::FillInputPortInformation(int, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkSbReliefMesh::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkPolyData* output = vtkPolyData::GetData(out);
  try {
    vtkImageData* input = vtkImageData::GetData(in[0]);
    if (!input || input->GetNumberOfPoints() == 0) throw sb::Error(sb::ErrorCode::InvalidArgument, "relief mesh: no input image");
    cv::Mat h = sb::toMat(input);
    if (h.channels() != 1) throw sb::Error(sb::ErrorCode::InvalidArgument, "relief mesh: the height image must have one component");
    cv::Mat height;
    h.convertTo(height, CV_64F);
    cv::Mat mask(height.size(), CV_8U, cv::Scalar(255));
    if (vtkDataArray* m = input->GetPointData()->GetArray("mask")) {
      vtkNew<vtkImageData> mi;
      mi->SetDimensions(input->GetDimensions());
      mi->GetPointData()->SetScalars(m);
      cv::Mat mm = sb::toMat(mi);
      mask = mm > 0;
    }
    vtkSmartPointer<vtkPolyData> grid = sb::toPolyData(sb::reliefMesh(height, mask, this->Params.heightScale));
    const vtkIdType faces = grid->GetNumberOfPolys();
    if (this->Params.targetTriangles > 0 && this->Params.targetTriangles < faces) {
      vtkNew<vtkQuadricDecimation> dec;
      dec->SetInputData(grid);
      dec->SetTargetReduction(1.0 - static_cast<double>(this->Params.targetTriangles) / static_cast<double>(faces));
      dec->Update();
      grid = dec->GetOutput();
    }
    output->ShallowCopy(grid);
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
