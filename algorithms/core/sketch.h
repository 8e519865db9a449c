#pragma once
// Strokes and sketches (thesis 3.3.1): strokes drawn in the 2D pane over an
// optional reference image, with anchors and joints for the later steps.
// The JSON form is versioned (kSketchFormatVersion); older versions migrate,
// newer ones are refused with a clear error.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "algorithms/core/camera.h"

namespace sb {

struct StrokePoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero(); // pixels, origin top-left, y down
  double time = 0.0;                                   // seconds since the stroke began
  double pressure = 1.0;                               // [0, 1]; 1 for a mouse
};

struct Stroke {
  std::vector<StrokePoint> points;
  double length() const;
  bool operator==(const Stroke& o) const;
};

// A named 2D point the user placed, e.g. an anchor matched to a mesh point.
struct SketchPoint {
  std::string name;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  bool operator==(const SketchPoint& o) const { return name == o.name && position == o.position; }
};

struct Sketch {
  std::vector<Stroke> strokes;
  std::string referenceImage; // path (relative to the project file when inside a project)
  std::vector<SketchPoint> anchors;
  std::vector<SketchPoint> joints;
  std::optional<Camera> camera; // the view the sketch was drawn in
  int canvasWidth = 1024;
  int canvasHeight = 1024;
};

constexpr int kSketchFormatVersion = 1;

nlohmann::json toJson(const Sketch& sketch);
// Validates as it reads (finite coordinates, pressure in [0,1], non-decreasing time).
Sketch sketchFromJson(const nlohmann::json& j);

std::string sketchToString(const Sketch& sketch);
Sketch sketchFromString(const std::string& text);

} // namespace sb
