// Project file boxes <-> Sketch-to-Box parts (project.h).
#include <cmath>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/box_parts.h"
#include "workbench/project/project.h"

namespace sb {

std::vector<BoxPart> partsFromProject(const std::vector<ProjectBox>& boxes) {
  std::vector<BoxPart> parts;
  for (const auto& b : boxes) {
    BoxPart p;
    p.box.lengths = b.lengths;
    p.box.rotation = b.rotation;
    p.box.originPx = b.origin;
    p.box.depth = b.depth;
    rotationAxisAngle(p.box.rotation, p.box.axis, p.box.angleDeg); // the stored rotation read back as axis and angle
    p.box.angleDeg *= 180.0 / M_PI;
    p.parent = b.parent;
    p.muscle = b.muscle;
    p.shape = b.shape;
    parts.push_back(std::move(p));
  }
  return parts;
}

std::vector<ProjectBox> partsToProject(const std::vector<BoxPart>& parts) {
  std::vector<ProjectBox> boxes;
  for (const auto& p : parts) {
    ProjectBox b;
    b.lengths = p.box.lengths;
    b.rotation = p.box.rotation;
    b.origin = p.box.originPx;
    b.depth = p.box.depth;
    b.parent = p.parent;
    b.muscle = p.muscle;
    b.shape = p.shape;
    boxes.push_back(std::move(b));
  }
  return boxes;
}

} // namespace sb
