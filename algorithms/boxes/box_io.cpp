#include "algorithms/boxes/box_io.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"
#include "algorithms/core/file_util.h"

namespace sb {

std::map<char, Eigen::Vector2d> boxCornersFromJson(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("corners") || !j["corners"].is_object())
    throw Error(ErrorCode::FileFormat, "expected {\"corners\": {\"A\": [x, y], ...}}");
  std::map<char, Eigen::Vector2d> out;
  for (const auto& [key, value] : j["corners"].items()) {
    if (key.size() != 1 || key[0] < 'A' || key[0] > 'H')
      throw Error(ErrorCode::FileFormat, "corner label '" + key + "' is not one of A..H");
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number())
      throw Error(ErrorCode::FileFormat, "corner " + key + " is not [x, y]");
    const Eigen::Vector2d p(value[0].get<double>(), value[1].get<double>());
    if (!p.allFinite()) throw Error(ErrorCode::FileFormat, "corner " + key + " is not finite");
    out[key[0]] = p;
  }
  return out;
}

std::map<char, Eigen::Vector2d> loadBoxCorners(const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(readFile(path), nullptr, false);
  if (j.is_discarded()) throw Error(ErrorCode::FileFormat, path + ": not valid JSON");
  try {
    return boxCornersFromJson(j);
  } catch (const Error& e) {
    throw Error(e.code(), path + ": " + e.what());
  }
}

nlohmann::json toJson(const BoxSolution& s) {
  nlohmann::json rot = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rot.push_back({s.rotation(r, 0), s.rotation(r, 1), s.rotation(r, 2)});
  return {{"lengths", {s.lengths.x(), s.lengths.y(), s.lengths.z()}},
          {"rotation", rot},
          {"axis", {s.axis.x(), s.axis.y(), s.axis.z()}},
          {"angle_deg", s.angleDeg},
          {"origin", {s.originPx.x(), s.originPx.y()}},
          {"residual", s.residualPx}};
}

nlohmann::json toJson(const BoxInference& b) {
  nlohmann::json j = toJson(b.answer);
  j["status"] = b.status == BoxStatus::Ok ? "ok" : "underdetermined";
  j["root"] = std::string(1, b.root);
  j["alternative"] = toJson(b.alternative);
  j["alternative"]["labels"] = "mirrored: G<->E, C<->A";
  return j;
}

nlohmann::json toJson(const BoxFromStrokes& b) {
  nlohmann::json j = toJson(b.box);
  nlohmann::json corners = nlohmann::json::object();
  for (const auto& [c, p] : b.corners) corners[std::string(1, c)] = {p.x(), p.y()};
  nlohmann::json edges = nlohmann::json::array();
  for (const auto& e : b.edges)
    edges.push_back({{"corners", std::string{e.from, e.to}}, {"from", {e.a.x(), e.a.y()}}, {"to", {e.b.x(), e.b.y()}}, {"points", e.points}});
  j["corners"] = corners;
  j["edges"] = edges;
  j["hidden"] = b.hidden ? std::string(1, b.hidden) : std::string();
  j["necker_ambiguous"] = b.neckerAmbiguous;
  j["line_residual_px"] = b.lineResidualPx;
  j["messages"] = b.messages;
  j["alternative"] = toJson(b.alternative);
  j["alternative"]["labels"] = "mirrored: the Necker reversal";
  return j;
}

} // namespace sb
