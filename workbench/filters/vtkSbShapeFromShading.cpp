#include "workbench/filters/vtkSbShapeFromShading.h"

#include <vtkDataObject.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include "algorithms/core/error.h"
#include "algorithms/sfs/shape_from_shading.h"
#include "workbench/filters/pipeline_util.h"
#include "workbench/filters/vtk_conversions.h"

vtkStandardNewMacro(vtkSbShapeFromShading);

vtkSbShapeFromShading::vtkSbShapeFromShading() {
  this->Table.addSchema(sb::shapeFromShadingSchema(), &this->Options, [this] { this->Modified(); });
}

void vtkSbShapeFromShading::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->Options.method << "\n";
}

int vtkSbShapeFromShading::FillInputPortInformation(int, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkSbShapeFromShading::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) {
  vtkDataObject::SetPointDataActiveScalarInfo(out->GetInformationObject(0), VTK_FLOAT, 1);
  return 1;
}

int vtkSbShapeFromShading::RequestData(vtkInformation*, vtkInformationVector** in, vtkInformationVector* out) {
  vtkImageData* output = vtkImageData::GetData(out);
  try {
    vtkImageData* input = vtkImageData::GetData(in[0]);
    if (!input || input->GetNumberOfPoints() == 0) throw sb::Error(sb::ErrorCode::InvalidArgument, "shape from shading: no input image");
    const cv::Mat raw = sb::toMat(input);
    if (raw.channels() != 1) throw sb::Error(sb::ErrorCode::InvalidArgument, "shape from shading: the image must have one component");
    cv::Mat image;
    raw.convertTo(image, CV_64F, raw.depth() == CV_8U ? 1.0 / 255.0 : 1.0);
    const cv::Mat mask = image > 0;
    const sb::SfsResult r = sb::shapeFromShading(image, mask, this->Options, sb::filterProgress(this));
    cv::Mat h32;
    r.height.convertTo(h32, CV_32F);
    vtkSmartPointer<vtkImageData> img = sb::toImageData(h32);
    img->GetPointData()->GetScalars()->SetName("height");
    vtkSmartPointer<vtkImageData> m = sb::toImageData(mask);
    vtkDataArray* maskArray = m->GetPointData()->GetScalars();
    maskArray->SetName("mask");
    img->GetPointData()->AddArray(maskArray);
    img->SetOrigin(input->GetOrigin());
    img->SetSpacing(input->GetSpacing());
    output->ShallowCopy(img);
    sb::addFieldValues(output, "energy_first", {r.energy.front()});
    sb::addFieldValues(output, "energy_last", {r.energy.back()});
    sb::addFieldValues(output, "ms", {r.ms});
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
