// The whole library from an installed lightlab: a scene in lightlab's JSON format (scene/),
// drawn by the CPU renderer (render/, raster/), checked at two pixels. The cube's front face
// faces the camera and the eye-space light, on GL's default material: 0.2·0.2 + 0.8·1 = 0.84,
// 214 in 8 bits (0.84·255 = 214.2); the corner is the clear colour.
#include <cstdio>
#include <exception>

#include "lightlab/render/render.h"
#include "lightlab/scene/scene_json.h"

namespace {

constexpr const char* kScene = R"({
  "width": 32, "height": 32, "clear_color": [0, 0, 0, 1],
  "camera": {"eye": [0, 0, 5], "center": [0, 0, 0], "up": [0, 1, 0], "fovy_degrees": 40},
  "shading": "gouraud",
  "objects": [{"shape": "cube", "params": {"size": 2}}],
  "lights": [{"space": "eye", "position": [0, 0, 1, 0], "diffuse": [1, 1, 1, 1]}]
})";

bool check(const lightlab::Image& image, int x, int y, glm::u8vec4 expected) {
  const glm::u8vec4 p = image.at(x, y);
  if (p != expected) {
    std::fprintf(stderr, "render_cube: pixel (%d, %d) is %d %d %d %d, expected %d %d %d %d\n", x, y,
                 p.r, p.g, p.b, p.a, expected.r, expected.g, expected.b, expected.a);
    return false;
  }
  return true;
}

}  // namespace

int main() {
  try {
    const lightlab::Scene scene = lightlab::loadScene(kScene, "render_cube.json");
    lightlab::raster::RenderOptions options;
    options.threads = 1;
    const lightlab::Image image = lightlab::raster::render(scene, options);
    const bool ok =
        check(image, 16, 16, {214, 214, 214, 255}) && check(image, 0, 0, {0, 0, 0, 255});
    if (ok) std::printf("render_cube: centre 214 214 214 255, corner 0 0 0 255\n");
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_cube: %s\n", e.what());
    return 1;
  }
}
