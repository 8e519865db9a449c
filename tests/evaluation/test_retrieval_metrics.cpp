// The retrieval measures on tiny hand-made rankings whose values are computed
// by hand (EVALUATION.md: "Test the implementation on tiny hand-made rankings").
#include <cmath>

#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "evaluation/retrieval_metrics.h"

using namespace sb;

// Ranked list G = 1 0 1 0 0 1 with n = 3 relevant items:
// NN 1; FT (1 + 0 + 1) / 3; ST over min(6, 6) = 3 / 3; E: c = 3, P = 3/32, R = 1 -> 6/35;
// DCG (1 + 1/log2 3 + 1/log2 6) / (1 + 1 + 1/log2 3); AP (1/1 + 2/3 + 3/6) / 3;
// PR: p = (1, 2/3, 1/2); at r = 1 (j = 20) xx = 2 -> 1/2; at r = 0.5 xx = 0.5 -> 1 + 0.5 (2/3 - 1);
// valid from j = 7 (n >= 20 / j), at r = 0.35 xx = 0.05 -> 1 - 0.05 / 3.
TEST(RetrievalMetrics, AHandMadeRanking) {
  const QueryScores s = scoreRanking({1, 0, 1, 0, 0, 1}, 3);
  EXPECT_EQ(s.nn, 1.0);
  EXPECT_NEAR(s.ft, 2.0 / 3, 1e-15);
  EXPECT_NEAR(s.st, 1.0, 1e-15);
  EXPECT_NEAR(s.e, 6.0 / 35, 1e-15);
  EXPECT_NEAR(s.dcg, (1 + 1 / std::log2(3.0) + 1 / std::log2(6.0)) / (2 + 1 / std::log2(3.0)), 1e-15);
  EXPECT_NEAR(s.ap, (1 + 2.0 / 3 + 0.5) / 3, 1e-15);
  EXPECT_NEAR(s.pr[19], 0.5, 1e-15);
  EXPECT_NEAR(s.pr[9], 1 + 0.5 * (2.0 / 3 - 1), 1e-15);
  EXPECT_FALSE(s.prValid[5]); // j = 6: 3 < 20 / 6
  EXPECT_TRUE(s.prValid[6]);
  EXPECT_NEAR(s.pr[6], 1 - 0.05 / 3, 1e-12);
  // Nothing relevant found in the top 32: E = 0; a miss first: NN = 0.
  std::vector<char> late(40, 0);
  late[35] = 1;
  const QueryScores l = scoreRanking(late, 1);
  EXPECT_EQ(l.e, 0.0);
  EXPECT_EQ(l.nn, 0.0);
  EXPECT_NEAR(l.ap, 1.0 / 36, 1e-15);
  EXPECT_THROW(scoreRanking({1, 0}, 0), Error);
  EXPECT_THROW(scoreRanking({}, 1), Error);
}

// Two classes on a line, 0 1 2 | 10 11 12.5: every query finds its class first.
// After swapping one item's place, the query at 2 has G = 1 0 1 0 0 (2 -> 1 then 5.5 ...).
TEST(RetrievalMetrics, DistanceMatricesAveragedOverQueries) {
  const auto matrix = [](const std::vector<double>& x) {
    Eigen::MatrixXd D(x.size(), x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = 0; j < x.size(); ++j) D(i, j) = std::abs(x[i] - x[j]);
    return D;
  };
  const std::vector<int> cls = {0, 0, 0, 1, 1, 1};
  const RetrievalSummary perfect = evaluateRetrieval(matrix({0, 1, 2, 10, 11, 12.5}), cls);
  EXPECT_EQ(perfect.queries, 6);
  EXPECT_NEAR(perfect.nn, 1.0, 1e-15);
  EXPECT_NEAR(perfect.ft, 1.0, 1e-15);
  EXPECT_NEAR(perfect.dcg, 1.0, 1e-15);
  EXPECT_NEAR(perfect.map, 1.0, 1e-15);
  EXPECT_NEAR(bullseye(matrix({0, 1, 2, 10, 11, 12.5}), cls, 3), 1.0, 1e-15);
  const auto k = kimiaRanks(matrix({0, 1, 2, 10, 11, 12.5}), cls);
  EXPECT_EQ(k[0], 6);
  EXPECT_EQ(k[1], 6);
  EXPECT_EQ(k[2], 0);
  // Class 0 at x = 0, 1, 6 and class 1 at 5, 10, 11; the rankings by hand (ties by index):
  // q0: 1 5 6 10 11 -> G 1 0 1 0 0; q1: 0 5 6 .. -> 1 0 1 0 0; q2 (x = 6): 5 10 1 11 0 -> 0 0 1 0 1;
  // q3 (x = 5): 6 1 0 10 11 -> 0 0 0 1 1; q4: 11 6 5 1 0 -> 1 0 1 0 0; q5: 10 6 5 1 0 -> 1 0 1 0 0.
  const std::vector<double> x = {0, 1, 6, 5, 10, 11};
  const RetrievalSummary mixed = evaluateRetrieval(matrix(x), cls);
  const std::vector<std::vector<char>> G = {{1, 0, 1, 0, 0}, {1, 0, 1, 0, 0}, {0, 0, 1, 0, 1},
                                            {0, 0, 0, 1, 1}, {1, 0, 1, 0, 0}, {1, 0, 1, 0, 0}};
  double nn = 0, ft = 0, ap = 0, dcg = 0;
  for (const auto& g : G) {
    const QueryScores s = scoreRanking(g, 2);
    nn += s.nn / 6, ft += s.ft / 6, ap += s.ap / 6, dcg += s.dcg / 6;
  }
  EXPECT_NEAR(nn, 4.0 / 6, 1e-15);
  EXPECT_NEAR(ft, 1.0 / 3, 1e-15);
  EXPECT_NEAR(mixed.nn, nn, 1e-15);
  EXPECT_NEAR(mixed.ft, ft, 1e-15);
  EXPECT_NEAR(mixed.map, ap, 1e-15);
  EXPECT_NEAR(mixed.dcg, dcg, 1e-15);
  EXPECT_EQ(mixed.prQueries[19], 6); // n = 2: only the levels j >= 10 are defined
  EXPECT_EQ(mixed.prQueries[8], 0);
  EXPECT_NEAR(bullseye(matrix(x), cls, 3), (2 + 2 + 1 + 1 + 2 + 2) / 18.0, 1e-15); // itself + the next two
  // Macro equals micro when every class has as many queries.
  RetrievalOptions macro;
  macro.macro = true;
  EXPECT_NEAR(evaluateRetrieval(matrix(x), cls, macro).ft, mixed.ft, 1e-12);
  // Sketch queries: n = |C|, the query not among the targets.
  RetrievalOptions sketch;
  sketch.sketchQueries = true;
  Eigen::MatrixXd Q(1, 6);
  Q << 0.1, 0.2, 0.3, 5, 6, 7; // a class-0 sketch finds the three class-0 targets first
  const RetrievalSummary sq = evaluateRetrieval(Q, {0}, cls, sketch);
  EXPECT_EQ(sq.queries, 1);
  EXPECT_NEAR(sq.ft, 1.0, 1e-15);
  EXPECT_THROW(evaluateRetrieval(Eigen::MatrixXd(2, 3), {0, 1}), Error);
  // Classes of two or fewer are skipped.
  EXPECT_EQ(evaluateRetrieval(matrix({0, 1, 5}), {0, 0, 1}).queries, 0);
}
