// Internal: the checks behind every validating setter of the lighting module.
// Private to lighting/ (not installed).
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/lighting/errors.h"

namespace lightlab::detail {

inline std::string formatValue(float v) {
  return fmt::format("{}", v);
}
inline std::string formatValue(const glm::vec3& v) {
  return fmt::format("({}, {}, {})", v.x, v.y, v.z);
}
inline std::string formatValue(const glm::vec4& v) {
  return fmt::format("({}, {}, {}, {})", v.x, v.y, v.z, v.w);
}

template <class V>
void requireFinite(const V& v, const char* parameter) {
  for (int i = 0; i < V::length(); ++i) {
    if (!std::isfinite(v[i])) {
      throw ParameterError(parameter, formatValue(v), "finite values");
    }
  }
}

inline void requireRange(float v, float lo, float hi, const char* parameter) {
  if (!(v >= lo && v <= hi)) {  // also rejects NaN
    throw ParameterError(parameter, formatValue(v), fmt::format("[{}, {}]", lo, hi));
  }
}

inline void requireNonNegative(float v, const char* parameter) {
  if (!(v >= 0.0f) || !std::isfinite(v)) {
    throw ParameterError(parameter, formatValue(v), "[0, +inf) (finite)");
  }
}

}  // namespace lightlab::detail
