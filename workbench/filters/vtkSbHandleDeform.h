#pragma once
// vtkSbHandleDeform: the base of the handle-driven deformation filters
// (vtkSbLaplacianDeform, vtkSbMeanValueDeform, vtkSbArapDeform).
// Port 0: the template mesh. Port 1: handles, as vtkSbContourCorrespondence
// outputs them (points at the targets, point data "vertex_id").
// The solver is set up (factorised) once and re-used while the mesh, the
// handle vertices and the filter's parameters stay the same: moving only the
// targets (an interactive drag) costs one solve. Field data of the output:
// "setup_ms", "solve_ms", "region_vertices", "unknowns" (the vertices the
// solve moves), "iterations" and "last_step" (the iterative methods' steps
// run and the last step's largest move as a fraction of the bounding-box
// diagonal; -1 for a direct solve), "refactored" (1 when set up anew).
#include <vector>

#include <Eigen/Core>
#include <vtkPolyDataAlgorithm.h>

#include "algorithms/core/tri_mesh.h"
#include "algorithms/deformation/template_deformation.h"
#include "workbench/filters/property_table.h"

class vtkSbHandleDeform : public vtkPolyDataAlgorithm, public sb::PropertyProvider {
public:
  vtkTypeMacro(vtkSbHandleDeform, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Region of interest (sb::deformationRegionSchema()): geodesic radius around
  // the handles as a fraction of the bounding-box diagonal (0 = the whole
  // components holding handles); each handle frees vertices within RoiFalloff x
  // its own move (at least RoiMinRadius, at most RoiRadius). 0 = RoiRadius for all.
  sbPropertyMacro(RoiRadius, double);
  sbPropertyMacro(RoiFalloff, double);
  sbPropertyMacro(RoiMinRadius, double);
  // Every parameter at once (the template pipeline's, `sketchbench deform`'s);
  // only this filter's part of it (its properties) is read.
  void SetParams(const sb::TemplateDeformationParams& params);
  const sb::TemplateDeformationParams& GetParams() const { return this->Params; }

  void SetHandleConnection(vtkAlgorithmOutput* handles) { this->SetInputConnection(1, handles); }
  sb::PropertyTable& properties() override { return this->Table; }

  int GetSetupCount() const { return this->SetupCount; } // factorisations so far (for tests and the GUI)

protected:
  vtkSbHandleDeform();
  ~vtkSbHandleDeform() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // Implemented by each method: factor for (mesh, handles, roi), then solve.
  virtual void Setup(const sb::TriMesh& mesh, const std::vector<int>& handles, const std::vector<int>& roi) = 0;
  virtual Eigen::MatrixX3d Solve(const Eigen::MatrixX3d& targets) = 0;
  // What the last Setup and Solve did (the output's "unknowns", "iterations", "last_step").
  struct SolveStats {
    int unknowns = 0;
    int iterations = -1;   // -1: a direct solve
    double lastStep = -1;  // fraction of the bbox diagonal; -1: not iterative
  };
  virtual SolveStats Stats() const = 0;

  // The values behind the property table: the region's (deformationRegionSchema)
  // and the method's (added by each subclass), defaults TemplateDeformationParams{}.
  sb::TemplateDeformationParams Params;
  sb::PropertyTable Table;

private:
  vtkSbHandleDeform(const vtkSbHandleDeform&) = delete;
  void operator=(const vtkSbHandleDeform&) = delete;
  vtkMTimeType SetupMeshTime = 0, SetupFilterTime = 0;
  std::vector<int> SetupHandles;
  int SetupCount = 0;
  int RegionVertices = 0;
};
