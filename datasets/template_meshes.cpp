#include "datasets/template_meshes.h"

#include <vtkLoopSubdivisionFilter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>

#include <algorithm>
#include <filesystem>

#include "algorithms/core/error.h"
#include "datasets/dataset_paths.h"
#include "datasets/makehuman.h"
#include "datasets/model_collection.h"
#include "workbench/filters/mesh_io.h"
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

std::string templateMeshPath(const std::string& spec) {
  return spec.rfind("cgal:", 0) == 0 ? cgalMesh(spec.substr(5)) : spec;
}

ModelFrame templateModelFrame(const std::string& spec) {
  return spec.rfind("makehuman:", 0) == 0 ? ModelFrame{} : modelFrameOfFile(templateMeshPath(spec));
}

TriMesh loadTemplateMesh(const std::string& spec, std::optional<Rig>* rig) {
  if (spec.rfind("makehuman:", 0) == 0) {
    HumanTemplate h = makeHumanTemplate(loadMakeHuman(resolveDataset("makehuman").path), spec.substr(10));
    if (rig) *rig = Rig{h.bones, h.weights};
    return std::move(h.mesh);
  }
  return readMesh(templateMeshPath(spec));
}

std::vector<std::string> shippedSessionFiles() {
  std::vector<std::string> out;
  const std::filesystem::path dir = std::filesystem::path(SB_SOURCE_DIR) / "datasets" / "sessions";
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

} // namespace sb
