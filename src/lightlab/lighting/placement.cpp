#include "lightlab/lighting/placement.h"

namespace lightlab {

glm::mat4 eyeFromLightSpace(LightSpace space, const glm::mat4& viewFromWorld,
                            const glm::mat4& worldFromObject) {
  switch (space) {
    case LightSpace::Eye:
      return glm::mat4(1.0f);
    case LightSpace::World:
      return viewFromWorld;
    case LightSpace::Object:
      return viewFromWorld * worldFromObject;
  }
  return glm::mat4(1.0f);
}

void placeLight(Light& light, const glm::vec4& position, const glm::vec3& spotDirection,
                LightSpace space, const glm::mat4& viewFromWorld,
                const glm::mat4& worldFromObject) {
  const glm::mat4 eyeFromSpace = eyeFromLightSpace(space, viewFromWorld, worldFromObject);
  Light placed = light;  // set both or neither
  placed.setPosition(position, eyeFromSpace);
  placed.setSpotDirection(spotDirection, eyeFromSpace);
  light = placed;
}

}  // namespace lightlab
