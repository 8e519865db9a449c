#include "algorithms/correspondence/contour_correspondence.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <flann/flann.hpp>

#include "algorithms/core/error.h"

namespace sb {

template <int D> void insertMidpointsTo(Polyline<D>& curve, std::size_t count, int* inserted) {
  if (curve.points.size() < 2) throw Error(ErrorCode::InvalidSketch, "a curve needs at least two points to subdivide");
  int added = 0;
  while (curve.points.size() < count) {
    std::size_t longest = 0;
    double best = -1;
    for (std::size_t i = 0; i + 1 < curve.points.size(); ++i) {
      const double len = (curve.points[i + 1] - curve.points[i]).squaredNorm();
      if (len > best) {
        best = len;
        longest = i;
      }
    }
    // Odd rule (eq 3.7): (4 p_i + 4 p_{i+1}) / 8.
    const auto mid = ((4.0 * curve.points[longest] + 4.0 * curve.points[longest + 1]) / 8.0).eval();
    curve.points.insert(curve.points.begin() + static_cast<std::ptrdiff_t>(longest) + 1, mid);
    ++added;
  }
  if (inserted) *inserted += added;
}

template <int D> void evenRule(Polyline<D>& curve) {
  if (curve.points.size() < 3) return;
  const auto old = curve.points;
  for (std::size_t i = 1; i + 1 < old.size(); ++i)
    curve.points[i] = (old[i - 1] + 6.0 * old[i] + old[i + 1]) / 8.0; // eq 3.8
}

template void insertMidpointsTo<2>(Polyline<2>&, std::size_t, int*);
template void insertMidpointsTo<3>(Polyline<3>&, std::size_t, int*);
template void evenRule<2>(Polyline<2>&);
template void evenRule<3>(Polyline<3>&);

namespace {
template <int D> Polyline<D> slice(const Polyline<D>& c, int from, int to) {
  Polyline<D> s;
  s.points.assign(c.points.begin() + from, c.points.begin() + to + 1);
  return s;
}
} // namespace

CurveCorrespondence correspondCurves(const Polyline2& sketch, const Polyline3& contour,
                                     const std::vector<AnchorPair>& anchors, const CorrespondenceParams& params) {
  if (sketch.points.size() < 2) throw Error(ErrorCode::InvalidSketch, "the sketched curve has fewer than two points");
  if (contour.points.size() < 2) throw Error(ErrorCode::InvalidSketch, "the guided contour has fewer than two points");
  if (static_cast<int>(anchors.size()) > params.maxAnchors)
    throw Error(ErrorCode::InvalidSketch, std::to_string(anchors.size()) + " anchor pairs given; at most " +
                                              std::to_string(params.maxAnchors) + " are allowed");
  for (const auto& p : sketch.points)
    if (!p.allFinite()) throw Error(ErrorCode::InvalidSketch, "the sketched curve has a non-finite point");
  for (const auto& p : contour.points)
    if (!p.allFinite()) throw Error(ErrorCode::InvalidSketch, "the guided contour has a non-finite point");
  // Split points: the curve ends plus the anchors, strictly increasing on both curves.
  std::vector<int> ks{0}, kc{0};
  const int ns = static_cast<int>(sketch.points.size()), nc = static_cast<int>(contour.points.size());
  for (std::size_t a = 0; a < anchors.size(); ++a) {
    const auto& an = anchors[a];
    if (an.sketchIndex < 0 || an.sketchIndex >= ns || an.contourIndex < 0 || an.contourIndex >= nc)
      throw Error(ErrorCode::InvalidSketch, "anchor " + std::to_string(a + 1) + " lies outside its curves");
    if (an.sketchIndex == ks.back() && an.contourIndex == kc.back() && a == 0 && an.sketchIndex == 0) continue;
    if (an.sketchIndex <= ks.back() || an.contourIndex <= kc.back())
      throw Error(ErrorCode::InvalidSketch, "anchors are out of order: anchor " + std::to_string(a + 1) +
                                                " must come after the previous one on both curves");
    ks.push_back(an.sketchIndex);
    kc.push_back(an.contourIndex);
  }
  if (ks.back() != ns - 1 || kc.back() != nc - 1) {
    if (ks.back() == ns - 1 || kc.back() == nc - 1)
      throw Error(ErrorCode::InvalidSketch, "the last anchor ends one curve but not the other");
    ks.push_back(ns - 1);
    kc.push_back(nc - 1);
  }
  CurveCorrespondence out;
  for (std::size_t s = 0; s + 1 < ks.size(); ++s) {
    Polyline2 a = slice(sketch, ks[s], ks[s + 1]);
    Polyline3 b = slice(contour, kc[s], kc[s + 1]);
    const std::size_t count = std::max(a.points.size(), b.points.size());
    insertMidpointsTo(a, count, &out.insertedSketch);
    insertMidpointsTo(b, count, &out.insertedContour);
    for (int p = 0; p < params.evenRulePasses; ++p) {
      evenRule(a);
      evenRule(b);
    }
    // Join sub-curves, sharing the anchor point between neighbours.
    const std::size_t skip = out.sketch.points.empty() ? 0 : 1;
    if (skip) out.anchorPoints.push_back(static_cast<int>(out.sketch.points.size()) - 1);
    out.sketch.points.insert(out.sketch.points.end(), a.points.begin() + static_cast<std::ptrdiff_t>(skip), a.points.end());
    out.contour.points.insert(out.contour.points.end(), b.points.begin() + static_cast<std::ptrdiff_t>(skip), b.points.end());
  }
  return out;
}

std::vector<Eigen::Vector2d> smoothAlongCurve(const std::vector<Eigen::Vector2d, Eigen::aligned_allocator<Eigen::Vector2d>>& points,
                                              const std::vector<Eigen::Vector2d>& values,
                                              double sigma, const std::vector<int>& starts) {
  if (points.size() != values.size()) throw Error(ErrorCode::InvalidArgument, "smoothing: points and values differ in number");
  if (!(sigma > 0)) return values;
  std::vector<Eigen::Vector2d> out(values.size());
  std::vector<int> bounds = starts;
  bounds.push_back(0);
  bounds.push_back(static_cast<int>(points.size()));
  std::sort(bounds.begin(), bounds.end());
  bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
  for (std::size_t b = 0; b + 1 < bounds.size(); ++b) {
    const int from = bounds[b], to = bounds[b + 1];
    if (from >= to) continue;
    std::vector<double> arc(static_cast<std::size_t>(to - from), 0.0);
    for (int i = from + 1; i < to; ++i)
      arc[static_cast<std::size_t>(i - from)] = arc[static_cast<std::size_t>(i - from - 1)] + (points[static_cast<std::size_t>(i)] - points[static_cast<std::size_t>(i - 1)]).norm();
    for (int i = from; i < to; ++i) {
      Eigen::Vector2d acc = Eigen::Vector2d::Zero();
      double wsum = 0;
      const double ai = arc[static_cast<std::size_t>(i - from)];
      // Walk out both ways while within 3 sigma.
      for (int j = i; j >= from && ai - arc[static_cast<std::size_t>(j - from)] <= 3 * sigma; --j) {
        const double d = ai - arc[static_cast<std::size_t>(j - from)], w = std::exp(-0.5 * d * d / (sigma * sigma));
        acc += w * values[static_cast<std::size_t>(j)];
        wsum += w;
      }
      for (int j = i + 1; j < to && arc[static_cast<std::size_t>(j - from)] - ai <= 3 * sigma; ++j) {
        const double d = arc[static_cast<std::size_t>(j - from)] - ai, w = std::exp(-0.5 * d * d / (sigma * sigma));
        acc += w * values[static_cast<std::size_t>(j)];
        wsum += w;
      }
      out[static_cast<std::size_t>(i)] = acc / wsum;
    }
  }
  return out;
}

Handles handlesFromCorrespondence(const TriMesh& mesh, const CurveCorrespondence& corr, const Camera& camera,
                                  HandleTargets mode, double offsetSmoothingPx) {
  if (mesh.empty()) throw Error(ErrorCode::InvalidMesh, "correspondence needs a non-empty mesh");
  if (corr.sketch.points.size() != corr.contour.points.size() || corr.sketch.points.empty())
    throw Error(ErrorCode::InvalidArgument, "correspondence curves must have the same, non-zero number of points");
  // FLANN KD-tree over the vertices (single tree, exact search for one neighbour).
  const int nv = mesh.vertexCount();
  std::vector<double> data(static_cast<std::size_t>(nv) * 3);
  for (int v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) data[static_cast<std::size_t>(v) * 3 + k] = mesh.V(v, k);
  flann::Matrix<double> dataset(data.data(), static_cast<std::size_t>(nv), 3);
  flann::Index<flann::L2<double>> index(dataset, flann::KDTreeSingleIndexParams(12));
  index.buildIndex();
  const std::size_t nq = corr.contour.points.size();
  std::vector<double> q(nq * 3);
  for (std::size_t i = 0; i < nq; ++i)
    for (int k = 0; k < 3; ++k) q[i * 3 + k] = corr.contour.points[i][k];
  flann::Matrix<double> queries(q.data(), nq, 3);
  std::vector<std::vector<size_t>> idx;
  std::vector<std::vector<double>> dist;
  index.knnSearch(queries, idx, dist, 1, flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));

  // A guided contour drawn on this mesh lies on its surface: far-away points
  // mean the session belongs to another template.
  {
    std::vector<double> d(nq);
    for (std::size_t i = 0; i < nq; ++i) d[i] = std::sqrt(dist[i][0]);
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(nq / 2), d.end());
    const double diag = boundingBox(mesh).diagonal();
    if (d[nq / 2] > 0.05 * diag)
      throw Error(ErrorCode::InvalidSketch, "the guided contour does not lie on this mesh (median distance " +
                                                std::to_string(d[nq / 2] / diag * 100) +
                                                "% of its size): is the session meant for another template?");
  }
  std::vector<int> vertices(nq);
  std::vector<Eigen::Vector3d> targets(nq);
  std::vector<Eigen::Vector2d> offsets(nq);
  for (std::size_t i = 0; i < nq; ++i) offsets[i] = corr.sketch.points[i] - camera.project(corr.contour.points[i]);
  if (mode == HandleTargets::ContourOffset && offsetSmoothingPx > 0)
    offsets = smoothAlongCurve(corr.sketch.points, offsets, offsetSmoothingPx, corr.curveStarts);
  for (std::size_t i = 0; i < nq; ++i) {
    const int v = static_cast<int>(idx[i][0]);
    double depth = 0;
    camera.project(mesh.V.row(v).transpose(), &depth);
    Eigen::Vector2d pixel = corr.sketch.points[i];
    if (mode == HandleTargets::ContourOffset) pixel = camera.project(mesh.V.row(v).transpose()) + offsets[i];
    vertices[i] = v;
    targets[i] = camera.unproject(pixel, depth);
  }
  return mergeHandleTargets(vertices, targets);
}

Handles mergeHandleTargets(const std::vector<int>& vertices, const std::vector<Eigen::Vector3d>& targets) {
  if (vertices.size() != targets.size()) throw Error(ErrorCode::InvalidArgument, "handle vertices and targets differ in number");
  Handles h;
  std::map<int, std::pair<Eigen::Vector3d, int>> acc; // vertex -> (sum of targets, count)
  std::vector<int> order;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    auto it = acc.find(vertices[i]);
    if (it == acc.end()) {
      acc[vertices[i]] = {targets[i], 1};
      order.push_back(vertices[i]);
    } else {
      it->second.first += targets[i];
      ++it->second.second;
      ++h.mergedPoints;
    }
  }
  h.vertices = order;
  h.targets.resize(static_cast<Eigen::Index>(order.size()), 3);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto& [sum, n] = acc[order[i]];
    h.targets.row(static_cast<Eigen::Index>(i)) = (sum / n).transpose();
  }
  return h;
}

} // namespace sb
