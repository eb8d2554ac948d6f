#include "lightlab/gpu/uniforms.h"

namespace lightlab::gpu {

LightStd140 packLight(const Light& light) {
  LightStd140 l;
  l.ambient = light.ambient();
  l.diffuse = light.diffuse();
  l.specular = light.specular();
  l.position = light.position();
  l.spotDirection = glm::vec4(light.spotDirection(), light.spotExponent());
  l.attenuation = {light.constantAttenuation(), light.linearAttenuation(),
                   light.quadraticAttenuation(), light.cosSpotCutoff()};
  l.spot = light.isSpot() ? 1 : 0;
  return l;
}

MaterialStd140 packMaterial(const Material& material) {
  MaterialStd140 m;
  m.ambient = material.ambient();
  m.diffuse = material.diffuse();
  m.specular = material.specular();
  m.emission = material.emission();
  m.shininess = material.shininess();
  return m;
}

MaterialsStd140 packMaterials(const Material& front, const Material& back) {
  return {packMaterial(front), packMaterial(back)};
}

LightModelStd140 packLightModel(const LightModel& model) {
  return {model.ambient()};
}

std::vector<LightStd140> packEnabledLights(const LightingState& state) {
  std::vector<LightStd140> out;
  for (const Light& light : state.lights) {
    if (light.enabled()) out.push_back(packLight(light));
  }
  return out;
}

}  // namespace lightlab::gpu
