// MVC, LME and ARAP side by side (evaluation/deformation_comparison.h) on a
// sphere whose quarter silhouette is redrawn 8 px outside: every method's row
// holds that method's own pipeline run and measures, in the order asked, and
// each pulls the silhouette towards the stroke.
#include <cmath>

#include <gtest/gtest.h>

#include "algorithms/core/camera.h"
#include "algorithms/core/error.h"
#include "algorithms/correspondence/guided_contour.h"
#include "evaluation/deformation_comparison.h"
#include "tests/test_util.h"

using namespace sb;

namespace {

struct SphereSketch {
  TriMesh mesh = test::uvSphere(1, 15, 48);
  Session session;
  SphereSketch() {
    // Seen along -Z the silhouette is the circle of radius 500 / 1.05 px about (500, 500).
    Sketch sk;
    sk.camera = cameraForView({0, 0}, Eigen::Vector3d::Zero(), 1.0, 1000);
    Stroke st;
    const double r = 500 / 1.05 + 8;
    for (int k = 0; k <= 30; ++k) {
      const double a = M_PI * k / 60.0;
      st.points.push_back({{500 + r * std::cos(a), 500 - r * std::sin(a)}, 0.01 * k, 1.0});
    }
    sk.strokes.push_back(st);
    session = sessionForTemplate(mesh, sk, {}, {});
  }
};

} // namespace

TEST(DeformationComparison, EachMethodsRowIsItsOwnRunAndEveryMethodMovesTheSilhouetteToTheStroke) {
  const SphereSketch s;
  const DeformationComparison c = compareDeformationMethods(s.mesh, s.session, {}, "sphere");
  ASSERT_EQ(c.runs.size(), 3u);
  ASSERT_EQ(c.table.rows.size(), 3u);
  ASSERT_EQ(c.timing.series.size(), 3u);
  ASSERT_EQ(c.gallery.size(), 4u);
  EXPECT_EQ(c.gallery[0].label, "template + sketch");
  EXPECT_EQ(c.gallery[0].mesh.V, s.mesh.V);
  EXPECT_EQ(c.timing.title, "Deformation time on sphere");
  // The stroke lies 8 px outside the circle; the faceted sphere's silhouette lies inside it (its rings
  // miss the equator by half a stack, its slices cut chords): the template's own fit is a little more than 8 px.
  const double restFit = deformationQuality(s.mesh, s.mesh, s.session, c.runs[0].run.handles.vertices).fitMeanPx;
  EXPECT_GE(restFit, 8.0);
  EXPECT_LT(restFit, 14.0);
  const char* names[] = {"mvc", "lme", "arap"};
  const char* labels[] = {"MVC", "LME", "ARAP"};
  for (std::size_t i = 0; i < 3; ++i) {
    const MethodRun& r = c.runs[i];
    EXPECT_EQ(r.method, names[i]);
    EXPECT_EQ(cellToString(c.table.at(i, "method")), labels[i]);
    EXPECT_EQ(c.gallery[i + 1].label, labels[i]);
    EXPECT_EQ(c.gallery[i + 1].mesh.V, r.run.mesh.V);
    // The row's figures are this run's, measured again here to the bit.
    const DeformationQuality q = deformationQuality(s.mesh, r.run.mesh, s.session, r.run.handles.vertices);
    EXPECT_EQ(c.table.number(i, "fit"), q.fitMeanPx);
    EXPECT_EQ(c.table.number(i, "flipped"), q.flippedFaces);
    EXPECT_EQ(c.table.number(i, "total"), r.run.totalMs);
    EXPECT_EQ(c.table.number(i, "setup"), r.run.setupMs);
    EXPECT_EQ(cellToString(c.table.at(i, "plausible")), q.plausible ? "yes" : "no");
    EXPECT_EQ(c.timing.series[i].y, (std::vector<double>{r.run.setupMs, r.run.solveMs, r.run.totalMs}));
    // Each method brings the silhouette to within half the stroke's distance.
    EXPECT_LT(q.fitMeanPx, 0.5 * restFit) << names[i];
    EXPECT_EQ(q.flippedFaces, 0) << names[i];
  }
  // A subset in another order keeps that order.
  const DeformationComparison two = compareDeformationMethods(s.mesh, s.session, {}, "sphere", {"arap", "lme"});
  ASSERT_EQ(two.runs.size(), 2u);
  EXPECT_EQ(two.runs[0].method, "arap");
  EXPECT_EQ(two.runs[1].run.mesh.V, c.runs[1].run.mesh.V); // LME is deterministic
}

TEST(DeformationComparison, AnEmptyOrUnknownMethodListIsRefusedByName) {
  const SphereSketch s;
  test::expectError(ErrorCode::InvalidArgument, [&] { compareDeformationMethods(s.mesh, s.session, {}, "sphere", {}); },
                    "no method");
  test::expectError(ErrorCode::InvalidArgument,
                    [&] { compareDeformationMethods(s.mesh, s.session, {}, "sphere", {"lme", "fem"}); }, "unknown method 'fem'");
}
