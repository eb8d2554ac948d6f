// JSON numbers for floats and GLM vectors, written so that they read back exactly: a float
// becomes the double with the float's shortest round-trip decimal form (0.1f is written 0.1,
// not 0.10000000149011612). Used by the savers and by the CLI's --json reports.
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

namespace lightlab {

/// A JSON number that prints as the shortest decimal whose nearest float is f. Non-finite f
/// (which JSON cannot hold) becomes null.
nlohmann::json toJson(float f);
/// [x, y, z] and [x, y, z, w], each element as toJson(float).
nlohmann::json toJson(const glm::vec3& v);
nlohmann::json toJson(const glm::vec4& v);

}  // namespace lightlab
