// The lighting core from an installed lightlab: OpenGL's lighting equation at one point, checked
// against its closed form. Light 0 with GL's defaults (white, directional along +z in eye space)
// on GL's default material, normal facing the light: global ambient 0.2·0.2 plus diffuse
// 0.8·1·(n·L = 1) = 0.84 in r, g and b; the material's specular is black, alpha its diffuse's 1.
#include <cmath>
#include <cstdio>

#include "lightlab/lighting/lighting_state.h"
#include "lightlab/lighting/shade.h"

int main() {
  lightlab::LightingState state;
  state.lights[0].setEnabled(true);
  const lightlab::ShadeResult lit =
      lightlab::shade(state, glm::vec3(0.0f, 0.0f, -5.0f), glm::vec3(0.0f, 0.0f, 1.0f));
  const glm::vec4 c = lit.front.primary;
  const float expected[4] = {0.84f, 0.84f, 0.84f, 1.0f};
  for (int i = 0; i < 4; ++i) {
    if (std::fabs(c[i] - expected[i]) > 1e-6f) {
      std::fprintf(stderr, "shade_point: channel %d is %.7f, expected %.7f\n", i,
                   static_cast<double>(c[i]), static_cast<double>(expected[i]));
      return 1;
    }
  }
  std::printf("shade_point: %.6f %.6f %.6f %.6f\n", static_cast<double>(c.r),
              static_cast<double>(c.g), static_cast<double>(c.b), static_cast<double>(c.a));
  return 0;
}
