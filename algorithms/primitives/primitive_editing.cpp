#include "algorithms/primitives/primitive_editing.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/mesh_topology.h"
#include "algorithms/primitives/primitives.h"

namespace sb {

namespace {

Eigen::Vector3d toWorld(const Eigen::Vector2d& px) { return Eigen::Vector3d(px.x(), -px.y(), 0.0); }

// The axis of a primitive: the sampled spine of a cylinder (with the largest
// section scale at each sample), the centre otherwise.
struct Axis {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> thickness; // cylinders: the section's larger semi-axis at each point
  double capStart = 0, capEnd = 0; // cylinders: how far each end cap reaches past the spine's ends (its depth, 0.5 (su + sv))
};

Axis axisOf(const PrimitiveSpec& p) {
  Axis a;
  if (p.type != "cylinder") {
    a.points = {primitiveCentre(p)};
    a.thickness = {0};
    return a;
  }
  std::vector<SectionControl> sections;
  for (const auto& s : p.sections) sections.push_back({s.x(), s.y(), s.z()});
  GeneralizedCylinderParams gp;
  gp.subdivisions = std::min(p.subdivisions, 3);
  gp.caps = false;
  const GeneralizedCylinder c = generalizedCylinder(p.controls, sections, gp);
  a.points = c.spine;
  const int n = static_cast<int>(a.points.size());
  for (int k = 0; k < n; ++k) {
    // The section at this sample: linear between the controls, as the cylinder does.
    const double t = n > 1 ? static_cast<double>(k) / (n - 1) : 0.0;
    if (p.sections.size() == 1) {
      a.thickness.push_back(std::max(p.sections[0].x(), p.sections[0].y()));
    } else {
      const double f = t * (p.sections.size() - 1);
      const std::size_t i = std::min(static_cast<std::size_t>(f), p.sections.size() - 2);
      const Eigen::Vector3d s = p.sections[i] + (f - i) * (p.sections[i + 1] - p.sections[i]);
      a.thickness.push_back(std::max(s.x(), s.y()));
    }
  }
  a.capStart = 0.5 * (p.sections.front().x() + p.sections.front().y());
  a.capEnd = 0.5 * (p.sections.back().x() + p.sections.back().y());
  return a;
}

// Distance from the centre of an ellipsoid / box to its surface along the unit direction d.
double reachAlong(const PrimitiveSpec& p, const Eigen::Vector3d& d) {
  if (p.type == "ellipsoid") return 1.0 / std::sqrt((d.array() / p.size.array()).square().sum());
  double r = HUGE_VAL;
  for (int k = 0; k < 3; ++k)
    if (std::abs(d[k]) > 1e-12) r = std::min(r, 0.5 * p.size[k] / std::abs(d[k]));
  return r;
}

} // namespace

PrimitiveSpec primitiveFromStroke(const std::string& type, const Polyline2& strokePx, double radius, int controlPoints) {
  if (strokePx.points.size() < 2) throw Error(ErrorCode::InvalidSketch, "a primitive needs a stroke of at least 2 points");
  Eigen::Vector2d lo = strokePx.points.front(), hi = lo;
  for (const auto& q : strokePx.points) {
    if (!q.allFinite()) throw Error(ErrorCode::InvalidSketch, "the stroke has a non-finite point");
    lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  }
  const Eigen::Vector2d ext = hi - lo;
  PrimitiveSpec p;
  p.type = type;
  if (type == "cylinder") {
    if (strokePx.length() < 1e-6) throw Error(ErrorCode::InvalidSketch, "the cylinder's stroke has no length");
    if (!(radius > 0) || !std::isfinite(radius)) throw Error(ErrorCode::InvalidArgument, "the cylinder's radius must be positive");
    Polyline3 pts;
    for (const auto& q : strokePx.points) pts.points.push_back(toWorld(q));
    const CubicBSpline fit = fitCubicBSpline(pts, std::max(4, controlPoints));
    p.controls.assign(fit.control.begin(), fit.control.end());
    p.sections = {Eigen::Vector3d(radius, radius, 0.0)};
    return p;
  }
  if (!(ext.minCoeff() > 1e-6)) throw Error(ErrorCode::InvalidSketch, "the " + type + "'s stroke has no width or no height");
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  p.centre = toWorld(mid);
  if (type == "ellipsoid") {
    p.size = Eigen::Vector3d(0.5 * ext.x(), 0.5 * ext.y(), 0.5 * ext.minCoeff());
  } else if (type == "box") {
    p.size = Eigen::Vector3d(ext.x(), ext.y(), ext.minCoeff());
  } else {
    throw Error(ErrorCode::InvalidArgument, "unknown primitive type '" + type + "' (cylinder, ellipsoid or box)");
  }
  return p;
}

Eigen::Vector3d primitiveCentre(const PrimitiveSpec& p) {
  if (p.type != "cylinder") return p.centre;
  if (p.controls.empty()) throw Error(ErrorCode::InvalidArgument, "a cylinder without control points");
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& q : p.controls) c += q;
  return c / static_cast<double>(p.controls.size());
}

std::vector<int> connectToPrimitives(PrimitiveSpec& p, const std::vector<PrimitiveSpec>& others, double tolerance) {
  std::vector<int> connected;
  if (p.type != "cylinder" || p.controls.size() < 2) return connected;
  for (const bool front : {true, false}) {
    Eigen::Vector3d& end = front ? p.controls.front() : p.controls.back();
    int best = -1;
    double bestGap = HUGE_VAL;
    Eigen::Vector3d bestAxis = Eigen::Vector3d::Zero();
    double bestReach = 0;
    for (std::size_t i = 0; i < others.size(); ++i) {
      const PrimitiveSpec& q = others[i];
      Eigen::Vector3d a;
      double reach = 0;
      if (q.type == "cylinder") {
        const Axis ax = axisOf(q);
        std::size_t k = 0;
        for (std::size_t j = 1; j < ax.points.size(); ++j)
          if ((ax.points[j] - end).squaredNorm() < (ax.points[k] - end).squaredNorm()) k = j;
        a = ax.points[k];
        reach = ax.thickness[k];
        // Past an end of the spine the surface is the end cap, whose depth is not the section's width.
        const std::size_t n = ax.points.size();
        if (n > 1 && (k == 0 || k + 1 == n)) {
          const Eigen::Vector3d out = k == 0 ? Eigen::Vector3d(ax.points[0] - ax.points[1]) : Eigen::Vector3d(ax.points[n - 1] - ax.points[n - 2]);
          const Eigen::Vector3d d = end - a;
          if (out.norm() > 1e-12 && d.norm() > 1e-12 && d.dot(out) > 0) {
            const double c = d.dot(out) / (d.norm() * out.norm()); // 1 straight out along the spine, 0 sideways
            reach = c * (k == 0 ? ax.capStart : ax.capEnd) + (1 - c) * reach;
          }
        }
      } else {
        a = q.centre;
        const Eigen::Vector3d d = end - a;
        reach = d.norm() > 1e-12 ? reachAlong(q, d.normalized()) : q.size.minCoeff();
      }
      const double gap = (end - a).norm() - reach; // < 0: inside
      if (gap <= tolerance && gap < bestGap) best = static_cast<int>(i), bestGap = gap, bestAxis = a, bestReach = reach;
    }
    if (best < 0) continue;
    const Eigen::Vector3d d = end - bestAxis;
    const double len = d.norm();
    if (len > 0.5 * bestReach && len > 1e-12) {
      const Eigen::Vector3d moved = bestAxis + d / len * (0.5 * bestReach);
      // Never past the neighbouring control: that folds the spine back on itself.
      const Eigen::Vector3d& next = front ? p.controls[1] : p.controls[p.controls.size() - 2];
      const Eigen::Vector3d along = next - end;
      if ((moved - end).dot(along) >= 0.9 * along.squaredNorm()) continue;
      end = moved;
    }
    connected.push_back(best);
  }
  return connected;
}

PrimitiveSpec drawnPrimitive(const std::string& type, const Polyline2& strokePx, double radius, int level,
                                const std::vector<PrimitiveSpec>& others, std::vector<int>* connected) {
  PrimitiveSpec p = primitiveFromStroke(type, strokePx, radius);
  p.subdivisions = level;
  const std::vector<int> joined = connectToPrimitives(p, others, 0.5 * radius);
  (void)primitiveMesh(p);
  if (connected) *connected = joined;
  return p;
}

void setPrimitiveSection(PrimitiveSpec& p, int control, const Eigen::Vector3d& s) {
  if (p.type != "cylinder") throw Error(ErrorCode::InvalidArgument, "only generalized cylinders have sections");
  if (control < -1 || control >= static_cast<int>(p.controls.size())) throw Error(ErrorCode::InvalidArgument, "no control point " + std::to_string(control));
  if (control >= 0 && p.sections.size() == 1) p.sections.assign(p.controls.size(), p.sections.front()); // per control from now on
  if (control < 0) p.sections.assign(p.sections.size(), s);
  else p.sections[static_cast<std::size_t>(control)] = s;
  (void)primitiveMesh(p);
}

int mirrorPlanePrimitive(const std::vector<PrimitiveSpec>& primitives, const std::vector<int>& selected) {
  for (int i = 0; i < static_cast<int>(primitives.size()); ++i)
    if (std::find(selected.begin(), selected.end(), i) == selected.end()) return i;
  throw Error(ErrorCode::InvalidArgument, "mirroring needs another primitive whose symmetry plane to use");
}

PrimitiveSpec mirrorPrimitive(const PrimitiveSpec& p, double planeX) {
  PrimitiveSpec m = p;
  for (auto& c : m.controls) c.x() = 2 * planeX - c.x();
  for (auto& s : m.sections) s.z() = -s.z(); // a reflection turns the section's rotation the other way
  m.centre.x() = 2 * planeX - m.centre.x();
  return m;
}

void translatePrimitive(PrimitiveSpec& p, const Eigen::Vector3d& t) {
  if (!t.allFinite()) throw Error(ErrorCode::InvalidArgument, "translate: the offset is not finite");
  for (auto& c : p.controls) c += t;
  p.centre += t;
}

void scalePrimitive(PrimitiveSpec& p, double factor) {
  if (!(factor > 0) || !std::isfinite(factor)) throw Error(ErrorCode::InvalidArgument, "scale: the factor must be positive");
  const Eigen::Vector3d c = primitiveCentre(p);
  for (auto& q : p.controls) q = c + factor * (q - c);
  for (auto& s : p.sections) s.head<2>() *= factor;
  p.size *= factor;
}

void rotatePrimitive(PrimitiveSpec& p, const Eigen::Matrix3d& R) {
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 || R.determinant() < 0)
    throw Error(ErrorCode::InvalidArgument, "rotate: not a rotation matrix");
  const Eigen::Vector3d c = primitiveCentre(p);
  if (p.type == "cylinder") {
    for (auto& q : p.controls) q = c + R * (q - c);
    return;
  }
  // Axis-aligned storage: only permutations of the axes (quarter turns) keep it exact.
  const Eigen::Matrix3d A = R.cwiseAbs();
  if ((A - A.array().round().matrix()).norm() > 1e-9)
    throw Error(ErrorCode::InvalidArgument, "rotate: " + p.type + "s are stored axis-aligned; turn them by quarter turns (or use a cylinder)");
  p.size = (A.array().round().matrix() * p.size).eval();
}

Polyline2 primitiveOutlinePx(const PrimitiveSpec& p) {
  const TriMesh m = primitiveMesh(p);
  Polyline2 out;
  const auto px = [](const Eigen::Vector3d& w) { return Eigen::Vector2d(w.x(), -w.y()); };
  if (p.type == "cylinder") {
    // Per spine sample, the extreme offsets of the nearby vertices across the spine's direction in the view.
    const Axis ax = axisOf(p);
    const int n = static_cast<int>(ax.points.size());
    std::vector<double> left(n, 0.0), right(n, 0.0);
    for (int v = 0; v < m.vertexCount(); ++v) {
      const Eigen::Vector3d x = m.V.row(v).transpose();
      int k = 0;
      for (int j = 1; j < n; ++j)
        if ((ax.points[j] - x).squaredNorm() < (ax.points[k] - x).squaredNorm()) k = j;
      const Eigen::Vector2d t = px(ax.points[std::min(k + 1, n - 1)]) - px(ax.points[std::max(k - 1, 0)]);
      if (t.norm() < 1e-12) continue;
      const Eigen::Vector2d perp = Eigen::Vector2d(-t.y(), t.x()).normalized();
      const double o = (px(x) - px(ax.points[k])).dot(perp);
      left[k] = std::max(left[k], o);
      right[k] = std::min(right[k], o);
    }
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d t = px(ax.points[std::min(k + 1, n - 1)]) - px(ax.points[std::max(k - 1, 0)]);
      const Eigen::Vector2d perp = t.norm() > 1e-12 ? Eigen::Vector2d(Eigen::Vector2d(-t.y(), t.x()).normalized()) : Eigen::Vector2d(0, 1);
      out.points.push_back(px(ax.points[k]) + left[k] * perp);
    }
    for (int k = n - 1; k >= 0; --k) {
      const Eigen::Vector2d t = px(ax.points[std::min(k + 1, n - 1)]) - px(ax.points[std::max(k - 1, 0)]);
      const Eigen::Vector2d perp = t.norm() > 1e-12 ? Eigen::Vector2d(Eigen::Vector2d(-t.y(), t.x()).normalized()) : Eigen::Vector2d(0, 1);
      out.points.push_back(px(ax.points[k]) + right[k] * perp);
    }
  } else {
    std::vector<cv::Point2f> pts, hull;
    for (int v = 0; v < m.vertexCount(); ++v) pts.emplace_back(static_cast<float>(m.V(v, 0)), static_cast<float>(-m.V(v, 1)));
    cv::convexHull(pts, hull);
    for (const auto& h : hull) out.points.emplace_back(h.x, h.y);
  }
  if (!out.points.empty()) out.points.push_back(out.points.front());
  return out;
}

int primitiveAt(const std::vector<PrimitiveSpec>& primitives, const Eigen::Vector2d& px) {
  for (int i = static_cast<int>(primitives.size()) - 1; i >= 0; --i) {
    const Polyline2 o = primitiveOutlinePx(primitives[static_cast<std::size_t>(i)]);
    std::vector<cv::Point2f> poly;
    for (const auto& q : o.points) poly.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
    if (poly.size() >= 3 && cv::pointPolygonTest(poly, cv::Point2f(static_cast<float>(px.x()), static_cast<float>(px.y())), false) >= 0)
      return i;
  }
  return -1;
}

TriMesh falloffEdit(const TriMesh& mesh, int vertex, double radius, const FalloffTransform& t, std::vector<double>* weights) {
  if (vertex < 0 || vertex >= mesh.vertexCount())
    throw Error(ErrorCode::InvalidArgument, "vertex edit: vertex " + std::to_string(vertex) + " is out of range");
  if (!(radius > 0) || !std::isfinite(radius)) throw Error(ErrorCode::InvalidArgument, "vertex edit: the radius must be positive");
  if (t.angleRad != 0 && !(t.axis.norm() > 1e-12)) throw Error(ErrorCode::InvalidArgument, "vertex edit: a rotation needs an axis");
  if (!(t.scale > 0) || !t.translation.allFinite() || !std::isfinite(t.angleRad))
    throw Error(ErrorCode::InvalidArgument, "vertex edit: the scale must be positive and the transform finite");
  const std::vector<double> d = geodesicDistances(mesh, {vertex}, radius);
  const Eigen::Vector3d c = mesh.V.row(vertex).transpose();
  const Eigen::Vector3d axis = t.angleRad != 0 ? Eigen::Vector3d(t.axis.normalized()) : Eigen::Vector3d::UnitZ();
  TriMesh out = mesh;
  out.N.resize(0, 3);
  if (weights) weights->assign(mesh.vertexCount(), 0.0);
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    if (!(d[v] <= radius)) continue;
    const double s = 1 - (d[v] / radius) * (d[v] / radius), w = s * s;
    if (weights) (*weights)[v] = w;
    Eigen::Vector3d p = mesh.V.row(v).transpose() - c;
    p = Eigen::AngleAxisd(w * t.angleRad, axis) * p;
    p *= 1 + w * (t.scale - 1);
    out.V.row(v) = (c + p + w * t.translation).transpose();
  }
  return out;
}


int frontVertexAtPixel(const TriMesh& mesh, const Eigen::Vector2d& px) {
  // The ray through the pixel runs along -z from the viewer: its first hit is the largest z over the triangles it crosses.
  const Eigen::Vector2d q(px.x(), -px.y());
  double bestZ = -HUGE_VAL;
  Eigen::Vector3d hit = Eigen::Vector3d::Zero();
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(det) < 1e-12) continue; // edge-on
    const double u = ((q.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (q.y() - a.y())) / det;
    const double v = ((b.x() - a.x()) * (q.y() - a.y()) - (q.x() - a.x()) * (b.y() - a.y())) / det;
    if (u < 0 || v < 0 || u + v > 1) continue;
    const Eigen::Vector3d p = a + u * (b - a) + v * (c - a);
    if (p.z() > bestZ) bestZ = p.z(), hit = p;
  }
  if (!std::isfinite(bestZ)) return -1;
  int best = -1;
  (mesh.V.rowwise() - hit.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return best;
}

} // namespace sb
