// Relaxing the folds of linear blend skinning (fold_relaxation.h) on small
// hand-made meshes whose answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/deformation/fold_relaxation.h"

using namespace sb;

namespace {

// An n x n grid of unit squares in the plane z = 0, two triangles each, normals +z.
TriMesh grid(int n) {
  TriMesh m;
  m.V.resize((n + 1) * (n + 1), 3);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) m.V.row(y * (n + 1) + x) << x, y, 0;
  m.F.resize(2 * n * n, 3);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.F.row(2 * (y * n + x)) << a, b, c;
      m.F.row(2 * (y * n + x) + 1) << a, c, d;
    }
  return m;
}

SkinWeights oneBone(int vertices) {
  SkinWeights w(vertices, 1);
  std::vector<Eigen::Triplet<double>> t;
  for (int v = 0; v < vertices; ++v) t.emplace_back(v, 0, 1.0);
  w.setFromTriplets(t.begin(), t.end());
  return w;
}

} // namespace

TEST(FoldRelaxation, ARigidTurnPastNinetyDegreesIsNoFold) {
  const TriMesh rest = grid(4);
  const Eigen::Affine3d turn(Eigen::AngleAxisd(M_PI * 0.9, Eigen::Vector3d::UnitX()));
  TriMesh posed = rest;
  for (int v = 0; v < posed.vertexCount(); ++v) posed.V.row(v) = (turn * Eigen::Vector3d(rest.V.row(v).transpose())).transpose();
  const Eigen::MatrixX3d expected = skinnedFrames(rest, oneBone(rest.vertexCount()), {turn}).faceNormals;
  EXPECT_TRUE(facesTurnedAgainst(posed, expected).empty());
  // Against the rest normals every face reads as turned over.
  EXPECT_EQ(facesTurnedAgainst(posed, faceNormals(rest)).size(), static_cast<std::size_t>(rest.faceCount()));
  // A thickening (a scale across the axis) keeps the normals' side too.
  Eigen::Affine3d squash = Eigen::Affine3d::Identity();
  squash.linear() = Eigen::Vector3d(3.0, 0.5, 1.0).asDiagonal();
  const Eigen::MatrixX3d n = skinnedFrames(rest, oneBone(rest.vertexCount()), {squash}).faceNormals;
  for (int f = 0; f < rest.faceCount(); ++f) EXPECT_NEAR(n(f, 2), 1.0, 1e-12);
}

TEST(FoldRelaxation, AVertexPushedThroughItsNeighboursIsRebuiltFromTheRestShapeAndTheRestStays) {
  const TriMesh rest = grid(8);
  const SkinnedFrames still = skinnedFrames(rest, oneBone(rest.vertexCount()), {Eigen::Affine3d::Identity()});
  TriMesh folded = rest;
  const int centre = 4 * 9 + 4;
  folded.V.row(centre) << 6.5, 4.2, 0; // past its right-hand neighbours: faces turn over
  const int before = static_cast<int>(facesTurnedAgainst(folded, still.faceNormals).size());
  ASSERT_GT(before, 0);
  TriMesh relaxed = folded;
  const FoldRelaxResult r = relaxFolds(relaxed, rest, still);
  EXPECT_EQ(r.turnedBefore, before);
  EXPECT_EQ(r.turnedAfter, 0);
  EXPECT_EQ(r.rounds, 1);
  EXPECT_TRUE(facesTurnedAgainst(relaxed, still.faceNormals).empty());
  // With the identity as every vertex's transform, the region is rebuilt as the grid itself; the rest never moves.
  EXPECT_LT((relaxed.V - rest.V).cwiseAbs().maxCoeff(), 1e-9);
  // The same fold on a grid turned a quarter about x (the bone's transform): rebuilt turned.
  const Eigen::Affine3d quarter(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const SkinnedFrames turnedFrames = skinnedFrames(rest, oneBone(rest.vertexCount()), {quarter});
  TriMesh turnedFold = folded;
  for (int v = 0; v < folded.vertexCount(); ++v) turnedFold.V.row(v) = (quarter * Eigen::Vector3d(folded.V.row(v).transpose())).transpose();
  ASSERT_GT(facesTurnedAgainst(turnedFold, turnedFrames.faceNormals).size(), 0u);
  EXPECT_EQ(relaxFolds(turnedFold, rest, turnedFrames).turnedAfter, 0);
  EXPECT_LT((turnedFold.V.row(centre) - (quarter * Eigen::Vector3d(4, 4, 0)).transpose()).norm(), 1e-9);
  // No fold: nothing moves.
  TriMesh flat = rest;
  EXPECT_EQ(relaxFolds(flat, rest, still).rounds, 0);
  EXPECT_EQ((flat.V - rest.V).norm(), 0.0);
  // Bad parameters and sizes are refused.
  FoldRelaxParams bad;
  bad.rings = -1;
  EXPECT_THROW(relaxFolds(flat, rest, still, bad), Error);
  EXPECT_THROW(relaxFolds(flat, grid(3), still), Error);
}
