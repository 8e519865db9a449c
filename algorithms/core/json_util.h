#pragma once
// Small JSON helpers shared by the .cpp files that read and write the
// project's JSON forms. Include only from .cpp files (nlohmann/json.hpp is big).
#include <cmath>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "algorithms/core/error.h"

namespace sb {

inline nlohmann::json toJson(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
inline nlohmann::json toJson(const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); }

// Reads a fixed-size numeric array, naming `what` in the error when it is not one.
template <int N> Eigen::Matrix<double, N, 1> vecFromJson(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array() || j.size() != N)
    throw Error(ErrorCode::FileFormat, what + " must be an array of " + std::to_string(N) + " numbers");
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    if (!j[i].is_number()) throw Error(ErrorCode::FileFormat, what + " must contain only numbers");
    v[i] = j[i].get<double>();
    if (!std::isfinite(v[i])) throw Error(ErrorCode::FileFormat, what + " contains a non-finite number");
  }
  return v;
}
inline Eigen::Vector3d vec3FromJson(const nlohmann::json& j, const std::string& what) { return vecFromJson<3>(j, what); }
inline Eigen::Vector2d vec2FromJson(const nlohmann::json& j, const std::string& what) { return vecFromJson<2>(j, what); }

// Parses text as JSON; malformed text becomes sb::Error naming `what` and the parser's reason.
inline nlohmann::json parseJson(const std::string& text, const std::string& what) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorCode::FileFormat, what + " is not valid JSON: " + e.what());
  }
}

} // namespace sb
