#include "algorithms/primitives/primitives.h"

#include <cmath>

#include <Eigen/Geometry>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/error.h"
#include "algorithms/core/timer.h"

namespace sb {

namespace {

// The first frame's normal: the depth axis z made perpendicular to t, so that
// a spine drawn in the view plane has n in depth and b = t x n across the
// stroke in the view plane (the section's s_v is its depth, s_u its width);
// x for a spine that runs in depth. A fixed rule: picking the smallest
// component of t instead flips between x and z on rounding noise of a
// vertical stroke's spline.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& t) {
  const Eigen::Vector3d axis = std::abs(t.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  return (axis - axis.dot(t) * t).normalized();
}

// Appends the triangles between two rings (or a ring and a pole) so that the
// surface faces away from the spine: a ring runs from b (r = 0) towards n.
void stitch(std::vector<Eigen::Vector3i>& F, const std::vector<int>& a, const std::vector<int>& b) {
  const std::size_t m = std::max(a.size(), b.size());
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t k = (j + 1) % m;
    const int a0 = a.size() == 1 ? a[0] : a[j], a1 = a.size() == 1 ? a[0] : a[k];
    const int b0 = b.size() == 1 ? b[0] : b[j], b1 = b.size() == 1 ? b[0] : b[k];
    if (b0 != b1) F.emplace_back(a0, b0, b1);
    if (a0 != a1) F.emplace_back(a0, b1, a1);
  }
}

TriMesh toMesh(const std::vector<Eigen::Vector3d>& V, const std::vector<Eigen::Vector3i>& F) {
  TriMesh m;
  m.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (std::size_t i = 0; i < V.size(); ++i) m.V.row(static_cast<Eigen::Index>(i)) = V[i].transpose();
  m.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (std::size_t i = 0; i < F.size(); ++i) m.F.row(static_cast<Eigen::Index>(i)) = F[i].transpose();
  return m;
}

} // namespace

std::vector<Frame> rotationMinimisingFrames(const std::vector<Eigen::Vector3d>& x) {
  if (x.size() < 2) throw Error(ErrorCode::InvalidArgument, "frames need at least two points");
  std::vector<Eigen::Vector3d> t(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Eigen::Vector3d d = i == 0 ? x[1] - x[0] : i + 1 == x.size() ? x[i] - x[i - 1] : x[i + 1] - x[i - 1];
    if (!(d.norm() > 0)) throw Error(ErrorCode::InvalidArgument, "frames: two consecutive spine points coincide");
    t[i] = d.normalized();
  }
  std::vector<Frame> f(x.size());
  f[0] = {t[0], perpendicular(t[0]), Eigen::Vector3d::Zero()};
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    // Double reflection: first in the bisector plane of x_i, x_i+1, then to match the tangent.
    const Eigen::Vector3d v1 = x[i + 1] - x[i];
    const double c1 = v1.squaredNorm();
    const Eigen::Vector3d nL = f[i].n - (2 / c1) * v1.dot(f[i].n) * v1;
    const Eigen::Vector3d tL = t[i] - (2 / c1) * v1.dot(t[i]) * v1;
    const Eigen::Vector3d v2 = t[i + 1] - tL;
    const double c2 = v2.squaredNorm();
    const Eigen::Vector3d n = c2 > 1e-30 ? Eigen::Vector3d(nL - (2 / c2) * v2.dot(nL) * v2) : nL;
    f[i + 1] = {t[i + 1], (n - n.dot(t[i + 1]) * t[i + 1]).normalized(), Eigen::Vector3d::Zero()};
  }
  for (auto& fr : f) fr.b = fr.t.cross(fr.n);
  return f;
}

GeneralizedCylinder generalizedCylinder(const std::vector<Eigen::Vector3d>& controls, const std::vector<SectionControl>& sections,
                                        const GeneralizedCylinderParams& p) {
  const std::size_t n = controls.size();
  if (n < 4) throw Error(ErrorCode::InvalidArgument, "a generalized cylinder's spine needs at least 4 control points (a cubic B-spline)");
  if (sections.size() != 1 && sections.size() != n)
    throw Error(ErrorCode::InvalidArgument, "give one cross-section for all control points or one per control point (" + std::to_string(n) + ")");
  for (const auto& s : sections)
    if (!(s.su > 0) || !(s.sv > 0) || !std::isfinite(s.thetaRad))
      throw Error(ErrorCode::InvalidArgument, "cross-section scales must be positive and the rotation finite");
  if (p.subdivisions < 0 || p.subdivisions > 5) throw Error(ErrorCode::InvalidArgument, "subdivision levels go from 0 to 5");
  if (p.sectionPoints < 3) throw Error(ErrorCode::InvalidArgument, "a cross-section needs at least 3 points");
  for (const auto& c : controls)
    if (!c.allFinite()) throw Error(ErrorCode::InvalidArgument, "a spine control point is not finite");
  // The clamped uniform cubic B-spline of the controls.
  CubicBSpline spline;
  spline.control.assign(controls.begin(), controls.end());
  spline.knots.assign(4, 0.0);
  for (std::size_t i = 1; i + 3 < n; ++i) spline.knots.push_back(static_cast<double>(i) / static_cast<double>(n - 3));
  spline.knots.insert(spline.knots.end(), 4, 1.0);
  const int rings = static_cast<int>(n - 1) * (1 << p.subdivisions) + 1;
  GeneralizedCylinder out;
  for (int i = 0; i < rings; ++i) out.spine.push_back(spline.evaluate(static_cast<double>(i) / (rings - 1)));
  out.frames = rotationMinimisingFrames(out.spine);
  const auto sectionAt = [&](double t) { // linear between the controls' sections
    if (sections.size() == 1) return sections.front();
    const double s = t * static_cast<double>(n - 1);
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(s), n - 2);
    const double w = s - static_cast<double>(k);
    SectionControl c;
    c.su = (1 - w) * sections[k].su + w * sections[k + 1].su;
    c.sv = (1 - w) * sections[k].sv + w * sections[k + 1].sv;
    c.thetaRad = (1 - w) * sections[k].thetaRad + w * sections[k + 1].thetaRad;
    return c;
  };
  std::vector<Eigen::Vector3d> V;
  std::vector<std::vector<int>> ringIds;
  const int m = p.sectionPoints;
  // eq 4.1-4.3 at one spine point, the section scaled by `shrink` and moved by `offset` along the tangent.
  const auto ring = [&](const Eigen::Vector3d& at, const Frame& fr, const SectionControl& s, double shrink) {
    std::vector<int> ids;
    const double c = std::cos(s.thetaRad), sn = std::sin(s.thetaRad);
    for (int j = 0; j < m; ++j) {
      const double r = 2 * M_PI * j / m, u = std::cos(r), v = std::sin(r);
      const double ut = shrink * (c * s.su * u - sn * s.sv * v), vt = shrink * (sn * s.su * u + c * s.sv * v);
      V.push_back(at + vt * fr.n + ut * fr.b);
      ids.push_back(static_cast<int>(V.size()) - 1);
    }
    return ids;
  };
  const int capRings = std::max(2, p.capRings * (1 << std::min(p.subdivisions, 2)) / 2);
  const auto cap = [&](int end) { // end 0: the start (rings towards the pole first), 1: the far end
    const Frame& fr = out.frames[end == 0 ? 0 : rings - 1];
    const Eigen::Vector3d& at = out.spine[end == 0 ? 0 : rings - 1];
    const SectionControl s = sectionAt(end == 0 ? 0.0 : 1.0);
    const double depth = 0.5 * (s.su + s.sv); // a quarter-ellipse profile of this depth
    const Eigen::Vector3d dir = end == 0 ? Eigen::Vector3d(-fr.t) : fr.t;
    std::vector<std::vector<int>> cr;
    for (int k = 1; k <= capRings; ++k) {
      const double phi = 0.5 * M_PI * k / (capRings + 1);
      cr.push_back(ring(at + depth * std::sin(phi) * dir, fr, s, std::cos(phi)));
    }
    V.push_back(at + depth * dir);
    cr.push_back({static_cast<int>(V.size()) - 1});
    return cr;
  };
  if (p.caps) {
    auto start = cap(0);
    for (auto it = start.rbegin(); it != start.rend(); ++it) ringIds.push_back(*it); // pole first
  }
  for (int i = 0; i < rings; ++i) ringIds.push_back(ring(out.spine[static_cast<std::size_t>(i)], out.frames[static_cast<std::size_t>(i)],
                                                         sectionAt(static_cast<double>(i) / (rings - 1)), 1.0));
  if (p.caps)
    for (auto& r : cap(1)) ringIds.push_back(r);
  std::vector<Eigen::Vector3i> F;
  for (std::size_t i = 0; i + 1 < ringIds.size(); ++i) stitch(F, ringIds[i], ringIds[i + 1]);
  out.mesh = toMesh(V, F);
  return out;
}

GeneralizedCylinder cylinderFromStroke(const Polyline2& strokePx, double radius, int controlPoints, const GeneralizedCylinderParams& params) {
  if (!(radius > 0)) throw Error(ErrorCode::InvalidArgument, "the cylinder's radius must be positive");
  Polyline3 pts;
  for (const auto& q : strokePx.points) pts.points.emplace_back(q.x(), -q.y(), 0.0);
  const CubicBSpline fit = fitCubicBSpline(pts, std::max(4, controlPoints));
  return generalizedCylinder(std::vector<Eigen::Vector3d>(fit.control.begin(), fit.control.end()), {SectionControl{radius, radius, 0.0}},
                             params);
}

TriMesh ellipsoidMesh(const Eigen::Vector3d& a, int rings, int segments) {
  if (!(a.minCoeff() > 0) || !a.allFinite()) throw Error(ErrorCode::InvalidArgument, "an ellipsoid's semi-axes must be positive");
  if (rings < 2 || segments < 3) throw Error(ErrorCode::InvalidArgument, "an ellipsoid needs >= 2 rings and >= 3 segments");
  std::vector<Eigen::Vector3d> V = {Eigen::Vector3d(0, 0, a.z())};
  std::vector<std::vector<int>> ringIds = {{0}};
  for (int i = 1; i < rings; ++i) {
    const double phi = M_PI * i / rings;
    std::vector<int> ids;
    for (int j = 0; j < segments; ++j) {
      const double th = 2 * M_PI * j / segments;
      V.emplace_back(a.x() * std::sin(phi) * std::cos(th), a.y() * std::sin(phi) * std::sin(th), a.z() * std::cos(phi));
      ids.push_back(static_cast<int>(V.size()) - 1);
    }
    ringIds.push_back(ids);
  }
  V.emplace_back(0, 0, -a.z());
  ringIds.push_back({static_cast<int>(V.size()) - 1});
  std::vector<Eigen::Vector3i> F;
  for (std::size_t i = 0; i + 1 < ringIds.size(); ++i) stitch(F, ringIds[i], ringIds[i + 1]);
  return toMesh(V, F);
}

TriMesh boxPrimitive(const Eigen::Vector3d& centre, const Eigen::Vector3d& lengths) {
  if (!(lengths.minCoeff() > 0) || !lengths.allFinite() || !centre.allFinite())
    throw Error(ErrorCode::InvalidArgument, "a box needs positive edge lengths and a finite centre");
  BoxSolution b; // the box module's mesh: corner F at (originPx.x, -originPx.y, depth)
  b.lengths = lengths;
  const Eigen::Vector3d corner = centre - 0.5 * lengths;
  b.originPx = Eigen::Vector2d(corner.x(), -corner.y());
  b.depth = corner.z();
  return boxMesh(b);
}

TriMesh primitiveMesh(const PrimitiveSpec& pr) {
  if (pr.type == "ellipsoid") {
    TriMesh m = ellipsoidMesh(pr.size);
    m.V.rowwise() += pr.centre.transpose();
    return m;
  }
  if (pr.type == "box") return boxPrimitive(pr.centre, pr.size);
  if (pr.type != "cylinder") throw Error(ErrorCode::InvalidArgument, "unknown primitive type '" + pr.type + "'");
  std::vector<SectionControl> sections;
  for (const auto& s : pr.sections) sections.push_back({s.x(), s.y(), s.z()});
  GeneralizedCylinderParams params;
  params.subdivisions = pr.subdivisions;
  return generalizedCylinder(pr.controls, sections, params).mesh;
}

BaseMeshResult baseMesh(const std::vector<PrimitiveSpec>& primitives, const ProgressFn& progress) {
  if (primitives.empty()) throw Error(ErrorCode::InvalidArgument, "the project has no primitives");
  Timer t;
  std::vector<TriMesh> meshes;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    names.push_back("primitive " + std::to_string(i) + " (" + primitives[i].type + ")");
    try {
      meshes.push_back(primitiveMesh(primitives[i]));
    } catch (const Error& e) {
      throw Error(e.code(), names.back() + ": " + e.what());
    }
  }
  BaseMeshResult out = unionMeshes(meshes, names, progress);
  out.ms = t.milliseconds();
  return out;
}

BaseMeshResult unionMeshes(const std::vector<TriMesh>& meshes, const std::vector<std::string>& names,
                           const ProgressFn& progress) {
  if (meshes.empty()) throw Error(ErrorCode::InvalidArgument, "union: no meshes");
  if (!names.empty() && names.size() != meshes.size()) throw Error(ErrorCode::InvalidArgument, "union: one name per mesh");
  Timer t;
  BaseMeshResult out;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const std::string what = names.empty() ? "mesh " + std::to_string(i) : names[i];
    const TriMesh& m = meshes[i];
    if (m.empty()) throw Error(ErrorCode::InvalidMesh, what + " is empty");
    if (meshSelfIntersects(m)) throw Error(ErrorCode::InvalidMesh, what + " intersects itself: widen its bends or shrink its sections");
    out.trianglesPerPrimitive.push_back(m.faceCount());
    if (i == 0) {
      out.mesh = m;
      continue;
    }
    reportProgress(progress, static_cast<double>(i) / static_cast<double>(meshes.size()), "union with " + what);
    try {
      out.mesh = joinMeshes(out.mesh, m);
    } catch (const Error& first) {
      // Primitives sharing a plane of symmetry put edges of both meshes in
      // one plane, a degenerate crossing the corefinement can leave open;
      // the same union with this primitive turned by 1e-5 rad about its
      // centroid (a symbolic perturbation, far below the modelling scale).
      const Eigen::RowVector3d c = m.V.colwise().mean();
      const Eigen::Matrix3d R = Eigen::AngleAxisd(1e-5, Eigen::Vector3d(0.36, 0.48, 0.8)).toRotationMatrix();
      TriMesh turned = m;
      turned.V = ((m.V.rowwise() - c) * R.transpose()).rowwise() + c;
      try {
        out.mesh = joinMeshes(out.mesh, turned);
        ++out.perturbed;
      } catch (const Error&) {
        throw Error(first.code(), "the union with " + what + " failed: " + first.what());
      }
    }
  }
  reportProgress(progress, 1.0, "union done");
  out.ms = t.milliseconds();
  return out;
}


const ParamSchema<CylinderStrokeParams>& cylinderStrokeSchema() {
  using P = CylinderStrokeParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("generalized cylinder from a stroke", "thesis 4.3.1.1, eq 4.1-4.3");
    s.real("Radius", "Radius", +[](P& p) -> double& { return p.radius; }, 0.01, 1e5, "px", "the circular section's radius")
        .integer("ControlPoints", "Spine control points", +[](P& p) -> int& { return p.controlPoints; }, 4, 64, "",
                 "control points of the spine's least-squares B-spline")
        .integer("Subdivisions", "Subdivision level", +[](P& p) -> int& { return p.cylinder.subdivisions; }, 0, 5, "",
                 "rings along the spine: (controls - 1) x 2^level + 1", "thesis Fig. 52")
        .integer("SectionPoints", "Section points", +[](P& p) -> int& { return p.cylinder.sectionPoints; }, 3, 256, "",
                 "vertices per cross-section")
        .integer("CapRings", "Cap rings", +[](P& p) -> int& { return p.cylinder.capRings; }, 2, 64, "",
                 "rings of each end cap (x 2^min(level, 2) / 2)")
        .flag("Caps", "End caps", +[](P& p) -> bool& { return p.cylinder.caps; }, "closed, tangent-continuous shrinking end caps");
    return s;
  }();
  return schema;
}

const ParamSchema<EllipsoidParams>& ellipsoidSchema() {
  using P = EllipsoidParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("ellipsoid", "thesis 4.3.1.2, eq 4.4");
    s.real("A", "Semi-axis a (x)", +[](P& p) -> double& { return p.semiAxes.x(); }, 1e-6, 1e6, "", "semi-axis along x", "eq 4.4")
        .real("B", "Semi-axis b (y)", +[](P& p) -> double& { return p.semiAxes.y(); }, 1e-6, 1e6, "", "semi-axis along y", "eq 4.4")
        .real("C", "Semi-axis c (z)", +[](P& p) -> double& { return p.semiAxes.z(); }, 1e-6, 1e6, "", "semi-axis along z", "eq 4.4")
        .real("CentreX", "Centre x", +[](P& p) -> double& { return p.centre.x(); }, -1e6, 1e6, "", "centre, x")
        .real("CentreY", "Centre y", +[](P& p) -> double& { return p.centre.y(); }, -1e6, 1e6, "", "centre, y")
        .real("CentreZ", "Centre z", +[](P& p) -> double& { return p.centre.z(); }, -1e6, 1e6, "", "centre, z")
        .integer("Rings", "Rings", +[](P& p) -> int& { return p.rings; }, 2, 1024, "", "latitude rings of the UV sphere")
        .integer("Segments", "Segments", +[](P& p) -> int& { return p.segments; }, 3, 2048, "", "meridians of the UV sphere");
    return s;
  }();
  return schema;
}

const ParamSchema<BoxPrimitiveParams>& boxPrimitiveSchema() {
  using P = BoxPrimitiveParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("box", "thesis 4.3.1.2");
    s.real("LengthX", "Edge length x", +[](P& p) -> double& { return p.lengths.x(); }, 1e-6, 1e6, "", "edge length along x")
        .real("LengthY", "Edge length y", +[](P& p) -> double& { return p.lengths.y(); }, 1e-6, 1e6, "", "edge length along y")
        .real("LengthZ", "Edge length z", +[](P& p) -> double& { return p.lengths.z(); }, 1e-6, 1e6, "", "edge length along z")
        .real("CentreX", "Centre x", +[](P& p) -> double& { return p.centre.x(); }, -1e6, 1e6, "", "centre, x")
        .real("CentreY", "Centre y", +[](P& p) -> double& { return p.centre.y(); }, -1e6, 1e6, "", "centre, y")
        .real("CentreZ", "Centre z", +[](P& p) -> double& { return p.centre.z(); }, -1e6, 1e6, "", "centre, z");
    return s;
  }();
  return schema;
}
} // namespace sb
