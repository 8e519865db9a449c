#include "algorithms/contours/suggestive_contours.h"

#include <cmath>

#include "algorithms/core/error.h"

namespace sb {

SuggestiveContours suggestiveContours(const TriMesh& mesh, const Camera& camera, const Curvatures& c,
                                      const SuggestiveContourParams& p) {
  if (mesh.empty()) throw Error(ErrorCode::InvalidMesh, "suggestive contours need a non-empty mesh");
  if (c.k1.size() != mesh.vertexCount()) throw Error(ErrorCode::InvalidArgument, "curvatures of another mesh");
  const int nv = mesh.vertexCount();
  SuggestiveContours out;
  out.kr.resize(nv);
  out.dwkr.resize(nv);
  Eigen::VectorXd ndotv(nv);
  for (int i = 0; i < nv; ++i) {
    const Eigen::Vector3d pos = mesh.V.row(i), n = c.normals.row(i);
    const Eigen::Vector3d view = camera.orthographic ? Eigen::Vector3d(-camera.viewDirection())
                                                     : Eigen::Vector3d((camera.position - pos).normalized());
    ndotv[i] = n.dot(view);
    const Eigen::Vector3d w = view - ndotv[i] * n;
    const double u = w.dot(Eigen::Vector3d(c.d1.row(i))), v = w.dot(Eigen::Vector3d(c.d2.row(i)));
    out.kr[i] = c.k1[i] * u * u + c.k2[i] * v * v;
    const double len = std::sqrt(u * u + v * v);
    const Eigen::Vector2d wd(u, v);
    out.dwkr[i] = len > 1e-12 ? curvatureDerivative(c.dcurv.row(i).transpose(), wd, wd, wd) / (len * len * len) : 0.0;
  }
  const double feature = p.featureSizeFraction * boundingBox(mesh).diagonal();
  const double thr = feature > 0 ? p.threshold / (feature * feature) : 0.0;
  auto keep = [&](int f) {
    double test = 0;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F(f, k);
      if (ndotv[v] <= p.minNdotV) return false;
      test += out.dwkr[v] / 3.0;
    }
    return test > thr;
  };
  ZeroSetCurves z = zeroSetCurves(mesh, out.kr, keep, p.minPoints);
  out.curves = std::move(z.curves);
  out.points = std::move(z.points);
  return out;
}

SuggestiveContours suggestiveContours(const TriMesh& mesh, const Camera& camera, const SuggestiveContourParams& p) {
  return suggestiveContours(mesh, camera, principalCurvatures(mesh), p);
}

const ParamSchema<SuggestiveContourParams>& suggestiveContourSchema() {
  using P = SuggestiveContourParams;
  static const ParamSchema<P> schema = [] {
    ParamSchema<P> s("suggestive contours", "DeCarlo et al. 2003, 2004");
    s.real("Threshold", "Derivative threshold", +[](P& p) -> double& { return p.threshold; }, 0, 10, "1/feature size^2",
           "keep points where D_w kr exceeds this (the fading threshold)", "DeCarlo et al. 2004")
        .real("FeatureSize", "Feature size", +[](P& p) -> double& { return p.featureSizeFraction; }, 1e-4, 1,
              "fraction of bbox diagonal", "the size of the features the threshold is relative to")
        .real("MinNdotV", "Smallest n.v", +[](P& p) -> double& { return p.minNdotV; }, 0, 1, "",
              "faces this close to the occluding contour are skipped")
        .integer("MinPoints", "Shortest chain", +[](P& p) -> int& { return p.minPoints; }, 2, 1000000, "points",
                 "chains with fewer points are dropped");
    return s;
  }();
  return schema;
}

} // namespace sb
