#include "algorithms/core/camera.h"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/json_util.h"
#include "algorithms/core/tri_mesh.h"

namespace sb {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Orthonormal camera frame: right, true up, forward (view direction).
void frame(const Camera& c, Eigen::Vector3d& right, Eigen::Vector3d& up, Eigen::Vector3d& fwd) {
  fwd = c.viewDirection();
  right = fwd.cross(c.up).normalized();
  up = right.cross(fwd);
}

// Half the image height in world units at `depth` along the view direction.
double halfHeight(const Camera& c, double depth) {
  return c.orthographic ? c.parallelScale : depth * std::tan(0.5 * c.viewAngleDeg * kPi / 180.0);
}
} // namespace

Eigen::Vector2d Camera::project(const Eigen::Vector3d& p, double* depth) const {
  Eigen::Vector3d r, u, f;
  frame(*this, r, u, f);
  const Eigen::Vector3d d = p - position;
  const double z = d.dot(f);
  if (depth) *depth = z;
  const double h = halfHeight(*this, z);
  const double s = 0.5 * height / h; // pixels per world unit at this depth
  return {0.5 * width + d.dot(r) * s, 0.5 * height - d.dot(u) * s};
}

Eigen::Vector3d Camera::unproject(const Eigen::Vector2d& pixel, double depth) const {
  Eigen::Vector3d r, u, f;
  frame(*this, r, u, f);
  const double h = halfHeight(*this, depth);
  const double s = 0.5 * height / h;
  return position + depth * f + ((pixel.x() - 0.5 * width) / s) * r - ((pixel.y() - 0.5 * height) / s) * u;
}

ViewSpec parseViewSpec(const std::string& text) {
  std::istringstream in(text);
  ViewSpec v;
  char comma = 0;
  if (!(in >> v.azimuthDeg >> comma >> v.elevationDeg) || comma != ',' || !(in >> std::ws).eof() ||
      !std::isfinite(v.azimuthDeg) || !std::isfinite(v.elevationDeg))
    throw Error(ErrorCode::InvalidArgument, "view '" + text + "' is not AZIMUTH,ELEVATION in degrees (e.g. 30,15)");
  if (std::abs(v.elevationDeg) > 90.0)
    throw Error(ErrorCode::InvalidArgument, "view '" + text + "': elevation must lie in [-90, 90] degrees");
  return v;
}

Camera cameraForView(const ViewSpec& view, const Eigen::Vector3d& center, double radius, int size) {
  if (size <= 0) throw Error(ErrorCode::InvalidArgument, "image size must be positive, got " + std::to_string(size));
  if (!(radius > 0)) radius = 1.0; // a single point: any scale shows it
  const double az = view.azimuthDeg * kPi / 180.0, el = view.elevationDeg * kPi / 180.0;
  // Azimuth 0, elevation 0 looks along -Z, so the camera sits on +Z.
  const Eigen::Vector3d dir(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  Camera c;
  c.focalPoint = center;
  c.position = center + 3.0 * radius * dir;
  // Up = +Y, except looking straight down/up where +Y is the view direction.
  c.up = std::abs(std::cos(el)) < 1e-9 ? Eigen::Vector3d(-std::sin(az), 0, -std::cos(az)) * (el > 0 ? 1.0 : -1.0)
                                       : Eigen::Vector3d(0, 1, 0);
  c.orthographic = true;
  c.parallelScale = radius * 1.05; // 5% margin
  c.width = c.height = size;
  return c;
}

Eigen::Vector3d parseAxis(const std::string& text) {
  std::string t = text;
  double sign = 1;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    sign = t[0] == '-' ? -1 : 1;
    t = t.substr(1);
  }
  if (t == "x" || t == "X") return Eigen::Vector3d(sign, 0, 0);
  if (t == "y" || t == "Y") return Eigen::Vector3d(0, sign, 0);
  if (t == "z" || t == "Z") return Eigen::Vector3d(0, 0, sign);
  throw Error(ErrorCode::InvalidArgument, "axis '" + text + "' is not one of +X, -X, +Y, -Y, +Z, -Z");
}

std::string axisName(const Eigen::Vector3d& axis) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(axis[k]) - 1.0) < 1e-9 && std::abs(axis[(k + 1) % 3]) < 1e-9 && std::abs(axis[(k + 2) % 3]) < 1e-9)
      return std::string(axis[k] > 0 ? "+" : "-") + "XYZ"[k];
  throw Error(ErrorCode::InvalidArgument, "the direction is not a world axis");
}

ModelFrame makeModelFrame(const Eigen::Vector3d& up, const Eigen::Vector3d& front) {
  if (!(up.norm() > 0) || !(front.norm() > 0) || !up.allFinite() || !front.allFinite())
    throw Error(ErrorCode::InvalidArgument, "a model frame needs non-zero up and front directions");
  if (std::abs(up.normalized().dot(front.normalized())) > 1e-6)
    throw Error(ErrorCode::InvalidArgument, "a model frame's up and front must be orthogonal");
  return ModelFrame{up.normalized(), front.normalized()};
}

Camera cameraForView(const ViewSpec& view, const Eigen::Vector3d& center, double radius, int size, const ModelFrame& frame) {
  Camera c = cameraForView(view, center, radius, size);
  if (frame.isDefault()) return c;
  // Canonical (x right, y up, z front) -> the model's world axes.
  const Eigen::Vector3d up = frame.up.normalized(), front = frame.front.normalized(), right = up.cross(front);
  auto toWorld = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v.x() * right + v.y() * up + v.z() * front); };
  c.position = center + toWorld(c.position - center);
  c.up = toWorld(c.up);
  return c;
}

Camera cameraForView(const ViewSpec& view, const TriMesh& mesh, int size) {
  Eigen::Vector3d center;
  double radius = 0;
  boundingSphere(mesh, center, radius);
  return cameraForView(view, center, radius, size);
}

nlohmann::json toJson(const Camera& c) {
  return {{"position", toJson(c.position)},
          {"focal_point", toJson(c.focalPoint)},
          {"up", toJson(c.up)},
          {"projection", c.orthographic ? "orthographic" : "perspective"},
          {"view_angle_deg", c.viewAngleDeg},
          {"parallel_scale", c.parallelScale},
          {"width", c.width},
          {"height", c.height}};
}

Camera cameraFromJson(const nlohmann::json& j) {
  Camera c;
  c.position = vec3FromJson(j.at("position"), "camera.position");
  c.focalPoint = vec3FromJson(j.at("focal_point"), "camera.focal_point");
  c.up = vec3FromJson(j.at("up"), "camera.up");
  const std::string proj = j.value("projection", std::string("orthographic"));
  if (proj != "orthographic" && proj != "perspective")
    throw Error(ErrorCode::FileFormat, "camera.projection must be 'orthographic' or 'perspective', got '" + proj + "'");
  c.orthographic = proj == "orthographic";
  c.viewAngleDeg = j.value("view_angle_deg", 30.0);
  c.parallelScale = j.value("parallel_scale", 1.0);
  c.width = j.value("width", 1024);
  c.height = j.value("height", 1024);
  if (c.width <= 0 || c.height <= 0 || !(c.parallelScale > 0) || (c.position - c.focalPoint).norm() == 0 ||
      c.up.norm() == 0 || c.viewDirection().cross(c.up).norm() < 1e-12)
    throw Error(ErrorCode::FileFormat, "camera is degenerate (size, scale, position/focal point or up vector)");
  return c;
}

const ParamSchema<ViewSpec>& viewSpecSchema() {
  static const ParamSchema<ViewSpec> schema = [] {
    ParamSchema<ViewSpec> s("view", "");
    s.real("Azimuth", "Azimuth", +[](ViewSpec& v) -> double& { return v.azimuthDeg; }, -360, 360, "deg",
           "view azimuth about the up axis (0 looks along -Z), when no camera is set")
        .real("Elevation", "Elevation", +[](ViewSpec& v) -> double& { return v.elevationDeg; }, -90, 90, "deg",
              "view elevation, when no camera is set");
    return s;
  }();
  return schema;
}

} // namespace sb
