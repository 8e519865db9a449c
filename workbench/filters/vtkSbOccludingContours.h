#pragma once
// vtkSbOccludingContours: occluding contours of the input mesh in a camera
// (thesis 3.3.3, eq 3.6; algorithms/contours). Output 0: the contour
// polylines (3D). Output 1: the input mesh with point data "ndotv" and
// "contour_band" (1 where |n.v| <= BandThreshold), for display.
#include <memory>

#include <vtkPolyDataAlgorithm.h>

#include "algorithms/contours/occluding_contours.h"
#include "algorithms/core/camera.h"
#include "workbench/filters/property_table.h"

class vtkSbOccludingContours : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbOccludingContours* New();
  vtkTypeMacro(vtkSbOccludingContours, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // The view: an explicit camera, or the view spec (azimuth, elevation) around the mesh.
  void SetCamera(const sb::Camera& camera);
  void ClearCamera();
  // sb::viewSpecSchema() and sb::occludingContourSchema().
  sbPropertyMacro(Azimuth, double);
  sbPropertyMacro(Elevation, double);
  sbPropertyMacro(BandThreshold, double);

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Occluding contours"; }

protected:
  vtkSbOccludingContours();
  ~vtkSbOccludingContours() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  sb::ViewSpec View;
  sb::OccludingContourParams Params;

private:
  vtkSbOccludingContours(const vtkSbOccludingContours&) = delete;
  void operator=(const vtkSbOccludingContours&) = delete;
  std::unique_ptr<sb::Camera> Camera;
  sb::PropertyTable Table;
};
