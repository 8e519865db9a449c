#pragma once
// Discrete exponential map (Schmidt, Grimm and Wyvill 2006; thesis 4.3.2.2;
// ALGORITHMS.md chapter 4 item 8): 2D normal coordinates u around a seed
// vertex, so that a flat relief can be laid onto a curved region.
//
// Vertices are frozen in Dijkstra order over the mesh edges. Each carries a
// tangent frame transported from its Dijkstra parent (the minimal rotation
// taking the parent's normal to its own), so every frame is aligned with the
// seed's and the rotation R_q of the method is folded into the frame. A new
// vertex p gets the weighted average over its frozen neighbours q of
// u_q + (v . e1_q, v . e2_q), v = p - q turned into q's tangent plane (length
// kept), weights 1 / (|p - q| + eps). When |u_p|^2 / d_p^2 strays from 1 by
// more than `rescaleTolerance` (d_p the Dijkstra distance), u_p is rescaled
// to length d_p. Exact on a plane; on curved regions |u| follows the geodesic
// distance with the distortion measured in the tests.
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/param_schema.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

struct ExpMapParams {
  double radius = 0;                               // Dijkstra radius (mesh units); <= 0: the whole component
  double rescaleTolerance = 0.75;                  // | |u|^2 / d^2 - 1 | above which u is rescaled to d
  Eigen::Vector3d seedTangent = Eigen::Vector3d::Zero(); // direction of the u axis; zero: towards the seed's first neighbour
};

// A map as vtkSbExponentialMap publishes it: its seed vertex and parameters.
struct ExpMapOptions {
  int seed = 0;
  ExpMapParams map;
};
const ParamSchema<ExpMapOptions>& exponentialMapSchema();

struct ExponentialMap {
  int seed = -1;
  std::vector<int> order;        // the mapped vertices, in the order they were frozen (the seed first)
  Eigen::MatrixX2d uv;           // per mesh vertex; NaN for vertices outside the map
  std::vector<double> distance;  // Dijkstra distance per mesh vertex; +inf outside
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY(),
                  normal = Eigen::Vector3d::UnitZ(); // the seed's frame
  int rescaled = 0;              // vertices whose u was rescaled to the Dijkstra distance
  bool contains(int v) const { return v >= 0 && v < static_cast<int>(distance.size()) && distance[v] < 1e300; }
};

// `region` (optional, one flag per vertex) limits the map to painted vertices;
// the seed must be in it. Throws sb::Error for an empty mesh, a seed out of
// range or outside the region, or a seed whose normal is undefined.
ExponentialMap discreteExponentialMap(const TriMesh& mesh, int seed, const ExpMapParams& params = {},
                                      const std::vector<char>* region = nullptr);

} // namespace sb
