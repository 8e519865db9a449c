#pragma once
// Vertex adjacency helpers shared by the deformation methods.
#include <vector>

#include "algorithms/core/tri_mesh.h"

namespace sb {

// Sorted, unique neighbours of every vertex.
std::vector<std::vector<int>> vertexNeighbours(const TriMesh& mesh);

// Connected component id per vertex (isolated vertices get their own).
std::vector<int> vertexComponents(const TriMesh& mesh, int* count = nullptr);

// Vertices whose edge-path (Dijkstra) distance from any seed is at most `radius`, sorted.
std::vector<int> geodesicRegion(const TriMesh& mesh, const std::vector<int>& seeds, double radius);
// Vertices within a radius of their own of any seed: v is in the region when
// min over seeds s of (d(s, v) - radius_s) <= 0 (one Dijkstra pass from every
// seed started at -radius_s). Sorted.
std::vector<int> geodesicRegion(const TriMesh& mesh, const std::vector<int>& seeds, const std::vector<double>& radii);
// The edge-path (Dijkstra) distance of every vertex from the nearest seed, +inf beyond `radius`.
std::vector<double> geodesicDistances(const TriMesh& mesh, const std::vector<int>& seeds, double radius);

// Ordered one-ring of each vertex: the neighbours in counter-clockwise order
// around the vertex (as seen from outside). `closed[v]` is false for boundary
// or non-manifold vertices, whose ring is then the sorted neighbour list.
void orderedOneRings(const TriMesh& mesh, std::vector<std::vector<int>>& rings, std::vector<char>& closed);

} // namespace sb
