#pragma once
// Camera and view specs (ARCHITECTURE.md, Data types).
// A view spec "AZ,EL" (degrees) looks at the bounding-sphere centre from that
// azimuth (about +Y; 0 = looking along -Z) and elevation, up = +Y,
// orthographic, the sphere filling the image with a 5% margin.
// Image coordinates: pixels, origin top-left, y down.
#include <string>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "algorithms/core/param_schema.h"

namespace sb {

struct TriMesh;

struct Camera {
  Eigen::Vector3d position{0, 0, 1};
  Eigen::Vector3d focalPoint{0, 0, 0};
  Eigen::Vector3d up{0, 1, 0};
  bool orthographic = true;
  double viewAngleDeg = 30.0;  // perspective only: vertical view angle
  double parallelScale = 1.0;  // orthographic only: half the image height in world units
  int width = 1024;
  int height = 1024;

  Eigen::Vector3d viewDirection() const { return (focalPoint - position).normalized(); }
  // World point -> pixel (x right, y down) and depth along the view direction.
  Eigen::Vector2d project(const Eigen::Vector3d& p, double* depth = nullptr) const;
  // Pixel + depth along the view direction -> world point (inverse of project).
  Eigen::Vector3d unproject(const Eigen::Vector2d& pixel, double depth) const;
};

struct ViewSpec {
  double azimuthDeg = 0;
  double elevationDeg = 0;
};

// A view as the filters that make their own camera publish it (Azimuth, Elevation).
const ParamSchema<ViewSpec>& viewSpecSchema();

// Parses "AZ,EL" (degrees, elevation in [-90, 90]); throws sb::Error with the offending text.
ViewSpec parseViewSpec(const std::string& text);

// The upright frame of a model: which world direction is its up and which its
// front (the CGAL man is Z-up; view specs are meant about +Y with
// azimuth 0 looking at the front). The default is the view-spec convention.
struct ModelFrame {
  Eigen::Vector3d up{0, 1, 0};
  Eigen::Vector3d front{0, 0, 1};
  bool isDefault() const { return up == Eigen::Vector3d(0, 1, 0) && front == Eigen::Vector3d(0, 0, 1); }
};
// Parses "+Z", "-y", ... (one axis, optional sign); throws sb::Error naming the text.
Eigen::Vector3d parseAxis(const std::string& text);
// The inverse: "+X" ... "-Z" for a unit world axis; throws sb::Error for another direction.
std::string axisName(const Eigen::Vector3d& axis);
// Throws sb::Error unless up and front are non-zero and orthogonal (they are normalised).
ModelFrame makeModelFrame(const Eigen::Vector3d& up, const Eigen::Vector3d& front);

// The camera of a view spec around a bounding sphere, for a square image of `size` pixels.
Camera cameraForView(const ViewSpec& view, const Eigen::Vector3d& center, double radius, int size);
// The same view taken in a model's upright frame: azimuth about frame.up, 0 looking at its front.
Camera cameraForView(const ViewSpec& view, const Eigen::Vector3d& center, double radius, int size, const ModelFrame& frame);
Camera cameraForView(const ViewSpec& view, const TriMesh& mesh, int size);

nlohmann::json toJson(const Camera& camera);
Camera cameraFromJson(const nlohmann::json& j);

} // namespace sb
