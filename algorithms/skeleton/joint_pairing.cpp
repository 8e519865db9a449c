#include "algorithms/skeleton/joint_pairing.h"

#include <algorithm>
#include <tuple>

#include "algorithms/core/error.h"

namespace sb {

namespace {
int hierarchyDepth(const std::vector<Bone>& bones, int b) {
  int d = 0;
  for (int a = bones[static_cast<std::size_t>(b)].parent; a >= 0 && d <= static_cast<int>(bones.size());
       a = bones[static_cast<std::size_t>(a)].parent)
    ++d;
  return d;
}
int degreeClass(int degree) { return degree <= 1 ? 0 : degree == 2 ? 1 : 2; }
} // namespace

std::vector<TemplateJoint> projectedJoints(const std::vector<Bone>& bones, const Camera& camera, double mergePx) {
  struct Candidate {
    std::string key;
    Eigen::Vector3d p;
    int depth;
  };
  std::vector<Candidate> cand;
  for (int b = 0; b < static_cast<int>(bones.size()); ++b) {
    const Bone& bone = bones[static_cast<std::size_t>(b)];
    const int d = hierarchyDepth(bones, b);
    if (bone.parent < 0) cand.push_back({bone.name + ":head", bone.head, d});
    cand.push_back({bone.name + ":tail", bone.tail, d + 1});
  }
  std::stable_sort(cand.begin(), cand.end(), [](const Candidate& a, const Candidate& b) { return a.depth < b.depth; });
  // Joints in 3D: a root's head shared by several roots, a tail shared with children's heads.
  double scale = 0;
  for (const Bone& b : bones) scale = std::max(scale, (b.tail - b.head).norm());
  const double eps3 = 1e-6 * std::max(scale, 1e-12);
  std::vector<TemplateJoint> out;
  std::vector<Eigen::Vector3d> kept3;
  for (const Candidate& c : cand) {
    bool dup = false;
    for (const auto& k : kept3) dup = dup || (k - c.p).norm() <= eps3;
    if (dup) continue;
    const Eigen::Vector2d px = camera.project(c.p);
    bool bunched = false;
    for (const auto& j : out) bunched = bunched || (j.pixel - px).norm() < mergePx;
    if (bunched) continue;
    int degree = 0;
    for (const Bone& b : bones) degree += ((b.head - c.p).norm() <= eps3) + ((b.tail - c.p).norm() <= eps3);
    out.push_back({c.key, px, degree});
    kept3.push_back(c.p);
  }
  return out;
}

JointPairing pairJoints(const SketchSkeleton& sketch, const std::vector<Bone>& bones, const Camera& camera,
                        const JointPairingParams& params) {
  if (sketch.joints.empty()) throw Error(ErrorCode::InvalidSketch, "joint pairing: the sketch skeleton has no joints");
  if (bones.empty()) throw Error(ErrorCode::InvalidArgument, "joint pairing: the template has no bones");
  const std::vector<TemplateJoint> tj = projectedJoints(bones, camera, params.mergePx);

  auto box = [](const std::vector<Eigen::Vector2d>& pts, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
    lo = hi = pts.front();
    for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  };
  std::vector<Eigen::Vector2d> tp;
  for (const auto& j : tj) tp.push_back(j.pixel);
  Eigen::Vector2d slo, shi, tlo, thi;
  box(sketch.joints, slo, shi);
  box(tp, tlo, thi);
  const double sDiag = (shi - slo).norm(), tDiag = std::max((thi - tlo).norm(), 1e-9);
  const double s = params.alignBoxes && sDiag > 1e-9 ? tDiag / sDiag : 1.0;
  const Eigen::Vector2d sc = params.alignBoxes ? Eigen::Vector2d(0.5 * (slo + shi)) : Eigen::Vector2d::Zero();
  const Eigen::Vector2d tc = params.alignBoxes ? Eigen::Vector2d(0.5 * (tlo + thi)) : Eigen::Vector2d::Zero();

  std::vector<std::tuple<double, int, int>> costs;
  for (int i = 0; i < static_cast<int>(sketch.joints.size()); ++i) {
    const Eigen::Vector2d mapped = tc + s * (sketch.joints[static_cast<std::size_t>(i)] - sc);
    const int si = i < static_cast<int>(sketch.jointDegree.size()) ? sketch.jointDegree[static_cast<std::size_t>(i)] : 1;
    if (si == 2) continue; // a bend left by pruning, not a joint
    for (int j = 0; j < static_cast<int>(tj.size()); ++j) {
      if (!params.pairRoots && tj[static_cast<std::size_t>(j)].key.size() > 5 &&
          tj[static_cast<std::size_t>(j)].key.compare(tj[static_cast<std::size_t>(j)].key.size() - 5, 5, ":head") == 0)
        continue;
      double c = (mapped - tj[static_cast<std::size_t>(j)].pixel).norm() / tDiag;
      if (degreeClass(si) != degreeClass(tj[static_cast<std::size_t>(j)].degree)) c += params.degreePenalty;
      if (c <= params.maxDistance) costs.emplace_back(c, i, j);
    }
  }
  std::sort(costs.begin(), costs.end());
  JointPairing out;
  for (std::size_t i = 0; i < sketch.joints.size(); ++i) out.sketchJoints.push_back({"s" + std::to_string(i), sketch.joints[i]});
  std::vector<char> usedS(sketch.joints.size(), 0), usedT(tj.size(), 0);
  for (const auto& [c, i, j] : costs) {
    if (usedS[static_cast<std::size_t>(i)] || usedT[static_cast<std::size_t>(j)]) continue;
    usedS[static_cast<std::size_t>(i)] = usedT[static_cast<std::size_t>(j)] = 1;
    out.pairs.push_back({tj[static_cast<std::size_t>(j)].key, "s" + std::to_string(i)});
  }
  return out;
}

Session withAutomaticJointPairs(const Session& session, const std::vector<Bone>& bones, const JointPairingParams& params,
                                const SketchSkeletonParams& skeletonParams) {
  const JointPairing p = pairJoints(sketchSkeleton(session.sketch, skeletonParams), bones, session.camera, params);
  Session out = session;
  out.sketch.joints = p.sketchJoints;
  out.jointPairs = p.pairs;
  return out;
}


const ParamSchema<SkeletonStepParams>& skeletonStepSchema() {
  using P = SkeletonStepParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("skeleton step", "thesis 3.3.5.1");
    s.choiceOf("Joints", "Joint pairs", {"session", "auto"},
               [](const P& p) { return std::string(p.automaticJoints ? "auto" : "session"); },
               [](P& p, const std::string& v) { p.automaticJoints = v == "auto"; },
               "the session's joint pairs, or pairs proposed from the sketch's skeleton (thesis 3.3.5.1)");
    return s;
  }();
  return schema;
}
} // namespace sb
