// Fog (GL 2.1 §3.10; glFog in OpenGL 1.1): the blend of each fragment's colour toward a fog
// colour by a factor of its distance from the eye. Plain data that liblightlab-gl sets and
// raster/ consumes (raster/fog.h is the fragment stage that applies it).
#pragma once

#include <glm/vec4.hpp>

namespace lightlab {

/// glFog(GL_FOG_MODE): how the factor f falls with the fog coordinate z (the fragment's eye
/// distance): Linear f = (end − z)/(end − start), Exp f = e^(−density·z), Exp2 f =
/// e^(−(density·z)²); f is clamped to [0, 1].
enum class FogMode { Linear, Exp, Exp2 };

/// GL_FOG's parameters as glFog sets them (GL 2.1 table 6.15 gives the defaults).
struct Fog {
  FogMode mode = FogMode::Exp;
  float density = 1.0f;  ///< ≥ 0 (glFog refuses a negative one)
  float start = 0.0f;    ///< eye-space distances, any values (start = end: see raster/fog.h)
  float end = 1.0f;
  glm::vec4 color{0.0f};  ///< each component in [0, 1] (glFog clamps it)
  bool operator==(const Fog&) const = default;
};

}  // namespace lightlab
