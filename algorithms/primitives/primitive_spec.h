#pragma once
// The description a hybrid-modeller primitive is built from (primitives.h
// builds its mesh); the project file stores it as it is.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sb {

// A primitive of the hybrid modeller (thesis 4.3.1), as drawn and stored: a generalized
// cylinder (its spine's control points and one (s_u, s_v, theta) section per
// control point or one for all, and its subdivision level), an ellipsoid
// (centre, semi-axes) or a box (centre, edge lengths). World units.
struct PrimitiveSpec {
  std::string type = "cylinder"; // cylinder | ellipsoid | box
  std::vector<Eigen::Vector3d> controls;
  std::vector<Eigen::Vector3d> sections; // (s_u, s_v, theta radians)
  int subdivisions = 3;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), size = Eigen::Vector3d::Ones();
};

} // namespace sb
