// LightingState: everything OpenGL's lighting equation reads, in one value — the lights (any
// number; 8 by default, like GL_MAX_LIGHTS), front and back materials, the light model and
// colour material. Renderers read it; nothing in it is renderer-specific.
#pragma once

#include <cstddef>
#include <vector>

#include "lightlab/lighting/light.h"
#include "lightlab/lighting/light_model.h"
#include "lightlab/lighting/material.h"

namespace lightlab {

/// Which equation: `OpenGL` is GL 2.1 §2.14.1 exactly (Blinn half vector, unclamped
/// attenuation); `Textbook` is the lecture's slide form (reflection vector (R·V)^s and
/// attenuation min(1/(c1 + c2·d + c3·d²), 1)). Everything else is shared.
enum class LightingVariant { OpenGL, Textbook };

struct LightingState {
  /// lightCount default lights with OpenGL's defaults (light 0 white, the others black).
  explicit LightingState(std::size_t lightCount = 8);

  std::vector<Light> lights;
  Material front;
  Material back;
  LightModel model;
  ColorMaterial colorMaterial;

  /// The material of one side (Face::FrontAndBack is not a side: it returns front).
  const Material& material(Face side) const { return side == Face::Back ? back : front; }

  bool operator==(const LightingState&) const = default;
};

}  // namespace lightlab
