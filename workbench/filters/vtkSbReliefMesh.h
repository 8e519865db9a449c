#pragma once
// vtkSbReliefMesh: a height image in (vtkSbShapeFromShading's output), the
// relief mesh out (thesis 4.3.2.2; algorithms/sfs reliefMesh): one vertex per
// mask pixel (the point array "mask" when present, else every pixel) at
// (column, -row, HeightScale height), facing +z; decimated to about
// TargetTriangles by vtkQuadricDecimation when that is set (0: the full grid).
#include <vtkPolyDataAlgorithm.h>

#include "algorithms/sfs/shape_from_shading.h"
#include "workbench/filters/property_table.h"

class vtkSbReliefMesh : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbReliefMesh* New();
  vtkTypeMacro(vtkSbReliefMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Relief mesh"; }

protected:
  vtkSbReliefMesh();
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
private:
  vtkSbReliefMesh(const vtkSbReliefMesh&) = delete;
  void operator=(const vtkSbReliefMesh&) = delete;
  sb::ReliefMeshParams Params; // behind the property table (sb::reliefMeshSchema())
  sb::PropertyTable Table;
};
