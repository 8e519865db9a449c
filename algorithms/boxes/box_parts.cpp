#include "algorithms/boxes/box_parts.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/bspline.h"
#include "algorithms/core/error.h"
#include "algorithms/core/surface_locator.h"

namespace sb {

namespace {

Eigen::Vector3d boxOrigin3(const BoxSolution& b) { return {b.originPx.x(), -b.originPx.y(), b.depth}; }

void setOrigin3(BoxSolution& b, const Eigen::Vector3d& o) {
  b.originPx = Eigen::Vector2d(o.x(), -o.y());
  b.depth = o.z();
}

void refreshAxisAngle(BoxSolution& b) {
  rotationAxisAngle(b.rotation, b.axis, b.angleDeg);
  b.angleDeg *= 180.0 / M_PI;
}

Eigen::Vector3d boxCentre(const BoxSolution& b) { return boxOrigin3(b) + b.rotation * (0.5 * b.lengths); }

std::vector<cv::Point2f> hullPx(const BoxPart& part, BoxView view) {
  std::vector<cv::Point2f> pts, hull;
  for (const auto& p : partOutlinePx(part, view)) pts.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  cv::convexHull(pts, hull);
  return hull;
}

// The centre of face f of a box (f / 2: the axis, f % 2: its far side), same frame as the box.
Eigen::Vector3d faceCentre(const BoxSolution& b, int f) {
  Eigen::Vector3d share = Eigen::Vector3d::Constant(0.5);
  share(f / 2) = f % 2 ? 1.0 : 0.0;
  return boxOrigin3(b) + b.rotation * b.lengths.cwiseProduct(share);
}

// Where two parts' outlines meet in the view (pixels): the centroid of their
// overlap, or the midpoint of their nearest vertices when they only come close.
Eigen::Vector2d contactPointPx(const BoxPart& a, const BoxPart& b, BoxView view) {
  const std::vector<cv::Point2f> ha = hullPx(a, view), hb = hullPx(b, view);
  std::vector<cv::Point2f> inter;
  if (cv::intersectConvexConvex(ha, hb, inter, true) > 0 && inter.size() >= 3) {
    const cv::Moments m = cv::moments(inter);
    if (m.m00 > 1e-9) return {m.m10 / m.m00, m.m01 / m.m00};
  }
  double best = 1e300;
  Eigen::Vector2d mid = Eigen::Vector2d::Zero();
  for (const auto& p : ha)
    for (const auto& q : hb) {
      const double d = std::hypot(p.x - q.x, p.y - q.y);
      if (d < best) best = d, mid = Eigen::Vector2d(0.5 * (p.x + q.x), 0.5 * (p.y + q.y));
    }
  return mid;
}

// The middle of a box's extent along the view ray through a pixel (the view
// frame's depth), the pixel first moved just inside the box's outline when the
// ray would miss it. `inView` is the part's box in the view's frame.
double midDepthAt(const BoxSolution& inView, const BoxPart& part, Eigen::Vector2d px, BoxView view) {
  const std::vector<cv::Point2f> hull = hullPx(part, view);
  if (cv::pointPolygonTest(hull, cv::Point2f(static_cast<float>(px.x()), static_cast<float>(px.y())), false) < 0) {
    Eigen::Vector2d nearest = px, centre = Eigen::Vector2d::Zero();
    double best = 1e300;
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const Eigen::Vector2d a(hull[i].x, hull[i].y), b(hull[(i + 1) % hull.size()].x, hull[(i + 1) % hull.size()].y);
      centre += a / static_cast<double>(hull.size());
      const double t = std::clamp((px - a).dot(b - a) / std::max(1e-12, (b - a).squaredNorm()), 0.0, 1.0);
      const Eigen::Vector2d c = a + t * (b - a);
      if ((c - px).norm() < best) best = (c - px).norm(), nearest = c;
    }
    px = nearest + 0.5 * (centre - nearest).normalized();
  }
  const Eigen::Vector3d o = boxOrigin3(inView);
  const Eigen::Vector3d ray(px.x(), -px.y(), 0.0); // view frame, z = 0; direction +z
  double t0 = -1e300, t1 = 1e300;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d axis = inView.rotation.col(i);
    const double a = axis.dot(ray - o), b = axis.z();
    if (std::abs(b) < 1e-12) {
      if (a < -1e-9 || a > inView.lengths(i) + 1e-9) return boxCentre(inView).z();
      continue;
    }
    double lo = -a / b, hi = (inView.lengths(i) - a) / b;
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo), t1 = std::min(t1, hi);
  }
  return t0 <= t1 ? 0.5 * (t0 + t1) : boxCentre(inView).z();
}

void checkIndex(const std::vector<BoxPart>& parts, int i, const char* what) {
  if (i < 0 || i >= static_cast<int>(parts.size()))
    throw Error(ErrorCode::InvalidArgument, std::string(what) + " " + std::to_string(i) + " is not a part (there are " +
                                                std::to_string(parts.size()) + ")");
}

TriMesh toFrame(const TriMesh& m, const Eigen::Matrix3d& worldToFrame) {
  TriMesh out = m;
  out.V = m.V * worldToFrame.transpose();
  out.N.resize(0, 3);
  return out;
}

// The part's box refitted around its shape: the same axes, the shape's extents along them.
void refitBox(BoxPart& part) {
  if (part.shape.vertexCount() == 0) return;
  const Eigen::Matrix3d& R = part.box.rotation;
  const Eigen::MatrixX3d u = part.shape.V * R; // rows: coordinates along the box axes
  const Eigen::Vector3d lo = u.colwise().minCoeff().transpose(), hi = u.colwise().maxCoeff().transpose();
  part.box.lengths = (hi - lo).cwiseMax(1e-6);
  setOrigin3(part.box, R * lo);
}

// Chain ancestor of each part (itself when on the chain), -1 when it hangs from none.
std::vector<int> chainAncestors(const std::vector<BoxPart>& parts, const std::vector<int>& chain) {
  const std::set<int> on(chain.begin(), chain.end());
  std::vector<int> anc(parts.size(), -1);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    int p = static_cast<int>(i);
    for (std::size_t guard = 0; p >= 0 && guard <= parts.size(); ++guard) {
      if (on.count(p)) {
        anc[i] = p;
        break;
      }
      p = parts[static_cast<std::size_t>(p)].parent;
    }
  }
  return anc;
}

PoseOutcome poseChain(const std::vector<BoxPart>& parts, const std::vector<int>& chain, const Polyline2& strokePx, BoxView view,
                      const LineOfActionParams& params) {
  if (chain.empty()) throw Error(ErrorCode::InvalidArgument, "posing needs at least one box");
  for (int i : chain) checkIndex(parts, i, "chain part");
  std::vector<BoxSolution> inView;
  for (int i : chain) inView.push_back(boxToView(parts[static_cast<std::size_t>(i)].box, view));
  PoseOutcome out;
  const std::vector<BoxSolution> posed = poseBoxChain(inView, strokePx, params, &out.fit);
  const Eigen::Matrix3d Rv = boxViewRotation(view);
  std::map<int, std::pair<Eigen::Matrix3d, Eigen::Vector3d>> motion; // world rigid motion of each chain part
  for (std::size_t k = 0; k < chain.size(); ++k) {
    const Eigen::Matrix3d Rm = posed[k].rotation * inView[k].rotation.transpose();
    const Eigen::Vector3d t = boxOrigin3(posed[k]) - Rm * boxOrigin3(inView[k]);
    motion[chain[k]] = {Rv * Rm * Rv.transpose(), Rv * t};
  }
  out.parts = parts;
  out.chain = chain;
  const std::vector<int> anc = chainAncestors(parts, chain);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (anc[i] < 0) continue;
    const auto& [R, t] = motion.at(anc[i]);
    movePart(out.parts[i], R, t);
    if (anc[i] != static_cast<int>(i)) ++out.followers;
  }
  return out;
}

} // namespace


TriMesh partMesh(const BoxPart& part) { return part.shape.faceCount() > 0 ? part.shape : boxMesh(part.box); }

Eigen::Matrix3d boxViewRotation(BoxView view) {
  Eigen::Matrix3d R;
  switch (view) {
  case BoxView::Front: return Eigen::Matrix3d::Identity();
  case BoxView::Side: R << 0, 0, 1, 0, 1, 0, -1, 0, 0; return R; // view x = world -z, y = y, z = x
  case BoxView::Top: R << 1, 0, 0, 0, 0, 1, 0, -1, 0; return R;  // view x = x, y = world -z, z = y
  }
  return Eigen::Matrix3d::Identity();
}

BoxView boxViewFromName(const std::string& name) {
  for (BoxView v : {BoxView::Front, BoxView::Side, BoxView::Top})
    if (name == boxViewName(v)) return v;
  throw Error(ErrorCode::InvalidArgument, "unknown view '" + name + "' (front, side or top)");
}

const char* boxViewName(BoxView view) {
  switch (view) {
  case BoxView::Front: return "front";
  case BoxView::Side: return "side";
  case BoxView::Top: return "top";
  }
  return "front";
}

BoxSolution boxToWorld(const BoxSolution& inView, BoxView view) {
  const Eigen::Matrix3d Rv = boxViewRotation(view);
  BoxSolution b = inView;
  b.rotation = Rv * inView.rotation;
  setOrigin3(b, Rv * boxOrigin3(inView));
  refreshAxisAngle(b);
  return b;
}

BoxSolution boxToView(const BoxSolution& inWorld, BoxView view) {
  const Eigen::Matrix3d Rv = boxViewRotation(view);
  BoxSolution b = inWorld;
  b.rotation = Rv.transpose() * inWorld.rotation;
  setOrigin3(b, Rv.transpose() * boxOrigin3(inWorld));
  refreshAxisAngle(b);
  return b;
}

std::vector<Eigen::Vector2d> partOutlinePx(const BoxPart& part, BoxView view) {
  const Eigen::Matrix3d Rt = boxViewRotation(view).transpose();
  std::vector<Eigen::Vector2d> px;
  const auto add = [&](const Eigen::Vector3d& w) {
    const Eigen::Vector3d v = Rt * w;
    px.emplace_back(v.x(), -v.y());
  };
  if (part.shape.vertexCount() > 0) {
    for (int v = 0; v < part.shape.vertexCount(); ++v) add(part.shape.V.row(v).transpose());
  } else {
    const TriMesh m = boxMesh(part.box);
    for (int v = 0; v < 8; ++v) add(m.V.row(v).transpose());
  }
  return px;
}

void movePart(BoxPart& part, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  part.box.rotation = R * part.box.rotation;
  setOrigin3(part.box, R * boxOrigin3(part.box) + t);
  refreshAxisAngle(part.box);
  if (part.shape.vertexCount() > 0) {
    part.shape.V = (part.shape.V * R.transpose()).rowwise() + t.transpose();
    part.shape.N.resize(0, 3);
  }
}

double partGap(const BoxPart& a, const BoxPart& b, BoxView view) {
  const std::vector<cv::Point2f> ha = hullPx(a, view), hb = hullPx(b, view);
  if (ha.size() < 3 || hb.size() < 3) throw Error(ErrorCode::InvalidSketch, "a part's outline is degenerate");
  std::vector<cv::Point2f> inter;
  if (cv::intersectConvexConvex(ha, hb, inter, true) > 0) return 0.0;
  double gap = 1e300;
  for (const auto& p : ha) gap = std::min(gap, std::max(0.0, -cv::pointPolygonTest(hb, p, true)));
  for (const auto& p : hb) gap = std::min(gap, std::max(0.0, -cv::pointPolygonTest(ha, p, true)));
  return gap;
}

int connectPart(std::vector<BoxPart>& parts, int index, BoxView view, const ConnectParams& params) {
  checkIndex(parts, index, "part");
  int best = -1;
  double bestGap = params.tolerancePx;
  for (int j = 0; j < index; ++j) {
    const double g = partGap(parts[static_cast<std::size_t>(index)], parts[static_cast<std::size_t>(j)], view);
    if (g <= bestGap) {
      bestGap = g;
      best = j;
    }
  }
  BoxPart& p = parts[static_cast<std::size_t>(index)];
  p.parent = best;
  if (best >= 0 && params.alignDepth) {
    // Joined where they touch. The faces that meet are the pair facing each
    // other (normals within 25 degrees of opposite) whose centres lie nearest
    // in the view; the new box slides along the view until their planes meet
    // (a leg under the pelvis, an arm against the chest, boxes drawn tilted
    // stack along their tilt). Faces seen edge-on cannot be met by sliding
    // along the view: then, where the outlines meet, both boxes get the same
    // middle depth along the view ray (boxes square to the view: their centres').
    const BoxPart& parent = parts[static_cast<std::size_t>(best)];
    const BoxSolution a = boxToView(parent.box, view), b = boxToView(p.box, view);
    double bestDist = 1e300, dz = 0;
    bool facing = false;
    for (int fa = 0; fa < 6; ++fa)
      for (int fb = 0; fb < 6; ++fb) {
        const Eigen::Vector3d na = (fa % 2 ? 1.0 : -1.0) * a.rotation.col(fa / 2), nb = (fb % 2 ? 1.0 : -1.0) * b.rotation.col(fb / 2);
        if (na.dot(nb) > -std::cos(25.0 * M_PI / 180.0)) continue;
        const Eigen::Vector3d ca = faceCentre(a, fa), cb = faceCentre(b, fb);
        const double d = (ca - cb).head<2>().norm();
        if (d >= bestDist) continue;
        bestDist = d;
        facing = std::abs(na.z()) >= 0.15;
        dz = facing ? na.dot(ca - cb) / na.z() : 0.0;
      }
    if (!facing) {
      const Eigen::Vector2d q = contactPointPx(parent, p, view);
      dz = midDepthAt(a, parent, q, view) - midDepthAt(b, p, q, view);
    }
    movePart(p, Eigen::Matrix3d::Identity(), dz * boxViewRotation(view).col(2));
  }
  return best;
}

int connectParts(std::vector<BoxPart>& parts, BoxView view, const ConnectParams& params) {
  int n = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    parts[i].parent = -1;
    if (i > 0 && connectPart(parts, static_cast<int>(i), view, params) >= 0) ++n;
  }
  return n;
}

std::vector<int> partPath(const std::vector<BoxPart>& parts, int from, int to) {
  checkIndex(parts, from, "part");
  checkIndex(parts, to, "part");
  const auto ancestors = [&](int i) {
    std::vector<int> up;
    for (std::size_t guard = 0; i >= 0 && guard <= parts.size(); ++guard) {
      up.push_back(i);
      i = parts[static_cast<std::size_t>(i)].parent;
    }
    return up;
  };
  const std::vector<int> a = ancestors(from), b = ancestors(to);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto it = std::find(b.begin(), b.end(), a[i]);
    if (it == b.end()) continue;
    std::vector<int> path(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(i) + 1); // from .. common ancestor
    for (auto r = std::make_reverse_iterator(it); r != b.rend(); ++r) path.push_back(*r); // .. down to `to`
    return path;
  }
  return from == to ? std::vector<int>{from} : std::vector<int>{from, to};
}

int partNearest(const std::vector<BoxPart>& parts, const Eigen::Vector2d& px, BoxView view) {
  int best = -1;
  double bestGap = 1e300, bestCentre = 1e300;
  const cv::Point2f q(static_cast<float>(px.x()), static_cast<float>(px.y()));
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const double gap = std::max(0.0, -cv::pointPolygonTest(hullPx(parts[i], view), q, true));
    const Eigen::Vector3d c = boxViewRotation(view).transpose() * boxCentre(parts[i].box);
    const double centre = (Eigen::Vector2d(c.x(), -c.y()) - px).norm();
    if (gap < bestGap - 1e-9 || (std::abs(gap - bestGap) <= 1e-9 && centre < bestCentre)) {
      best = static_cast<int>(i);
      bestGap = gap;
      bestCentre = centre;
    }
  }
  return best;
}

PoseOutcome poseParts(const std::vector<BoxPart>& parts, const Polyline2& strokePx, BoxView view, const LineOfActionParams& params) {
  if (parts.empty()) throw Error(ErrorCode::InvalidArgument, "posing needs at least one box");
  if (strokePx.points.size() < 2) throw Error(ErrorCode::InvalidSketch, "the line of action needs a stroke of two points or more");
  const bool connected = std::any_of(parts.begin(), parts.end(), [](const BoxPart& p) { return p.parent >= 0; });
  std::vector<int> chain;
  if (connected) {
    chain = partPath(parts, partNearest(parts, strokePx.points.front(), view), partNearest(parts, strokePx.points.back(), view));
  } else {
    for (std::size_t i = 0; i < parts.size(); ++i) chain.push_back(static_cast<int>(i));
  }
  return poseChain(parts, chain, strokePx, view, params);
}

PoseOutcome alignPartsToSpline(const std::vector<BoxPart>& parts, const std::vector<int>& chain, const Polyline2& strokePx,
                               BoxView view) {
  Polyline3 pts;
  for (const auto& p : strokePx.points) pts.points.emplace_back(p.x(), p.y(), 0.0);
  const int controls = std::clamp(static_cast<int>(pts.points.size()) / 4, 4, 8);
  const CubicBSpline spline = fitCubicBSpline(pts, controls);
  Polyline2 curve;
  for (const auto& p : spline.sample(64).points) curve.points.emplace_back(p.x(), p.y());
  LineOfActionParams params;
  params.lambdaT = 1.0; // the direction of the curve matters as much as its place
  return poseChain(parts, chain, curve, view, params);
}

BoxPart mirrorPart(const BoxPart& part, double planeX) {
  const Eigen::Matrix3d M = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const Eigen::Vector3d shift(2 * planeX, 0, 0);
  BoxPart out = part;
  const BoxSolution& b = part.box;
  out.box.rotation = M * b.rotation * M; // the x edge flipped: proper again, F moves to the old G
  setOrigin3(out.box, M * (boxOrigin3(b) + b.rotation.col(0) * b.lengths.x()) + shift);
  refreshAxisAngle(out.box);
  if (part.shape.vertexCount() > 0) {
    out.shape.V = (part.shape.V * M).rowwise() + shift.transpose();
    out.shape.F.col(1).swap(out.shape.F.col(2));
    out.shape.N.resize(0, 3);
  }
  return out;
}

std::vector<BoxPart> removeParts(const std::vector<BoxPart>& parts, std::vector<int> indices) {
  for (int i : indices) checkIndex(parts, i, "part");
  const std::set<int> gone(indices.begin(), indices.end());
  std::vector<int> renum(parts.size(), -1);
  int n = 0;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (!gone.count(static_cast<int>(i))) renum[i] = n++;
  std::vector<BoxPart> out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (gone.count(static_cast<int>(i))) continue;
    BoxPart p = parts[i];
    int q = p.parent;
    for (std::size_t guard = 0; q >= 0 && gone.count(q) && guard <= parts.size(); ++guard) q = parts[static_cast<std::size_t>(q)].parent;
    p.parent = q >= 0 && !gone.count(q) ? renum[static_cast<std::size_t>(q)] : -1;
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<int> copyParts(std::vector<BoxPart>& parts, const std::vector<int>& indices, const Eigen::Vector3d& offset) {
  for (int i : indices) checkIndex(parts, i, "part");
  std::map<int, int> copyOf;
  const int base = static_cast<int>(parts.size());
  for (std::size_t k = 0; k < indices.size(); ++k) copyOf[indices[k]] = base + static_cast<int>(k);
  std::vector<int> added;
  for (int i : indices) {
    BoxPart p = parts[static_cast<std::size_t>(i)];
    movePart(p, Eigen::Matrix3d::Identity(), offset);
    if (copyOf.count(p.parent)) p.parent = copyOf[p.parent];
    parts.push_back(std::move(p));
    added.push_back(static_cast<int>(parts.size()) - 1);
  }
  return added;
}

SculptOp sculptOpFromName(const std::string& name) {
  for (SculptOp op : {SculptOp::Cut, SculptOp::Break, SculptOp::Join, SculptOp::Stretch, SculptOp::Bend, SculptOp::Extrude})
    if (name == sculptOpName(op)) return op;
  throw Error(ErrorCode::InvalidArgument, "unknown sculpt operation '" + name + "' (cut, break, join, stretch, bend or extrude)");
}

const char* sculptOpName(SculptOp op) {
  switch (op) {
  case SculptOp::Cut: return "cut";
  case SculptOp::Break: return "break";
  case SculptOp::Join: return "join";
  case SculptOp::Stretch: return "stretch";
  case SculptOp::Bend: return "bend";
  case SculptOp::Extrude: return "extrude";
  }
  return "cut";
}

SculptOutcome sculptParts(const std::vector<BoxPart>& parts, const SculptRequest& rq) {
  checkIndex(parts, rq.target, "target");
  const Eigen::Matrix3d Rv = boxViewRotation(rq.view);
  const BoxPart& target = parts[static_cast<std::size_t>(rq.target)];
  const TriMesh world = partMesh(target);
  const TriMesh m = toFrame(world, Rv.transpose()); // in the view's frame, where the strokes are
  SculptOutcome out;
  out.parts = parts;
  out.volumeBefore = meshVolume(world);
  BoxPart& t = out.parts[static_cast<std::size_t>(rq.target)];
  const auto setShape = [&](BoxPart& p, const TriMesh& inView) {
    p.shape = toFrame(inView, Rv);
    refitBox(p);
  };
  char buf[200];
  switch (rq.op) {
  case SculptOp::Cut: {
    const CutPlane plane = rq.second.points.empty() ? cutPlaneFromStroke(m, rq.stroke) : cutPlaneFromTwoStrokes(m, rq.stroke, rq.second);
    auto [a, b] = breakMesh(m, plane);
    const bool keepA = meshVolume(a) >= meshVolume(b);
    setShape(t, keepA ? a : b);
    std::snprintf(buf, sizeof buf, "cut%s: kept %.0f of %.0f px^3", rq.second.points.empty() ? "" : " (two strokes)",
                  meshVolume(t.shape), out.volumeBefore);
    break;
  }
  case SculptOp::Break: {
    const CutPlane plane = rq.second.points.empty() ? cutPlaneFromStroke(m, rq.stroke) : cutPlaneFromTwoStrokes(m, rq.stroke, rq.second);
    auto [a, b] = breakMesh(m, plane);
    BoxPart second = t;
    setShape(t, a);
    setShape(second, b);
    second.parent = rq.target;
    out.parts.push_back(std::move(second));
    std::snprintf(buf, sizeof buf, "break: pieces of %.0f and %.0f px^3", meshVolume(out.parts[static_cast<std::size_t>(rq.target)].shape),
                  meshVolume(out.parts.back().shape));
    break;
  }
  case SculptOp::Join: {
    checkIndex(parts, rq.other, "join: the other part");
    if (rq.other == rq.target) throw Error(ErrorCode::InvalidArgument, "join: a part cannot be joined with itself");
    const TriMesh u = joinMeshes(world, partMesh(parts[static_cast<std::size_t>(rq.other)]));
    t.shape = u;
    refitBox(t);
    std::snprintf(buf, sizeof buf, "join: one solid of %.0f px^3", meshVolume(u));
    out.volumeAfter = meshVolume(u);
    out.parts = removeParts(out.parts, {rq.other});
    out.summary = buf;
    return out;
  }
  case SculptOp::Stretch: {
    if (rq.stroke.points.size() < 2) throw Error(ErrorCode::InvalidSketch, "the stretch stroke needs two points or more");
    const SurfaceLocator loc(m);
    const Eigen::Vector2d p0 = rq.stroke.points.front(), p1 = rq.stroke.points.back();
    const auto hit = loc.firstHit(Eigen::Vector3d(p0.x(), -p0.y(), m.V.col(2).maxCoeff() + 1.0), Eigen::Vector3d(0, 0, -1));
    if (!hit) throw Error(ErrorCode::InvalidSketch, "the stretch stroke must start on the face to move");
    const Eigen::Vector3d n = faceNormals(m).row(hit->face).transpose();
    const Eigen::VectorXd s = m.V * n;
    const double extent = s.maxCoeff() - s.minCoeff();
    double factor = rq.factor;
    if (!(factor > 0)) {
      const Eigen::Vector2d nxy = n.head<2>();
      if (nxy.norm() < 0.2)
        throw Error(ErrorCode::InvalidSketch, "the face faces the viewer: stretch it from a view that sees it from the side, or give a factor");
      const Eigen::Vector2d drag(p1.x() - p0.x(), -(p1.y() - p0.y()));
      factor = (extent + drag.dot(nxy) / nxy.squaredNorm()) / extent;
      if (!(factor > 0.05)) throw Error(ErrorCode::InvalidSketch, "the stretch stroke would contract the part to nothing");
    }
    setShape(t, stretchMesh(m, n, factor));
    std::snprintf(buf, sizeof buf, "stretch by %.3f along the face's normal", factor);
    break;
  }
  case SculptOp::Bend: {
    const BendResult r = bendMesh(m, rq.stroke);
    setShape(t, r.mesh);
    std::snprintf(buf, sizeof buf, "bend: %d pieces, %zu corners", r.pieces, r.jointAnglesDeg.size());
    break;
  }
  case SculptOp::Extrude: {
    const ExtrudeResult r = extrudeFace(m, rq.stroke);
    setShape(t, r.mesh);
    std::snprintf(buf, sizeof buf, "extrude: a face of %.0f px^2 moved %.1f px", r.faceArea, r.displacement.norm());
    break;
  }
  }
  out.volumeAfter = meshVolume(out.parts[static_cast<std::size_t>(rq.target)].shape);
  if (rq.op == SculptOp::Break) out.volumeAfter += meshVolume(out.parts.back().shape);
  out.summary = buf;
  return out;
}

} // namespace sb
