// A box read from its drawn edges (box_strokes.h). The cuboid fit to the
// stroke points uses Ceres, kept in this .cpp (ARCHITECTURE.md, build speed).
#include "algorithms/boxes/box_strokes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "algorithms/boxes/cuboid_params.h"
#include "algorithms/boxes/small_dense_solve.h"
#include "algorithms/core/error.h"

namespace sb {

namespace {

using Points = std::vector<Eigen::Vector2d>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kResamplePx = 1.5;

[[noreturn]] void refuse(const std::string& why) { throw Error(ErrorCode::InvalidSketch, "box strokes: " + why); }

std::string px(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "(" << std::lround(p.x()) << ", " << std::lround(p.y()) << ") px";
  return s.str();
}

// Points every kResamplePx along the polyline, so every length of stroke weighs the same.
Points resample(const Polyline2& line) {
  Points out;
  if (line.points.empty()) return out;
  out.push_back(line.points.front());
  double carry = 0;
  for (std::size_t i = 1; i < line.points.size(); ++i) {
    const Eigen::Vector2d a = line.points[i - 1], b = line.points[i];
    const double len = (b - a).norm();
    double t = kResamplePx - carry;
    while (t <= len) {
      out.push_back(a + (b - a) * (t / len));
      t += kResamplePx;
    }
    carry = len - (t - kResamplePx);
  }
  if ((out.back() - line.points.back()).norm() > 0.25 * kResamplePx) out.push_back(line.points.back());
  return out;
}

void douglasPeucker(const Points& p, std::size_t i, std::size_t j, double tol, std::vector<std::size_t>& cuts) {
  if (j <= i + 1) return;
  const Eigen::Vector2d d = p[j] - p[i];
  const double len = d.norm();
  double worst = -1;
  std::size_t at = i;
  for (std::size_t k = i + 1; k < j; ++k) {
    const Eigen::Vector2d v = p[k] - p[i];
    const double dist = len > 1e-12 ? std::abs(d.x() * v.y() - d.y() * v.x()) / len : v.norm();
    if (dist > worst) worst = dist, at = k;
  }
  if (worst <= tol) return;
  douglasPeucker(p, i, at, tol, cuts);
  cuts.push_back(at);
  douglasPeucker(p, at, j, tol, cuts);
}

struct Line {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(), dir = Eigen::Vector2d::UnitX();
  double t0 = 0, t1 = 0;  // the points' extent along dir
  double maxDev = 0;      // largest distance of a point from the line
  Eigen::Vector2d normal() const { return {-dir.y(), dir.x()}; }
  Eigen::Vector2d end(int s) const { return centre + (s ? t1 : t0) * dir; }
  double length() const { return t1 - t0; }
};

// Total least squares: the principal direction of the points' scatter.
Line fitLine(const Points& p) {
  Line l;
  for (const auto& q : p) l.centre += q;
  l.centre /= static_cast<double>(std::max<std::size_t>(p.size(), 1));
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  for (const auto& q : p) S += (q - l.centre) * (q - l.centre).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
  l.dir = es.eigenvectors().col(1).normalized();
  l.t0 = HUGE_VAL, l.t1 = -HUGE_VAL;
  for (const auto& q : p) {
    const double t = (q - l.centre).dot(l.dir);
    l.t0 = std::min(l.t0, t), l.t1 = std::max(l.t1, t);
    l.maxDev = std::max(l.maxDev, std::abs((q - l.centre).dot(l.normal())));
  }
  return l;
}

struct Piece {
  Points points;
  Line line;
};

// Angle of a direction modulo 180 degrees, in [0, pi).
double lineAngle(const Eigen::Vector2d& d) {
  double a = std::atan2(d.y(), d.x());
  if (a < 0) a += kPi;
  if (a >= kPi) a -= kPi;
  return a;
}
double angleDiff(double a, double b) { // of two line angles, in [0, pi/2]
  double d = std::fmod(std::abs(a - b), kPi);
  return std::min(d, kPi - d);
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) { return parent[static_cast<std::size_t>(i)] == i ? i : parent[static_cast<std::size_t>(i)] = find(parent[static_cast<std::size_t>(i)]); }
  void unite(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

char labelOfOffset(int bits) { // bit 0: x, bit 1: y, bit 2: z
  static const char labels[8] = {'F', 'G', 'E', 'H', 'B', 'C', 'A', 'D'};
  return labels[bits & 7];
}

// Edge lines of the fit: the stroke points of one edge, and dangling corners' stroke ends.
struct EdgeLineResidual {
  Eigen::Vector3d from, to; // corner offsets, edge units
  Eigen::Vector2d point;    // view frame (y up)
  template <class T> bool operator()(const T* w, const T* len, const T* origin, T* res) const {
    T pa[3], pb[3];
    const T la[3] = {T(from.x()) * len[0], T(from.y()) * len[1], T(from.z()) * len[2]};
    const T lb[3] = {T(to.x()) * len[0], T(to.y()) * len[1], T(to.z()) * len[2]};
    ceres::AngleAxisRotatePoint(w, la, pa);
    ceres::AngleAxisRotatePoint(w, lb, pb);
    const T dx = pb[0] - pa[0], dy = pb[1] - pa[1];
    const T n = ceres::sqrt(dx * dx + dy * dy + T(1e-12));
    const T vx = T(point.x()) - (origin[0] + pa[0]), vy = T(point.y()) - (origin[1] + pa[1]);
    res[0] = (dx * vy - dy * vx) / n;
    return true;
  }
};
struct CornerAlongResidual { // a dangling corner: its distance from the stroke's end along the edge
  Eigen::Vector3d corner, other;
  Eigen::Vector2d end;
  template <class T> bool operator()(const T* w, const T* len, const T* origin, T* res) const {
    T pc[3], po[3];
    const T lc[3] = {T(corner.x()) * len[0], T(corner.y()) * len[1], T(corner.z()) * len[2]};
    const T lo[3] = {T(other.x()) * len[0], T(other.y()) * len[1], T(other.z()) * len[2]};
    ceres::AngleAxisRotatePoint(w, lc, pc);
    ceres::AngleAxisRotatePoint(w, lo, po);
    const T dx = pc[0] - po[0], dy = pc[1] - po[1];
    const T n = ceres::sqrt(dx * dx + dy * dy + T(1e-12));
    res[0] = ((origin[0] + pc[0] - T(end.x())) * dx + (origin[1] + pc[1] - T(end.y())) * dy) / n;
    return true;
  }
};

struct LabelledEdge {
  char from, to;
  const Points* points;
};

// The cuboid fitted to the edges' stroke points, started from `start`.
BoxSolution fitToStrokes(const std::vector<LabelledEdge>& edges, const std::map<char, Eigen::Vector2d>& danglingEnds,
                         const BoxSolution& start, double* lineRms) {
  CuboidParams x(start);
  double* w = x.w;
  double* len = x.len;
  double* origin = x.origin;
  ceres::Problem problem;
  int lineResiduals = 0;
  for (const auto& e : edges) {
    const Eigen::Vector3d a = boxCornerOffset(e.from).cast<double>(), b = boxCornerOffset(e.to).cast<double>();
    for (const auto& p : *e.points) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<EdgeLineResidual, 1, 3, 3, 2>(new EdgeLineResidual{a, b, {p.x(), -p.y()}}),
                               new ceres::HuberLoss(2.0), w, len, origin);
      ++lineResiduals;
    }
  }
  for (const auto& [corner, endPx] : danglingEnds) {
    // The one edge at a dangling corner: its neighbour along that edge is any drawn edge's other corner.
    for (const auto& e : edges) {
      if (e.from != corner && e.to != corner) continue;
      const char other = e.from == corner ? e.to : e.from;
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CornerAlongResidual, 1, 3, 3, 2>(new CornerAlongResidual{
                                   boxCornerOffset(corner).cast<double>(), boxCornerOffset(other).cast<double>(), {endPx.x(), -endPx.y()}}),
                               new ceres::HuberLoss(3.0), w, len, origin);
      break;
    }
  }
  for (int i = 0; i < 3; ++i) problem.SetParameterLowerBound(len, i, 1e-3);
  const SmallDenseSummary sum = solveSmallDense(problem, {100, false});
  if (!sum.usable) throw Error(ErrorCode::NumericalFailure, "box strokes: the cuboid fit did not converge: " + sum.report);
  BoxSolution s = x.solution(start);
  // RMS distance of the stroke points from their projected edges.
  const auto proj = projectBox(s.originPx, s.rotation, s.lengths);
  double sq = 0;
  for (const auto& e : edges) {
    const Eigen::Vector2d a = proj.at(e.from), d = (proj.at(e.to) - a).normalized();
    for (const auto& p : *e.points) {
      const Eigen::Vector2d v = p - a;
      sq += std::pow(d.x() * v.y() - d.y() * v.x(), 2);
    }
  }
  s.residualPx = lineResiduals ? std::sqrt(sq / lineResiduals) : 0.0;
  if (lineRms) *lineRms = s.residualPx;
  return s;
}

// The indices of the points on their convex hull (Andrew's monotone chain).
std::set<std::size_t> convexHullVertices(const std::vector<Eigen::Vector2d>& p) {
  std::vector<std::size_t> idx(p.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && p[a].y() < p[b].y()); });
  const auto turn = [&](std::size_t o, std::size_t a, std::size_t b) {
    const Eigen::Vector2d u = p[a] - p[o], v = p[b] - p[o];
    return u.x() * v.y() - u.y() * v.x();
  };
  std::vector<std::size_t> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  for (std::size_t i = idx.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && turn(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  return std::set<std::size_t>(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(k));
}

// Depth (towards the viewer) of a corner of a solution, F at 0.
double cornerDepth(const BoxSolution& s, char c) { return (s.rotation * s.lengths.cwiseProduct(boxCornerOffset(c).cast<double>())).z(); }

} // namespace

const std::vector<std::pair<char, char>>& boxEdgeLabels() {
  static const std::vector<std::pair<char, char>> edges = {{'F', 'G'}, {'F', 'E'}, {'F', 'B'}, {'G', 'H'}, {'G', 'C'}, {'E', 'H'},
                                                           {'E', 'A'}, {'B', 'C'}, {'B', 'A'}, {'H', 'D'}, {'C', 'D'}, {'A', 'D'}};
  return edges;
}

namespace {
BoxFromStrokes readBox(const std::vector<Polyline2>& strokes, const BoxStrokeParams& params);
} // namespace

BoxFromStrokes boxFromStrokes(const std::vector<Polyline2>& strokes, const BoxStrokeParams& params) {
  try {
    return readBox(strokes, params);
  } catch (const Error& first) {
    // A corner between two short edges whose directions differ little can read
    // as one straight piece, leaving the drawing without a direction or a
    // corner. Read once more with straightness and same-line tolerances at
    // 60%, which cut such a corner; the first reading's reason stands if that
    // fails too.
    if (first.code() != ErrorCode::InvalidSketch) throw;
    BoxStrokeParams finer = params;
    finer.straightnessPx *= 0.6;
    finer.sameLinePx *= 0.6;
    try {
      return readBox(strokes, finer);
    } catch (const Error&) {
      throw first;
    }
  }
}

namespace {
BoxFromStrokes readBox(const std::vector<Polyline2>& strokes, const BoxStrokeParams& params) {
  BoxFromStrokes out;
  // 1. Straight pieces of every stroke.
  std::vector<Piece> pieces;
  for (const auto& s : strokes) {
    for (const auto& p : s.points)
      if (!p.allFinite()) refuse("a stroke has a point that is not finite");
    const Points p = resample(s);
    if (p.size() < 2) continue;
    std::vector<std::size_t> cuts{0};
    douglasPeucker(p, 0, p.size() - 1, params.straightnessPx, cuts);
    cuts.push_back(p.size() - 1);
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      Piece piece;
      piece.points.assign(p.begin() + static_cast<std::ptrdiff_t>(cuts[k]), p.begin() + static_cast<std::ptrdiff_t>(cuts[k + 1]) + 1);
      if (static_cast<double>(piece.points.size() - 1) * kResamplePx < params.minEdgePx) continue;
      piece.line = fitLine(piece.points);
      pieces.push_back(std::move(piece));
    }
  }
  if (pieces.empty()) refuse("no straight edge in the strokes (a box is drawn as its edges)");

  // Pieces on one line become one edge: repeatedly merge the pair whose joint
  // line fits best, while it fits within sameLinePx, their own lines lie
  // within sameLineOffsetPx sideways and no gap wider than joinPx parts them.
  for (;;) {
    double best = HUGE_VAL;
    std::size_t bi = 0, bj = 0;
    std::optional<Line> bestLine;
    for (std::size_t i = 0; i < pieces.size(); ++i)
      for (std::size_t j = i + 1; j < pieces.size(); ++j) {
        const Line& a = pieces[i].line;
        const Line& b = pieces[j].line;
        if (angleDiff(lineAngle(a.dir), lineAngle(b.dir)) > kPi / 6) continue;
        Points both = pieces[i].points;
        both.insert(both.end(), pieces[j].points.begin(), pieces[j].points.end());
        const Line u = fitLine(both);
        if (u.maxDev > params.sameLinePx || u.maxDev >= best) continue;
        if (std::abs((a.centre - b.centre).dot(u.normal())) > params.sameLineOffsetPx) continue;
        const double a0 = (a.end(0) - u.centre).dot(u.dir), a1 = (a.end(1) - u.centre).dot(u.dir);
        const double b0 = (b.end(0) - u.centre).dot(u.dir), b1 = (b.end(1) - u.centre).dot(u.dir);
        const double gap = std::max(std::min(a0, a1), std::min(b0, b1)) - std::min(std::max(a0, a1), std::max(b0, b1));
        if (gap > params.joinPx) continue;
        best = u.maxDev, bi = i, bj = j, bestLine = u;
      }
    if (!bestLine) break;
    pieces[bi].points.insert(pieces[bi].points.end(), pieces[bj].points.begin(), pieces[bj].points.end());
    pieces[bi].line = *bestLine;
    pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(bj));
  }

  // 2. Corners: edge ends whose lines meet near both ends.
  const int ne = static_cast<int>(pieces.size());
  UnionFind ends(2 * ne);
  for (int k = 0; k < ne; ++k)
    for (int l = k + 1; l < ne; ++l) {
      const Line& a = pieces[static_cast<std::size_t>(k)].line;
      const Line& b = pieces[static_cast<std::size_t>(l)].line;
      const double cross = a.dir.x() * b.dir.y() - a.dir.y() * b.dir.x();
      if (std::abs(cross) < std::sin(10.0 * kPi / 180.0)) continue; // parallel lines meet nowhere near
      const Eigen::Vector2d d = b.centre - a.centre;
      const double ta = (d.x() * b.dir.y() - d.y() * b.dir.x()) / cross;
      const Eigen::Vector2d x = a.centre + ta * a.dir;
      for (int s = 0; s < 2; ++s)
        for (int r = 0; r < 2; ++r) {
          const double ja = std::min(params.joinPx, 0.4 * a.length()), jb = std::min(params.joinPx, 0.4 * b.length());
          if ((x - a.end(s)).norm() <= ja && (x - b.end(r)).norm() <= jb) ends.unite(2 * k + s, 2 * l + r);
        }
    }
  std::map<int, int> cornerOfRoot;
  std::vector<std::array<int, 2>> edgeCorners(static_cast<std::size_t>(ne));
  for (int k = 0; k < ne; ++k)
    for (int s = 0; s < 2; ++s) {
      const int root = ends.find(2 * k + s);
      if (!cornerOfRoot.count(root)) cornerOfRoot.emplace(root, static_cast<int>(cornerOfRoot.size()));
      edgeCorners[static_cast<std::size_t>(k)][static_cast<std::size_t>(s)] = cornerOfRoot.at(root);
    }
  for (int k = 0; k < ne; ++k)
    if (edgeCorners[static_cast<std::size_t>(k)][0] == edgeCorners[static_cast<std::size_t>(k)][1])
      refuse("the edge at " + px(pieces[static_cast<std::size_t>(k)].line.centre) + " meets itself: its two ends join one corner");
  // An edge drawn twice between the same two corners (not merged above) is one edge.
  for (int k = 0; k < static_cast<int>(pieces.size()); ++k)
    for (int l = k + 1; l < static_cast<int>(pieces.size()); ++l) {
      auto ck = edgeCorners[static_cast<std::size_t>(k)], cl = edgeCorners[static_cast<std::size_t>(l)];
      std::sort(ck.begin(), ck.end());
      std::sort(cl.begin(), cl.end());
      if (ck != cl) continue;
      auto& pk = pieces[static_cast<std::size_t>(k)];
      pk.points.insert(pk.points.end(), pieces[static_cast<std::size_t>(l)].points.begin(), pieces[static_cast<std::size_t>(l)].points.end());
      pk.line = fitLine(pk.points);
      pieces.erase(pieces.begin() + l);
      edgeCorners.erase(edgeCorners.begin() + l);
      --l;
    }
  const int nc = static_cast<int>(cornerOfRoot.size());
  const int nEdges = static_cast<int>(pieces.size());

  // Connected drawings: one box at a time; a lone edge is ignored.
  UnionFind comp(nc);
  for (const auto& ec : edgeCorners) comp.unite(ec[0], ec[1]);
  std::map<int, int> edgesPerComp;
  for (const auto& ec : edgeCorners) ++edgesPerComp[comp.find(ec[0])];
  int drawings = 0, mainComp = -1, mainEdges = 0;
  for (const auto& [c, n] : edgesPerComp)
    if (n >= 2) {
      ++drawings;
      if (n > mainEdges) mainEdges = n, mainComp = c;
    }
  if (drawings > 1)
    refuse("the strokes make " + std::to_string(drawings) + " separate drawings; draw one box, finish it, then the next");
  std::vector<int> keep;
  for (int k = 0; k < nEdges; ++k) {
    if (mainComp >= 0 && comp.find(edgeCorners[static_cast<std::size_t>(k)][0]) == mainComp) keep.push_back(k);
    else if (mainComp >= 0) out.messages.push_back("ignored a stroke at " + px(pieces[static_cast<std::size_t>(k)].line.centre) + " that joins no other edge");
  }
  if (keep.size() < 3) refuse("found " + std::to_string(keep.size()) + " joined straight edge(s); a box needs at least the three edges at a corner");

  // 3. Three directions: the circular partition of the edges' angles into three runs of least spread.
  const int m = static_cast<int>(keep.size());
  std::vector<std::pair<double, int>> angles;
  for (int k : keep) angles.emplace_back(lineAngle(pieces[static_cast<std::size_t>(k)].line.dir), k);
  std::sort(angles.begin(), angles.end());
  std::vector<int> direction(static_cast<std::size_t>(nEdges), -1);
  std::array<double, 3> classAngle{};
  double bestSpread = HUGE_VAL;
  const auto meanAngle = [&](int from, int count) { // circular mean of doubled angles, halved
    Eigen::Vector2d s = Eigen::Vector2d::Zero();
    for (int i = 0; i < count; ++i) {
      const double a = 2 * angles[static_cast<std::size_t>((from + i) % m)].first;
      s += Eigen::Vector2d(std::cos(a), std::sin(a));
    }
    double a = 0.5 * std::atan2(s.y(), s.x());
    return a < 0 ? a + kPi : a;
  };
  for (int s0 = 0; s0 < m; ++s0) // three cuts s0 < s1 < s2 in circular order
    for (int s1 = s0 + 1; s1 < m; ++s1)
      for (int s2 = s1 + 1; s2 < m; ++s2) {
        const int starts[3] = {s0, s1, s2}, counts[3] = {s1 - s0, s2 - s1, m - s2 + s0};
        double spread = 0;
        std::array<double, 3> means{};
        for (int c = 0; c < 3; ++c) {
          means[static_cast<std::size_t>(c)] = meanAngle(starts[c], counts[c]);
          for (int i = 0; i < counts[c]; ++i)
            spread = std::max(spread, angleDiff(angles[static_cast<std::size_t>((starts[c] + i) % m)].first, means[static_cast<std::size_t>(c)]));
        }
        if (spread < bestSpread) {
          bestSpread = spread;
          classAngle = means;
          for (int c = 0; c < 3; ++c)
            for (int i = 0; i < counts[c]; ++i) direction[static_cast<std::size_t>(angles[static_cast<std::size_t>((starts[c] + i) % m)].second)] = c;
        }
      }
  const double parallel = params.parallelDeg * kPi / 180.0;
  if (bestSpread > parallel)
    refuse("the edges run in more than three directions (an edge lies " + std::to_string(std::lround(bestSpread * 180 / kPi)) +
           " degrees off the nearest; a box's parallel edges stay parallel in an orthographic view)");
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      if (angleDiff(classAngle[static_cast<std::size_t>(a)], classAngle[static_cast<std::size_t>(b)]) <= parallel)
        refuse("the edges run in only two directions: a rectangle or a flat drawing, not a box (draw the edges going back as well)");

  // 4. Offsets: every edge flips its direction's bit; the graph must close up as a cube's.
  std::vector<int> offset(static_cast<std::size_t>(nc), -1);
  std::vector<std::vector<std::pair<int, int>>> adj(static_cast<std::size_t>(nc)); // (corner, edge)
  for (int k : keep) {
    const auto& ec = edgeCorners[static_cast<std::size_t>(k)];
    adj[static_cast<std::size_t>(ec[0])].emplace_back(ec[1], k);
    adj[static_cast<std::size_t>(ec[1])].emplace_back(ec[0], k);
  }
  const int start = edgeCorners[static_cast<std::size_t>(keep.front())][0];
  offset[static_cast<std::size_t>(start)] = 0;
  std::vector<int> queue{start};
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const int c = queue[qi];
    for (const auto& [n, k] : adj[static_cast<std::size_t>(c)]) {
      const int o = offset[static_cast<std::size_t>(c)] ^ (1 << direction[static_cast<std::size_t>(k)]);
      if (offset[static_cast<std::size_t>(n)] < 0) {
        offset[static_cast<std::size_t>(n)] = o;
        queue.push_back(n);
      } else if (offset[static_cast<std::size_t>(n)] != o) {
        refuse("the edges do not close up as a box's around " + px(pieces[static_cast<std::size_t>(k)].line.centre) +
               " (an edge too many, or one drawn in a box's wrong direction)");
      }
    }
  }
  // Corner positions: the least-squares meeting point of their edges' lines, or a dangling end.
  std::map<int, int> cornerOfOffset; // offset -> corner
  std::vector<Eigen::Vector2d> cornerPx(static_cast<std::size_t>(nc), Eigen::Vector2d::Zero());
  std::vector<int> degree(static_cast<std::size_t>(nc), 0);
  for (int c : queue) {
    if (cornerOfOffset.count(offset[static_cast<std::size_t>(c)]))
      refuse("two corners of the drawing, near " + px(cornerPx[static_cast<std::size_t>(cornerOfOffset.at(offset[static_cast<std::size_t>(c)]))]) +
             ", would be one corner of a box");
    cornerOfOffset[offset[static_cast<std::size_t>(c)]] = c;
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero(), endSum = Eigen::Vector2d::Zero();
    std::set<int> dirs;
    for (const auto& [n, k] : adj[static_cast<std::size_t>(c)]) {
      const Line& l = pieces[static_cast<std::size_t>(k)].line;
      const Eigen::Vector2d nn = l.normal();
      A += nn * nn.transpose();
      rhs += nn * nn.dot(l.centre);
      endSum += l.end(edgeCorners[static_cast<std::size_t>(k)][0] == c ? 0 : 1);
      dirs.insert(direction[static_cast<std::size_t>(k)]);
      ++degree[static_cast<std::size_t>(c)];
    }
    cornerPx[static_cast<std::size_t>(c)] = dirs.size() >= 2 ? Eigen::Vector2d(A.ldlt().solve(rhs)) : Eigen::Vector2d(endSum / degree[static_cast<std::size_t>(c)]);
  }

  // 5. The hidden corner and F opposite it.
  int fOffset = -1;
  const auto present = [&](int o) { return cornerOfOffset.count(o) > 0; };
  const auto rootable = [&](int o) { return present(o) && present(o ^ 1) && present(o ^ 2) && present(o ^ 4); };
  if (cornerOfOffset.size() == 8) {
    // No visibility cue: of the two corners inside the drawing's outline (not on its convex hull), the lower on screen.
    out.neckerAmbiguous = true;
    std::vector<Eigen::Vector2d> all;
    for (const auto& [o, c] : cornerOfOffset) all.push_back(cornerPx[static_cast<std::size_t>(c)]);
    const std::set<std::size_t> hull = convexHullVertices(all);
    double bestY = -HUGE_VAL;
    std::size_t i = 0;
    for (const auto& [o, c] : cornerOfOffset) {
      if (!hull.count(i) && all[i].y() > bestY) bestY = all[i].y(), fOffset = o;
      ++i;
    }
  } else {
    for (const auto& [o, c] : cornerOfOffset)
      if (!present(o ^ 7) && rootable(o) && (fOffset < 0 || degree[static_cast<std::size_t>(c)] > degree[static_cast<std::size_t>(cornerOfOffset.at(fOffset))]))
        fOffset = o;
  }
  if (fOffset < 0 || !rootable(fOffset)) {
    refuse("found " + std::to_string(cornerOfOffset.size()) + " corners but none with its three edges' far ends; draw the three edges at the near corner and the outline around them");
  }

  // 6. Axes: y along the direction nearest the image vertical; x and z ordered so that F is the near corner.
  int yClass = 0;
  for (int c = 1; c < 3; ++c)
    if (angleDiff(classAngle[static_cast<std::size_t>(c)], kPi / 2) < angleDiff(classAngle[static_cast<std::size_t>(yClass)], kPi / 2)) yClass = c;
  const int others[2] = {(yClass + 1) % 3, (yClass + 2) % 3};
  struct Labelling {
    std::array<int, 3> axisOfClass{};
    std::map<char, Eigen::Vector2d> corners;
    std::map<char, int> cornerId;
    BoxSolution start;
    bool ok = false;
  };
  const auto label = [&](int xClass, int zClass) {
    Labelling L;
    L.axisOfClass[static_cast<std::size_t>(xClass)] = 0;
    L.axisOfClass[static_cast<std::size_t>(yClass)] = 1;
    L.axisOfClass[static_cast<std::size_t>(zClass)] = 2;
    for (const auto& [o, c] : cornerOfOffset) {
      const int rel = o ^ fOffset;
      int bits = 0;
      for (int cls = 0; cls < 3; ++cls)
        if (rel & (1 << cls)) bits |= 1 << L.axisOfClass[static_cast<std::size_t>(cls)];
      const char lab = labelOfOffset(bits);
      L.corners[lab] = cornerPx[static_cast<std::size_t>(c)];
      L.cornerId[lab] = c;
    }
    try {
      L.start = L.corners.size() >= 6 ? fitBoxFromCorners(L.corners) : inferBox(L.corners, 'F').answer;
      L.ok = true;
    } catch (const Error&) {
    }
    return L;
  };
  Labelling first = label(others[0], others[1]), second = label(others[1], others[0]);
  if (!first.ok && !second.ok)
    refuse("the corners found do not make an orthographic box (two faces seen edge-on, or edges that cannot be at right angles)");
  const auto nearF = [&](const Labelling& L) { return cornerDepth(L.start, 'G') + cornerDepth(L.start, 'E') + cornerDepth(L.start, 'B') < 0; };
  const bool useFirst = first.ok && (!second.ok || nearF(first) || !nearF(second));
  const Labelling& L = useFirst ? first : second;
  const Labelling& R = useFirst ? second : first;

  // 7. The cuboid fitted to the strokes.
  const auto labelledEdges = [&](const Labelling& lab, std::vector<BoxStrokeEdge>* described) {
    std::map<int, char> labelOfCorner;
    for (const auto& [c, id] : lab.cornerId) labelOfCorner[id] = c;
    std::vector<LabelledEdge> le;
    for (int k : keep) {
      const auto& ec = edgeCorners[static_cast<std::size_t>(k)];
      le.push_back({labelOfCorner.at(ec[0]), labelOfCorner.at(ec[1]), &pieces[static_cast<std::size_t>(k)].points});
      if (described) {
        BoxStrokeEdge e;
        const Line& l = pieces[static_cast<std::size_t>(k)].line;
        e.a = l.end(0), e.b = l.end(1);
        e.from = le.back().from, e.to = le.back().to;
        e.direction = lab.axisOfClass[static_cast<std::size_t>(direction[static_cast<std::size_t>(k)])];
        e.points = static_cast<int>(pieces[static_cast<std::size_t>(k)].points.size());
        described->push_back(e);
      }
    }
    std::map<char, Eigen::Vector2d> dangling;
    for (const auto& [c, id] : lab.cornerId)
      if (degree[static_cast<std::size_t>(id)] == 1) dangling[c] = cornerPx[static_cast<std::size_t>(id)];
    return std::make_pair(le, dangling);
  };
  const auto [edgesL, danglingL] = labelledEdges(L, &out.edges);
  out.box = fitToStrokes(edgesL, danglingL, L.start, &out.lineResidualPx);
  out.corners = L.corners;
  if (R.ok) {
    const auto [edgesR, danglingR] = labelledEdges(R, nullptr);
    out.alternative = fitToStrokes(edgesR, danglingR, R.start, nullptr);
  }
  if (!out.neckerAmbiguous) out.hidden = 'D';
  // Visible edges that were not drawn.
  std::set<std::pair<char, char>> drawn;
  for (const auto& e : out.edges) drawn.insert(std::minmax(e.from, e.to));
  for (const auto& [a, b] : boxEdgeLabels()) {
    if (a == 'D' || b == 'D') {
      if (out.neckerAmbiguous && !drawn.count(std::minmax(a, b))) out.messages.push_back(std::string("edge ") + a + b + " was not drawn");
      continue;
    }
    if (!drawn.count(std::minmax(a, b))) out.messages.push_back(std::string("edge ") + a + b + " was not drawn; inferred from the others");
  }
  return out;
}
} // namespace

BoxComparison compareBoxes(const Eigen::Matrix3d& truthRotation, const Eigen::Vector3d& truthLengths, const BoxSolution& got) {
  BoxComparison best{HUGE_VAL, HUGE_VAL};
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& perm : perms)
    for (int signs = 0; signs < 8; ++signs) {
      // got's axis perm[i], signed, stands for truth's axis i.
      Eigen::Matrix3d M;
      Eigen::Vector3d L;
      for (int i = 0; i < 3; ++i) {
        M.col(i) = ((signs >> i) & 1 ? -1.0 : 1.0) * got.rotation.col(perm[i]);
        L(i) = got.lengths(perm[i]);
      }
      if (M.determinant() < 0) continue;
      const double deg = Eigen::AngleAxisd(Eigen::Matrix3d(truthRotation.transpose() * M)).angle() * 180.0 / kPi;
      if (deg < best.rotationDeg) {
        best.rotationDeg = deg;
        best.maxLengthError = (L - truthLengths).cwiseAbs().cwiseQuotient(truthLengths).maxCoeff();
      }
    }
  return best;
}

const ParamSchema<BoxStrokeParams>& boxStrokeSchema() {
  using P = BoxStrokeParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("box strokes", "thesis 5.3.1, Fig. 67 (boxes drawn as edges)");
    s.real("StraightnessPx", "Straightness", +[](P& p) -> double& { return p.straightnessPx; }, 0.5, 50, "px",
           "a stroke bending farther than this from its chord is cut there into straight pieces")
        .real("SameLinePx", "Same line", +[](P& p) -> double& { return p.sameLinePx; }, 0.5, 50, "px",
              "pieces whose joint line fits all their points this closely are one edge (over-sketching, wobble)")
        .real("SameLineOffsetPx", "Same line offset", +[](P& p) -> double& { return p.sameLineOffsetPx; }, 0.1, 50, "px",
              "...and whose own lines lie this close sideways (the parallel edges of a thin face stay apart)")
        .real("MinEdgePx", "Shortest edge", +[](P& p) -> double& { return p.minEdgePx; }, 1, 500, "px",
              "straight pieces shorter than this (a hook at a stroke's end, a rounded corner) are dropped")
        .real("JoinPx", "Corner join", +[](P& p) -> double& { return p.joinPx; }, 1, 200, "px",
              "edge ends whose lines meet this close to both are one corner (overshoot and gaps)")
        .real("ParallelDeg", "Parallel tolerance", +[](P& p) -> double& { return p.parallelDeg; }, 1, 45, "degrees",
              "an edge farther than this from its direction's mean refuses the drawing");
    return s;
  }();
  return schema;
}

} // namespace sb
