#include "algorithms/skeleton/limb_pairing.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>

#include "algorithms/core/error.h"

namespace sb {

double Limb::length() const {
  double l = 0;
  for (std::size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
  return l;
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxTurn = 110.0 * kPi / 180.0; // a limb's chain does not turn back more than this

// The point at arc-length share `f` (0..1) along a path.
Eigen::Vector2d along(const std::vector<Eigen::Vector2d>& path, double f) {
  double total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) total += (path[i] - path[i - 1]).norm();
  double want = std::clamp(f, 0.0, 1.0) * total;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double seg = (path[i] - path[i - 1]).norm();
    if (want <= seg && seg > 0) return path[i - 1] + (want / seg) * (path[i] - path[i - 1]);
    want -= seg;
  }
  return path.back();
}

double angleDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)) * 180.0 / kPi;
}

} // namespace

std::vector<LimbSegment> limbSegments(const Limb& limb, const LimbPairingParams& params) {
  const std::size_t n = limb.bones.size();
  if (limb.path.size() != n + 1) throw Error(ErrorCode::InvalidArgument, "limb segments: a rig limb's path must have one point per bone and its base");
  std::vector<double> len(n);
  double total = 0;
  for (std::size_t k = 0; k < n; ++k) total += len[k] = (limb.path[k + 1] - limb.path[k]).norm();
  if (n == 0 || total < 1e-9) return {};
  // Straight runs: a bone that turns away from its run's direction starts a
  // new one (bones seen end-on join the run they are in).
  std::vector<LimbSegment> runs;
  for (std::size_t k = 0; k < n; ++k) {
    const int b = static_cast<int>(k);
    if (runs.empty()) {
      runs.push_back({b, b});
      continue;
    }
    LimbSegment& cur = runs.back();
    const Eigen::Vector2d dir = limb.path[k] - limb.path[static_cast<std::size_t>(cur.first)];
    const Eigen::Vector2d d = limb.path[k + 1] - limb.path[k];
    const bool tiny = len[k] < params.minSegmentShare * total || dir.norm() < 1e-9;
    if (tiny || angleDeg(dir, d) <= params.segmentTurnDeg) cur.last = b;
    else runs.push_back({b, b});
  }
  auto length = [&](const LimbSegment& r) {
    double l = 0;
    for (int k = r.first; k <= r.last; ++k) l += len[static_cast<std::size_t>(k)];
    return l;
  };
  // Tiny runs (a hand's last bones, a wobble of a curve skeleton) join the run before.
  std::vector<LimbSegment> merged;
  for (const LimbSegment& r : runs) {
    if (!merged.empty() && length(r) < params.minSegmentShare * total) merged.back().last = r.last;
    else merged.push_back(r);
  }
  // A short first run that leaves the limb's line (a clavicle, a hip bone)
  // stays: the limb turns at its end, the shoulder or the hip.
  // So does a longer first run across the limb's line (a curve skeleton's
  // arm starts at the neck and runs along the shoulder); one as long as the
  // rest is an upper arm bent at the elbow, and turns.
  if (merged.size() > 1) {
    const LimbSegment& first = merged.front();
    const Eigen::Vector2d across = limb.path[static_cast<std::size_t>(first.last) + 1] - limb.path[static_cast<std::size_t>(first.first)];
    const Eigen::Vector2d onwards = limb.path.back() - limb.path[static_cast<std::size_t>(first.last) + 1];
    const bool crosses = across.norm() > 1e-9 && onwards.norm() > 1e-9 && angleDeg(across, onwards) > params.baseTurnDeg;
    if (length(first) < params.baseShare * total || (crosses && length(first) < params.baseCrossShare * total)) merged.erase(merged.begin());
  }
  // A long straight run (an arm hanging straight) bends where it may: at
  // the joint nearest its middle (the elbow, the knee).
  std::vector<LimbSegment> out;
  for (const LimbSegment& r : merged) {
    const double l = length(r);
    if (r.first == r.last || l < params.splitShare * total) {
      out.push_back(r);
      continue;
    }
    int best = r.first;
    double acc = 0, bestGap = HUGE_VAL;
    for (int k = r.first; k < r.last; ++k) {
      acc += len[static_cast<std::size_t>(k)];
      if (std::abs(acc - 0.5 * l) < bestGap) bestGap = std::abs(acc - 0.5 * l), best = k;
    }
    double upper = 0;
    for (int k = r.first; k <= best; ++k) upper += len[static_cast<std::size_t>(k)];
    if (std::min(upper, l - upper) < 2.0 * params.minSegmentShare * total) { // no joint near the middle: one piece
      out.push_back(r);
      continue;
    }
    out.push_back({r.first, best});
    out.push_back({best + 1, r.last});
  }
  // A segment begins at a bone long enough to have a direction in the image.
  for (LimbSegment& r : out)
    while (r.first < r.last && len[static_cast<std::size_t>(r.first)] < 2.0) ++r.first;
  return out;
}

std::vector<Limb> sketchLimbs(const SketchSkeleton& s) {
  const int nj = static_cast<int>(s.joints.size());
  std::vector<std::vector<int>> incident(static_cast<std::size_t>(nj));
  for (int b = 0; b < static_cast<int>(s.bones.size()); ++b) {
    incident[static_cast<std::size_t>(s.bones[static_cast<std::size_t>(b)].first)].push_back(b);
    incident[static_cast<std::size_t>(s.bones[static_cast<std::size_t>(b)].second)].push_back(b);
  }
  std::vector<Limb> out;
  for (int e = 0; e < nj; ++e) {
    if (incident[static_cast<std::size_t>(e)].size() != 1) continue;
    Limb limb;
    std::vector<char> used(s.bones.size(), 0);
    int cur = e;
    while (true) {
      int next = -1;
      for (int b : incident[static_cast<std::size_t>(cur)])
        if (!used[static_cast<std::size_t>(b)]) next = b;
      if (next < 0) break;
      used[static_cast<std::size_t>(next)] = 1;
      const auto& [a, z] = s.bones[static_cast<std::size_t>(next)];
      std::vector<Eigen::Vector2d> p = s.branches[static_cast<std::size_t>(next)];
      if (a != cur) std::reverse(p.begin(), p.end());
      limb.path.insert(limb.path.end(), p.begin() + (limb.path.empty() ? 0 : 1), p.end());
      cur = a == cur ? z : a;
      if (incident[static_cast<std::size_t>(cur)].size() != 2) break;
    }
    if (limb.path.size() < 2) continue;
    std::reverse(limb.path.begin(), limb.path.end()); // base (junction) first
    out.push_back(std::move(limb));
  }
  return out;
}

std::vector<Limb> rigLimbs(const std::vector<Bone>& bones, const Camera& camera, double significantShare) {
  const int n = static_cast<int>(bones.size());
  std::vector<std::vector<int>> kids(static_cast<std::size_t>(n));
  std::vector<int> roots;
  for (int b = 0; b < n; ++b) {
    const int p = bones[static_cast<std::size_t>(b)].parent;
    if (p >= n) throw Error(ErrorCode::InvalidArgument, "rig limbs: bone " + bones[static_cast<std::size_t>(b)].name + " has an unknown parent");
    (p >= 0 ? kids[static_cast<std::size_t>(p)] : roots).push_back(b);
  }
  std::vector<Eigen::Vector2d> head(static_cast<std::size_t>(n)), tail(static_cast<std::size_t>(n));
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (int b = 0; b < n; ++b) {
    head[static_cast<std::size_t>(b)] = camera.project(bones[static_cast<std::size_t>(b)].head);
    tail[static_cast<std::size_t>(b)] = camera.project(bones[static_cast<std::size_t>(b)].tail);
    lo = std::min({lo, head[static_cast<std::size_t>(b)].y(), tail[static_cast<std::size_t>(b)].y()});
    hi = std::max({hi, head[static_cast<std::size_t>(b)].y(), tail[static_cast<std::size_t>(b)].y()});
  }
  const double threshold = significantShare * std::max(hi - lo, 1e-9);
  // Longest projected path from each bone's head down its subtree.
  std::vector<double> reach(static_cast<std::size_t>(n), -1);
  std::function<double(int, int)> reachOf = [&](int b, int depth) -> double {
    if (depth > n) throw Error(ErrorCode::InvalidArgument, "rig limbs: the bone hierarchy has a cycle");
    double& r = reach[static_cast<std::size_t>(b)];
    if (r >= 0) return r;
    double best = 0;
    for (int c : kids[static_cast<std::size_t>(b)]) best = std::max(best, reachOf(c, depth + 1));
    return r = (tail[static_cast<std::size_t>(b)] - head[static_cast<std::size_t>(b)]).norm() + best;
  };
  for (int b = 0; b < n; ++b) reachOf(b, 0);
  std::vector<Limb> out;
  // Walks a chain from `b`; a chain that ends in a significant junction is torso, not a limb.
  std::function<void(int)> walk = [&](int start) {
    Limb limb;
    limb.path.push_back(head[static_cast<std::size_t>(start)]);
    int b = start;
    while (true) {
      limb.bones.push_back(b);
      limb.path.push_back(tail[static_cast<std::size_t>(b)]);
      std::vector<int> longKids;
      for (int c : kids[static_cast<std::size_t>(b)])
        if (reach[static_cast<std::size_t>(c)] >= threshold) longKids.push_back(c);
      if (longKids.size() >= 2) {
        for (int c : longKids) walk(c);
        return; // torso
      }
      // Onwards along the child of longest reach among those that carry on in
      // about the same direction: a head's jaw and tongue turn back down, a
      // hand's middle finger carries on.
      const Eigen::Vector2d dir = tail[static_cast<std::size_t>(b)] - head[static_cast<std::size_t>(b)];
      int next = -1;
      for (int c : kids[static_cast<std::size_t>(b)]) {
        const Eigen::Vector2d d = tail[static_cast<std::size_t>(c)] - head[static_cast<std::size_t>(c)];
        const bool onwards = dir.norm() < 1e-9 || d.norm() < 1e-9 || d.dot(dir) > std::cos(kMaxTurn) * d.norm() * dir.norm();
        const bool tiny = reach[static_cast<std::size_t>(c)] < 0.25 * threshold; // an eye, a toe's last joint
        if (onwards && !tiny && (next < 0 || reach[static_cast<std::size_t>(c)] > reach[static_cast<std::size_t>(next)])) next = c;
      }
      if (next < 0) break;
      b = next;
    }
    if (limb.length() >= threshold) out.push_back(std::move(limb));
  };
  // Several long roots meet at one point too (a pelvis): each is its own limb.
  std::vector<int> longRoots;
  for (int r : roots)
    if (reach[static_cast<std::size_t>(r)] >= threshold) longRoots.push_back(r);
  for (int r : longRoots) walk(r);
  return out;
}

LimbPairing pairLimbs(const SketchSkeleton& sketch, const std::vector<Bone>& bones, const Camera& camera, const LimbPairingParams& params,
                      const LimbRadii* radii) {
  if (bones.empty()) throw Error(ErrorCode::InvalidArgument, "limb pairing: the template has no bones");
  LimbPairing out;
  out.rig = rigLimbs(bones, camera, params.significantShare);
  if (out.rig.empty()) throw Error(ErrorCode::InvalidArgument, "limb pairing: the template's rig has no limbs");
  double lo = HUGE_VAL, hi = -HUGE_VAL; // the whole rig's image height (limbs leave the torso out)
  for (const Bone& b : bones)
    for (const Eigen::Vector3d& q : {b.head, b.tail}) lo = std::min(lo, camera.project(q).y()), hi = std::max(hi, camera.project(q).y());
  const double height = std::max(hi - lo, 1e-9);
  for (Limb& l : sketchLimbs(sketch))
    if (l.length() >= params.minSketchLimbShare * height) out.sketch.push_back(std::move(l));
  if (out.sketch.empty()) throw Error(ErrorCode::InvalidSketch, "limb pairing: the sketch's skeleton has no limbs (no ends)");
  std::vector<std::tuple<double, int, int>> costs;
  for (int s = 0; s < static_cast<int>(out.sketch.size()); ++s)
    for (int r = 0; r < static_cast<int>(out.rig.size()); ++r) {
      const Limb& a = out.sketch[static_cast<std::size_t>(s)];
      const Limb& b = out.rig[static_cast<std::size_t>(r)];
      const Eigen::Vector2d da = a.path.back() - a.path.front(), db = b.path.back() - b.path.front();
      const double cosAngle = da.norm() > 0 && db.norm() > 0 ? da.dot(db) / (da.norm() * db.norm()) : 0.0;
      const double c = (a.path.back() - b.path.back()).norm() / height + params.directionWeight * (1.0 - cosAngle);
      if (c <= params.maxCost) costs.emplace_back(c, s, r);
    }
  std::sort(costs.begin(), costs.end());
  std::vector<char> sUsed(out.sketch.size(), 0), rUsed(out.rig.size(), 0);
  for (const auto& [c, s, r] : costs) {
    if (sUsed[static_cast<std::size_t>(s)] || rUsed[static_cast<std::size_t>(r)]) continue;
    sUsed[static_cast<std::size_t>(s)] = rUsed[static_cast<std::size_t>(r)] = 1;
    out.pairs.emplace_back(s, r);
  }
  std::sort(out.pairs.begin(), out.pairs.end());
  for (const auto& [s, r] : out.pairs) {
    const Limb& rl = out.rig[static_cast<std::size_t>(r)];
    const Limb& whole = out.sketch[static_cast<std::size_t>(s)];
    std::vector<LimbSegment> segments = limbSegments(rl, params);
    // Twin limbs: another rig limb leaves the same junction the same way (a
    // curve skeleton's legs from the pelvis). Turned about the shared
    // junction, the two would sweep their inner skin through each other (the
    // crotch turns over as the legs close); the first bone stays instead, as
    // a hip bone does, and the limb turns about its tail.
    if (!segments.empty() && segments.front().first == 0 && (segments.front().last > 0 || segments.size() > 1)) {
      const Eigen::Vector2d d = rl.path.back() - rl.path.front();
      for (std::size_t o = 0; o < out.rig.size(); ++o) {
        const Limb& other = out.rig[o];
        if (o == static_cast<std::size_t>(r) || other.path.size() < 2 || (other.path.front() - rl.path.front()).norm() > 2.0) continue;
        const Eigen::Vector2d e = other.path.back() - other.path.front();
        if (d.norm() > 0 && e.norm() > 0 && angleDeg(d, e) < params.twinLimbDeg) {
          if (segments.front().last > 0) segments.front().first = 1;
          else segments.erase(segments.begin()); // a segment of the first bone alone: it stays
          break;
        }
      }
    }
    // The sketch limb from where it passes the first turned segment's pivot:
    // a sketch's arm runs from the chest's junction, a rig's from the shoulder.
    const Eigen::Vector2d pivot0 = rl.path[static_cast<std::size_t>(segments.empty() ? 0 : segments.front().first)];
    std::vector<Eigen::Vector2d> sl = whole.path;
    std::size_t from = 0;
    for (std::size_t i = 1; i + 1 < sl.size(); ++i)
      if ((sl[i] - pivot0).squaredNorm() < (sl[from] - pivot0).squaredNorm()) from = i;
    sl.erase(sl.begin(), sl.begin() + static_cast<std::ptrdiff_t>(from));
    const Eigen::Vector2d ds = sl.back() - sl.front(), dr = rl.path.back() - pivot0;
    out.turnDeg.push_back(ds.norm() > 0 && dr.norm() > 0 ? angleDeg(dr, ds) : 0.0);
    out.lengthFactor.push_back(1.0);
    if (segments.empty()) continue;
    // Arc length of the rig limb from the first pivot to each path point.
    std::vector<double> run(rl.path.size(), 0.0);
    for (std::size_t k = 1; k < rl.path.size(); ++k) run[k] = run[k - 1] + (rl.path[k] - rl.path[k - 1]).norm();
    const double base = run[static_cast<std::size_t>(segments.front().first)];
    const double total = std::max(run.back() - base, 1e-9);
    // Pose the limb segment by segment in the image, as alignBonesInView
    // will: each segment turns about its pivot so that its end lands on the
    // sketch limb at the same share of length; everything beyond turns with it.
    std::vector<Eigen::Vector2d> P = rl.path;
    // The limb's scale: from the pivot on, reaching as far as the sketch limb.
    if (radii && radii->sketch && radii->rig && params.maxLengthFactor > 1.0) {
      auto tip = [&](const std::vector<Eigen::Vector2d>& path, double radius) {
        const Eigen::Vector2d dir = path.back() - along(path, 0.9);
        return dir.norm() > 1e-9 ? Eigen::Vector2d(path.back() + radius * dir.normalized()) : path.back();
      };
      const double reachSketch = (tip(sl, radii->sketch(sl.back())) - pivot0).norm();
      const double reachRig = (tip(rl.path, radii->rig(rl.path.back())) - pivot0).norm();
      // The long bones of the chain from the pivot take the difference (a
      // hand and its fingers are carried, not stretched).
      const std::size_t a0 = static_cast<std::size_t>(segments.front().first);
      std::vector<char> stretch(rl.bones.size(), 0);
      double stretched = 0;
      for (std::size_t k = a0; k < rl.bones.size(); ++k) {
        const double len = (rl.path[k + 1] - rl.path[k]).norm();
        if (len >= params.minStretchedBoneShare * reachRig) stretch[k] = 1, stretched += len;
      }
      // The reaches are measured to about a tenth (where a medial axis ends
      // in a round tip, which bone ends a rig's limb): the first
      // minLengthChange of the difference is left to the silhouette warp and
      // the final deformation, the rest is stretched.
      const double asked = stretched > 1e-9 ? (reachSketch - reachRig) / stretched : 0.0;
      const double kept = std::copysign(std::max(0.0, std::abs(asked) - params.minLengthChange), asked);
      const double f = std::clamp(1.0 + kept, 1.0 / params.maxLengthFactor, params.maxLengthFactor);
      if (f != 1.0) {
        Eigen::Vector2d shift = Eigen::Vector2d::Zero();
        for (std::size_t k = a0; k < rl.bones.size(); ++k) {
          if (stretch[k]) {
            shift += (f - 1.0) * (rl.path[k + 1] - rl.path[k]);
            out.boneLengths[bones[static_cast<std::size_t>(rl.bones[k])].name] = f;
          }
          P[k + 1] += shift;
        }
        out.lengthFactor.back() = f;
      }
    }
    // A base run that stays (a clavicle) follows a big turn of the first
    // segment by a third of the turn beyond baseFollowFromDeg: the
    // scapulohumeral rhythm (the shoulder rises as the arm goes up).
    if (segments.front().first > 0 && params.baseFollowShare > 0) {
      const LimbSegment& seg = segments.front();
      const std::size_t a = static_cast<std::size_t>(seg.first), z = static_cast<std::size_t>(seg.last) + 1;
      const Eigen::Vector2d target = along(sl, (run[z] - base) / total);
      const Eigen::Vector2d cur = P[z] - P[a], want = target - P[a];
      if (cur.norm() > 1e-9 && want.norm() > 1e-9) {
        const double angle = std::atan2(cur.x() * want.y() - cur.y() * want.x(), cur.dot(want));
        const double beyond = std::abs(angle) - params.baseFollowFromDeg * kPi / 180.0;
        // The first bone of the base with a direction in the image turns.
        std::size_t b0 = 0;
        while (b0 + 1 < a && (P[b0 + 1] - P[b0]).norm() < 2.0) ++b0;
        if (beyond > 0 && (P[b0 + 1] - P[b0]).norm() >= 2.0) {
          const Eigen::Rotation2Dd R(std::copysign(params.baseFollowShare * beyond, angle));
          for (std::size_t k = b0 + 1; k < P.size(); ++k) P[k] = P[b0] + R * (P[k] - P[b0]);
          const std::string name = "limb" + std::to_string(s) + ".base";
          out.sketchJoints.push_back({name, P[b0 + 1]});
          out.jointPairs.push_back({bones[static_cast<std::size_t>(rl.bones[b0])].name + ":tail", name});
        }
      }
    }
    for (const LimbSegment& seg : segments) {
      const std::size_t a = static_cast<std::size_t>(seg.first), z = static_cast<std::size_t>(seg.last) + 1;
      const Eigen::Vector2d target = along(sl, (run[z] - base) / total);
      const Eigen::Vector2d cur = P[z] - P[a], want = target - P[a];
      if (cur.norm() < 1e-9 || want.norm() < 1e-9) continue;
      const double angle = std::atan2(cur.x() * want.y() - cur.y() * want.x(), cur.dot(want));
      if (std::abs(angle) * 180.0 / kPi < params.minTurnDeg) continue;
      const Eigen::Rotation2Dd R(angle);
      for (std::size_t k = a + 1; k < P.size(); ++k) P[k] = P[a] + R * (P[k] - P[a]);
      const std::string name = "limb" + std::to_string(s) + "." + std::to_string(seg.first);
      out.sketchJoints.push_back({name, P[a + 1]});
      out.jointPairs.push_back({bones[static_cast<std::size_t>(rl.bones[a])].name + ":tail", name});
    }
  }
  return out;
}

} // namespace sb
