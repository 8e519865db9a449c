#pragma once
// Retrieval measures (EVALUATION.md, "Retrieval measures" and "2D protocols";
// Shilane et al. 2004's psbTable / psbPlot): per query NN, first and second
// tier, e-measure, DCG, average precision and the 20-point precision-recall
// curve; their micro or macro averages over a distance matrix; the MPEG-7 /
// Tari bull's-eye and the Kimia-99 ranks.
#include <array>
#include <vector>

#include <Eigen/Core>

namespace sb {

struct QueryScores {
  double nn = 0, ft = 0, st = 0, e = 0, dcg = 0, ap = 0;
  std::array<double, 20> pr{};   // precision at recall j / 20, j = 1..20
  std::array<char, 20> prValid{}; // whether the query counts at that level (n >= 2 and n >= 20 / j)
};

// One ranked list (the query excluded): relevant[i] = G_(i+1); n = the number of
// relevant items in the whole list (|C| - 1, or |C| for sketch queries). Throws
// sb::Error for n < 1 or an empty list.
QueryScores scoreRanking(const std::vector<char>& relevant, int n);

struct RetrievalOptions {
  bool macro = false;       // average per class first, then over classes
  bool sketchQueries = false; // queries are not in the targets: n = |C| (evaluateRetrieval with a Q x T matrix)
  int minClassSize = 3;     // classes with |C| <= 2 are skipped (EVALUATION.md)
};

struct RetrievalSummary {
  double nn = 0, ft = 0, st = 0, e = 0, dcg = 0, map = 0;
  std::array<double, 20> pr{}; // averaged over the queries valid at each level
  std::array<int, 20> prQueries{}; // how many queries count at each level (0: the level is undefined here)
  int queries = 0;
};

// A square distance matrix over one set (each item queries the others), or,
// with options.sketchQueries, queries x targets with their own classes. Ties
// are broken by target index (stable). Throws sb::Error on mismatched sizes.
RetrievalSummary evaluateRetrieval(const Eigen::MatrixXd& distances, const std::vector<int>& queryClasses,
                                   const std::vector<int>& targetClasses, const RetrievalOptions& options = {});
RetrievalSummary evaluateRetrieval(const Eigen::MatrixXd& distances, const std::vector<int>& classes, const RetrievalOptions& options = {});

// Bull's-eye: for each item, the same-class items among its `top` nearest, itself
// included, summed and divided by the sum of the class sizes (1400 x 20 on MPEG-7).
double bullseye(const Eigen::MatrixXd& distances, const std::vector<int>& classes, int top = 40);

// Kimia-99: correct matches at ranks 1..10 (the query excluded) summed over the queries.
std::array<int, 10> kimiaRanks(const Eigen::MatrixXd& distances, const std::vector<int>& classes);

} // namespace sb
