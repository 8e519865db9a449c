#include "algorithms/skeleton/skeleton.h"

#include <cmath>

#include "algorithms/core/error.h"

namespace sb {

Eigen::Affine3d boneStretch(const Bone& bone, double factor) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  const Eigen::Vector3d axis = bone.tail - bone.head;
  if (axis.norm() <= 0) return t;
  const Eigen::Vector3d a = axis.normalized();
  t.linear() += (factor - 1.0) * a * a.transpose();
  t.translation() = bone.head - t.linear() * bone.head;
  return t;
}

std::vector<Eigen::Affine3d> alignBonesInView(const std::vector<Bone>& bones, const Camera& camera,
                                              const JointTargets& targets, const BoneLengths& lengths) {
  const int n = static_cast<int>(bones.size());
  std::map<std::string, int> index;
  for (int b = 0; b < n; ++b) index[bones[static_cast<std::size_t>(b)].name] = b;
  for (const auto& [key, px] : targets) {
    const auto colon = key.rfind(':');
    const std::string bone = colon == std::string::npos ? key : key.substr(0, colon);
    const std::string end = colon == std::string::npos ? "" : key.substr(colon + 1);
    if (!index.count(bone) || (end != "head" && end != "tail"))
      throw Error(ErrorCode::InvalidSketch, "joint '" + key + "' is not BONE:head or BONE:tail of the template's skeleton");
    if (!px.allFinite()) throw Error(ErrorCode::InvalidSketch, "joint '" + key + "' has a non-finite position");
  }
  std::vector<double> factor(static_cast<std::size_t>(n), 1.0);
  for (const auto& [name, f] : lengths) {
    if (!index.count(name)) throw Error(ErrorCode::InvalidSketch, "bone length factor names bone '" + name + "', which the skeleton lacks");
    if (!(f > 0.05 && f < 20)) throw Error(ErrorCode::InvalidSketch, "bone '" + name + "' has length factor " + std::to_string(f) + " (expected 0.05 to 20)");
    factor[static_cast<std::size_t>(index[name])] = f;
  }
  // Parents first (depth order), refusing cycles.
  std::vector<int> depth(static_cast<std::size_t>(n), -1);
  for (int b = 0; b < n; ++b) {
    int d = 0;
    for (int a = bones[static_cast<std::size_t>(b)].parent; a >= 0; a = bones[static_cast<std::size_t>(a)].parent) {
      if (++d > n) throw Error(ErrorCode::InvalidArgument, "the skeleton's hierarchy has a cycle at bone " + bones[static_cast<std::size_t>(b)].name);
      if (a >= n) throw Error(ErrorCode::InvalidArgument, "bone " + bones[static_cast<std::size_t>(b)].name + " has a missing parent");
    }
    depth[static_cast<std::size_t>(b)] = d;
  }
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) order[static_cast<std::size_t>(b)] = b;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return depth[static_cast<std::size_t>(a)] < depth[static_cast<std::size_t>(b)]; });

  const Eigen::Vector3d axis = camera.viewDirection();
  std::vector<Eigen::Affine3d> T(static_cast<std::size_t>(n), Eigen::Affine3d::Identity()); // skinning: pose * stretch
  std::vector<Eigen::Affine3d> pose(static_cast<std::size_t>(n), Eigen::Affine3d::Identity()); // rigid: what children inherit
  for (int b : order) {
    const Bone& bone = bones[static_cast<std::size_t>(b)];
    Eigen::Affine3d M = Eigen::Affine3d::Identity();
    if (bone.parent >= 0) {
      const std::size_t p = static_cast<std::size_t>(bone.parent);
      // The parent's pose, shifted so that this head lands where the parent's stretch puts it.
      M = Eigen::Translation3d(T[p] * bone.head - pose[p] * bone.head) * pose[p];
    }
    if (bone.parent < 0) {
      const auto it = targets.find(bone.name + ":head");
      if (it != targets.end()) {
        double depthHead = 0;
        const Eigen::Vector2d now = camera.project(M * bone.head, &depthHead);
        const Eigen::Vector3d shift = camera.unproject(it->second, depthHead) - camera.unproject(now, depthHead);
        M = Eigen::Translation3d(shift) * M;
      }
    }
    const auto it = targets.find(bone.name + ":tail");
    if (it != targets.end()) {
      const Eigen::Vector3d head = M * bone.head, tail = M * bone.tail;
      const Eigen::Vector2d h2 = camera.project(head), t2 = camera.project(tail);
      const Eigen::Vector2d cur = t2 - h2, want = it->second - h2;
      if (cur.norm() > 1e-9 && want.norm() > 1e-9) {
        // Image angles (y down) -> a rotation about the view axis through the head.
        const double angle = std::atan2(cur.x() * want.y() - cur.y() * want.x(), cur.dot(want));
        // A positive image angle (clockwise on screen, y down) is a clockwise turn seen from the eye,
        // i.e. a positive rotation about the view direction.
        M = Eigen::Translation3d(head) * Eigen::AngleAxisd(angle, axis) * Eigen::Translation3d(-head) * M;
      }
    }
    pose[static_cast<std::size_t>(b)] = M;
    T[static_cast<std::size_t>(b)] = factor[static_cast<std::size_t>(b)] == 1.0 ? M : M * boneStretch(bone, factor[static_cast<std::size_t>(b)]);
  }
  return T;
}

} // namespace sb
