#include "lightlab/scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>

namespace lightlab {

glm::mat4 Camera::clipFromView(float aspect) const {
  if (projection == Projection::Orthographic) {
    const float h = orthoHalfHeight, w = orthoHalfHeight * aspect;
    return glm::ortho(-w, w, -h, h, nearPlane, farPlane);
  }
  return glm::perspective(glm::radians(fovyDegrees), aspect, nearPlane, farPlane);
}

}  // namespace lightlab
