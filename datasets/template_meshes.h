#pragma once
// Template meshes at the sizes of thesis Table 4 (about 32K, 39K and 80K
// triangles) made from a base mesh by one Loop subdivision step
// (vtkLoopSubdivisionFilter) and quadric decimation (vtkQuadricDecimation).
#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/camera.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/skeleton/skeleton.h"

namespace sb {

// One Loop step (4x triangles); needs a manifold triangle mesh.
TriMesh loopSubdivide(const TriMesh& mesh);
// Decimates to about `targetTriangles` (quadric error metric, topology kept).
TriMesh decimateTo(const TriMesh& mesh, int targetTriangles);
// `mesh` brought to about `targetTriangles`: decimated when larger; when smaller, Loop-subdivided until
// it is at least that large, then decimated.
TriMesh templateOfSize(const TriMesh& mesh, int targetTriangles);

// A template by its spec: "cgal:NAME" (an embedded CGAL demo mesh),
// "makehuman:VARIANT[@TRIANGLES]" (a generated MakeHuman template, its rig
// returned through `rig` when asked) or a mesh file path.
TriMesh loadTemplateMesh(const std::string& spec, std::optional<Rig>* rig = nullptr);
// The mesh path of a spec: cgal:NAME resolved, anything else unchanged.
std::string templateMeshPath(const std::string& spec);
// The upright frame a spec's views are taken in: a MakeHuman template's own
// (y up, facing +z), a mesh file's from model_collection.h's frames.
ModelFrame templateModelFrame(const std::string& spec);

// The sessions shipped with the project (datasets/sessions/*.json), sorted.
std::vector<std::string> shippedSessionFiles();

} // namespace sb
