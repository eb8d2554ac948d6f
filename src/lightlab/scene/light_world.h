// Where a scene's light is in world space, for what works in the world (shadow maps are fitted
// there): the light as the scene gives it where it is placed in world space, so that moving the
// camera leaves its bits alone; else its eye-space light taken back to the world.
#pragma once

#include <cstddef>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/lighting/light.h"
#include "lightlab/scene/scene.h"

namespace lightlab {

struct WorldLight {
  glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};  ///< w = 0: the direction towards the light
  glm::vec3 spotDirection{0.0f, 0.0f, -1.0f};
};

/// Light i of `scene`, whose eye-space light (eyeLighting's) is `eyeLight`, in world space;
/// worldFromEye is the inverse of the camera's viewFromWorld.
WorldLight worldLight(const Scene& scene, std::size_t i, const Light& eyeLight,
                      const glm::mat4& worldFromEye);

}  // namespace lightlab
