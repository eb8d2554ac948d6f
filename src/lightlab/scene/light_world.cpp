#include "lightlab/scene/light_world.h"

#include <glm/mat3x3.hpp>

namespace lightlab {

WorldLight worldLight(const Scene& scene, std::size_t i, const Light& eyeLight,
                      const glm::mat4& worldFromEye) {
  WorldLight w;
  const glm::mat3 rotationToWorld(worldFromEye);
  w.position = eyeLight.position();
  w.spotDirection = rotationToWorld * eyeLight.spotDirection();
  const LightPlacement* placement =
      i < scene.lightPlacements.size() ? &scene.lightPlacements[i] : nullptr;
  const bool worldPlaced = placement != nullptr && placement->space == LightSpace::World;
  if (worldPlaced && placement->positionGiven) {
    w.position = scene.lighting.lights[i].position();
  } else {
    w.position = worldFromEye * w.position;
  }
  if (worldPlaced && placement->spotDirectionGiven) {
    w.spotDirection = scene.lighting.lights[i].spotDirection();
  }
  return w;
}

}  // namespace lightlab
