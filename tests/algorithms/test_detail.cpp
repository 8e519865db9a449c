// Detail transfer (thesis 4.3.2.2): the discrete exponential map on a plane
// (exact) and a sphere (measured distortion), the midpoint refinement, and the
// relief laid onto a plane where the displaced heights are known.
#include <cmath>
#include <map>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/core/tri_mesh.h"
#include "algorithms/detail/detail_transfer.h"
#include "algorithms/detail/exponential_map.h"
#include "algorithms/primitives/primitives.h"
#include "algorithms/sfs/shape_from_shading.h"

using namespace sb;

namespace {

// An n x n planar grid of unit spacing in z = 0 (the relief mesh of a flat height map), jittered in the plane.
TriMesh planeGrid(int n, double jitter, unsigned seed = 1) {
  cv::Mat z(n, n, CV_64F, cv::Scalar(0)), m(n, n, CV_8U, cv::Scalar(255));
  TriMesh g = reliefMesh(z, m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int v = 0; v < g.vertexCount(); ++v) {
    g.V(v, 0) += u(rng);
    g.V(v, 1) += u(rng);
  }
  return g;
}

int nearestVertex(const TriMesh& m, const Eigen::Vector3d& p) {
  int best = 0;
  (m.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return best;
}

// Edges used by exactly one face, and edges used by more than two (none in a conforming manifold mesh).
void edgeUse(const TriMesh& m, int& boundary, int& over) {
  std::map<std::pair<int, int>, int> use;
  for (int f = 0; f < m.faceCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      ++use[{std::min(a, b), std::max(a, b)}];
    }
  boundary = over = 0;
  for (const auto& [e, c] : use) boundary += c == 1, over += c > 2;
}

} // namespace

TEST(ExponentialMap, IsExactOnAnIrregularTiltedPlane) {
  TriMesh g = planeGrid(21, 0.3);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 0.5).normalized()).toRotationMatrix();
  const Eigen::MatrixX3d flat = g.V;
  g.V = (flat * rot.transpose()).eval();
  const int seed = nearestVertex(g, rot * Eigen::Vector3d(10, -10, 0));
  ExpMapParams p;
  p.seedTangent = rot * Eigen::Vector3d::UnitX();
  const ExponentialMap m = discreteExponentialMap(g, seed, p);
  ASSERT_EQ(static_cast<int>(m.order.size()), g.vertexCount());
  EXPECT_EQ(m.order.front(), seed);
  for (int v = 0; v < g.vertexCount(); ++v) {
    const Eigen::Vector2d want = (flat.row(v) - flat.row(seed)).leftCols<2>().transpose();
    EXPECT_NEAR((m.uv.row(v).transpose() - want).norm(), 0.0, 1e-9) << v;
  }
  EXPECT_EQ(m.rescaled, 0);
  // A radius limits the map to the Dijkstra disk.
  p.radius = 3.0;
  const ExponentialMap disk = discreteExponentialMap(g, seed, p);
  for (int v = 0; v < g.vertexCount(); ++v) {
    EXPECT_EQ(disk.contains(v), disk.distance[v] <= 3.0);
    if (!disk.contains(v)) {
      EXPECT_TRUE(std::isnan(disk.uv(v, 0)));
    }
  }
  EXPECT_LT(disk.order.size(), 60u);
}

// On a unit sphere the exponential map keeps geodesic distances (|u| = the
// great-circle angle) and turns directions by the parallel transport along the
// radial geodesics. Measured on a 96 x 192 UV sphere within 1 rad of an
// equatorial seed: median |u| error 0.25 %, 95th percentile 1.5 % - the
// averaging of neighbour estimates and the Dijkstra order, not a defect; the
// bounds are 1 % and 4 %.
TEST(ExponentialMap, FollowsGeodesicDistanceOnASphere) {
  const TriMesh s = ellipsoidMesh(Eigen::Vector3d(1, 1, 1), 96, 192);
  const int seed = nearestVertex(s, Eigen::Vector3d(1, 0, 0));
  const ExponentialMap m = discreteExponentialMap(s, seed, {1.3});
  const Eigen::Vector3d ns = s.V.row(seed).normalized();
  std::vector<double> rel;
  for (int v : m.order) {
    const Eigen::Vector3d n = s.V.row(v).normalized();
    const double geo = std::acos(std::clamp(n.dot(ns), -1.0, 1.0));
    if (geo < 0.1 || geo > 1.0) continue;
    rel.push_back(std::abs(m.uv.row(v).norm() - geo) / geo);
  }
  ASSERT_GT(rel.size(), 1000u);
  std::sort(rel.begin(), rel.end());
  const double median = rel[rel.size() / 2], p95 = rel[rel.size() * 95 / 100];
  RecordProperty("median_rel_error", std::to_string(median));
  RecordProperty("p95_rel_error", std::to_string(p95));
  EXPECT_LT(median, 0.01);
  EXPECT_LT(p95, 0.04);
}

TEST(ExponentialMap, RefusesBadSeedsAndRegions) {
  const TriMesh g = planeGrid(5, 0.0);
  EXPECT_THROW(discreteExponentialMap(g, -1), Error);
  EXPECT_THROW(discreteExponentialMap(g, 25), Error);
  std::vector<char> region(25, 0);
  EXPECT_THROW(discreteExponentialMap(g, 3, {}, &region), Error); // the seed is not painted
  region[3] = region[4] = region[8] = 1;
  const ExponentialMap m = discreteExponentialMap(g, 3, {}, &region);
  EXPECT_EQ(m.order.size(), 3u); // the map stays on the painted vertices
  EXPECT_THROW(discreteExponentialMap(TriMesh{}, 0), Error);
}

TEST(Refine, SplitsFlaggedFacesUntilShortAndStaysConforming) {
  TriMesh sq; // the unit square as two triangles; only the first is flagged
  sq.V.resize(4, 3);
  sq.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  sq.F.resize(2, 3);
  sq.F << 0, 1, 2, 0, 2, 3;
  std::vector<char> flags = {1, 0};
  std::vector<std::pair<int, int>> parents;
  const int passes = refineFaces(sq, flags, 0.3, 10, 100000, &parents);
  EXPECT_GT(passes, 2);
  EXPECT_EQ(static_cast<int>(parents.size()), sq.vertexCount() - 4);
  EXPECT_EQ(sq.V.topRows(4), (Eigen::MatrixX3d(4, 3) << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0).finished()); // originals in place
  EXPECT_NEAR(surfaceArea(sq), 1.0, 1e-12);
  int boundary = 0, over = 0;
  edgeUse(sq, boundary, over);
  EXPECT_EQ(over, 0);
  double perimeter = 0; // no T-junction: the boundary edges add up to the square's perimeter, inner edges are shared twice
  std::map<std::pair<int, int>, int> use;
  for (int f = 0; f < sq.faceCount(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = sq.F(f, k), b = sq.F(f, (k + 1) % 3);
      ++use[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [e, c] : use)
    if (c == 1) perimeter += (sq.V.row(e.first) - sq.V.row(e.second)).norm();
  EXPECT_NEAR(perimeter, 4.0, 1e-12);
  const Eigen::MatrixX3d n = faceNormals(sq);
  for (int f = 0; f < sq.faceCount(); ++f) {
    EXPECT_GT(n(f, 2), 0.999); // orientation kept
    if (!flags[f]) continue;
    for (int k = 0; k < 3; ++k) EXPECT_LE((sq.V.row(sq.F(f, k)) - sq.V.row(sq.F(f, (k + 1) % 3))).norm(), 0.3 + 1e-12);
  }
  TriMesh big = sq;
  std::vector<char> all(big.faceCount(), 1);
  EXPECT_THROW(refineFaces(big, all, 1e-4, 10, 5000), Error); // past the vertex budget: refused, named
}

// A hemisphere relief of radius 10 px (a 32 px height map) laid onto a flat
// grid with a geodesic radius of 5 units: the disk maps onto the relief's
// inscribed circle (15.5 px -> 5 units, s = 3.1 px per unit), so the seed
// rises by 10 / 3.1 units and a vertex at planar offset (dx, dy) by the
// hemisphere's height at (dx, dy) s, divided by s.
TEST(DetailTransfer, LaysAKnownReliefOntoAPlane) {
  cv::Mat hz, hm;
  sphereHeight(32, 10, hz, hm);
  hm.setTo(255); // the whole square, height 0 outside the dome
  const TriMesh relief = reliefMesh(hz, hm);
  const TriMesh target = planeGrid(21, 0.0);
  const int seed = nearestVertex(target, Eigen::Vector3d(10, -10, 0));
  DetailParams p;
  p.seed = seed;
  p.radius = 5.0;
  p.feather = 0;
  p.edgeLength = -1; // no refinement: compare at the grid's own vertices
  const DetailResult r = transferDetail(target, relief, p);
  const double s = 15.5 / 5.0;
  EXPECT_EQ(r.addedVertices, 0);
  EXPECT_NEAR(r.mesh.V(seed, 2), std::sqrt(100.0 - 0.5) / s, 0.05); // the relief's top is 0.5 px off its centre sample
  int checked = 0;
  for (int v = 0; v < target.vertexCount(); ++v) {
    const double dx = target.V(v, 0) - 10, dy = target.V(v, 1) + 10, d = std::hypot(dx, dy);
    if (d > 4.5) continue;
    // The relief is sampled between its grid nodes: the dome's height within a pixel's interpolation.
    const double rx = dx * s, ry = dy * s, inside = 100.0 - rx * rx - ry * ry;
    const double want = inside > 0 ? std::sqrt(inside) / s : 0.0;
    EXPECT_NEAR(r.mesh.V(v, 2), want, 0.35) << dx << "," << dy;
    EXPECT_NEAR(r.mesh.V(v, 0), target.V(v, 0), 1e-12); // along the normal (+z) only
    ++checked;
  }
  EXPECT_GT(checked, 50);
  // Refinement to the relief's resolution adds vertices inside the disk only.
  DetailParams fine = p;
  fine.edgeLength = 0;
  const DetailResult rf = transferDetail(target, relief, fine);
  EXPECT_GT(rf.addedVertices, 200);
  EXPECT_GT(rf.refinePasses, 0);
  EXPECT_NEAR(rf.maxDisplacement, 10.0 / s, 0.05);
  for (int v = rf.mesh.vertexCount() - rf.addedVertices; v < rf.mesh.vertexCount(); ++v) {
    const double d = std::hypot(rf.mesh.V(v, 0) - 10, rf.mesh.V(v, 1) + 10);
    EXPECT_LT(d, 1.5 * 5.0 + 2.0); // the disk and the margin refined beyond it
  }
  EXPECT_THROW(transferDetail(target, relief, [&] { DetailParams b = p; b.radius = 0; return b; }()), Error);
  EXPECT_THROW(transferDetail(target, relief, [&] { DetailParams b = p; b.seed = 9999; return b; }()), Error);
  EXPECT_THROW(transferDetail(target, TriMesh{}, p), Error);
}

// A painted region's radius is its farthest painted vertex along the mesh from the centre.
TEST(DetailTransfer, APaintedRegionsRadiusIsItsFarthestVertexFromTheCentre) {
  const TriMesh target = planeGrid(21, 0.0); // unit spacing
  const int seed = nearestVertex(target, Eigen::Vector3d(10, -10, 0));
  std::vector<char> painted(static_cast<std::size_t>(target.vertexCount()), 0);
  painted[static_cast<std::size_t>(seed)] = 1;
  painted[static_cast<std::size_t>(nearestVertex(target, Eigen::Vector3d(13, -10, 0)))] = 1;
  painted[static_cast<std::size_t>(nearestVertex(target, Eigen::Vector3d(10, -8, 0)))] = 1;
  const double r = paintedRegionRadius(target, seed, painted);
  EXPECT_GE(r, 3.0 - 1e-9); // edge paths are never shorter than the straight line
  EXPECT_LE(r, 3.0 * std::sqrt(2.0) + 1e-9);
  EXPECT_THROW(paintedRegionRadius(target, -1, painted), Error);
  EXPECT_THROW(paintedRegionRadius(target, seed, std::vector<char>(3, 1)), Error);
  std::vector<char> only(static_cast<std::size_t>(target.vertexCount()), 0);
  only[static_cast<std::size_t>(seed)] = 1;
  EXPECT_THROW(paintedRegionRadius(target, seed, only), Error); // nothing painted around it
}

TEST(DetailTransfer, TilingRepeatsTheRelief) {
  cv::Mat hz, hm;
  sphereHeight(16, 6, hz, hm);
  hm.setTo(255);
  const TriMesh relief = reliefMesh(hz, hm);
  const TriMesh target = planeGrid(41, 0.0);
  DetailParams p;
  p.seed = nearestVertex(target, Eigen::Vector3d(20, -20, 0));
  p.radius = 15;
  p.tile = true;
  p.tileSize = 5; // one 15 px tile per 5 units
  p.tangent = Eigen::Vector3d::UnitX();
  p.feather = 0;
  p.edgeLength = -1;
  const DetailResult r = transferDetail(target, relief, p);
  // Points one tile apart along u are displaced alike.
  int compared = 0;
  for (int v = 0; v < target.vertexCount(); ++v) {
    const double x = target.V(v, 0), y = target.V(v, 1);
    if (std::abs(x - 20) > 8 || std::abs(y + 20) > 8) continue;
    const int w = nearestVertex(target, Eigen::Vector3d(x + 5, y, 0));
    if (std::hypot(x + 5 - 20, y + 20) > 8) continue;
    EXPECT_NEAR(r.mesh.V(v, 2), r.mesh.V(w, 2), 1e-9);
    ++compared;
  }
  EXPECT_GT(compared, 50);
  EXPECT_GT(r.maxDisplacement, 0.5);
}
