#pragma once
// vtkSbSuggestiveContours: suggestive contours of the input mesh in a camera
// (DeCarlo et al. 2003 with Rusinkiewicz 2004 curvatures; algorithms/contours).
// Output: polylines (3D) with field data "curves". The curvatures are cached
// while the input mesh is unchanged, so turning the view is cheap.
#include <memory>

#include <vtkPolyDataAlgorithm.h>

#include "algorithms/contours/suggestive_contours.h"
#include "algorithms/core/camera.h"
#include "workbench/filters/property_table.h"

class vtkSbSuggestiveContours : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbSuggestiveContours* New();
  vtkTypeMacro(vtkSbSuggestiveContours, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetCamera(const sb::Camera& camera);
  // sb::viewSpecSchema() and sb::suggestiveContourSchema() (FeatureSize: fraction of the bounding-box diagonal).
  sbPropertyMacro(Azimuth, double);
  sbPropertyMacro(Elevation, double);
  sbPropertyMacro(Threshold, double);
  sbPropertyMacro(FeatureSize, double);

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Suggestive contours"; }

protected:
  vtkSbSuggestiveContours();
  ~vtkSbSuggestiveContours() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  sb::ViewSpec View;
  sb::SuggestiveContourParams Params;

private:
  vtkSbSuggestiveContours(const vtkSbSuggestiveContours&) = delete;
  void operator=(const vtkSbSuggestiveContours&) = delete;
  std::unique_ptr<sb::Camera> Camera;
  std::unique_ptr<sb::Curvatures> Cached;
  vtkMTimeType CachedTime = 0;
  sb::PropertyTable Table;
};
