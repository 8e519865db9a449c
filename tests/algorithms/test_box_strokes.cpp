// A box drawn as strokes (box_strokes.h): hand-made drawings whose corners are
// known, the seeded drawing generator's wobble and overshoot, and the drawings
// that are not one box (two boxes, a rectangle, a star, nothing straight).
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "algorithms/boxes/box_strokes.h"
#include "algorithms/core/error.h"
#include "datasets/box_drawings.h"

using namespace sb;

namespace {

Polyline2 line(std::initializer_list<Eigen::Vector2d> pts) {
  Polyline2 l;
  for (const auto& p : pts) l.points.push_back(p);
  return l;
}

// A box in a three-quarter view, seen from above and turned 35 degrees: its view-frame solution.
BoxSolution threeQuarterBox() {
  BoxSolution b;
  b.rotation = (Eigen::AngleAxisd(0.45, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY())).toRotationMatrix();
  b.lengths = Eigen::Vector3d(90, 60, 70);
  b.originPx = Eigen::Vector2d(200, 300);
  return b;
}

// The nine visible edges of `box`, one exact straight stroke each, `overshoot` px past both corners.
std::vector<Polyline2> visibleEdgeStrokes(const BoxSolution& box, double overshoot, const std::string& skip = {}) {
  const auto c = projectBox(box.originPx, box.rotation, box.lengths);
  const char far = hiddenBoxCorner(box);
  std::vector<Polyline2> out;
  for (const auto& [a, b] : boxEdgeLabels()) {
    if (a == far || b == far) continue;
    if (skip == std::string{a, b}) continue;
    const Eigen::Vector2d d = (c.at(b) - c.at(a)).normalized();
    out.push_back(line({c.at(a) - overshoot * d, c.at(b) + overshoot * d}));
  }
  return out;
}

void expectError(const std::vector<Polyline2>& strokes, const std::string& words) {
  try {
    boxFromStrokes(strokes);
    FAIL() << "expected a refusal naming: " << words;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidSketch);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

} // namespace

TEST(BoxStrokes, ExactEdgesWithOvershootGiveTheBoxAndItsCorners) {
  const BoxSolution truth = threeQuarterBox();
  const BoxFromStrokes r = boxFromStrokes(visibleEdgeStrokes(truth, 3.0));
  const BoxComparison cmp = compareBoxes(truth.rotation, truth.lengths, r.box);
  EXPECT_LT(cmp.rotationDeg, 0.05);
  EXPECT_LT(cmp.maxLengthError, 1e-3);
  EXPECT_EQ(r.edges.size(), 9u);
  EXPECT_EQ(r.corners.size(), 7u);
  EXPECT_EQ(r.hidden, 'D');
  EXPECT_FALSE(r.neckerAmbiguous);
  EXPECT_TRUE(r.messages.empty());
  EXPECT_LT(r.lineResidualPx, 0.05);
  // F is the near corner: every edge from it runs away from the viewer.
  for (int i = 0; i < 3; ++i) EXPECT_LT(r.box.rotation.col(i).z(), 0.0) << i;
  // The corners found are the box's projected corners (labels aside): each lies on one of them.
  const auto truthCorners = projectBox(truth.originPx, truth.rotation, truth.lengths);
  for (const auto& [label, p] : r.corners) {
    double nearest = HUGE_VAL;
    for (const auto& [l2, q] : truthCorners) nearest = std::min(nearest, (p - q).norm());
    EXPECT_LT(nearest, 0.05) << label;
  }
}

TEST(BoxStrokes, AHandDrawnCubeInOneOutlineStrokeAndThreeEdges) {
  // A unit-ish cube drawn by hand coordinates: the outline hexagon in one stroke
  // (turning at its corners, closing past its start), the near corner's Y in three.
  const Eigen::Vector2d n(300, 300); // the near corner
  const Eigen::Vector2d a(80, 40), b(-80, 40), up(0, -90);
  const Eigen::Vector2d hex[6] = {n + a, n + a + up, n + up, n + b + up, n + b, n + a + b};
  Polyline2 outline;
  for (int k = 0; k <= 6; ++k) outline.points.push_back(hex[k % 6]);
  outline.points.push_back(hex[0] + 0.1 * (hex[1] - hex[0])); // overshoot past the start
  const std::vector<Polyline2> strokes = {outline, line({n + Eigen::Vector2d(-2, 3), n + a + Eigen::Vector2d(3, 1)}),
                                          line({n, n + b}), line({n + Eigen::Vector2d(0, 2), n + up + Eigen::Vector2d(0, -3)})};
  const BoxFromStrokes r = boxFromStrokes(strokes);
  EXPECT_EQ(r.corners.size(), 7u);
  EXPECT_LT((r.corners.at('F') - n).norm(), 3.5); // the near corner, where the Y's strokes (drawn up to 3 px off) meet
  EXPECT_EQ(r.hidden, 'D');
  // The closed form of these image edges (view frame y up): a = (80, -40),
  // b = (-80, -40), up = (0, 90) give p = -4800, q = r = -3600, depths
  // sqrt(4800), sqrt(4800), 3600 / sqrt(4800): lengths 113.1, 113.1 and 103.9,
  // y being the vertical edge.
  EXPECT_NEAR(r.box.lengths.y(), 103.9, 2.0);
  EXPECT_NEAR(r.box.lengths.x(), 113.1, 2.0);
  EXPECT_NEAR(r.box.lengths.z(), 113.1, 2.0);
  EXPECT_LT(r.lineResidualPx, 1.5);
  const auto fitted = projectBox(r.box.originPx, r.box.rotation, r.box.lengths);
  EXPECT_LT((fitted.at('E') - (n + up)).norm(), 3.0);
}

TEST(BoxStrokes, WobblyOvershootingDrawingsOfDrawableBoxesAreReadWithin5DegreesAnd5Percent) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> len(30, 120);
  BoxDrawingStyle style;
  style.wobblePx = 1.5;
  int drawn = 0, ok = 0;
  while (drawn < 40) {
    BoxSolution b;
    b.rotation = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
    b.lengths = Eigen::Vector3d(len(rng), len(rng), len(rng));
    b.originPx = Eigen::Vector2d(256, 256);
    if (!boxIsDrawable(b)) continue;
    ++drawn;
    try {
      const BoxFromStrokes r = boxFromStrokes(drawBoxStrokes(b, style, rng));
      const BoxComparison c = compareBoxes(b.rotation, b.lengths, r.box);
      ok += c.rotationDeg < 5 && c.maxLengthError < 0.05;
    } catch (const Error&) {
    }
  }
  // 35 of these 40 (`sketchbench bench boxes` measures the rate on 478 boxes):
  // the rest are boxes whose short edges' wobble tilts them by a few degrees,
  // which the orthographic lift turns into more than 5% of length.
  EXPECT_GE(ok, 33) << ok << " of " << drawn;
}

TEST(BoxStrokes, AnUndrawnEdgeIsNamedAndInferred) {
  const BoxSolution truth = threeQuarterBox();
  const auto c = projectBox(truth.originPx, truth.rotation, truth.lengths);
  const char far = hiddenBoxCorner(truth);
  char near = 'F';
  for (const auto& [label, p] : c)
    if ((boxCornerOffset(label) + boxCornerOffset(far)) == Eigen::Vector3i(1, 1, 1)) near = label;
  // An outline edge: neither at the hidden corner nor at the near one.
  std::pair<char, char> skipped{0, 0};
  for (const auto& [a, b] : boxEdgeLabels())
    if (a != far && b != far && a != near && b != near) skipped = {a, b};
  ASSERT_NE(skipped.first, 0);
  const BoxFromStrokes r = boxFromStrokes(visibleEdgeStrokes(truth, 3.0, std::string{skipped.first, skipped.second}));
  EXPECT_EQ(r.edges.size(), 8u);
  EXPECT_EQ(r.corners.size(), 7u);
  // The corner left with one edge is placed by its stroke's end, 3 px past it: a fraction of a degree.
  EXPECT_LT(compareBoxes(truth.rotation, truth.lengths, r.box).rotationDeg, 0.5);
  // The message names the undrawn edge by the labels the drawing's corners got.
  const auto labelAt = [&](const Eigen::Vector2d& p) {
    char best = 0;
    double d = HUGE_VAL;
    for (const auto& [label, q] : r.corners)
      if ((q - p).norm() < d) d = (q - p).norm(), best = label;
    return best;
  };
  const char la = labelAt(c.at(skipped.first)), lb = labelAt(c.at(skipped.second));
  ASSERT_EQ(r.messages.size(), 1u);
  const std::string& m = r.messages[0];
  EXPECT_NE(m.find("was not drawn"), std::string::npos) << m;
  EXPECT_TRUE(m.find(std::string{la, lb}) != std::string::npos || m.find(std::string{lb, la}) != std::string::npos) << m << " " << la << lb;
}

TEST(BoxStrokes, AllTwelveEdgesLeaveTheNeckerReversalOpen) {
  const BoxSolution truth = threeQuarterBox();
  const auto c = projectBox(truth.originPx, truth.rotation, truth.lengths);
  std::vector<Polyline2> strokes;
  for (const auto& [a, b] : boxEdgeLabels()) strokes.push_back(line({c.at(a), c.at(b)}));
  const BoxFromStrokes r = boxFromStrokes(strokes);
  EXPECT_TRUE(r.neckerAmbiguous);
  EXPECT_EQ(r.hidden, 0);
  EXPECT_EQ(r.corners.size(), 8u);
  // Both readings project onto the drawing; one of them is the truth.
  const double answer = compareBoxes(truth.rotation, truth.lengths, r.box).rotationDeg;
  const double alternative = compareBoxes(truth.rotation, truth.lengths, r.alternative).rotationDeg;
  EXPECT_LT(std::min(answer, alternative), 0.05);
  EXPECT_GT(std::max(answer, alternative), 1.0);
}

TEST(BoxStrokes, DrawingsThatAreNotOneBoxAreRefusedWithTheReason) {
  expectError({}, "no straight edge");
  expectError({line({{10, 10}, {12, 11}})}, "no straight edge");
  // Two boxes side by side.
  BoxSolution left = threeQuarterBox(), right = threeQuarterBox();
  right.originPx.x() += 400;
  std::vector<Polyline2> two = visibleEdgeStrokes(left, 3.0);
  for (const auto& s : visibleEdgeStrokes(right, 3.0)) two.push_back(s);
  expectError(two, "2 separate drawings");
  // A rectangle: two directions only.
  expectError({line({{100, 100}, {300, 100}}), line({{300, 100}, {300, 200}}), line({{300, 200}, {100, 200}}), line({{100, 200}, {100, 100}})},
              "only two directions");
  // A five-pointed star's five directions.
  Polyline2 star;
  for (int k = 0; k <= 5; ++k) {
    const double t = 2 * M_PI * (2 * k % 5) / 5.0;
    star.points.emplace_back(300 + 100 * std::sin(t), 300 - 100 * std::cos(t));
  }
  expectError({star}, "more than three directions");
}

TEST(BoxStrokes, ComparisonIgnoresTheLabelsButNotTheShape) {
  const BoxSolution truth = threeQuarterBox();
  BoxSolution relabelled = truth;
  // x -> y, y -> -x: a proper relabelling of the same box.
  relabelled.rotation.col(0) = truth.rotation.col(1);
  relabelled.rotation.col(1) = -truth.rotation.col(0);
  relabelled.lengths = Eigen::Vector3d(truth.lengths.y(), truth.lengths.x(), truth.lengths.z());
  const BoxComparison same = compareBoxes(truth.rotation, truth.lengths, relabelled);
  EXPECT_LT(same.rotationDeg, 1e-6);
  EXPECT_LT(same.maxLengthError, 1e-12);
  BoxSolution longer = truth;
  longer.lengths.z() *= 1.1;
  EXPECT_NEAR(compareBoxes(truth.rotation, truth.lengths, longer).maxLengthError, 0.1, 1e-12);
}
