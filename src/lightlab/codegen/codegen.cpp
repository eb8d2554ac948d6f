#include "lightlab/codegen/codegen.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/fixed/names.h"
#include "lightlab/geometry/normals.h"

#include "lightlab/codegen/writer.h"

namespace lightlab::codegen {

using namespace detail;

std::string cFloat(float value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(fmt::format("cFloat: {} has no C constant", value));
  }
  std::string s = fmt::format("{}", value);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

std::vector<std::string> substitutions(const Scene& scene) {
  std::vector<std::string> notes;
  if (scene.shading == Shading::Phong) {
    notes.push_back(
        "Phong shading: OpenGL 1.x has no per-pixel lighting; drawn with Gouraud shading "
        "(glShadeModel(GL_SMOOTH) with the vertex normals).");
  }
  if (scene.variant == LightingVariant::Textbook) {
    notes.push_back(
        "The textbook lighting equation (R.V)^s with min(1/(c1 + c2 d + c3 d^2), 1): OpenGL 1.x "
        "computes only its own (half vector, unclamped attenuation); drawn with that.");
  }
  for (std::size_t i = kMaxGlLights; i < scene.lighting.lights.size(); ++i) {
    if (scene.lighting.lights[i].enabled()) {
      notes.push_back(fmt::format(
          "Light {}: OpenGL 1.x guarantees GL_LIGHT0..GL_LIGHT7 only; it is left out.", i));
    }
  }
  bool shadowed = false;
  for (std::size_t i = 0; i < scene.lighting.lights.size(); ++i) {
    shadowed |= scene.lighting.lights[i].enabled() &&
                shadowMode(scene.shadows, lightShadow(scene.lightShadows, i)) != ShadowMode::Off;
  }
  if (shadowed) {
    notes.push_back(
        "Shadows (shadow maps, shadow rays): OpenGL 1.x lighting is local, no object shadows "
        "another; drawn without them.");
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Optics& o = scene.objects[i].optics;
    if (o.reflectance != glm::vec3(0.0f) || o.transmittance != glm::vec3(0.0f)) {
      notes.push_back(fmt::format(
          "Object {}: mirror reflection and refraction are ray tracing, beyond OpenGL 1.x's local "
          "model; drawn without them.",
          i));
    }
  }
  return notes;
}

Scene representable(const Scene& scene) {
  Scene s = scene;
  if (s.shading == Shading::Phong) s.shading = Shading::Gouraud;
  s.variant = LightingVariant::OpenGL;
  for (std::size_t i = kMaxGlLights; i < s.lighting.lights.size(); ++i) {
    s.lighting.lights[i].setEnabled(false);
  }
  s.shadows.mode = ShadowMode::Off;
  for (LightShadow& l : s.lightShadows) l.mode.reset();
  for (Object& o : s.objects) o.optics = Optics{};
  return s;
}

std::string lightingCalls(const Scene& scene, const CallOptions& options) {
  const std::vector<std::string> ids = objectIdentifiers(scene);
  Writer w(scene, options, ids, "");
  w.lightSetup();
  w.blank();
  w.viewAndLightPositions();
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
    w.blank();
    w.line(fmt::format("/* {} */", objectLabel(scene.objects[oi], oi)));
    w.materialCalls(oi, ids[oi]);
    w.line(fmt::format("/* ... glPushMatrix(), its model transform, draw it, glPopMatrix() */"));
  }
  return w.decls.empty() ? w.code : w.decls + "\n" + w.code;
}

}  // namespace lightlab::codegen