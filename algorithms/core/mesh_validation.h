#pragma once
// Mesh validation and cleaning. Every reader's output and every user mesh
// passes through here before an algorithm trusts it. validateMesh() only
// looks; cleanMesh() repairs and says exactly what it changed.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/param_schema.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

// Raw polygons as files store them (any size, possibly bad indices).
struct PolygonSoup {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<int>> polygons;
};

struct MeshReport {
  int vertices = 0;
  int faces = 0;
  int nonFiniteVertices = 0;   // NaN or inf coordinates
  int outOfRangeFaces = 0;     // faces with an index < 0 or >= vertices
  int degenerateFaces = 0;     // repeated index or (numerically) zero area
  int duplicateFaces = 0;      // same vertex set as an earlier face (extra copies counted)
  int nonManifoldEdges = 0;    // edges shared by more than two faces
  int nonManifoldVertices = 0; // vertices whose faces form more than one fan
  int boundaryEdges = 0;       // edges of exactly one face
  int boundaryLoops = 0;       // connected chains of boundary edges
  int components = 0;          // connected components of faces
  int isolatedVertices = 0;    // vertices used by no face

  bool manifold() const { return nonManifoldEdges == 0 && nonManifoldVertices == 0; }
  bool closed() const { return boundaryEdges == 0; }
  // No defect that cleanMesh() repairs (open boundaries and several components are allowed).
  bool clean() const {
    return nonFiniteVertices == 0 && outOfRangeFaces == 0 && degenerateFaces == 0 && duplicateFaces == 0 &&
           manifold() && isolatedVertices == 0;
  }
  // One sentence per defect found, e.g. "12 non-manifold edges".
  std::vector<std::string> problems() const;
};

MeshReport validateMesh(const TriMesh& mesh);

struct CleanParams {
  // Vertices closer than this fraction of the bounding-box diagonal merge;
  // 0 merges exact duplicates only.
  double mergeTolerance = 0.0;
  // Triangles whose area is below this fraction of diagonal^2 count as degenerate.
  double degenerateAreaTolerance = 1e-14;
  bool removeNonManifoldFaces = true;   // keep the first two faces of an edge shared by more
  bool splitNonManifoldVertices = true; // one vertex copy per extra fan (as CGAL's repair does)
  bool removeUnreferencedVertices = true;
};

// The parameters of mesh cleaning as the filter, the CLI and the docs publish them.
const ParamSchema<CleanParams>& cleanSchema();

struct CleanReport {
  int polygonsTriangulated = 0;  // faces with more than 3 corners that were split
  int trianglesFromPolygons = 0; // triangles those faces became
  int nonFiniteVerticesRemoved = 0;
  int invalidFacesRemoved = 0;   // out-of-range indices or fewer than 3 corners
  int mergedVertices = 0;
  int degenerateFacesRemoved = 0;
  int duplicateFacesRemoved = 0;
  int nonManifoldFacesRemoved = 0;
  int nonManifoldVerticesSplit = 0;
  int unreferencedVerticesRemoved = 0;

  bool changed() const;
  std::vector<std::string> changes() const; // one sentence per change, empty when nothing changed
};

struct CleanResult {
  TriMesh mesh;
  CleanReport report;
};

CleanResult cleanMesh(const PolygonSoup& soup, const CleanParams& params = {});
// Keeps normals and named fields (a merged vertex keeps its first copy's values).
CleanResult cleanMesh(const TriMesh& mesh, const CleanParams& params = {});

// Splits one planar-ish polygon into triangles by ear clipping in its best-fit
// plane (Newell normal); returns index triples into `polygon`. Falls back to a
// fan when the polygon is self-intersecting.
std::vector<Eigen::Vector3i> triangulatePolygon(const std::vector<Eigen::Vector3d>& polygon);

// Triangulates every polygon of a soup without any other change. Throws
// sb::Error (InvalidMesh) on out-of-range indices or non-finite points.
TriMesh triangulate(const PolygonSoup& soup, int* polygonsSplit = nullptr);

} // namespace sb
