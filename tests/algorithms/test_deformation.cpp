// Deformation: Laplacian editing, linear blend skinning and the mean-value
// encoding on small meshes whose answers are known.
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/deformation/arap.h"
#include "algorithms/deformation/laplacian_editing.h"
#include "algorithms/deformation/linear_blend_skinning.h"
#include "algorithms/deformation/mean_value_encoding.h"
#include "algorithms/deformation/template_deformation.h"
#include "datasets/synthetic_session.h"
#include "tests/test_util.h"

using namespace sb;

namespace {
Eigen::MatrixX3d rows(const Eigen::MatrixX3d& V, const std::vector<int>& idx) {
  Eigen::MatrixX3d out(static_cast<Eigen::Index>(idx.size()), 3);
  for (std::size_t i = 0; i < idx.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = V.row(idx[i]);
  return out;
}
Eigen::MatrixX3d transformed(const Eigen::MatrixX3d& V, const Eigen::Affine3d& T) {
  return ((T.linear() * V.transpose()).colwise() + T.translation()).transpose();
}
const std::vector<int> kCap = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}; // north pole + first ring of a 12-slice sphere
} // namespace

TEST(LaplacianEditing, HandlesAtRestGiveTheRestMesh) {
  const TriMesh s = test::uvSphere(1, 9, 12);
  for (auto w : {LaplacianWeights::Uniform, LaplacianWeights::Cotangent}) {
    LaplacianEditParams p;
    p.weights = w;
    const Eigen::MatrixX3d out = laplacianEdit(s, kCap, rows(s.V, kCap), p);
    EXPECT_LT((out - s.V).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(LaplacianEditing, ReproducesAnExactTranslation) {
  const TriMesh s = test::uvSphere(1, 9, 12);
  const Eigen::RowVector3d t(0.3, -1.2, 2.0);
  for (auto w : {LaplacianWeights::Uniform, LaplacianWeights::Cotangent}) {
    LaplacianEditParams p;
    p.weights = w;
    LaplacianEditor ed(s, kCap, p);
    EXPECT_EQ(ed.regionSize(), s.vertexCount());
    const Eigen::MatrixX3d out = ed.solve(rows(s.V, kCap).rowwise() + t);
    EXPECT_LT((out - (s.V.rowwise() + t)).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(LaplacianEditing, RotationInvariantVariantReproducesARotation) {
  // Handles on both poles' caps rotated rigidly by 70 degrees: plain LME keeps
  // the rest Laplacian coordinates and shears; the rotation-invariant variant
  // re-fits the rotations and reaches the rigid motion.
  const TriMesh s = test::uvSphere(1, 11, 16);
  std::vector<int> handles;
  for (int v = 0; v < s.vertexCount(); ++v)
    if (std::abs(s.V(v, 2)) > 0.8) handles.push_back(v);
  const Eigen::Affine3d R(Eigen::AngleAxisd(70 * M_PI / 180, Eigen::Vector3d(1, 1, 0).normalized()));
  const Eigen::MatrixX3d rigid = transformed(s.V, R);
  LaplacianEditParams plain;
  const double errPlain = (laplacianEdit(s, handles, rows(rigid, handles), plain) - rigid).rowwise().norm().maxCoeff();
  LaplacianEditParams rot;
  rot.rotationIterations = 30;
  const double errRot = (laplacianEdit(s, handles, rows(rigid, handles), rot) - rigid).rowwise().norm().maxCoeff();
  EXPECT_GT(errPlain, 0.05);
  EXPECT_LT(errRot, 0.01);
}

TEST(LaplacianEditing, FactorOnceSolveManyAndBadInput) {
  const TriMesh s = test::uvSphere(1, 9, 12);
  LaplacianEditor ed(s, kCap);
  for (double dz : {0.1, 0.2, 0.3}) {
    Eigen::MatrixX3d targets = rows(s.V, kCap);
    targets.col(2).array() += dz;
    const Eigen::MatrixX3d out = ed.solve(targets);
    EXPECT_GT(out(0, 2), s.V(0, 2) + 0.5 * dz); // the handles moved up
  }
  EXPECT_THROW(LaplacianEditor(s, {}), Error);
  EXPECT_THROW(LaplacianEditor(s, {s.vertexCount()}), Error);
  EXPECT_THROW(ed.solve(Eigen::MatrixX3d::Zero(2, 3)), Error);
  // Two cubes, handles on the first, region = both: the second has nothing holding it.
  TriMesh two = test::unitCube();
  const TriMesh c2 = test::unitCube();
  two.V.conservativeResize(16, 3);
  two.V.bottomRows(8) = c2.V.rowwise() + Eigen::RowVector3d(3, 0, 0);
  two.F.conservativeResize(24, 3);
  two.F.bottomRows(12) = c2.F.array() + 8;
  LaplacianEditParams p;
  for (int v = 0; v < 16; ++v) p.regionOfInterest.push_back(v);
  try {
    LaplacianEditor bad(two, {0}, p);
    FAIL() << "a disconnected region was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("disconnected"), std::string::npos) << e.what();
  }
  // The default region is the handles' component only: the second cube stays put.
  const Eigen::MatrixX3d moved = laplacianEdit(two, {0}, Eigen::RowVector3d(0, 0, 1));
  EXPECT_EQ(moved.bottomRows(8), two.V.bottomRows(8));
}

TEST(LinearBlendSkinning, IdentityTransformsAreTheIdentity) {
  const TriMesh s = test::uvSphere(1, 7, 10);
  SkinWeights w(s.vertexCount(), 2);
  for (int v = 0; v < s.vertexCount(); ++v) {
    w.insert(v, 0) = 0.3;
    w.insert(v, 1) = 0.7;
  }
  const std::vector<Eigen::Affine3d> id(2, Eigen::Affine3d::Identity());
  EXPECT_LT((linearBlendSkinning(s.V, w, id) - s.V).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(LinearBlendSkinning, BlendsAndNormalisesWeights) {
  Eigen::MatrixX3d V(3, 3);
  V << 1, 0, 0, 0, 1, 0, 0, 0, 1;
  SkinWeights w(3, 2);
  w.insert(0, 0) = 2.0; // unnormalised: bone 0 only
  w.insert(1, 0) = 0.5;
  w.insert(1, 1) = 0.5; // half and half
  // vertex 2: no weights -> stays
  std::vector<Eigen::Affine3d> bones(2, Eigen::Affine3d::Identity());
  bones[0].translate(Eigen::Vector3d(1, 0, 0));
  bones[1] = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  int unweighted = 0;
  const Eigen::MatrixX3d out = linearBlendSkinning(V, w, bones, &unweighted);
  EXPECT_TRUE(out.row(0).isApprox(Eigen::RowVector3d(2, 0, 0)));
  // (0,1,0): bone 0 -> (1,1,0), bone 1 -> (-1,0,0); average (0, 0.5, 0).
  EXPECT_TRUE(out.row(1).isApprox(Eigen::RowVector3d(0, 0.5, 0)));
  EXPECT_TRUE(out.row(2).isApprox(V.row(2)));
  EXPECT_EQ(unweighted, 1);
  EXPECT_THROW(linearBlendSkinning(V, SkinWeights(2, 2), bones), Error);
  EXPECT_THROW(linearBlendSkinning(V, w, {Eigen::Affine3d::Identity()}), Error);
}

TEST(MeanValueEncoding, ReconstructsTheUndeformedMesh) {
  for (const TriMesh& m : {test::uvSphere(1, 9, 12), test::grid(4)}) { // closed, and open with boundary
    MeanValueDeformer mvc(m, {0});
    EXPECT_LT((mvc.reconstruct(m.V) - m.V).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::MatrixX3d same = mvc.solve(m.V.row(0));
    EXPECT_LT((same - m.V).cwiseAbs().maxCoeff(), 1e-9);
  }
  // On the sphere every height is positive (vertices bulge above their rings).
  const TriMesh s = test::uvSphere(1, 9, 12);
  MeanValueDeformer mvc(s, {0});
  EXPECT_GT(mvc.heights().minCoeff(), 0.0);
}

TEST(MeanValueEncoding, TranslationAndRotationAreReproduced) {
  const TriMesh s = test::uvSphere(1, 9, 12);
  MeanValueDeformer mvc(s, kCap);
  const Eigen::RowVector3d t(1, 2, 3);
  const Eigen::MatrixX3d shifted = s.V.rowwise() + t;
  // A translation is a fixed point of the lagged iteration...
  EXPECT_LT((mvc.solve(rows(shifted, kCap), &shifted) - shifted).cwiseAbs().maxCoeff(), 1e-9);
  // ... and Gauss-Newton from the rest pose approaches it, closer with every iteration.
  double previous = HUGE_VAL;
  for (int iters : {1, 5, 40}) {
    MeanValueParams p;
    p.iterations = iters;
    const double err = (MeanValueDeformer(s, kCap, p).solve(rows(shifted, kCap)) - shifted).cwiseAbs().maxCoeff();
    EXPECT_LT(err, previous) << iters << " iterations";
    previous = err;
  }
  EXPECT_LT(previous, 1e-4);
  // Started from the rotated mesh (as after skeleton skinning), a rotation is a fixed point.
  const Eigen::Affine3d R(Eigen::AngleAxisd(1.0, Eigen::Vector3d(0.2, 1, 0.4).normalized()));
  const Eigen::MatrixX3d rotated = transformed(s.V, R);
  EXPECT_LT((mvc.solve(rows(rotated, kCap), &rotated) - rotated).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(mvc.iterationsRun(), 1); // converged at once
}

// The figures the deformation bench prints: the unknowns are the
// non-handle vertices, and the residual (the last proposed step) falls below
// the tolerance exactly when the run stops before its iteration limit.
TEST(MeanValueEncoding, ReportsItsUnknownsAndTheResidualItStoppedAt) {
  const TriMesh s = test::uvSphere(1, 9, 12);
  const Eigen::RowVector3d t(1, 2, 3);
  const Eigen::MatrixX3d shifted = s.V.rowwise() + t;
  MeanValueParams p;
  p.iterations = 100;
  p.tolerance = 1e-4;
  MeanValueDeformer converged(s, kCap, p);
  EXPECT_EQ(converged.unknowns(), s.vertexCount() - static_cast<int>(kCap.size()));
  EXPECT_EQ(converged.lastStepShare(), 0.0); // no solve yet
  const Eigen::MatrixX3d out = converged.solve(rows(shifted, kCap));
  EXPECT_LT(converged.iterationsRun(), 100);
  EXPECT_LE(converged.lastStepShare(), 1e-4);
  EXPECT_GT(converged.lastStepShare(), 0.0);
  EXPECT_NEAR(converged.lastEnergy(), 0.5 * (out - converged.reconstruct(out)).squaredNorm(), 1e-12);
  // Stopped after one step: far from the fixed point, and it says so.
  p.iterations = 1;
  MeanValueDeformer once(s, kCap, p);
  once.solve(rows(shifted, kCap));
  EXPECT_EQ(once.iterationsRun(), 1);
  EXPECT_GT(once.lastStepShare(), 1e-3);
  // A region of interest: only its non-handle vertices are unknowns.
  MeanValueParams roi;
  roi.regionOfInterest = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19};
  std::vector<int> handles = {0};
  EXPECT_EQ(MeanValueDeformer(s, handles, roi).unknowns(), 19);
  ArapParams arap;
  arap.regionOfInterest = roi.regionOfInterest;
  EXPECT_EQ(ArapDeformer(s, handles, arap).unknowns(), 19);
}

TEST(MeanValueEncoding, GaussNewtonReducesTheEnergyAndFixedHeightIsAnOption) {
  const TriMesh s = test::uvSphere(1, 9, 12);
  MeanValueParams p;
  p.iterations = 5;
  MeanValueDeformer mvc(s, kCap, p);
  Eigen::MatrixX3d targets = rows(s.V, kCap);
  targets.col(2).array() += 0.5;
  const Eigen::MatrixX3d out = mvc.solve(targets);
  for (std::size_t h = 0; h < kCap.size(); ++h) EXPECT_TRUE(out.row(kCap[h]).isApprox(targets.row(static_cast<Eigen::Index>(h))));
  const double energy = 0.5 * (out - mvc.reconstruct(out)).squaredNorm();
  EXPECT_LT(energy, 1e-3);
  MeanValueParams fixed;
  fixed.fixedHeight = true;
  MeanValueDeformer thesis(s, kCap, fixed);
  EXPECT_GT((thesis.reconstruct(s.V) - s.V).cwiseAbs().maxCoeff(), 1e-3) << "h = 0.01 does not reproduce the sphere";
  EXPECT_THROW(MeanValueDeformer(s, {}), Error);
  EXPECT_THROW(mvc.solve(Eigen::MatrixX3d::Zero(1, 3)), Error);
}

TEST(Arap, HandlesAtRestAndATranslationAreReproduced) {
  const TriMesh s = test::uvSphere(1, 9, 12);
  ArapDeformer rest(s, kCap);
  EXPECT_LT((rest.solve(rows(s.V, kCap)) - s.V).cwiseAbs().maxCoeff(), 1e-6);
  const Eigen::RowVector3d t(0.5, 0, -0.25);
  ArapDeformer moved(s, kCap);
  EXPECT_LT((moved.solve(rows(s.V, kCap).rowwise() + t) - (s.V.rowwise() + t)).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Arap, RigidRotationOfAllHandlesIsReproduced) {
  const TriMesh s = test::uvSphere(1, 11, 16);
  std::vector<int> handles;
  for (int v = 0; v < s.vertexCount(); ++v)
    if (std::abs(s.V(v, 2)) > 0.8) handles.push_back(v);
  const Eigen::Affine3d R(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized()));
  const Eigen::MatrixX3d rigid = transformed(s.V, R);
  ArapParams p;
  p.iterations = 30;
  p.tolerance = 0;
  ArapDeformer arap(s, handles, p);
  EXPECT_LT((arap.solve(rows(rigid, handles)) - rigid).rowwise().norm().maxCoeff(), 0.02);
  EXPECT_THROW(ArapDeformer(s, {}), Error);
}

// LME with uniform weights makes the displacement smooth per edge hop, not per
// length: a sliver column in a strip folds over when the strip is pushed.
// Cotangent weights (the template pipeline's default) give the geometric,
// linear falloff and keep every face.
TEST(LaplacianEditing, CotangentWeightsKeepSliversThatUniformWeightsFold) {
  // A strip of 12 columns x 3 rows; column 6 sits 0.01 to the right of column 5 (a row of slivers).
  std::vector<double> xs = {0, 1, 2, 3, 4, 5, 5.01, 6, 7, 8, 9, 10};
  const int nx = static_cast<int>(xs.size()), ny = 3;
  TriMesh m;
  m.V.resize(nx * ny, 3);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) m.V.row(y * nx + x) << xs[static_cast<std::size_t>(x)], y, 0;
  m.F.resize(2 * (nx - 1) * (ny - 1), 3);
  int f = 0;
  for (int y = 0; y + 1 < ny; ++y)
    for (int x = 0; x + 1 < nx; ++x) {
      const int a = y * nx + x, b = a + 1, c = a + nx + 1, d = a + nx;
      m.F.row(f++) << a, b, c;
      m.F.row(f++) << a, c, d;
    }
  // Handles: the left column pushed 0.5 to the right; the right column held.
  std::vector<int> handles;
  Eigen::MatrixX3d targets(2 * ny, 3);
  for (int y = 0; y < ny; ++y) {
    handles.push_back(y * nx);
    targets.row(y) = m.V.row(y * nx) + Eigen::RowVector3d(0.5, 0, 0);
  }
  for (int y = 0; y < ny; ++y) {
    handles.push_back(y * nx + nx - 1);
    targets.row(ny + y) = m.V.row(y * nx + nx - 1);
  }
  auto flipped = [&](const Eigen::MatrixX3d& V) {
    TriMesh d = m;
    d.V = V;
    const Eigen::MatrixX3d n0 = faceNormals(m), n1 = faceNormals(d);
    int k = 0;
    for (int i = 0; i < m.faceCount(); ++i) k += n0.row(i).dot(n1.row(i)) < 0 ? 1 : 0;
    return k;
  };
  LaplacianEditParams uniform;
  uniform.handleWeight = 100;
  EXPECT_GT(flipped(laplacianEdit(m, handles, targets, uniform)), 0); // the defect
  LaplacianEditParams cot = uniform;
  cot.weights = LaplacianWeights::Cotangent;
  const Eigen::MatrixX3d V = laplacianEdit(m, handles, targets, cot);
  EXPECT_EQ(flipped(V), 0);
  // The sliver keeps (almost) its width: the falloff is linear in x.
  EXPECT_GT(V(6, 0) - V(5, 0), 0.005);
}

// The region of interest grows from each handle by its own move
// (TemplateDeformationParams::roiFalloff): a handle that does not move frees
// only the minimum radius around it.
TEST(TemplateDeformation, RegionRadiusFollowsEachHandlesMove) {
  const TriMesh g = test::grid(20); // vertices at integer (x, y), diagonal sqrt(800)
  const double diag = std::sqrt(800.0);
  Handles h;
  h.vertices = {0, 20};                           // (0, 0) and (20, 0)
  h.targets.resize(2, 3);
  h.targets.row(0) = g.V.row(0);                  // not moved
  h.targets.row(1) = g.V.row(20) + Eigen::RowVector3d(0, 0.5, 0); // moved by 0.5
  // falloff 6: radii max(0.02 diag, 0) = 0.566 and 3.0 (both below the cap 0.15 diag = 4.24).
  const std::vector<int> roi = deformationRegion(g, h, 0.15, 6.0, 0.02);
  auto in = [&](int x, int y) { return std::binary_search(roi.begin(), roi.end(), y * 21 + x); };
  EXPECT_TRUE(in(0, 0));
  EXPECT_FALSE(in(1, 0));   // 1 > 0.566 from the still handle
  EXPECT_TRUE(in(17, 0));   // 3 from the moved one
  EXPECT_FALSE(in(16, 0));  // 4
  EXPECT_TRUE(in(20, 3));
  EXPECT_FALSE(in(20, 4));
  // Falloff 0: one radius (0.15 diag) for both.
  const std::vector<int> flat = deformationRegion(g, h, 0.15, 0.0, 0.02);
  EXPECT_TRUE(std::binary_search(flat.begin(), flat.end(), 4));  // (4, 0): 4 < 4.24 from the still handle
  (void)diag;
}

// The baseline's match-and-deform loop (Kraevoy et al. 2009): a stroke drawn
// 30 px outside the sphere's rim is matched, the sphere deformed towards it
// and matched again, until at most 5 % of the sketch points change vertex;
// one round is one matching, as the anchored correspondence.
TEST(KraevoyLoop, AlternatesMatchingAndDeformingUntilTheMatchSettles) {
  const TriMesh s = test::uvSphere(1.0, 31, 96);
  SyntheticSessionParams sp;
  sp.amplitudePx = 30;
  const Session session = syntheticSession(s, sp);
  TemplateDeformationParams p;
  HmmLoopStats loop;
  const Handles h = sessionHandlesHmm(s, session, p, &loop);
  EXPECT_GE(loop.iterations, 2);
  EXPECT_LE(loop.iterations, p.hmmIterations);
  if (loop.iterations < p.hmmIterations) {
    EXPECT_TRUE(loop.converged); // stopped early only because the match settled
  }
  EXPECT_FALSE(h.vertices.empty());
  p.hmmIterations = 1;
  sessionHandlesHmm(s, session, p, &loop);
  EXPECT_EQ(loop.iterations, 1);
  EXPECT_FALSE(loop.converged);
  p.hmmIterations = 0;
  test::expectError(ErrorCode::InvalidArgument, [&] { sessionHandlesHmm(s, session, p); }, "at least one");
}
