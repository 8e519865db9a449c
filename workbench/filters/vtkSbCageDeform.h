#pragma once
// vtkSbCageDeform: a mesh carried by its cage (3D mean value coordinates of
// a closed triangle cage, Ju et al. 2005; algorithms/deformation/cage_deformation).
// Input 0: the mesh. Input 1: the cage at rest. Input 2: the same cage
// deformed (same vertices, same order). Output: the mesh deformed. The
// coordinates are computed once and kept while inputs 0 and 1 are unchanged,
// so dragging the cage (input 2) only costs a matrix product. Field data:
// "encode_ms", "deform_ms", "encoded" (1 when the coordinates were recomputed).
#include <memory>

#include <vtkPolyDataAlgorithm.h>

#include "workbench/filters/property_table.h"

namespace sb {
class CageDeformer;
}

class vtkSbCageDeform : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  static vtkSbCageDeform* New();
  vtkTypeMacro(vtkSbCageDeform, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  sb::PropertyTable& properties() override { return this->Table; }
  std::string displayName() const override { return "Cage deformation (3D MVC)"; }
  int GetEncodeCount() const { return this->EncodeCount; }

protected:
  vtkSbCageDeform();
  ~vtkSbCageDeform() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkSbCageDeform(const vtkSbCageDeform&) = delete;
  void operator=(const vtkSbCageDeform&) = delete;
  std::unique_ptr<sb::CageDeformer> Deformer;
  vtkMTimeType EncodedMeshTime = 0, EncodedCageTime = 0;
  int EncodeCount = 0;
  sb::PropertyTable Table; // no parameters: the cages say everything
};
