#include "lightlab/scene/json_writer.h"

#include <charconv>
#include <cmath>

namespace lightlab {

nlohmann::json toJson(float f) {
  if (!std::isfinite(f)) return nullptr;
  // to_chars(float) gives the shortest decimal that reads back as f; reading that decimal as a
  // double and letting nlohmann print the double's shortest form reproduces the same digits.
  char buffer[32];
  const auto written = std::to_chars(buffer, buffer + sizeof buffer, f);
  double d = 0.0;
  std::from_chars(buffer, written.ptr, d);
  return d;
}

nlohmann::json toJson(const glm::vec3& v) {
  return {toJson(v.x), toJson(v.y), toJson(v.z)};
}

nlohmann::json toJson(const glm::vec4& v) {
  return {toJson(v.x), toJson(v.y), toJson(v.z), toJson(v.w)};
}

}  // namespace lightlab
