#include "workbench/filters/vtkSbShapeFromShading.h"

#include <type_traits>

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
  const auto setter = [this](auto* field) {
    return [this, field](auto v) {
      *field = static_cast<std::remove_pointer_t<decltype(field)>>(v);
      this->Modified();
    };
  };
  const auto getter = [](auto* field) { return [field] { return *field; }; };
  this->Table
      .addEnum("Method", "Method", {"yang-han", "tsai-shah"}, "yang-han", "Yang-Han hybrid-reflectance descent or the Tsai-Shah linear baseline",
               getter(&this->Method), setter(&this->Method))
      .addDouble("Mu", "Step mu", 1e-6, 10, 0.02, "", "Yang-Han step (thesis 0.02; 0.5 distorts, Fig. 56)", getter(&this->Mu), setter(&this->Mu))
      .addInt("Iterations", "Iterations (Yang-Han)", 0, 100000, 10, "", "thesis: 10",
              [this] { return static_cast<long long>(this->Iterations); }, setter(&this->Iterations))
      .addInt("TsaiShahIterations", "Iterations (Tsai-Shah)", 0, 100000, 2, "", "usually 1-2",
              [this] { return static_cast<long long>(this->TsaiShahIterations); }, setter(&this->TsaiShahIterations))
      .addDouble("Omega", "Specular share w", 0, 1, 0, "", "eq 4.6", getter(&this->Omega), setter(&this->Omega))
      .addDouble("Exponent", "Specular exponent K", 1, 1000, 20, "", "eq 4.6", getter(&this->Exponent), setter(&this->Exponent))
      .addDouble("LightX", "Light x", -1e3, 1e3, 0, "", "along the columns", getter(&this->Light[0]), setter(&this->Light[0]))
      .addDouble("LightY", "Light y", -1e3, 1e3, 0, "", "down the rows", getter(&this->Light[1]), setter(&this->Light[1]))
      .addDouble("LightZ", "Light z", 1e-6, 1e3, 1, "", "towards the viewer (> 0)", getter(&this->Light[2]), setter(&this->Light[2]));
}

void vtkSbShapeFromShading::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->Method << "\n";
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
    const sb::Reflectance R = sb::Reflectance::fromLight(Eigen::Vector3d(this->Light[0], this->Light[1], this->Light[2]), this->Omega, this->Exponent);
    sb::SfsResult r;
    if (this->Method == "tsai-shah") {
      sb::TsaiShahParams p;
      p.iterations = this->TsaiShahIterations;
      r = sb::tsaiShah(image, mask, R, p);
    } else {
      sb::SfsParams p;
      p.mu = this->Mu;
      p.iterations = this->Iterations;
      r = sb::yangHan(image, mask, R, p);
    }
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
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
