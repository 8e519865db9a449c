// Ceres stays in this .cpp (ARCHITECTURE.md, build speed).
#include "algorithms/boxes/line_of_action.h"
#include "algorithms/boxes/small_dense_solve.h"

#include <algorithm>
#include <cmath>

#include <ceres/ceres.h>
#include <Eigen/Geometry>

#include <ceres/ceres.h>
#include "algorithms/core/error.h"

namespace sb {


namespace {
// The stroke as a cubic Hermite curve through its points (Catmull-Rom
// tangents), evaluated by arc length.
class HermiteStroke {
public:
  explicit HermiteStroke(const Polyline2& s) {
    for (const auto& p : s.points)
      if (pts_.empty() || (p - pts_.back()).norm() > 1e-9) pts_.push_back(p);
    if (pts_.size() < 2) throw Error(ErrorCode::InvalidSketch, "the line of action needs a stroke of at least two distinct points");
    arc_.push_back(0);
    for (std::size_t i = 1; i < pts_.size(); ++i) arc_.push_back(arc_.back() + (pts_[i] - pts_[i - 1]).norm());
    const std::size_t n = pts_.size();
    tan_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(n - 1, i + 1);
      tan_[i] = (pts_[b] - pts_[a]) / std::max(1e-12, arc_[b] - arc_[a]); // d point / d arc
    }
  }
  double length() const { return arc_.back(); }
  // Position and unit tangent at arc length t.
  void eval(double t, Eigen::Vector2d& p, Eigen::Vector2d& tangent) const {
    t = std::clamp(t, 0.0, length());
    std::size_t i = std::upper_bound(arc_.begin(), arc_.end(), t) - arc_.begin();
    i = std::clamp<std::size_t>(i, 1, pts_.size() - 1) - 1;
    const double h = std::max(1e-12, arc_[i + 1] - arc_[i]), u = (t - arc_[i]) / h;
    const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u, h01 = -2 * u * u * u + 3 * u * u,
                 h11 = u * u * u - u * u;
    p = h00 * pts_[i] + h10 * h * tan_[i] + h01 * pts_[i + 1] + h11 * h * tan_[i + 1];
    const double d00 = 6 * u * u - 6 * u, d10 = 3 * u * u - 4 * u + 1, d01 = -6 * u * u + 6 * u, d11 = 3 * u * u - 2 * u;
    tangent = (d00 * pts_[i] + d10 * h * tan_[i] + d01 * pts_[i + 1] + d11 * h * tan_[i + 1]) / h;
    tangent = tangent.norm() > 1e-12 ? Eigen::Vector2d(tangent.normalized()) : Eigen::Vector2d(pts_[i + 1] - pts_[i]).normalized();
  }
  // The arc length of the stroke point closest to q, searched in [lo, length], sampled then refined.
  double closest(const Eigen::Vector2d& q, double lo) const {
    const int samples = std::max(16, static_cast<int>(length() / 1.0));
    double best = lo, bestD = HUGE_VAL;
    Eigen::Vector2d p, t;
    for (int k = 0; k <= samples; ++k) {
      const double s = lo + (length() - lo) * k / samples;
      eval(s, p, t);
      const double d = (p - q).squaredNorm();
      if (d < bestD) bestD = d, best = s;
    }
    return best;
  }

private:
  std::vector<Eigen::Vector2d> pts_, tan_;
  std::vector<double> arc_;
};

// Residuals of joint i (eq 5.4): position and tangent against the stroke at w_i.
struct JointResidual {
  int joint = 0, bones = 0;
  std::vector<double> lengths;
  Eigen::Vector2d target, targetTangent;
  double sqrtP = 1, sqrtT = 1;
  template <class T> bool operator()(T const* const* params, T* res) const {
    const T* root = params[0];
    const T* angles = params[1];
    T x = root[0], y = root[1];
    for (int k = 0; k < joint; ++k) {
      x += T(lengths[static_cast<std::size_t>(k)]) * ceres::cos(angles[k]);
      y += T(lengths[static_cast<std::size_t>(k)]) * ceres::sin(angles[k]);
    }
    res[0] = T(sqrtP) * (x - T(target.x()));
    res[1] = T(sqrtP) * (y - T(target.y()));
    const int b = std::min(joint, bones - 1); // the tangent at a joint: its box's axis (the last joint: the last box)
    res[2] = T(sqrtT) * (ceres::cos(angles[b]) - T(targetTangent.x()));
    res[3] = T(sqrtT) * (ceres::sin(angles[b]) - T(targetTangent.y()));
    return true;
  }
};
} // namespace

std::vector<Eigen::Vector2d> chainJoints(const BoneChain2D& c) {
  std::vector<Eigen::Vector2d> j{c.root};
  for (std::size_t k = 0; k < c.lengths.size(); ++k)
    j.push_back(j.back() + c.lengths[k] * Eigen::Vector2d(std::cos(c.angles[k]), std::sin(c.angles[k])));
  return j;
}

LineOfActionResult fitLineOfAction(const BoneChain2D& start, const Polyline2& strokeIn, const LineOfActionParams& params) {
  const int m = static_cast<int>(start.lengths.size());
  if (m == 0 || start.angles.size() != start.lengths.size())
    throw Error(ErrorCode::InvalidArgument, "the line of action needs a chain of at least one box, with one angle per box");
  const HermiteStroke stroke(strokeIn);
  double total = 0;
  for (double l : start.lengths) total += l;
  const double meanLen = total / m;
  LineOfActionResult r;
  r.chain = start;
  // Start: joints spread along the stroke in proportion to the bone lengths.
  r.strokeParams.assign(static_cast<std::size_t>(m + 1), 0.0);
  double acc = 0;
  for (int i = 1; i <= m; ++i) {
    acc += start.lengths[static_cast<std::size_t>(i - 1)];
    r.strokeParams[static_cast<std::size_t>(i)] = stroke.length() * acc / std::max(total, 1e-12);
  }
  for (r.iterations = 1; r.iterations <= params.maxIterations; ++r.iterations) {
    // Pose step (eq 5.4).
    double root[2] = {r.chain.root.x(), r.chain.root.y()};
    std::vector<double> angles = r.chain.angles;
    ceres::Problem problem;
    for (int i = 0; i <= m; ++i) {
      auto* f = new JointResidual;
      f->joint = i;
      f->bones = m;
      f->lengths = r.chain.lengths;
      stroke.eval(r.strokeParams[static_cast<std::size_t>(i)], f->target, f->targetTangent);
      f->sqrtP = std::sqrt(params.lambdaP);
      f->sqrtT = std::sqrt(params.lambdaT) * meanLen;
      auto* cost = new ceres::DynamicAutoDiffCostFunction<JointResidual, 8>(f);
      cost->AddParameterBlock(2);
      cost->AddParameterBlock(m);
      cost->SetNumResiduals(4);
      problem.AddResidualBlock(cost, nullptr, root, angles.data());
    }
    solveSmallDense(problem);
    r.chain.root = Eigen::Vector2d(root[0], root[1]);
    r.chain.angles = angles;
    // Correspondence step (eq 5.5): each joint's closest stroke point, in order along the stroke.
    const auto joints = chainJoints(r.chain);
    double moved = 0, lo = 0;
    for (int i = 0; i <= m; ++i) {
      const double w = stroke.closest(joints[static_cast<std::size_t>(i)], lo);
      moved = std::max(moved, std::abs(w - r.strokeParams[static_cast<std::size_t>(i)]));
      r.strokeParams[static_cast<std::size_t>(i)] = w;
      lo = w;
    }
    if (moved < params.tolerancePx) break;
  }
  r.iterations = std::min(r.iterations, params.maxIterations);
  const auto joints = chainJoints(r.chain);
  double sum = 0;
  for (int i = 0; i <= m; ++i) {
    Eigen::Vector2d p, t;
    stroke.eval(r.strokeParams[static_cast<std::size_t>(i)], p, t);
    sum += (joints[static_cast<std::size_t>(i)] - p).squaredNorm();
  }
  r.fitErrorPx = std::sqrt(sum / (m + 1));
  return r;
}

std::vector<BoxSolution> poseBoxChain(const std::vector<BoxSolution>& boxes, const Polyline2& strokePx,
                                      const LineOfActionParams& params, LineOfActionResult* result) {
  if (boxes.empty()) throw Error(ErrorCode::InvalidArgument, "posing needs at least one box");
  // Each box's bone: its longest edge through the box centre, in the view frame (3D, pixel units).
  struct Bone3 {
    Eigen::Vector3d a, b;
  };
  std::vector<Bone3> bones;
  for (const auto& bx : boxes) {
    Eigen::Index k = 0;
    bx.lengths.maxCoeff(&k);
    const Eigen::Vector3d origin(bx.originPx.x(), -bx.originPx.y(), bx.depth);
    const Eigen::Vector3d centre = origin + bx.rotation * (0.5 * bx.lengths);
    const Eigen::Vector3d half = 0.5 * bx.lengths(k) * bx.rotation.col(k);
    bones.push_back({centre - half, centre + half});
  }
  // Orient the bones along the chain: each starts at the end nearer the previous bone.
  if (bones.size() > 1) {
    const auto dist = [](const Eigen::Vector3d& p, const Bone3& b) { return std::min((p - b.a).norm(), (p - b.b).norm()); };
    if (dist(bones[0].a, bones[1]) < dist(bones[0].b, bones[1])) std::swap(bones[0].a, bones[0].b);
    for (std::size_t i = 1; i < bones.size(); ++i)
      if ((bones[i].b - bones[i - 1].b).norm() < (bones[i].a - bones[i - 1].b).norm()) std::swap(bones[i].a, bones[i].b);
  }
  BoneChain2D chain;
  chain.root = bones[0].a.head<2>();
  for (const auto& b : bones) {
    const Eigen::Vector2d d = (b.b - b.a).head<2>();
    chain.lengths.push_back(std::max(d.norm(), 1e-6));
    chain.angles.push_back(std::atan2(d.y(), d.x()));
  }
  Polyline2 stroke;
  for (const auto& p : strokePx.points) stroke.points.emplace_back(p.x(), -p.y());
  const LineOfActionResult r = fitLineOfAction(chain, stroke, params);
  if (result) *result = r;
  const auto joints = chainJoints(r.chain);
  std::vector<BoxSolution> out = boxes;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const double turn = r.chain.angles[i] - chain.angles[i];
    const Eigen::Matrix3d Rz = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d start = bones[i].a;
    const Eigen::Vector3d newStart(joints[i].x(), joints[i].y(), start.z());
    const Eigen::Vector3d origin(boxes[i].originPx.x(), -boxes[i].originPx.y(), boxes[i].depth);
    Eigen::Vector3d o = newStart + Rz * (origin - start);
    out[i].rotation = Rz * boxes[i].rotation;
    out[i].originPx = Eigen::Vector2d(o.x(), -o.y());
    out[i].depth = o.z();
    rotationAxisAngle(out[i].rotation, out[i].axis, out[i].angleDeg);
    out[i].angleDeg *= 180.0 / M_PI;
  }
  return out;
}

const ParamSchema<LineOfActionParams>& lineOfActionSchema() {
  using P = LineOfActionParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("line of action", "thesis 5.3.1, eq 5.4-5.5; Guay et al. 2013");
    s.real("LambdaP", "Position weight", +[](P& p) -> double& { return p.lambdaP; }, 0, 100, "per px^2",
           "lambda^P of eq 5.4: how close the joints stay to their stroke points", "thesis eq 5.4")
        .real("LambdaT", "Tangent weight", +[](P& p) -> double& { return p.lambdaT; }, 0, 100, "x mean bone length^2",
              "lambda^T of eq 5.4 (rigidity of the boxes)", "thesis eq 5.4")
        .integer("MaxIterations", "Alternations", +[](P& p) -> int& { return p.maxIterations; }, 1, 200, "",
                 "pose / correspondence alternations", "thesis eq 5.4 / 5.5")
        .real("TolerancePx", "Stop tolerance", +[](P& p) -> double& { return p.tolerancePx; }, 0, 1000, "px",
              "stop when no stroke parameter moves more than this (arc length)");
    return s;
  }();
  return schema;
}

} // namespace sb
