// The orbit camera every demo view uses: yaw and pitch about a target at a distance, turned
// into the gluLookAt arguments of a Camera. Dragging a view changes yaw and pitch, the wheel
// changes the distance.
#pragma once

#include <span>
#include <string>

#include <glm/vec3.hpp>

#include "lightlab/scene/scene.h"

namespace lightlab::studio {

struct OrbitCamera {
  float yawDegrees = 25.0f;    ///< about +y, 0 looks down −z
  float pitchDegrees = 20.0f;  ///< above the horizon, clamped to (−89, 89)
  float distance = 4.0f;       ///< from the target, clamped to [0.2, maxDistance]
  float maxDistance = 500.0f;  ///< the scene's scale (the Cornell box is in millimetres)
  glm::vec3 target{0.0f};

  /// The eye position in world space.
  glm::vec3 eye() const;
  /// Sets camera.viewFromWorld and camera.lookAt (so saveScene writes eye/center/up).
  void apply(Camera& camera) const;
  /// A drag of (dx, dy) pixels: 0.4° per pixel.
  void drag(float dx, float dy);
  /// The script command "orbit YAW PITCH DISTANCE" (tokens[0] == "orbit"); pitch and distance
  /// are clamped as drag and zoom clamp them. Throws std::invalid_argument.
  void setFromCommand(std::span<const std::string> tokens);
  /// A wheel step: each notch moves 10 % closer (positive) or farther.
  void zoom(float notches);
};

}  // namespace lightlab::studio
