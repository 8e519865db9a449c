#pragma once
// vtkSbSuggestiveContours: suggestive contours of the input mesh in a camera
// (DeCarlo et al. 2003 with Rusinkiewicz 2004 curvatures; algorithms/contours).
// Output: polylines (3D) with field data "curves". The curvatures are cached
// while the input mesh is unchanged, so turning the view is cheap.
#include <memory>

#include <vtkPolyDataAlgorithm.h>

#include "algorithms/core/camera.h"
#include "workbench/filters/property_table.h"

namespace sb {
struct Curvatures;
}

class vtkSbSuggestiveContours : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbSuggestiveContours* New();
  vtkTypeMacro(vtkSbSuggestiveContours, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetCamera(const sb::Camera& camera);
  vtkSetClampMacro(Azimuth, double, -360.0, 360.0);
  vtkGetMacro(Azimuth, double);
  vtkSetClampMacro(Elevation, double, -90.0, 90.0);
  vtkGetMacro(Elevation, double);
  vtkSetClampMacro(Threshold, double, 0.0, 10.0);
  vtkGetMacro(Threshold, double);
  vtkSetClampMacro(FeatureSize, double, 1e-4, 1.0); // fraction of the bounding-box diagonal
  vtkGetMacro(FeatureSize, double);

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Suggestive contours"; }

protected:
  vtkSbSuggestiveContours();
  ~vtkSbSuggestiveContours() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Azimuth = 0, Elevation = 0, Threshold = 0.05, FeatureSize = 0.1;

private:
  vtkSbSuggestiveContours(const vtkSbSuggestiveContours&) = delete;
  void operator=(const vtkSbSuggestiveContours&) = delete;
  std::unique_ptr<sb::Camera> Camera;
  std::unique_ptr<sb::Curvatures> Cached;
  vtkMTimeType CachedTime = 0;
  sb::PropertyTable Table;
};
