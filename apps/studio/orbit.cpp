#include "orbit.h"

#include "script.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

namespace lightlab::studio {

glm::vec3 OrbitCamera::eye() const {
  const float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
  const glm::vec3 back(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                       std::cos(yaw) * std::cos(pitch));
  return target + distance * back;
}

void OrbitCamera::apply(Camera& camera) const {
  Camera::LookAt l;
  l.eye = eye();
  l.center = target;
  l.up = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.lookAt = l;
  camera.viewFromWorld = glm::lookAt(l.eye, l.center, l.up);
}

void OrbitCamera::drag(float dx, float dy) {
  yawDegrees = std::fmod(yawDegrees - 0.4f * dx, 360.0f);
  pitchDegrees = std::clamp(pitchDegrees + 0.4f * dy, -89.0f, 89.0f);
}

void OrbitCamera::setFromCommand(std::span<const std::string> t) {
  if (t.size() != 4) throw std::invalid_argument("orbit: expected YAW PITCH DISTANCE");
  yawDegrees = scriptNumber("orbit", t[1]);
  pitchDegrees = std::clamp(scriptNumber("orbit", t[2]), -89.0f, 89.0f);
  distance = std::clamp(scriptNumber("orbit", t[3]), 0.2f, maxDistance);
}

void OrbitCamera::zoom(float notches) {
  distance = std::clamp(distance * std::pow(0.9f, notches), 0.2f, maxDistance);
}

}  // namespace lightlab::studio
