#include "algorithms/retrieval/upright_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/descriptors/shape3d.h"

namespace sb {

namespace {

// Mean distance from each mirrored sample of P to its nearest point of the
// denser set T (brute force: a few million distances).
double mirrorResidual(const Eigen::MatrixX3d& P, const Eigen::MatrixX3d& T, const Eigen::RowVector3d& c, int axis) {
  double sum = 0;
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    Eigen::RowVector3d q = P.row(i);
    q[axis] = 2 * c[axis] - q[axis];
    sum += std::sqrt((T.rowwise() - q).rowwise().squaredNorm().minCoeff());
  }
  return sum / static_cast<double>(P.rows());
}

struct Support {
  double score = 0;     // hull area over the footprint, quartered when the centroid is not over the hull
  double occupancy = 1; // the share of the hull that the contact samples occupy (feet: low; a back or a flat cut: high)
};

// Standing on `axis` with `sign` up: the samples within `slab` of the extent
// above the lowest point are the contact.
Support support(const Eigen::MatrixX3d& P, const Eigen::RowVector3d& c, int axis, double sign, double slab) {
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  const Eigen::VectorXd h = sign * P.col(axis);
  const double lo = h.minCoeff(), hi = h.maxCoeff();
  const double amin = P.col(a).minCoeff(), bmin = P.col(b).minCoeff();
  const double ea = P.col(a).maxCoeff() - amin, eb = P.col(b).maxCoeff() - bmin;
  std::vector<cv::Point2f> contact;
  constexpr int kGrid = 32; // occupancy cells over the footprint
  std::vector<char> cells(kGrid * kGrid, 0);
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    if (h[i] <= lo + slab * (hi - lo)) {
      contact.emplace_back(static_cast<float>(P(i, a)), static_cast<float>(P(i, b)));
      const int u = std::clamp(static_cast<int>((P(i, a) - amin) / ea * kGrid), 0, kGrid - 1);
      const int v = std::clamp(static_cast<int>((P(i, b) - bmin) / eb * kGrid), 0, kGrid - 1);
      cells[static_cast<std::size_t>(v * kGrid + u)] = 1;
    }
  Support s;
  if (contact.size() < 3 || !(ea > 0) || !(eb > 0)) return s;
  std::vector<cv::Point2f> hull;
  cv::convexHull(contact, hull);
  const double area = cv::contourArea(hull);
  s.score = area / (ea * eb);
  if (cv::pointPolygonTest(hull, cv::Point2f(static_cast<float>(c[a]), static_cast<float>(c[b])), false) < 0) s.score *= 0.25;
  const double occupied = static_cast<double>(std::count(cells.begin(), cells.end(), 1)) * (ea / kGrid) * (eb / kGrid);
  s.occupancy = area > 0 ? std::min(1.0, occupied / area) : 1.0;
  return s;
}

Eigen::Vector3d axisVector(int axis, double sign) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[axis] = sign;
  return v;
}

} // namespace

UprightEstimate estimateUprightFrame(const TriMesh& mesh, const UprightParams& params) {
  if (mesh.faceCount() == 0) throw Error(ErrorCode::InvalidMesh, "upright frame: the mesh has no faces");
  if (params.samples < 16 || !(params.contactSlab > 0) || params.contactSlab >= 1 || !(params.topSlab > 0) || params.topSlab >= 1)
    throw Error(ErrorCode::InvalidArgument, "upright frame: parameters out of range");
  const Eigen::MatrixX3d P = sampleSurface(mesh, params.samples, params.seed);
  const Eigen::RowVector3d c = P.colwise().mean();
  const double diagonal = (P.colwise().maxCoeff() - P.colwise().minCoeff()).norm();
  if (!(diagonal > 0)) throw Error(ErrorCode::InvalidMesh, "upright frame: the mesh has no extent");
  UprightEstimate e;
  // Mirrored samples against four times as many (the residual's floor is their spacing).
  const Eigen::MatrixX3d T = sampleSurface(mesh, 4 * params.samples, params.seed + 1);
  for (int k = 0; k < 3; ++k) e.mirrorResidual[k] = mirrorResidual(P, T, c, k) / diagonal;
  e.rightAxis = static_cast<int>(std::min_element(e.mirrorResidual, e.mirrorResidual + 3) - e.mirrorResidual);
  // A clear mirror axis is not the up axis; without one (a posed or
  // asymmetric model) every axis may be.
  double second = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (k != e.rightAxis) second = std::min(second, e.mirrorResidual[k]);
  const bool clearMirror = e.mirrorResidual[e.rightAxis] < params.clearMirrorRatio * second;
  int upAxis = -1;
  double upSign = 1, best = -1;
  std::vector<double> scores;
  for (int k = 0; k < 3; ++k) {
    if (clearMirror && k == e.rightAxis) continue;
    for (const double sign : {1.0, -1.0}) {
      const Support sp = support(P, c, k, sign, params.contactSlab);
      const double score = sp.score * (1.0 - sp.occupancy); // standing on separate supports, not on a wall or a back
      scores.push_back(score);
      if (score > best) best = score, upAxis = k, upSign = sign;
    }
  }
  std::sort(scores.begin(), scores.end(), std::greater<double>());
  e.upScore = best;
  e.runnerUpScore = scores.size() > 1 ? scores[1] : 0;
  if (!clearMirror && upAxis == e.rightAxis) { // the right axis is then the more symmetric of the other two
    const int a = (upAxis + 1) % 3, b = (upAxis + 2) % 3;
    e.rightAxis = e.mirrorResidual[a] <= e.mirrorResidual[b] ? a : b;
  }
  const int frontAxis = 3 - e.rightAxis - upAxis;
  // The front's sign: where the top part leans, relative to the whole.
  const Eigen::VectorXd h = upSign * P.col(upAxis);
  const double lo = h.minCoeff(), hi = h.maxCoeff();
  double topMean = 0;
  int top = 0;
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    if (h[i] >= hi - params.topSlab * (hi - lo)) topMean += P(i, frontAxis), ++top;
  const double lean = top > 0 ? topMean / top - c[frontAxis] : 0.0;
  e.frame = makeModelFrame(axisVector(upAxis, upSign), axisVector(frontAxis, lean >= 0 ? 1.0 : -1.0));
  return e;
}

} // namespace sb
