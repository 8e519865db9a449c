#pragma once
// Detail transfer (thesis 4.3.2.2, Fig. 48-50; ALGORITHMS.md chapter 4 item 8):
// a relief (the height field of shape from shading, as a mesh facing +z) is
// laid onto a painted region of a target mesh through the discrete
// exponential map around a seed, after the region is refined to about the
// relief's resolution, and the region's vertices move along their normals by
// the relief's height sampled at their map coordinates.
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/param_schema.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

// Midpoint (red-green) refinement of the faces flagged in `faces` until none of
// their edges is longer than `edgeLength`: every pass splits the long edges at
// their midpoints and re-triangulates each face by the number of its split
// edges (1: two triangles, 2: three, 3: four), unflagged neighbours included so
// the mesh stays conforming. Original vertices keep their indices and places
// (the surface is unchanged; new vertices lie on it), children inherit their
// face's flag. Stops after `maxPasses` or before exceeding `maxVertices` (then
// throws sb::Error naming the sizes). Returns the passes made; `parents`, when
// given, receives the two end vertices of the edge each new vertex split, in order.
int refineFaces(TriMesh& mesh, std::vector<char>& faces, double edgeLength, int maxPasses = 10, int maxVertices = 4000000,
                std::vector<std::pair<int, int>>* parents = nullptr);

// Heights of a relief mesh seen from +z: h(x, y) = z of its first surface hit
// from above, minus the level of its rim (the median z of its border
// vertices; its lowest vertex when it has no border), so grooves below the
// rim engrave; none outside the relief.
class ReliefSampler {
public:
  explicit ReliefSampler(const TriMesh& relief); // throws sb::Error for an empty or edge-on relief
  ~ReliefSampler();
  ReliefSampler(const ReliefSampler&) = delete;
  ReliefSampler& operator=(const ReliefSampler&) = delete;
  bool sample(double x, double y, double& height) const;
  const BoundingBox& bounds() const { return box_; }
  double spacing() const { return spacing_; } // mean edge length in the xy plane
private:
  struct Impl;
  Impl* impl_ = nullptr;
  BoundingBox box_;
  double spacing_ = 0;
};

struct DetailParams {
  int seed = 0;              // target vertex at the centre of the relief
  double radius = 1;         // geodesic radius of the disk (the exponential map's |u|), target units; > 0
  std::vector<char> painted; // optional per-vertex painted region (the map stays inside it)
  double scale = 1.0;        // height multiplier (1: the relief's own proportions)
  Eigen::Vector3d tangent = Eigen::Vector3d::Zero(); // direction of the relief's x axis at the seed; zero: towards the seed's first neighbour
  double rotationDeg = 0;    // further turn of the relief about the seed normal
  bool tile = false;         // repeat the relief (Fig. 49) instead of one copy over the disk
  double tileSize = 0;       // target units per relief width when tiling; 0: the radius
  double feather = 0.1;      // share of the radius over which the displacement fades out at the rim
  int normalSmoothing = 50;  // rounds of one-ring averaging of the normals the region is displaced along (0: the raw vertex normals;
                             // a concave crease under the relief folds faces over along it otherwise)
  double edgeLength = 0;     // refinement target; 0: one relief sample spacing on the target; < 0: no refinement
  int maxVertices = 4000000;
};

// The published parameters (seed, radius, scale, rotation, tiling, feather,
// refinement): vtkSbDetailTransfer's properties, `sketchbench detail`'s options.
const ParamSchema<DetailParams>& detailTransferSchema();

// The radius of a painted region about its centre: the farthest painted
// vertex from `seed` along the mesh (edge-path distance), what a painted
// region's transfer takes as DetailParams::radius. Throws sb::Error for a bad
// seed, a mask of the wrong size or a region that reaches nothing.
double paintedRegionRadius(const TriMesh& mesh, int seed, const std::vector<char>& painted);

struct DetailResult {
  TriMesh mesh;
  int refinePasses = 0, addedVertices = 0, displaced = 0, rescaled = 0;
  double maxDisplacement = 0;
  double msRefine = 0, msMap = 0, msDisplace = 0;
};

// Throws sb::Error for a bad seed or radius, an empty relief, or a refinement past maxVertices.
DetailResult transferDetail(const TriMesh& target, const TriMesh& relief, const DetailParams& params);

} // namespace sb
