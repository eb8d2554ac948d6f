#include "lightlab/lighting/lighting_state.h"

namespace lightlab {

LightingState::LightingState(std::size_t lightCount) {
  lights.reserve(lightCount);
  for (std::size_t i = 0; i < lightCount; ++i) lights.push_back(Light::makeDefault(int(i)));
}

}  // namespace lightlab
