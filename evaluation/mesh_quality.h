#pragma once
// Triangle quality of a mesh as a results table and a histogram chart: the
// evaluation panel of the workbench shows it for the mesh in the 3D view.
#include "algorithms/core/tri_mesh.h"
#include "evaluation/charts.h"
#include "evaluation/results_table.h"

namespace sb {

struct MeshQuality {
  ResultsTable summary;   // vertices, triangles, min/mean angle, area, defects
  ChartSpec minAngleHistogram; // bar chart, 5-degree bins over [0, 60]
};

MeshQuality meshQuality(const TriMesh& mesh, const std::string& meshName);

// Smallest interior angle of each triangle, in degrees (0 for degenerate ones).
std::vector<double> minAnglesDeg(const TriMesh& mesh);

} // namespace sb
