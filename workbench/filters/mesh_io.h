#pragma once
// Mesh I/O, in one place (ARCHITECTURE.md, workbench/filters).
// Reads OBJ, PLY (ascii and binary), STL (ascii and binary), OFF and VTP;
// writes OBJ, PLY, STL, OFF, VTP and glTF. The text/binary formats are parsed
// by the project's own readers, which check every count against the file
// size, every index against the vertex count and every number for finiteness
// before anything is allocated; VTP goes through vtkXMLPolyDataReader with
// its errors captured, then through the same checks. Any problem becomes an
// sb::Error naming the file and the problem.
#include <string>
#include <vector>

#include "algorithms/core/mesh_validation.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct MeshReadInfo {
  std::string format;          // "obj", "ply", ...
  int polygonsTriangulated = 0; // faces with > 3 corners split at load time
  std::uintmax_t bytes = 0;
};

// The raw polygons of a file (indices checked to be in range, numbers finite).
PolygonSoup readPolygonSoup(const std::string& path, MeshReadInfo* info = nullptr);
// readPolygonSoup + triangulation; the result satisfies the TriMesh invariants
// (indices in range, finite coordinates) but may still have defects that
// validateMesh() reports and cleanMesh() repairs.
TriMesh readMesh(const std::string& path, MeshReadInfo* info = nullptr);

// Writes by extension (obj, ply, stl, off, vtp, gltf/glb is not supported:
// gltf only). Atomic: the file appears complete or not at all.
void writeMesh(const TriMesh& mesh, const std::string& path);

std::vector<std::string> readableMeshExtensions();
std::vector<std::string> writableMeshExtensions();

} // namespace sb
