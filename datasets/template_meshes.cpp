#include "datasets/template_meshes.h"

#include <vtkLoopSubdivisionFilter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "workbench/filters/vtk_conversions.h"

namespace sb {

TriMesh loopSubdivide(const TriMesh& mesh) {
  if (!validateMesh(mesh).manifold()) throw Error(ErrorCode::InvalidMesh, "Loop subdivision needs a manifold mesh; clean it first");
  vtkNew<vtkLoopSubdivisionFilter> loop;
  loop->SetInputData(toPolyData(mesh));
  loop->SetNumberOfSubdivisions(1);
  loop->Update();
  return fromPolyData(loop->GetOutput());
}

TriMesh decimateTo(const TriMesh& mesh, int target) {
  if (target <= 0 || target >= mesh.faceCount()) return mesh;
  vtkNew<vtkQuadricDecimation> dec;
  dec->SetInputData(toPolyData(mesh));
  dec->SetTargetReduction(1.0 - static_cast<double>(target) / mesh.faceCount());
  dec->VolumePreservationOn();
  dec->Update();
  return cleanMesh(fromPolyData(dec->GetOutput())).mesh;
}

TriMesh templateOfSize(const TriMesh& mesh, int target) {
  if (mesh.faceCount() >= target) return decimateTo(mesh, target);
  TriMesh m = loopSubdivide(mesh);
  while (m.faceCount() < target) m = loopSubdivide(m); // large targets (the 1M-triangle scale run) need several steps
  return decimateTo(m, target);
}

} // namespace sb
