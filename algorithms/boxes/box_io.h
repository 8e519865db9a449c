#pragma once
// The box-corner input of `sketchbench boxes infer` and its JSON answer:
//   {"corners": {"A": [x, y], ..., "H": [x, y]}}  (view pixels; a missing
//   corner is hidden), labels as in box_inference.h (thesis Fig. 69).
#include <map>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "algorithms/boxes/box_inference.h"
#include "algorithms/boxes/box_strokes.h"

namespace sb {

// Throws sb::Error (FileFormat) naming the problem: no "corners" object, a
// label other than A..H, a value that is not two finite numbers.
std::map<char, Eigen::Vector2d> boxCornersFromJson(const nlohmann::json& j);
std::map<char, Eigen::Vector2d> loadBoxCorners(const std::string& path); // errors prefixed with the path

nlohmann::json toJson(const BoxSolution& s);
// status, lengths, rotation, axis, angle_deg, residual, root, alternative.
nlohmann::json toJson(const BoxInference& b);
// A box read from strokes: the fitted box, its corners and edges, the hidden
// corner, whether the Necker reversal stays open, the messages.
nlohmann::json toJson(const BoxFromStrokes& b);

} // namespace sb
