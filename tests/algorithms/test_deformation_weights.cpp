// The deformations' weights derived by hand (libigl-style known answers), and
// their invariants on every shipped template mesh: Laplacian rows on a
// regular and a right-corner tetrahedron (uniform and cotangent), mean-value
// coordinates on a regular fan and a triangle, LME with its handles at rest
// and the mean-value encoding's reconstruction returning each mesh.
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "algorithms/deformation/laplacian_editing.h"
#include "algorithms/deformation/mean_value_encoding.h"
#include "datasets/dataset_paths.h"
#include "tests/test_util.h"
#include "workbench/filters/mesh_io.h"

using namespace sb;

namespace {

// The four faces of a tetrahedron on vertices 0..3, outward for the corner tetrahedron below.
TriMesh tetrahedron(const Eigen::Matrix<double, 4, 3>& V) {
  TriMesh m;
  m.V = V;
  m.F.resize(4, 3);
  m.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return m;
}

std::map<int, double> row(const std::vector<std::vector<std::pair<int, double>>>& rows, int v) {
  std::map<int, double> out;
  for (const auto& [u, w] : rows[static_cast<std::size_t>(v)]) out[u] = w;
  return out;
}

} // namespace

TEST(LaplacianWeights, ARegularTetrahedronHasAThirdOnEveryEdgeWithEitherWeighting) {
  // Every vertex has three neighbours: uniform 1/3. Every edge sees two 60-degree angles: cotangent
  // (cot 60 + cot 60) / 2 = 1/sqrt(3) on each of the three edges, normalised: 1/3 again.
  Eigen::Matrix<double, 4, 3> V;
  V << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  const TriMesh t = tetrahedron(V);
  for (auto kind : {LaplacianWeights::Uniform, LaplacianWeights::Cotangent}) {
    const auto rows = laplacianWeights(t, kind);
    ASSERT_EQ(rows.size(), 4u);
    for (int v = 0; v < 4; ++v) {
      const auto r = row(rows, v);
      ASSERT_EQ(r.size(), 3u);
      for (const auto& [u, w] : r) {
        EXPECT_NE(u, v);
        EXPECT_NEAR(w, 1.0 / 3.0, 1e-12);
      }
    }
  }
}

TEST(LaplacianWeights, ARightCornerTetrahedronGivesTheHandDerivedCotangentRows) {
  // O = 0 at the origin, X = 1, Y = 2, Z = 3 on the unit axes. The edges from O see two 45-degree angles
  // (cot 1 each): weight 1. An edge XY sees the right angle at O (cot 0) and 60 degrees at Z (the face XYZ is
  // equilateral): weight 1 / (2 sqrt 3). Row O: three weights 1, each 1/3 after normalising. Row X: 1 to O and
  // 1 / (2 sqrt 3) to Y and Z; their sum is 1 + 1 / sqrt 3.
  Eigen::Matrix<double, 4, 3> V;
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  const TriMesh t = tetrahedron(V);
  const auto cot = laplacianWeights(t, LaplacianWeights::Cotangent);
  for (const auto& [u, w] : row(cot, 0)) EXPECT_NEAR(w, 1.0 / 3.0, 1e-12) << u;
  const double s3 = std::sqrt(3.0), sum = 1.0 + 1.0 / s3;
  for (int v = 1; v <= 3; ++v) {
    const auto r = row(cot, v);
    ASSERT_EQ(r.size(), 3u);
    EXPECT_NEAR(r.at(0), 1.0 / sum, 1e-12); // sqrt 3 / (sqrt 3 + 1) = 0.634
    for (int u = 1; u <= 3; ++u)
      if (u != v) EXPECT_NEAR(r.at(u), 1.0 / (2 * s3) / sum, 1e-12); // 1 / (2 (sqrt 3 + 1)) = 0.183
  }
  // Uniform weights ignore the shape: a third everywhere.
  const auto uni = laplacianWeights(t, LaplacianWeights::Uniform);
  for (int v = 0; v < 4; ++v)
    for (const auto& [u, w] : row(uni, v)) EXPECT_DOUBLE_EQ(w, 1.0 / 3.0) << v << " " << u;
}

TEST(LaplacianWeights, AnEdgeOppositeTwoObtuseAnglesIsClampedToZero) {
  // A flat rhombus split along its long diagonal 0-2: the angles opposite that diagonal (at 1 and 3) are
  // 126.9 degrees (cot = dot / cross = -3 / 4 each), so the diagonal's weight -3/4 is clamped to 0. The
  // boundary edges 0-1 and 0-3 each see one angle, at vertex 2 (cot = 8 / 4 = 2, weight 1): vertex 0's row
  // keeps them, half each.
  TriMesh m;
  m.V.resize(4, 3);
  m.V << -2, 0, 0, 0, -1, 0, 2, 0, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  const auto r = row(laplacianWeights(m, LaplacianWeights::Cotangent), 0);
  EXPECT_EQ(r.at(2), 0.0);
  EXPECT_NEAR(r.at(1), 0.5, 1e-12);
  EXPECT_NEAR(r.at(3), 0.5, 1e-12);
}

TEST(MeanValueCoordinates, ARegularFanGivesEqualWeightsAndATriangleItsBarycentrics) {
  for (int n : {3, 5, 6, 12}) {
    std::vector<Eigen::Vector2d> ring;
    for (int j = 0; j < n; ++j) ring.emplace_back(std::cos(2 * M_PI * j / n), std::sin(2 * M_PI * j / n));
    std::vector<double> w;
    ASSERT_TRUE(meanValueCoordinates(ring, Eigen::Vector2d::Zero(), w));
    ASSERT_EQ(static_cast<int>(w.size()), n);
    for (double x : w) EXPECT_NEAR(x, 1.0 / n, 1e-12) << n;
  }
  // Inside a triangle the mean-value coordinates are the barycentric ones: (1, 0.5) in (0,0), (4,0), (0,2)
  // is 0.5 (0,0) + 0.25 (4,0) + 0.25 (0,2).
  std::vector<double> w;
  ASSERT_TRUE(meanValueCoordinates({{0, 0}, {4, 0}, {0, 2}}, {1, 0.5}, w));
  EXPECT_NEAR(w[0], 0.5, 1e-12);
  EXPECT_NEAR(w[1], 0.25, 1e-12);
  EXPECT_NEAR(w[2], 0.25, 1e-12);
  // In any star-shaped ring they reproduce the point and sum to one.
  const std::vector<Eigen::Vector2d> pentagon = {{1, 0}, {0.4, 1.3}, {-0.9, 0.7}, {-1.1, -0.6}, {0.3, -1.4}};
  const Eigen::Vector2d x(0.1, -0.2);
  ASSERT_TRUE(meanValueCoordinates(pentagon, x, w));
  Eigen::Vector2d back = Eigen::Vector2d::Zero();
  double sum = 0;
  for (std::size_t j = 0; j < w.size(); ++j) back += w[j] * pentagon[j], sum += w[j];
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_LT((back - x).norm(), 1e-12);
  // On a vertex or an edge they are undefined.
  EXPECT_FALSE(meanValueCoordinates(pentagon, pentagon[2], w));
  EXPECT_FALSE(meanValueCoordinates({{0, 0}, {4, 0}, {0, 2}}, {2, 0}, w));
}

// Every shipped template mesh (the CGAL demo meshes the workbench offers):
// LME with its handles where they are returns the mesh, with either
// weighting, and the mean-value encoding decodes to the mesh it encoded.
class ShippedMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedMesh, LmeWithHandlesAtRestAndTheMeanValueEncodingReturnTheMesh) {
  const std::string path = cgalDataDir() + "/" + GetParam();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "CGAL demo meshes absent: run ./run setup (" << path << ")";
  const TriMesh m = readMesh(path);
  const double diag = (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
  std::vector<int> handles;
  for (int v = 0; v < m.vertexCount(); v += std::max(1, m.vertexCount() / 40)) handles.push_back(v);
  Eigen::MatrixX3d targets(static_cast<int>(handles.size()), 3);
  for (std::size_t k = 0; k < handles.size(); ++k) targets.row(static_cast<int>(k)) = m.V.row(handles[k]);
  for (auto kind : {LaplacianWeights::Uniform, LaplacianWeights::Cotangent}) {
    LaplacianEditParams p;
    p.weights = kind;
    const Eigen::MatrixX3d out = laplacianEdit(m, handles, targets, p);
    EXPECT_LT((out - m.V).cwiseAbs().maxCoeff(), 1e-9 * diag) << GetParam();
  }
  const MeanValueDeformer mvc(m, handles);
  EXPECT_LT((mvc.reconstruct(m.V) - m.V).cwiseAbs().maxCoeff(), 1e-9 * diag) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(CgalDemo, ShippedMesh,
                         ::testing::Values("man.off", "homer.off", "mannequin-devil.off", "elephant.off", "bunny00.off",
                                           "armadillo.off"),
                         [](const auto& info) {
                           std::string n = info.param.substr(0, info.param.find('.'));
                           for (auto& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });
