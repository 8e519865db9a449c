#pragma once
// vtkSbShapeFromShading: a shaded photograph in, its height map out (thesis
// 4.3.2.1; algorithms/sfs): Yang-Han (eq 4.5-4.7) or the Tsai-Shah baseline.
// Input: a one-component image, unsigned char (0..255) or float (0..1); the
// mask is the pixels above 0. Output: float heights in pixels (0 outside the
// mask) with a point array "mask" (unsigned char). Field data: "energy_first",
// "energy_last", "ms".
#include <vtkImageAlgorithm.h>

#include "algorithms/sfs/shape_from_shading.h"
#include "workbench/filters/property_table.h"

class vtkSbShapeFromShading : public vtkImageAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbShapeFromShading* New();
  vtkTypeMacro(vtkSbShapeFromShading, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  const sb::ShapeFromShadingOptions& GetOptions() const { return this->Options; }
  std::string displayName() const override { return "Shape from shading"; }

protected:
  vtkSbShapeFromShading();
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
private:
  vtkSbShapeFromShading(const vtkSbShapeFromShading&) = delete;
  void operator=(const vtkSbShapeFromShading&) = delete;
  sb::ShapeFromShadingOptions Options; // its properties are sb::shapeFromShadingSchema()'s
  sb::PropertyTable Table;
};
