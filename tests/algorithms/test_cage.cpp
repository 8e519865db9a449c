// Mean value coordinates of closed triangle cages (Ju et al. 2005): linear
// reproduction to 1e-10, interpolation on the cage, affine cage motions.
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/deformation/cage_deformation.h"
#include "algorithms/core/error.h"
#include "tests/test_util.h"

using namespace sb;

namespace {
TriMesh boxCage(const Eigen::Vector3d& lengths) {
  BoxSolution b;
  b.lengths = lengths;
  TriMesh m = boxMesh(b); // axis-aligned, from the origin (view frame)
  return m;
}
} // namespace

TEST(CageCoordinates, LinearFunctionsAreReproducedInsideAndOutside) {
  const TriMesh cube = boxCage({2, 3, 4});
  const TriMesh sphere = test::uvSphere(1.5, 8, 12); // a rounder cage
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> in(0.05, 0.95), out(-3, 6);
  for (const TriMesh* cage : {&cube, &sphere}) {
    const Eigen::Vector3d lo = cage->V.colwise().minCoeff(), hi = cage->V.colwise().maxCoeff();
    for (int k = 0; k < 200; ++k) {
      const bool inside = k < 150;
      Eigen::Vector3d x;
      for (int a = 0; a < 3; ++a) x(a) = inside ? lo(a) + (hi(a) - lo(a)) * (cage == &sphere ? 0.3 + 0.4 * in(rng) : in(rng)) : out(rng);
      const Eigen::VectorXd l = meanValueCoordinates(*cage, x);
      EXPECT_NEAR(l.sum(), 1.0, 1e-12);
      // Inside to 1e-10 (the bar); outside the weights change sign and cancel, costing a digit.
      EXPECT_LT((cage->V.transpose() * l - x).norm(), inside ? 1e-10 : 1e-8) << (inside ? "inside " : "outside ") << x.transpose();
      if (inside) {
        EXPECT_GT(l.minCoeff(), -1e-12); // positive inside a convex cage
      }
    }
  }
  // On a vertex: that vertex's coordinate is 1; on a face: that face's barycentric coordinates.
  const Eigen::VectorXd atVertex = meanValueCoordinates(cube, cube.V.row(7).transpose());
  EXPECT_DOUBLE_EQ(atVertex(7), 1.0);
  const Eigen::Vector3d onFace(1.0, 1.5, 0.0); // the z = 0 face's centre
  const Eigen::VectorXd f = meanValueCoordinates(cube, onFace);
  EXPECT_LT((cube.V.transpose() * f - onFace).norm(), 1e-10);
  for (int v = 0; v < 8; ++v)
    if (cube.V(v, 2) > 0) {
      EXPECT_NEAR(f(v), 0.0, 1e-12);
    }
}

TEST(CageDeformer, AnAffineCageMotionMovesThePointsByTheSameMap) {
  const TriMesh cage = boxCage({2, 2, 2});
  TriMesh inner = test::uvSphere(0.6, 10, 16);
  inner.V.rowwise() += Eigen::RowVector3d(1, 1, 1);
  const CageDeformer def(cage, inner.V);
  Eigen::Affine3d A = Eigen::Translation3d(0.5, -2, 3) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
                      Eigen::Scaling(Eigen::Vector3d(1.5, 0.5, 2.0));
  Eigen::MatrixX3d moved(cage.vertexCount(), 3);
  for (int v = 0; v < cage.vertexCount(); ++v) moved.row(v) = (A * cage.V.row(v).transpose()).transpose();
  const Eigen::MatrixX3d out = def.deform(moved);
  for (int v = 0; v < inner.vertexCount(); ++v) EXPECT_LT((out.row(v).transpose() - A * inner.V.row(v).transpose()).norm(), 1e-10);
  // The rest cage gives the points back.
  EXPECT_LT((def.deform(cage.V) - inner.V).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_THROW(def.deform(Eigen::MatrixX3d(3, 3)), Error);
  TriMesh open = cage;
  open.F.conservativeResize(11, 3);
  EXPECT_THROW(CageDeformer(open, inner.V), Error);
}
