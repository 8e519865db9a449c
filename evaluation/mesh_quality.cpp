#include "evaluation/mesh_quality.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Geometry>

#include "algorithms/core/mesh_validation.h"

namespace sb {

std::vector<double> minAnglesDeg(const TriMesh& mesh) {
  std::vector<double> out(static_cast<std::size_t>(mesh.faceCount()));
  for (int f = 0; f < mesh.faceCount(); ++f) {
    double best = 180.0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = mesh.V.row(mesh.F(f, k)), b = mesh.V.row(mesh.F(f, (k + 1) % 3)),
                            c = mesh.V.row(mesh.F(f, (k + 2) % 3));
      const Eigen::Vector3d u = b - a, v = c - a;
      const double nu = u.norm(), nv = v.norm();
      if (nu == 0 || nv == 0) {
        best = 0;
        break;
      }
      best = std::min(best, std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI);
    }
    out[static_cast<std::size_t>(f)] = best;
  }
  return out;
}

MeshQuality meshQuality(const TriMesh& mesh, const std::string& meshName) {
  MeshQuality q;
  const std::vector<double> angles = minAnglesDeg(mesh);
  const MeshReport rep = validateMesh(mesh);
  ResultsTable& t = q.summary;
  t.name = "quality";
  t.title = "Mesh quality: " + meshName;
  t.source = "sketchbench info";
  t.addColumn("measure").addColumn("value").addColumn("unit");
  auto row = [&](const std::string& m, Cell v, const std::string& u) { t.addRow({{"measure", m}, {"value", v}, {"unit", u}}); };
  row("vertices", static_cast<long long>(rep.vertices), "");
  row("triangles", static_cast<long long>(rep.faces), "");
  row("surface area", surfaceArea(mesh), "units^2");
  if (!angles.empty()) {
    row("min angle (smallest)", *std::min_element(angles.begin(), angles.end()), "deg");
    row("min angle (mean)", std::accumulate(angles.begin(), angles.end(), 0.0) / angles.size(), "deg");
  }
  row("boundary loops", static_cast<long long>(rep.boundaryLoops), "");
  row("components", static_cast<long long>(rep.components), "");
  row("non-manifold edges", static_cast<long long>(rep.nonManifoldEdges), "");
  row("degenerate faces", static_cast<long long>(rep.degenerateFaces), "");

  ChartSpec& c = q.minAngleHistogram;
  c.type = ChartType::Bar;
  c.title = "Smallest triangle angle: " + meshName;
  c.xLabel = "min angle (deg)";
  c.yLabel = "triangles (%)";
  ChartSeries s;
  s.name = "triangles";
  const int bins = 12;
  std::vector<double> counts(bins, 0.0);
  for (double a : angles) counts[std::min(bins - 1, static_cast<int>(a / 5.0))] += 1;
  for (int b = 0; b < bins; ++b) {
    s.x.push_back(b);
    s.y.push_back(angles.empty() ? 0.0 : 100.0 * counts[b] / angles.size());
    c.categories.push_back(std::to_string(5 * b));
  }
  c.series.push_back(s);
  return q;
}

} // namespace sb
