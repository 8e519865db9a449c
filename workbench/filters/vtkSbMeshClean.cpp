#include "workbench/filters/vtkSbMeshClean.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include "algorithms/core/error.h"
#include "workbench/filters/vtk_conversions.h"
#include "workbench/filters/pipeline_util.h"

vtkStandardNewMacro(vtkSbMeshClean);

vtkSbMeshClean::vtkSbMeshClean() {
  this->Table.addSchema(sb::cleanSchema(), &this->Params, [this] { this->Modified(); });
}

void vtkSbMeshClean::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  for (const auto& s : this->Table.specs())
    os << indent << s.name << ": " << sb::toString(this->Table.get(s.name)) << "\n";
}

namespace {
void addCount(vtkFieldData* fd, const char* name, int value) {
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
} // namespace

int vtkSbMeshClean::RequestData(vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector) {
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->Changes.clear();
  this->Remaining.clear();
  try {
    if (input->GetNumberOfPoints() > 0 && input->GetNumberOfPolys() == 0)
      throw sb::Error(sb::ErrorCode::InvalidMesh, "mesh clean: the input has " + std::to_string(input->GetNumberOfPoints()) +
                                                      " points but no faces (" + std::to_string(input->GetNumberOfLines()) +
                                                      " lines): it is not a surface mesh");
    const sb::CleanResult result = sb::cleanMesh(sb::polygonSoupFromPolyData(input), this->Params);
    const sb::MeshReport after = sb::validateMesh(result.mesh);
    output->ShallowCopy(sb::toPolyData(result.mesh));

    vtkFieldData* fd = output->GetFieldData();
    const sb::CleanReport& r = result.report;
    addCount(fd, "clean.polygons_triangulated", r.polygonsTriangulated);
    addCount(fd, "clean.non_finite_vertices_removed", r.nonFiniteVerticesRemoved);
    addCount(fd, "clean.invalid_faces_removed", r.invalidFacesRemoved);
    addCount(fd, "clean.merged_vertices", r.mergedVertices);
    addCount(fd, "clean.degenerate_faces_removed", r.degenerateFacesRemoved);
    addCount(fd, "clean.duplicate_faces_removed", r.duplicateFacesRemoved);
    addCount(fd, "clean.non_manifold_faces_removed", r.nonManifoldFacesRemoved);
    addCount(fd, "clean.non_manifold_vertices_split", r.nonManifoldVerticesSplit);
    addCount(fd, "clean.unreferenced_vertices_removed", r.unreferencedVerticesRemoved);
    addCount(fd, "validate.boundary_loops", after.boundaryLoops);
    addCount(fd, "validate.components", after.components);
    addCount(fd, "validate.non_manifold_edges", after.nonManifoldEdges);
    addCount(fd, "validate.non_manifold_vertices", after.nonManifoldVertices);
    this->Changes = r.changes();
    this->Remaining = after.problems();
    vtkNew<vtkStringArray> log;
    log->SetName("clean.changes");
    for (const auto& c : this->Changes) log->InsertNextValue(c);
    fd->AddArray(log);
  } catch (const sb::Error& e) {
    return sb::failRequest(this, e);
  }
  return 1;
}
