#pragma once
// 3D shape descriptors (thesis chapter 2; issue 4): the D2 shape distribution
// (Osada et al. 2002), the light field descriptor (Chen et al. 2003) and the
// spherical harmonics descriptor (Kazhdan, Funkhouser, Rusinkiewicz 2003).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "algorithms/core/tri_mesh.h"

namespace sb {

// D2: the histogram of distances between random point pairs on the surface
// (points area-weighted over the triangles, seeded), the distances divided by
// their mean (scale invariance), `bins` bins over [0, maxRatio], normalised
// to sum 1. Compared with the L1 distance, as Osada et al. do.
struct D2Params {
  int pairs = 200000;
  int bins = 64;
  double maxRatio = 3.0;
  std::uint64_t seed = 1;
};
// Throws sb::Error (InvalidMesh) for a mesh without area.
Eigen::VectorXd d2Descriptor(const TriMesh& mesh, const D2Params& params = {});

// Area-weighted random points on the surface (seeded). Throws sb::Error
// (InvalidMesh) for a mesh without area.
Eigen::MatrixX3d sampleSurface(const TriMesh& mesh, int count, std::uint64_t seed);

// Light field descriptor (Chen et al. 2003): silhouettes from the 20 vertices
// of a dodecahedron around the bounding sphere (10 distinct, antipodal ones
// being mirror images), each described by Zernike moments (order <= 10) and
// 10 Fourier coefficients. Two models compare by the smallest sum of the ten
// view distances (L1) over the 60 rotations of the dodecahedron, which
// permute its views. One light field per model (Chen use 10, rotated).
struct LfdParams {
  int size = 128;       // silhouette image side
  int zernikeOrder = 10;
  int fourierCoefficients = 10;
  double fourierWeight = 1.0; // relative weight of the Fourier part in a view's L1 distance
};
struct LightField {
  std::vector<Eigen::VectorXd> views; // 10 view descriptors (Zernike then Fourier)
};
LightField lightFieldDescriptor(const TriMesh& mesh, const LfdParams& params = {});
double lightFieldDistance(const LightField& a, const LightField& b);
// The 10 view directions (unit, one of each antipodal pair) and, per rotation
// of the dodecahedron's group (60), the view each view is carried to.
const std::vector<Eigen::Vector3d>& lightFieldDirections();
const std::vector<std::vector<int>>& lightFieldRotations();

// Spherical harmonics descriptor (Kazhdan et al. 2003): the surface rasterised
// into a grid x grid x grid voxel grid (centred on the surface's centroid,
// the mean distance from it scaled to grid/4 voxels) and Gaussian-blurred
// (sigma sqrt(2) voxels: on the PSB subset NN 0.66 against 0.64 at sigma 1);
// on each of `radii` concentric spheres, the energy sqrt(sum_m |a_lm|^2) of
// every frequency l <= bandwidth: rotation invariant. Compared with L2.
struct ShdParams {
  int grid = 64;
  int radii = 32;
  int bandwidth = 16;  // frequencies 0..bandwidth
  int angularSamples = 32; // theta x phi samples per sphere: angularSamples x 2 angularSamples
  int surfaceSamples = 60000;
  int blurPasses = 2;      // passes of the sigma = 1 voxel Gaussian (n passes: sigma sqrt(n))
  std::uint64_t seed = 1;
};
Eigen::VectorXd sphericalHarmonicsDescriptor(const TriMesh& mesh, const ShdParams& params = {});

} // namespace sb
