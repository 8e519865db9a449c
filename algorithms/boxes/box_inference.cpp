#include "algorithms/boxes/box_inference.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "algorithms/core/error.h"

namespace sb {

namespace {
constexpr char kLabels[] = {'F', 'G', 'E', 'B', 'H', 'C', 'A', 'D'};

Eigen::Vector2d toView(const Eigen::Vector2d& px) { return {px.x(), -px.y()}; }
Eigen::Vector2d toPixel(const Eigen::Vector2d& v) { return {v.x(), -v.y()}; }

char labelOf(const Eigen::Vector3i& o) {
  for (char c : kLabels)
    if (boxCornerOffset(c) == o) return c;
  return '?';
}

double rmsResidual(const std::map<char, Eigen::Vector2d>& given, const BoxSolution& s) {
  const auto proj = projectBox(s.originPx, s.rotation, s.lengths);
  double sum = 0;
  for (const auto& [c, p] : given) sum += (proj.at(c) - p).squaredNorm();
  return given.empty() ? 0.0 : std::sqrt(sum / given.size());
}
} // namespace

Eigen::Vector3i boxCornerOffset(char label) {
  switch (label) {
  case 'F': return {0, 0, 0};
  case 'G': return {1, 0, 0};
  case 'E': return {0, 1, 0};
  case 'B': return {0, 0, 1};
  case 'H': return {1, 1, 0};
  case 'C': return {1, 0, 1};
  case 'A': return {0, 1, 1};
  case 'D': return {1, 1, 1};
  default: throw Error(ErrorCode::InvalidArgument, std::string("'") + label + "' is not a box corner (A..H)");
  }
}

std::map<char, Eigen::Vector2d> projectBox(const Eigen::Vector2d& originPx, const Eigen::Matrix3d& rotation,
                                           const Eigen::Vector3d& lengths) {
  std::map<char, Eigen::Vector2d> out;
  const Eigen::Vector2d o = toView(originPx);
  for (char c : kLabels) {
    const Eigen::Vector3d off = boxCornerOffset(c).cast<double>();
    const Eigen::Vector3d p = rotation * lengths.cwiseProduct(off);
    out[c] = toPixel(o + p.head<2>());
  }
  return out;
}

void rotationAxisAngle(const Eigen::Matrix3d& R, Eigen::Vector3d& axis, double& angle) {
  // atan2 of the sine (half the skew part's norm) and the cosine keeps full precision near 0 and pi, where acos does not.
  const Eigen::Vector3d w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  angle = std::atan2(0.5 * w.norm(), std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0));
  if (angle < 1e-12) {
    axis = Eigen::Vector3d::UnitZ();
    angle = 0;
  } else if (M_PI - angle < 1e-6) {
    // Near pi the skew part vanishes: the axis from the symmetric part, R = 2 a a^T - I.
    Eigen::Index k = 0;
    R.diagonal().maxCoeff(&k);
    axis = (R.col(k) + Eigen::Vector3d::Unit(k)).normalized();
    if (w.norm() > 1e-12 && axis.dot(w) < 0) axis = -axis;
  } else {
    axis = w / (2.0 * std::sin(angle));
    axis.normalize();
  }
}

std::vector<char> boxRoots(const std::map<char, Eigen::Vector2d>& corners) {
  std::vector<char> out;
  for (char c : kLabels) {
    if (!corners.count(c)) continue;
    bool all = true;
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3i o = boxCornerOffset(c);
      o(i) = 1 - o(i);
      all = all && corners.count(labelOf(o));
    }
    if (all) out.push_back(c);
  }
  return out;
}

BoxInference inferBox(const std::map<char, Eigen::Vector2d>& corners, char forcedRoot) {
  for (const auto& [c, p] : corners) {
    boxCornerOffset(c); // validates the label
    if (!p.allFinite()) throw Error(ErrorCode::InvalidSketch, std::string("box corner ") + c + " is not a finite point");
  }
  if (corners.size() < 4) throw Error(ErrorCode::InvalidSketch, "box inference needs at least 4 corners (a root and its three neighbours)");
  // The root: F, else any visible corner with its three neighbours visible.
  const std::vector<char> roots = boxRoots(corners);
  if (roots.empty()) throw Error(ErrorCode::InvalidSketch, "no visible corner has its three neighbours visible: the box cannot be rooted");
  if (forcedRoot && std::find(roots.begin(), roots.end(), forcedRoot) == roots.end())
    throw Error(ErrorCode::InvalidSketch, std::string("corner ") + forcedRoot + " cannot root the box (it or a neighbour is hidden)");
  const char root = forcedRoot ? forcedRoot : roots.front();
  const Eigen::Vector3i ro = boxCornerOffset(root);
  const Eigen::Vector2d r2 = toView(corners.at(root));
  Eigen::Vector2d a[3];
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3i o = ro;
    o(i) = 1 - o(i);
    a[i] = (ro(i) ? -1.0 : 1.0) * (toView(corners.at(labelOf(o))) - r2);
  }
  double scale2 = 0;
  for (const auto& v : a) scale2 = std::max(scale2, v.squaredNorm());
  if (!(scale2 > 0)) throw Error(ErrorCode::InvalidSketch, "degenerate: the box's corners coincide");
  for (const auto& v : a)
    if (v.squaredNorm() <= 1e-12 * scale2)
      throw Error(ErrorCode::InvalidSketch, "degenerate: an edge points at the viewer, so two faces project to lines (thesis 5.3.1.6)");
  const double p = a[0].dot(a[1]), q = a[0].dot(a[2]), r = a[1].dot(a[2]);
  const double tol = 1e-9 * scale2;
  const bool zp = std::abs(p) <= tol, zq = std::abs(q) <= tol, zr = std::abs(r) <= tol;
  const int zeros = zp + zq + zr;
  // Two zeros mean an edge parallel to the image plane (and the face of the
  // other two seen edge-on): underdetermined, handled below. Otherwise a face
  // projecting to a line leaves no box.
  if (zeros != 2)
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const double cross = a[i].x() * a[j].y() - a[i].y() * a[j].x();
        if (std::abs(cross) <= 1e-9 * scale2)
          throw Error(ErrorCode::InvalidSketch, "degenerate: a face projects to a line (thesis 5.3.1.6); turn the box a little");
      }
  BoxInference out;
  out.root = root;
  double b[3];
  if (zeros == 0) {
    const double v = -p * q / r;
    if (!(v > 0))
      throw Error(ErrorCode::InvalidSketch, "not an orthographic box: the edges' depths would be imaginary (-pq/r = " +
                                                std::to_string(v) + " <= 0)");
    b[0] = std::sqrt(v);
    b[1] = -p / b[0];
    b[2] = -q / b[0];
  } else if (zeros == 2) {
    // One edge parallel to the image plane: the other two depths form the
    // family b_i b_j = -k; the symmetric choice |b_i| = |b_j|.
    out.status = BoxStatus::Underdetermined;
    const int flat = zp && zr ? 1 : zp && zq ? 0 : 2; // the edge with zero depth
    const double k = flat == 1 ? q : flat == 0 ? r : p;
    const int i = flat == 0 ? 1 : 0, j = flat == 2 ? 1 : 2;
    b[flat] = 0;
    b[i] = std::sqrt(std::abs(k));
    b[j] = -k / b[i];
  } else {
    throw Error(ErrorCode::InvalidSketch,
                "not an orthographic box: the edges' image directions cannot be orthogonal in 3D (p, q, r = " +
                    std::to_string(p) + ", " + std::to_string(q) + ", " + std::to_string(r) + ")");
  }

  auto solution = [&](double sign, bool swapXY) {
    Eigen::Vector3d e[3];
    for (int i = 0; i < 3; ++i) e[i] = Eigen::Vector3d(a[i].x(), a[i].y(), sign * b[i]);
    BoxSolution s;
    const int ix = swapXY ? 1 : 0, iy = swapXY ? 0 : 1;
    s.lengths = Eigen::Vector3d(e[ix].norm(), e[iy].norm(), e[2].norm());
    s.rotation.col(0) = e[ix] / s.lengths(0); // R = P' P^-1 (eq 5.3)
    s.rotation.col(1) = e[iy] / s.lengths(1);
    s.rotation.col(2) = e[2] / s.lengths(2);
    // F from the root: the root sits at offset ro along the (unswapped) edges.
    Eigen::Vector2d f = r2;
    for (int k = 0; k < 3; ++k) f -= ro(k) * a[k];
    s.originPx = toPixel(f);
    rotationAxisAngle(s.rotation, s.axis, s.angleDeg);
    s.angleDeg *= 180.0 / M_PI;
    return s;
  };
  BoxSolution plus = solution(1.0, false);
  const bool plusProper = plus.rotation.determinant() > 0;
  out.answer = plusProper ? plus : solution(-1.0, false);
  out.alternative = solution(plusProper ? -1.0 : 1.0, true);
  out.answer.residualPx = rmsResidual(corners, out.answer);
  // The alternative's labels are mirrored (G <-> E, C <-> A): compare against the relabelled corners.
  std::map<char, Eigen::Vector2d> mirrored;
  const std::map<char, char> swap = {{'F', 'F'}, {'G', 'E'}, {'E', 'G'}, {'B', 'B'}, {'H', 'H'}, {'C', 'A'}, {'A', 'C'}, {'D', 'D'}};
  for (const auto& [c, pt] : corners) mirrored[swap.at(c)] = pt;
  out.alternative.residualPx = rmsResidual(mirrored, out.alternative);
  return out;
}

TriMesh boxMesh(const BoxSolution& box) {
  TriMesh m;
  m.V.resize(8, 3);
  const Eigen::Vector3d origin(box.originPx.x(), -box.originPx.y(), box.depth);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d off(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    m.V.row(i) = (origin + box.rotation * box.lengths.cwiseProduct(off)).transpose();
  }
  m.F.resize(12, 3);
  m.F << 0, 2, 3, 0, 3, 1,  // z = 0
      4, 5, 7, 4, 7, 6,     // z = 1
      0, 1, 5, 0, 5, 4,     // y = 0
      2, 6, 7, 2, 7, 3,     // y = 1
      0, 4, 6, 0, 6, 2,     // x = 0
      1, 3, 7, 1, 7, 5;     // x = 1
  return m;
}

BoxSolution inferBoxSolution(const std::map<char, Eigen::Vector2d>& cornersPx, const BoxInferenceParams& params, BoxStatus* status) {
  const BoxInference b = inferBox(cornersPx);
  if (status) *status = b.status;
  if (params.fit && cornersPx.size() >= 6 && !params.useAlternative) return fitBoxFromCorners(cornersPx);
  return params.useAlternative ? b.alternative : b.answer;
}

const ParamSchema<BoxInferenceParams>& boxInferenceSchema() {
  using P = BoxInferenceParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("box inference", "thesis 5.3.1, eq 5.1-5.3");
    s.flag("Fit", "Least-squares fit", +[](P& p) -> bool& { return p.fit; },
           "fit the cuboid to all visible corners (sketched, noisy corners); off: the closed form alone")
        .choiceOf("Solution", "Solution", {"answer", "alternative"},
                  [](const P& p) { return std::string(p.useAlternative ? "alternative" : "answer"); },
                  [](P& p, const std::string& v) { p.useAlternative = v == "alternative"; },
                  "the proper-rotation answer, or its Necker reversal (labels mirrored G<->E, C<->A)");
    return s;
  }();
  return schema;
}
} // namespace sb
