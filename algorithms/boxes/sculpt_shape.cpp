// Bend and extrude (thesis 5.3.2.2) and the plane split they build on: vertex
// maps and local surgery on TriMesh, no CGAL here (the self-intersection
// test they end with lives in sculpt.cpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "algorithms/boxes/sculpt.h"
#include "algorithms/core/error.h"
#include "algorithms/core/mesh_validation.h"
#include "algorithms/core/surface_locator.h"

namespace sb {

namespace {

void requireClosedManifold(const TriMesh& mesh, const char* what) {
  if (mesh.faceCount() == 0) throw Error(ErrorCode::InvalidMesh, std::string(what) + " needs a mesh with faces");
  const MeshReport r = validateMesh(mesh);
  if (!r.closed() || !r.manifold())
    throw Error(ErrorCode::InvalidMesh, std::string(what) + " needs a closed manifold mesh (" + std::to_string(r.boundaryEdges) +
                                            " boundary edges)");
}

// The stroke in the view frame (x right, y up), simplified by Douglas-Peucker
// (OpenCV's approxPolyDP), consecutive duplicates dropped.
std::vector<Eigen::Vector2d> simplifiedStroke(const Polyline2& strokePx, double tolerancePx) {
  std::vector<cv::Point2f> in, out;
  for (const auto& p : strokePx.points) {
    if (!p.allFinite()) throw Error(ErrorCode::InvalidSketch, "the stroke has a non-finite point");
    in.emplace_back(static_cast<float>(p.x()), static_cast<float>(-p.y()));
  }
  if (in.size() < 2) throw Error(ErrorCode::InvalidSketch, "the stroke needs at least two points");
  cv::approxPolyDP(in, out, std::max(0.0, tolerancePx), false);
  std::vector<Eigen::Vector2d> pts;
  for (const auto& p : out) {
    const Eigen::Vector2d q(p.x, p.y);
    if (pts.empty() || (q - pts.back()).norm() > 1e-6) pts.push_back(q);
  }
  return pts;
}

double pointSegmentDistance2D(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// 0 inside the triangle (either orientation), else the distance to its nearest edge.
double pointTriangleDistance2D(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  if ((d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0)) return 0.0;
  return std::min({pointSegmentDistance2D(p, a, b), pointSegmentDistance2D(p, b, c), pointSegmentDistance2D(p, c, a)});
}

double wrapAngle(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}

} // namespace

TriMesh splitAlongPlane(const TriMesh& mesh, const CutPlane& plane, double eps) {
  const Eigen::Vector3d n = plane.normal.normalized();
  std::vector<Eigen::Vector3d> V;
  std::vector<double> d;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    V.push_back(mesh.V.row(v).transpose());
    const double s = (V.back() - plane.point).dot(n);
    d.push_back(std::abs(s) < eps ? 0.0 : s);
  }
  std::map<std::pair<int, int>, int> cut; // undirected crossing edge -> its new vertex
  const auto crossing = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto it = cut.find(key);
    if (it != cut.end()) return it->second;
    const double t = d[static_cast<std::size_t>(a)] / (d[static_cast<std::size_t>(a)] - d[static_cast<std::size_t>(b)]);
    V.push_back(V[static_cast<std::size_t>(a)] + t * (V[static_cast<std::size_t>(b)] - V[static_cast<std::size_t>(a)]));
    d.push_back(0.0);
    const int id = static_cast<int>(V.size()) - 1;
    cut.emplace(key, id);
    return id;
  };
  const auto sign = [&](int v) { return d[static_cast<std::size_t>(v)] > 0 ? 1 : d[static_cast<std::size_t>(v)] < 0 ? -1 : 0; };
  std::vector<Eigen::Vector3i> F;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const int t[3] = {mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)};
    const int s[3] = {sign(t[0]), sign(t[1]), sign(t[2])};
    const bool pos = s[0] > 0 || s[1] > 0 || s[2] > 0, neg = s[0] < 0 || s[1] < 0 || s[2] < 0;
    if (!(pos && neg)) {
      F.emplace_back(t[0], t[1], t[2]);
      continue;
    }
    // Rotate (keeping the orientation) so that vertex 0 is the one on the plane
    // (one-on-plane case) or the one alone on its side (two crossing edges).
    int r = 0;
    const bool onPlane = s[0] == 0 || s[1] == 0 || s[2] == 0;
    for (int k = 0; k < 3; ++k) {
      const int a = s[k], b = s[(k + 1) % 3], c = s[(k + 2) % 3];
      if (onPlane ? a == 0 : (b == c && a != b)) r = k;
    }
    const int i = t[r], j = t[(r + 1) % 3], k = t[(r + 2) % 3];
    if (onPlane) { // j and k on opposite sides
      const int m = crossing(j, k);
      F.emplace_back(i, j, m);
      F.emplace_back(i, m, k);
    } else {
      const int m1 = crossing(i, j), m2 = crossing(k, i);
      F.emplace_back(i, m1, m2);
      F.emplace_back(m1, j, k);
      F.emplace_back(m1, k, m2);
    }
  }
  TriMesh out;
  out.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (std::size_t v = 0; v < V.size(); ++v) out.V.row(static_cast<Eigen::Index>(v)) = V[v].transpose();
  out.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (std::size_t f = 0; f < F.size(); ++f) out.F.row(static_cast<Eigen::Index>(f)) = F[f].transpose();
  return out;
}

BendResult bendMesh(const TriMesh& mesh, const Polyline2& strokePx, double simplifyPx) {
  requireClosedManifold(mesh, "a bend");
  const std::vector<Eigen::Vector2d> P = simplifiedStroke(strokePx, simplifyPx);
  if (P.size() < 3)
    throw Error(ErrorCode::InvalidSketch, "the bend stroke is straight (no corner left after simplifying it to " +
                                              std::to_string(simplifyPx) + " px): draw it with the bend");
  // The long axis of the mesh in the view plane (PCA of the vertices' x, y).
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int v = 0; v < mesh.vertexCount(); ++v) c += mesh.V.row(v).head<2>().transpose();
  c /= mesh.vertexCount();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const Eigen::Vector2d q = mesh.V.row(v).head<2>().transpose() - c;
    cov += q * q.transpose();
  }
  Eigen::Vector2d a = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors().col(1);
  if (a.dot(P.back() - P.front()) < 0) a = -a;
  const Eigen::Vector2d perp(-a.y(), a.x());
  // Rest coordinates along the axis of the stroke's corners, and the bent
  // polyline moved so that the stroke's start lies on the axis.
  const std::size_t n = P.size() - 1; // segments
  std::vector<double> x(n + 1);
  std::vector<Eigen::Vector2d> Q(n + 1), d(n);
  const double x0 = (P[0] - c).dot(a);
  const Eigen::Vector2d shift = c + x0 * a - P[0];
  double s = 0;
  for (std::size_t k = 0; k <= n; ++k) {
    if (k > 0) s += (P[k] - P[k - 1]).norm();
    x[k] = x0 + s;
    Q[k] = P[k] + shift;
  }
  for (std::size_t k = 0; k < n; ++k) d[k] = (P[k + 1] - P[k]).normalized();
  double xmin = 1e300, xmax = -1e300, ymax = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const Eigen::Vector2d q = mesh.V.row(v).head<2>().transpose() - c;
    xmin = std::min(xmin, q.dot(a));
    xmax = std::max(xmax, q.dot(a));
    ymax = std::max(ymax, std::abs(q.dot(perp)));
  }
  // The corners over the mesh: joints jlo..jhi (contiguous, x grows along the stroke).
  std::size_t jlo = 0, jhi = 0;
  for (std::size_t j = 1; j < n; ++j)
    if (x[j] > xmin && x[j] < xmax) {
      if (jlo == 0) jlo = j;
      jhi = j;
    }
  if (jlo == 0) throw Error(ErrorCode::InvalidSketch, "the bend stroke has no corner over the mesh: draw the bend across it");
  std::vector<double> theta(n + 1, 0.0), tilt(n + 1, 0.0);
  BendResult result;
  for (std::size_t j = jlo; j <= jhi; ++j) {
    theta[j] = wrapAngle(std::atan2(d[j].y(), d[j].x()) - std::atan2(d[j - 1].y(), d[j - 1].x()));
    if (std::abs(theta[j]) > 170.0 * M_PI / 180.0) throw Error(ErrorCode::InvalidSketch, "the bend stroke folds back on itself");
    tilt[j] = std::tan(0.5 * theta[j]);
    result.jointAnglesDeg.push_back(theta[j] * 180.0 / M_PI);
  }
  // Split along the rest planes of the joints, so every triangle lies in one piece.
  TriMesh m = mesh;
  for (std::size_t j = jlo; j <= jhi; ++j) {
    CutPlane pl;
    pl.point = Eigen::Vector3d(c.x() + x[j] * a.x(), c.y() + x[j] * a.y(), 0.0);
    pl.normal = Eigen::Vector3d(a.x(), a.y(), 0.0);
    m = splitAlongPlane(m, pl, 1e-9 * std::max(1.0, xmax - xmin));
  }
  // Piece k (jlo - 1 .. jhi) spans [x_k, x_k+1] between joints (the first and
  // last reach the mesh's ends); sheared so its end planes take the mitre
  // tilts, then laid along segment k anchored at (x_k, Q_k).
  for (int v = 0; v < m.vertexCount(); ++v) {
    const Eigen::Vector2d q = m.V.row(v).head<2>().transpose() - c;
    const double xv = q.dot(a), yv = q.dot(perp);
    std::size_t k = jlo - 1;
    while (k + 1 <= jhi && xv >= x[k + 1]) ++k;
    const bool hasStart = k >= jlo, hasEnd = k + 1 <= jhi;
    const double tS = hasStart ? tilt[k] : 0.0, tE = hasEnd ? tilt[k + 1] : 0.0;
    const double lo = hasStart ? x[k] : std::min(xmin, x[k + 1] - 1.0), hi = hasEnd ? x[k + 1] : std::max(xmax, x[k] + 1.0);
    const double len = hi - lo;
    if (1.0 - ymax * (std::abs(tS) + std::abs(tE)) / len < 0.05)
      throw Error(ErrorCode::InvalidSketch, "the bend is too tight for the mesh's thickness (a piece of " + std::to_string(len) +
                                                " px would fold over itself): draw the corners further apart or the bend gentler");
    const double lambda = (xv - lo) / len;
    const double xs = xv + yv * ((1.0 - lambda) * tS - lambda * tE);
    const Eigen::Vector2d dk = d[k], nk(-dk.y(), dk.x());
    const Eigen::Vector2d p = Q[k] + (xs - x[k]) * dk + yv * nk;
    m.V(v, 0) = p.x();
    m.V(v, 1) = p.y();
  }
  m.N.resize(0, 3);
  if (meshSelfIntersects(m))
    throw Error(ErrorCode::InvalidSketch, "the bend would make the mesh cross itself: draw a gentler bend");
  result.pieces = static_cast<int>(jhi - jlo + 2);
  result.mesh = std::move(m);
  return result;
}

ExtrudeResult extrudeFace(const TriMesh& mesh, const Polyline2& strokePx, double simplifyPx) {
  requireClosedManifold(mesh, "an extrusion");
  const std::vector<Eigen::Vector2d> P = simplifiedStroke(strokePx, simplifyPx);
  if (P.size() < 2 || (P.back() - P.front()).norm() < 1.0)
    throw Error(ErrorCode::InvalidSketch, "the extrude stroke is too short (under 1 px)");
  // The face: among the visible or edge-on triangles within a few pixels of the
  // stroke's start, the one whose normal points most along the stroke (so a
  // side face seen edge-on is extruded by a stroke leaving it sideways).
  const Eigen::Vector3d dir = Eigen::Vector3d(P[1].x() - P[0].x(), P[1].y() - P[0].y(), 0.0).normalized();
  const Eigen::MatrixX3d fn = faceNormals(mesh);
  constexpr double kPickPx = 6.0;
  int picked = -1, near = 0;
  double bestDot = 0.1;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d n = fn.row(f).transpose();
    if (n.z() < -0.25) continue; // facing away: hidden (a face nearly edge-on still counts)
    if (pointTriangleDistance2D(P[0], mesh.V.row(mesh.F(f, 0)).head<2>(), mesh.V.row(mesh.F(f, 1)).head<2>(),
                                mesh.V.row(mesh.F(f, 2)).head<2>()) > kPickPx)
      continue;
    ++near;
    if (n.dot(dir) > bestDot) {
      bestDot = n.dot(dir);
      picked = f;
    }
  }
  if (near == 0) throw Error(ErrorCode::InvalidSketch, "the extrude stroke must start on a face of the mesh");
  if (picked < 0)
    throw Error(ErrorCode::InvalidSketch,
                "the extrude stroke must leave a face outwards; a face that faces the viewer is extruded from a view that "
                "sees it from the side");
  const Eigen::Vector3d n0 = fn.row(picked).transpose();
  const double scale = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
  const double planeD = n0.dot(mesh.V.row(mesh.F(picked, 0)).transpose());
  // The face: the triangles coplanar with the picked one, grown over shared edges.
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces;
  for (int f = 0; f < mesh.faceCount(); ++f)
    for (int e = 0; e < 3; ++e) edgeFaces[std::minmax(mesh.F(f, e), mesh.F(f, (e + 1) % 3))].push_back(f);
  std::vector<char> inFace(static_cast<std::size_t>(mesh.faceCount()), 0);
  std::vector<int> stack = {picked};
  inFace[static_cast<std::size_t>(picked)] = 1;
  const double cosTol = std::cos(1.0 * M_PI / 180.0);
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int e = 0; e < 3; ++e)
      for (int g : edgeFaces[std::minmax(mesh.F(f, e), mesh.F(f, (e + 1) % 3))]) {
        if (inFace[static_cast<std::size_t>(g)] || fn.row(g).dot(n0) < cosTol) continue;
        bool coplanar = true;
        for (int c = 0; c < 3; ++c) coplanar = coplanar && std::abs(n0.dot(mesh.V.row(mesh.F(g, c)).transpose()) - planeD) < 1e-6 * scale;
        if (!coplanar) continue;
        inFace[static_cast<std::size_t>(g)] = 1;
        stack.push_back(g);
      }
  }
  // Its boundary: directed edges of face triangles whose twin is outside the face.
  std::set<std::pair<int, int>> directed;
  for (int f = 0; f < mesh.faceCount(); ++f)
    if (inFace[static_cast<std::size_t>(f)])
      for (int e = 0; e < 3; ++e) directed.emplace(mesh.F(f, e), mesh.F(f, (e + 1) % 3));
  std::map<int, int> next;
  for (const auto& [u, w] : directed)
    if (!directed.count({w, u})) {
      if (next.count(u)) throw Error(ErrorCode::InvalidSketch, "the picked face touches itself at a vertex: it cannot be extruded");
      next[u] = w;
    }
  std::vector<int> loop = {next.begin()->first};
  while (true) {
    const int w = next.at(loop.back());
    if (w == loop.front()) break;
    loop.push_back(w);
    if (loop.size() > next.size()) throw Error(ErrorCode::Internal, "extrude: the face boundary does not close");
  }
  if (loop.size() != next.size())
    throw Error(ErrorCode::InvalidSketch, "the picked face has holes (" + std::to_string(next.size() - loop.size()) +
                                              " more boundary edges): only a face with one outline can be extruded");
  // The path: the simplified stroke's segments, in the view plane.
  std::vector<Eigen::Vector3d> steps;
  for (std::size_t i = 1; i < P.size(); ++i) steps.emplace_back(P[i].x() - P[i - 1].x(), P[i].y() - P[i - 1].y(), 0.0);
  // Build: the rest of the mesh as it is, a ring of side walls per step, the face moved to the end.
  std::vector<Eigen::Vector3d> V;
  for (int v = 0; v < mesh.vertexCount(); ++v) V.push_back(mesh.V.row(v).transpose());
  std::vector<Eigen::Vector3i> F;
  for (int f = 0; f < mesh.faceCount(); ++f)
    if (!inFace[static_cast<std::size_t>(f)]) F.emplace_back(mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2));
  std::vector<int> prev = loop;
  Eigen::Vector3d moved = Eigen::Vector3d::Zero();
  const std::size_t L = loop.size();
  for (const auto& st : steps) {
    moved += st;
    std::vector<int> cur;
    for (int v : loop) {
      V.push_back(mesh.V.row(v).transpose() + moved);
      cur.push_back(static_cast<int>(V.size()) - 1);
    }
    for (std::size_t i = 0; i < L; ++i) {
      const std::size_t j = (i + 1) % L;
      F.emplace_back(prev[i], prev[j], cur[j]);
      F.emplace_back(prev[i], cur[j], cur[i]);
    }
    prev = cur;
  }
  std::map<int, int> top;
  for (std::size_t i = 0; i < L; ++i) top[loop[i]] = prev[i];
  ExtrudeResult result;
  std::map<int, int> interior; // face vertices off the outline: moved with the face
  for (int f = 0; f < mesh.faceCount(); ++f) {
    if (!inFace[static_cast<std::size_t>(f)]) continue;
    Eigen::Vector3i t;
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      if (top.count(v)) {
        t(c) = top[v];
      } else {
        if (!interior.count(v)) {
          V.push_back(mesh.V.row(v).transpose() + moved);
          interior[v] = static_cast<int>(V.size()) - 1;
        }
        t(c) = interior[v];
      }
    }
    F.push_back(t);
    ++result.faceTriangles;
    const Eigen::Vector3d e1 = mesh.V.row(mesh.F(f, 1)) - mesh.V.row(mesh.F(f, 0));
    const Eigen::Vector3d e2 = mesh.V.row(mesh.F(f, 2)) - mesh.V.row(mesh.F(f, 0));
    result.faceArea += 0.5 * e1.cross(e2).norm();
  }
  TriMesh out;
  // Interior vertices of the face were only used by the face: drop the originals.
  std::vector<int> remap(V.size(), -1);
  std::vector<char> used(V.size(), 0);
  for (const auto& t : F)
    for (int c = 0; c < 3; ++c) used[static_cast<std::size_t>(t(c))] = 1;
  int count = 0;
  for (std::size_t v = 0; v < V.size(); ++v)
    if (used[v]) remap[v] = count++;
  out.V.resize(count, 3);
  for (std::size_t v = 0; v < V.size(); ++v)
    if (used[v]) out.V.row(remap[v]) = V[v].transpose();
  out.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (std::size_t f = 0; f < F.size(); ++f)
    for (int c = 0; c < 3; ++c) out.F(static_cast<Eigen::Index>(f), c) = remap[static_cast<std::size_t>(F[f](c))];
  if (meshSelfIntersects(out))
    throw Error(ErrorCode::InvalidMesh, "the extrusion would make the mesh intersect itself: draw a shorter or straighter stroke");
  result.displacement = moved;
  result.mesh = std::move(out);
  return result;
}

} // namespace sb
