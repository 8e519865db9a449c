#pragma once
// Template meshes at the sizes of thesis Table 4 (about 32K, 39K and 80K
// triangles) made from a base mesh by one Loop subdivision step
// (vtkLoopSubdivisionFilter) and quadric decimation (vtkQuadricDecimation).
#include "algorithms/core/tri_mesh.h"

namespace sb {

// One Loop step (4x triangles); needs a manifold triangle mesh.
TriMesh loopSubdivide(const TriMesh& mesh);
// Decimates to about `targetTriangles` (quadric error metric, topology kept).
TriMesh decimateTo(const TriMesh& mesh, int targetTriangles);
// `mesh` brought to about `targetTriangles`: decimated when larger; when smaller, Loop-subdivided until
// it is at least that large, then decimated.
TriMesh templateOfSize(const TriMesh& mesh, int targetTriangles);

} // namespace sb
