#include "algorithms/contours/zero_set.h"

#include <array>
#include <unordered_map>

namespace sb {

namespace {
std::uint64_t key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}
} // namespace

ZeroSetCurves zeroSetCurves(const TriMesh& mesh, const Eigen::VectorXd& values, const std::function<bool(int)>& keepFace,
                            int minPoints) {
  auto g = [&](int v) { return values[v] == 0.0 ? 1e-300 : values[v]; };
  std::vector<std::array<std::uint64_t, 2>> segments;
  std::unordered_map<std::uint64_t, ContourPoint> crossing;
  std::unordered_map<std::uint64_t, std::vector<int>> segmentsAtEdge;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    if (keepFace && !keepFace(f)) continue;
    std::uint64_t crossed[2];
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      if ((g(a) > 0) == (g(b) > 0)) continue;
      const std::uint64_t e = key(a, b);
      if (!crossing.count(e)) {
        const int lo = std::min(a, b), hi = std::max(a, b);
        crossing[e] = ContourPoint{lo, hi, g(lo) / (g(lo) - g(hi))};
      }
      if (n < 2) crossed[n] = e;
      ++n;
    }
    if (n != 2) continue;
    const int s = static_cast<int>(segments.size());
    segments.push_back({crossed[0], crossed[1]});
    segmentsAtEdge[crossed[0]].push_back(s);
    segmentsAtEdge[crossed[1]].push_back(s);
  }
  ZeroSetCurves out;
  std::vector<char> used(segments.size(), 0);
  auto pointOf = [&](std::uint64_t e) {
    const ContourPoint& c = crossing.at(e);
    return Eigen::Vector3d((1 - c.t) * mesh.V.row(c.edgeA) + c.t * mesh.V.row(c.edgeB));
  };
  auto nextSegment = [&](std::uint64_t e, int from) {
    for (int s : segmentsAtEdge[e])
      if (s != from && !used[static_cast<std::size_t>(s)]) return s;
    return -1;
  };
  for (std::size_t s0 = 0; s0 < segments.size(); ++s0) {
    if (used[s0]) continue;
    used[s0] = 1;
    // Walk forward from the segment's second end, then backward from its first.
    std::vector<std::uint64_t> fwd{segments[s0][0], segments[s0][1]};
    for (int cur = static_cast<int>(s0);;) {
      const int nx = nextSegment(fwd.back(), cur);
      if (nx < 0) break;
      used[static_cast<std::size_t>(nx)] = 1;
      const auto& seg = segments[static_cast<std::size_t>(nx)];
      fwd.push_back(seg[0] == fwd.back() ? seg[1] : seg[0]);
      cur = nx;
    }
    std::vector<std::uint64_t> back;
    for (int cur = static_cast<int>(s0);;) {
      const std::uint64_t at = back.empty() ? fwd.front() : back.back();
      const int nx = nextSegment(at, cur);
      if (nx < 0) break;
      used[static_cast<std::size_t>(nx)] = 1;
      const auto& seg = segments[static_cast<std::size_t>(nx)];
      back.push_back(seg[0] == at ? seg[1] : seg[0]);
      cur = nx;
    }
    std::vector<std::uint64_t> chain(back.rbegin(), back.rend());
    chain.insert(chain.end(), fwd.begin(), fwd.end());
    Polyline3 curve;
    std::vector<ContourPoint> where;
    if (chain.size() > 2 && chain.front() == chain.back()) {
      curve.closed = true;
      chain.pop_back();
    }
    for (std::uint64_t e : chain) {
      curve.points.push_back(pointOf(e));
      where.push_back(crossing.at(e));
    }
    if (static_cast<int>(curve.points.size()) < minPoints) continue;
    out.curves.push_back(std::move(curve));
    out.points.push_back(std::move(where));
  }
  return out;
}

} // namespace sb
