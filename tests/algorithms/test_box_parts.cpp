// The boxy character (thesis 5.3.1.7-5.3.1.9, 5.3.2): views, connections,
// posing with followers, spline alignment, mirror/copy/delete and sculpting of parts.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "algorithms/boxes/box_parts.h"
#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"

using namespace sb;

namespace {
// An axis-aligned box with corner F at view-frame (x, y, z) (y up).
BoxPart part(double x, double y, double z, double lx, double ly, double lz) {
  BoxPart p;
  p.box.originPx = Eigen::Vector2d(x, -y);
  p.box.depth = z;
  p.box.lengths = Eigen::Vector3d(lx, ly, lz);
  return p;
}
Eigen::Vector3d corner(const BoxSolution& b, int i) { return boxMesh(b).V.row(i).transpose(); }
Polyline2 line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int n = 20) {
  Polyline2 p;
  for (int k = 0; k <= n; ++k) p.points.push_back(a + (b - a) * (double(k) / n));
  return p;
}
void expectClosed(const TriMesh& m) {
  const MeshReport r = validateMesh(m);
  EXPECT_TRUE(r.closed() && r.manifold());
}
} // namespace

TEST(BoxParts, ViewsAreProperRotationsAndRoundTrip) {
  for (BoxView v : {BoxView::Front, BoxView::Side, BoxView::Top}) {
    const Eigen::Matrix3d R = boxViewRotation(v);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
    EXPECT_TRUE((R.transpose() * R).isApprox(Eigen::Matrix3d::Identity()));
    EXPECT_EQ(boxViewFromName(boxViewName(v)), v);
    BoxSolution b = part(3, 4, 5, 10, 20, 30).box;
    b.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const BoxSolution back = boxToView(boxToWorld(b, v), v);
    for (int i = 0; i < 8; ++i) EXPECT_NEAR((corner(back, i) - corner(b, i)).norm(), 0.0, 1e-9);
  }
  // The side view looks from +x: a box in front of the viewer there lies at +x in the world.
  const BoxSolution w = boxToWorld(part(0, 0, 50, 1, 1, 1).box, BoxView::Side);
  EXPECT_NEAR(corner(w, 0).x(), 50.0, 1e-12);
  EXPECT_THROW(boxViewFromName("back"), Error);
}

TEST(BoxParts, GapsAndAutomaticConnectionsFormATreeWithDepthsAligned) {
  std::vector<BoxPart> parts = {part(0, 0, 0, 40, 80, 30),   // torso
                                part(42, 50, -40, 50, 12, 12), // arm, 2 px right of the torso, at another depth
                                part(200, 0, 0, 10, 10, 10),  // far away
                                part(94, 50, 0, 40, 10, 10)};  // forearm, touching the arm
  EXPECT_NEAR(partGap(parts[0], parts[1], BoxView::Front), 2.0, 1e-4);
  EXPECT_NEAR(partGap(parts[0], parts[0], BoxView::Front), 0.0, 1e-12);
  EXPECT_NEAR(partGap(parts[0], parts[2], BoxView::Front), 160.0, 1e-3);
  EXPECT_EQ(connectParts(parts), 2);
  EXPECT_EQ(parts[0].parent, -1);
  EXPECT_EQ(parts[1].parent, 0);
  EXPECT_EQ(parts[2].parent, -1);
  EXPECT_EQ(parts[3].parent, 1);
  // The arm's centre moved to the torso's centre depth (15).
  EXPECT_NEAR(parts[1].box.depth + 6.0, 15.0, 1e-9);
  EXPECT_EQ(partPath(parts, 3, 0), (std::vector<int>{3, 1, 0}));
  EXPECT_EQ(partPath(parts, 0, 3), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(partPath(parts, 2, 3), (std::vector<int>{2, 3})); // not connected
  EXPECT_EQ(partNearest(parts, Eigen::Vector2d(100, -55), BoxView::Front), 3);
}

TEST(BoxParts, TiltedBoxesSketchedInOneViewStackAlongTheirTiltWhenJoined) {
  // A column of three boxes leaning 30 degrees towards the viewer (a figure seen
  // from above), each on top of the last, all sketched at depth 0 as a view gives them.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d L(60, 80, 40);
  std::vector<BoxPart> parts(3);
  std::vector<Eigen::Vector3d> truth(3);
  for (int i = 0; i < 3; ++i) {
    truth[static_cast<std::size_t>(i)] = Eigen::Vector3d(0, 0, 0) + R * Eigen::Vector3d(0, 80.0 * i, 0); // F of each
    parts[static_cast<std::size_t>(i)].box.rotation = R;
    parts[static_cast<std::size_t>(i)].box.lengths = L;
    parts[static_cast<std::size_t>(i)].box.originPx = Eigen::Vector2d(truth[static_cast<std::size_t>(i)].x(), -truth[static_cast<std::size_t>(i)].y());
    parts[static_cast<std::size_t>(i)].box.depth = 0;
  }
  EXPECT_EQ(connectParts(parts), 2);
  EXPECT_EQ(parts[1].parent, 0);
  EXPECT_EQ(parts[2].parent, 1);
  // Where each box meets the next: the top face's centre of the lower one and the bottom face's of the upper one.
  const auto faceCentre = [&](int i, double share) {
    const BoxSolution& b = parts[static_cast<std::size_t>(i)].box;
    return Eigen::Vector3d(Eigen::Vector3d(b.originPx.x(), -b.originPx.y(), b.depth) + b.rotation * L.cwiseProduct(Eigen::Vector3d(0.5, share, 0.5)));
  };
  for (int i = 0; i < 2; ++i) {
    const double apart = (faceCentre(i, 1.0) - faceCentre(i + 1, 0.0)).norm();
    // Centres at one depth would leave them 80 sin 30 = 40 px apart at every joint.
    EXPECT_LT(apart, 15.0) << "joint " << i;
  }
  // The whole column leans as drawn: the top box nearer the viewer than the bottom one by most of 2 * 40 px.
  EXPECT_GT(faceCentre(2, 0.5).z() - faceCentre(0, 0.5).z(), 60.0);
}

TEST(BoxParts, PosingAChainMovesItsDescendantsRigidlyAndLeavesTheRestAlone) {
  std::vector<BoxPart> parts = {part(0, 0, 0, 40, 80, 30), part(40, 50, 9, 50, 12, 12), part(90, 50, 9, 40, 12, 12),
                                part(130, 48, 9, 12, 16, 12)}; // torso, upper arm, forearm, hand
  ASSERT_EQ(connectParts(parts), 3);
  // A stroke from the upper arm down and out: the chain is upper arm -> forearm; the hand follows.
  Polyline2 stroke;
  for (int k = 0; k <= 30; ++k) {
    const double t = k / 30.0;
    stroke.points.emplace_back(42 + 60 * t, -(56 - 40 * t * t));
  }
  const PoseOutcome o = poseParts(parts, stroke);
  EXPECT_EQ(o.chain, (std::vector<int>{1, 2}));
  EXPECT_EQ(o.followers, 1);
  EXPECT_LT(o.fit.fitErrorPx, 15.0);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR((corner(o.parts[0].box, i) - corner(parts[0].box, i)).norm(), 0.0, 1e-12); // torso
  EXPECT_FALSE(o.parts[2].box.rotation.isApprox(parts[2].box.rotation, 1e-3)); // the forearm turned
  // The hand in the forearm's frame is where it was.
  const auto local = [](const BoxSolution& frame, const BoxSolution& b) {
    return Eigen::Vector3d(frame.rotation.transpose() * (corner(b, 0) - corner(frame, 0)));
  };
  EXPECT_NEAR((local(o.parts[2].box, o.parts[3].box) - local(parts[2].box, parts[3].box)).norm(), 0.0, 1e-9);
  EXPECT_TRUE((o.parts[2].box.rotation.transpose() * o.parts[3].box.rotation).isApprox(Eigen::Matrix3d::Identity(), 1e-9));
}

TEST(BoxParts, ASplineInTheSideViewSwingsALegOutOfTheFrontPlane) {
  // A leg sketched in the front view: long along y (x = 0..12, y = -100..0, z = 0..12).
  std::vector<BoxPart> parts = {part(0, -100, 0, 12, 100, 12)};
  // In the side view (from +x, view x = world -z) a stroke from the hip going down and towards the viewer of the front view.
  const Eigen::Vector3d hipView = boxViewRotation(BoxView::Side).transpose() * Eigen::Vector3d(6, 0, 6);
  const Eigen::Vector2d hip(hipView.x(), -hipView.y());
  const PoseOutcome o = alignPartsToSpline(parts, {0}, line(hip, hip + Eigen::Vector2d(-60, 80)), BoxView::Side);
  Eigen::Index k = 0;
  o.parts[0].box.lengths.maxCoeff(&k);
  const Eigen::Vector3d bone = o.parts[0].box.rotation.col(k);
  EXPECT_NEAR(bone.x(), 0.0, 1e-9); // turned about the side view's axis (world x) only
  EXPECT_NEAR(std::abs(bone.normalized().dot(Eigen::Vector3d(0, -0.8, 0.6))), 1.0, 1e-3); // along the stroke, out of the front plane
}

TEST(BoxParts, MirrorReflectsCornersAndStaysProper) {
  BoxPart p = part(10, 20, 5, 30, 8, 6);
  p.box.rotation = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1, 0.3).normalized()).toRotationMatrix();
  p.shape = boxMesh(p.box);
  const BoxPart m = mirrorPart(p, -7.0);
  EXPECT_NEAR(m.box.rotation.determinant(), 1.0, 1e-12);
  for (int i = 0; i < 8; ++i) { // every mirrored corner is a corner of the mirrored box
    Eigen::Vector3d c = corner(p.box, i);
    c.x() = -14.0 - c.x();
    double best = 1e9;
    for (int j = 0; j < 8; ++j) best = std::min(best, (corner(m.box, j) - c).norm());
    EXPECT_NEAR(best, 0.0, 1e-9);
  }
  EXPECT_NEAR(meshVolume(m.shape), meshVolume(p.shape), 1e-9); // outward faces still
  expectClosed(m.shape);
}

TEST(BoxParts, RemoveAndCopyKeepTheConnections) {
  std::vector<BoxPart> parts = {part(0, 0, 0, 1, 1, 1), part(1, 0, 0, 1, 1, 1), part(2, 0, 0, 1, 1, 1), part(3, 0, 0, 1, 1, 1)};
  parts[1].parent = 0;
  parts[2].parent = 1;
  parts[3].parent = 2;
  const auto r = removeParts(parts, {1});
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[1].parent, 0); // the child of the removed part joins its parent
  EXPECT_EQ(r[2].parent, 1);
  const auto added = copyParts(parts, {2, 3}, Eigen::Vector3d(0, 10, 0));
  EXPECT_EQ(added, (std::vector<int>{4, 5}));
  EXPECT_EQ(parts[4].parent, 1); // the original's parent (not copied)
  EXPECT_EQ(parts[5].parent, 4); // the copy of its parent
  EXPECT_NEAR(corner(parts[4].box, 0).y() - corner(parts[2].box, 0).y(), 10.0, 1e-12);
  EXPECT_THROW(removeParts(parts, {9}), Error);
}

TEST(BoxParts, SculptingPartsCutsBreaksJoinsStretchesBendsAndExtrudes) {
  // A 40 x 20 x 20 box turned 30 degrees about y, so its front and one side face the viewer.
  BoxPart b = part(0, 0, 0, 40, 20, 20);
  b.box.rotation = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const std::vector<BoxPart> parts = {b};
  const double v0 = 16000.0;
  SculptRequest rq;
  // Cut: a vertical stroke across the front face near its right end keeps the larger piece.
  rq.op = SculptOp::Cut;
  rq.stroke = line({30, -1}, {30, -19});
  SculptOutcome o = sculptParts(parts, rq);
  ASSERT_EQ(o.parts.size(), 1u);
  EXPECT_NEAR(o.volumeBefore, v0, 1e-6);
  EXPECT_GT(o.volumeAfter, 0.5 * v0);
  EXPECT_LT(o.volumeAfter, v0);
  expectClosed(o.parts[0].shape);
  // Break: two closed parts whose volumes add up; the second is joined to the first.
  rq.op = SculptOp::Break;
  o = sculptParts(parts, rq);
  ASSERT_EQ(o.parts.size(), 2u);
  EXPECT_NEAR(meshVolume(o.parts[0].shape) + meshVolume(o.parts[1].shape), v0, 1e-6);
  EXPECT_EQ(o.parts[1].parent, 0);
  // Stretch: the stroke drags the front face (normal (0.5, 0, 0.87)) 10 px to the right: a move of
  // delta along the normal shows as 0.5 delta, so delta = 20 and the extent along the normal goes 20 -> 40.
  rq.op = SculptOp::Stretch;
  rq.stroke = line({30, -10}, {40, -10});
  o = sculptParts(parts, rq);
  EXPECT_NEAR(o.volumeAfter, v0 * (20.0 + 20.0) / 20.0, 1e-6);
  // Join: two overlapping boxes become one solid and one part.
  std::vector<BoxPart> two = {part(0, 0, 0, 10, 10, 10), part(5, 3, 3, 10, 4, 4)};
  two[1].parent = 0;
  rq = SculptRequest();
  rq.op = SculptOp::Join;
  rq.target = 0;
  rq.other = 1;
  o = sculptParts(two, rq);
  ASSERT_EQ(o.parts.size(), 1u);
  EXPECT_NEAR(o.volumeAfter, 1000.0 + 5 * 16.0, 1e-6);
  expectClosed(o.parts[0].shape);
  EXPECT_NEAR(o.parts[0].box.lengths.x(), 15.0, 1e-9); // the box refitted around the union
  rq.other = 0;
  EXPECT_THROW(sculptParts(two, rq), Error);
  // Bend and extrude in the side view: the strokes act in that view's frame.
  std::vector<BoxPart> bar = {part(0, 0, -40, 10, 10, 40)}; // along world z = the side view's -x
  rq = SculptRequest();
  rq.view = BoxView::Side;
  rq.op = SculptOp::Bend;
  rq.stroke.points = {Eigen::Vector2d(-5, -5), Eigen::Vector2d(20, -5), Eigen::Vector2d(35, -25)};
  o = sculptParts(bar, rq);
  EXPECT_NEAR(o.volumeAfter, 4000.0, 1e-6 * 4000);
  expectClosed(o.parts[0].shape);
  EXPECT_NEAR(o.parts[0].shape.V.col(0).minCoeff(), 0.0, 1e-6); // world x untouched by a side-view bend
  EXPECT_NEAR(o.parts[0].shape.V.col(0).maxCoeff(), 10.0, 1e-6);
  rq.op = SculptOp::Extrude;
  rq.stroke.points = {Eigen::Vector2d(20, -5), Eigen::Vector2d(20, -25)}; // from next to the top face (edge-on), 20 px up
  o = sculptParts(bar, rq);
  EXPECT_NEAR(o.volumeAfter, 4000.0 + 40 * 10 * 20, 1e-6);
  EXPECT_NEAR(o.parts[0].shape.V.col(1).maxCoeff(), 30.0, 1e-9); // world y: the top face moved up 20
  expectClosed(o.parts[0].shape);
  rq.target = 3; // no such part
  EXPECT_THROW(sculptParts(bar, rq), Error);
}
