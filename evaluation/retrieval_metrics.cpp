#include "evaluation/retrieval_metrics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "algorithms/core/error.h"

namespace sb {

namespace {

// Targets ordered by distance from row q (ties by index), `skip` left out (-1: none).
std::vector<int> ranking(const Eigen::MatrixXd& D, int q, int skip) {
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(D.cols()));
  for (int t = 0; t < D.cols(); ++t)
    if (t != skip) order.push_back(t);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return D(q, a) < D(q, b); });
  return order;
}

void checkMatrix(const Eigen::MatrixXd& D, std::size_t rows, std::size_t cols, const char* what) {
  if (static_cast<std::size_t>(D.rows()) != rows || static_cast<std::size_t>(D.cols()) != cols)
    throw Error(ErrorCode::InvalidArgument, std::string(what) + ": the distance matrix does not match the class lists");
  if (!D.allFinite()) throw Error(ErrorCode::InvalidArgument, std::string(what) + ": the distance matrix has non-finite entries");
}

} // namespace

QueryScores scoreRanking(const std::vector<char>& G, int n) {
  if (n < 1) throw Error(ErrorCode::InvalidArgument, "retrieval: a query needs at least one relevant item");
  if (G.empty()) throw Error(ErrorCode::InvalidArgument, "retrieval: an empty ranked list");
  const int L = static_cast<int>(G.size());
  QueryScores s;
  s.nn = G[0];
  int c = 0;
  for (int i = 0; i < std::min(n, L); ++i) c += G[i];
  s.ft = static_cast<double>(c) / n;
  c = 0;
  for (int i = 0; i < std::min(2 * n, L); ++i) c += G[i];
  s.st = static_cast<double>(c) / n;
  c = 0;
  for (int i = 0; i < std::min(32, L); ++i) c += G[i];
  if (c > 0) {
    const double P = c / 32.0, R = static_cast<double>(c) / n;
    s.e = 2.0 / (1.0 / P + 1.0 / R);
  }
  double dcg = G[0], ideal = 1;
  for (int i = 2; i <= L; ++i) dcg += G[i - 1] / std::log2(static_cast<double>(i));
  for (int j = 2; j <= n; ++j) ideal += 1.0 / std::log2(static_cast<double>(j));
  s.dcg = dcg / ideal;
  std::vector<double> p; // precision at the k-th relevant hit
  for (int i = 0; i < L; ++i)
    if (G[i]) p.push_back(static_cast<double>(p.size() + 1) / (i + 1));
  double apSum = 0;
  for (double v : p) apSum += v;
  s.ap = apSum / n;
  for (int j = 1; j <= 20; ++j) {
    s.prValid[j - 1] = n >= 2 && n * j >= 20;
    if (!s.prValid[j - 1]) continue;
    const double xx = j / 20.0 * n - 1;
    const int x1 = static_cast<int>(std::floor(xx));
    const double dx = xx - x1;
    const auto at = [&](int k) { return k < static_cast<int>(p.size()) ? p[static_cast<std::size_t>(k)] : 0.0; };
    s.pr[j - 1] = x1 + 1 < n ? at(x1) + dx * (at(x1 + 1) - at(x1)) : at(x1);
  }
  return s;
}

RetrievalSummary evaluateRetrieval(const Eigen::MatrixXd& D, const std::vector<int>& qc, const std::vector<int>& tc,
                                   const RetrievalOptions& o) {
  checkMatrix(D, qc.size(), tc.size(), "retrieval");
  if (!o.sketchQueries && D.rows() != D.cols()) throw Error(ErrorCode::InvalidArgument, "retrieval: a square matrix unless the queries are sketches");
  std::map<int, int> size;
  for (int c : tc) ++size[c];
  struct Acc {
    double nn = 0, ft = 0, st = 0, e = 0, dcg = 0, ap = 0;
    std::array<double, 20> pr{};
    std::array<int, 20> prCount{};
    int queries = 0;
  };
  std::map<int, Acc> perClass;
  Acc all;
  const auto add = [](Acc& a, const QueryScores& s) {
    a.nn += s.nn, a.ft += s.ft, a.st += s.st, a.e += s.e, a.dcg += s.dcg, a.ap += s.ap;
    for (int j = 0; j < 20; ++j)
      if (s.prValid[j]) a.pr[j] += s.pr[j], ++a.prCount[j];
    ++a.queries;
  };
  for (int q = 0; q < D.rows(); ++q) {
    const int cls = qc[static_cast<std::size_t>(q)];
    const int classSize = size.count(cls) ? size[cls] : 0;
    if (classSize + (o.sketchQueries ? 1 : 0) < o.minClassSize) continue; // |C| <= 2: skipped
    const int n = o.sketchQueries ? classSize : classSize - 1;
    if (n < 1) continue;
    const std::vector<int> order = ranking(D, q, o.sketchQueries ? -1 : q);
    std::vector<char> G(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) G[i] = tc[static_cast<std::size_t>(order[i])] == cls;
    const QueryScores s = scoreRanking(G, n);
    add(all, s);
    add(perClass[cls], s);
  }
  RetrievalSummary r;
  r.queries = all.queries;
  r.prQueries = all.prCount;
  if (all.queries == 0) return r;
  const auto finish = [](const Acc& a, RetrievalSummary& out, double weight) {
    out.nn += weight * a.nn / a.queries, out.ft += weight * a.ft / a.queries, out.st += weight * a.st / a.queries;
    out.e += weight * a.e / a.queries, out.dcg += weight * a.dcg / a.queries, out.map += weight * a.ap / a.queries;
  };
  if (o.macro) {
    for (const auto& [c, a] : perClass) finish(a, r, 1.0 / perClass.size());
    for (int j = 0; j < 20; ++j) {
      double sum = 0;
      int classes = 0;
      for (const auto& [c, a] : perClass)
        if (a.prCount[j] > 0) sum += a.pr[j] / a.prCount[j], ++classes;
      r.pr[j] = classes ? sum / classes : 0.0;
    }
  } else {
    finish(all, r, 1.0);
    for (int j = 0; j < 20; ++j) r.pr[j] = all.prCount[j] ? all.pr[j] / all.prCount[j] : 0.0;
  }
  return r;
}

RetrievalSummary evaluateRetrieval(const Eigen::MatrixXd& D, const std::vector<int>& classes, const RetrievalOptions& o) {
  return evaluateRetrieval(D, classes, classes, o);
}

double bullseye(const Eigen::MatrixXd& D, const std::vector<int>& classes, int top) {
  checkMatrix(D, classes.size(), classes.size(), "bull's-eye");
  if (top < 1) throw Error(ErrorCode::InvalidArgument, "bull's-eye: top must be positive");
  std::map<int, int> size;
  for (int c : classes) ++size[c];
  long long hits = 0, possible = 0;
  for (int q = 0; q < D.rows(); ++q) {
    std::vector<int> order = ranking(D, q, q);
    order.insert(order.begin(), q); // itself included, first
    for (int i = 0; i < std::min<int>(top, static_cast<int>(order.size())); ++i) hits += classes[static_cast<std::size_t>(order[i])] == classes[static_cast<std::size_t>(q)];
    possible += size[classes[static_cast<std::size_t>(q)]];
  }
  return possible ? static_cast<double>(hits) / possible : 0.0;
}

std::array<int, 10> kimiaRanks(const Eigen::MatrixXd& D, const std::vector<int>& classes) {
  checkMatrix(D, classes.size(), classes.size(), "Kimia ranks");
  std::array<int, 10> r{};
  for (int q = 0; q < D.rows(); ++q) {
    const std::vector<int> order = ranking(D, q, q);
    for (int i = 0; i < 10 && i < static_cast<int>(order.size()); ++i) r[i] += classes[static_cast<std::size_t>(order[i])] == classes[static_cast<std::size_t>(q)];
  }
  return r;
}

} // namespace sb
