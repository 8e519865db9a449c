#include "algorithms/contours/occluding_contours.h"

#include <array>
#include <unordered_map>

#include "algorithms/core/error.h"

namespace sb {

OccludingContours occludingContours(const TriMesh& mesh, const Camera& camera, const OccludingContourParams& params) {
  if (mesh.empty()) throw Error(ErrorCode::InvalidMesh, "occluding contours need a non-empty mesh");
  if (!(params.bandThreshold >= 0 && params.bandThreshold <= 1))
    throw Error(ErrorCode::InvalidArgument, "the contour band threshold must lie in [0, 1]");
  const Eigen::MatrixX3d N = mesh.hasNormals() ? mesh.N : vertexNormals(mesh);
  const int nv = mesh.vertexCount();
  OccludingContours out;
  out.ndotv.resize(nv);
  const Eigen::Vector3d towardsEye = -camera.viewDirection();
  for (int v = 0; v < nv; ++v) {
    const Eigen::Vector3d view =
        camera.orthographic ? towardsEye : Eigen::Vector3d((camera.position - mesh.V.row(v).transpose()).normalized());
    out.ndotv[v] = N.row(v).dot(view);
    if (std::abs(out.ndotv[v]) <= params.bandThreshold) out.bandVertices.push_back(v);
  }
  // A vertex exactly on the zero set counts as front-facing, so every crossing
  // lies strictly inside an edge and each face holds 0 or 2 crossings.
  ZeroSetCurves z = zeroSetCurves(mesh, out.ndotv, {}, params.minPoints);
  out.curves = std::move(z.curves);
  out.points = std::move(z.points);
  return out;
}

std::vector<Polyline2> projectCurves(const std::vector<Polyline3>& curves, const Camera& camera) {
  std::vector<Polyline2> out;
  out.reserve(curves.size());
  for (const auto& c : curves) {
    Polyline2 p;
    p.closed = c.closed;
    for (const auto& q : c.points) p.points.push_back(camera.project(q));
    out.push_back(std::move(p));
  }
  return out;
}

const ParamSchema<OccludingContourParams>& occludingContourSchema() {
  using P = OccludingContourParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("occluding contours", "thesis 3.3.3, eq 3.6");
    s.real("BandThreshold", "Band |n.v|", +[](P& p) -> double& { return p.bandThreshold; }, 0, 1, "",
           "vertices with |n.v| below this form the guide band", "thesis eq 3.6")
        .integer("MinPoints", "Shortest chain", +[](P& p) -> int& { return p.minPoints; }, 2, 1000000, "points",
                 "contour chains with fewer points are dropped");
    return s;
  }();
  return schema;
}

} // namespace sb
