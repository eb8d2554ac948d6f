// Texture sampling and texture environment of OpenGL 1.x (GL 2.1 §3.8.8, §3.8.13): nearest and
// bilinear filtering with repeat or clamp-to-edge wrapping, and the MODULATE, REPLACE and DECAL
// functions that combine the fragment's primary colour with the texel. (Textures themselves are
// fixed-function data: fixed/texture.h makes checker and image textures.)
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "lightlab/fixed/texture.h"

namespace lightlab::raster {

/// The filtered texel at texture coordinates (s, t), as floats in [0, 1]. Non-finite
/// coordinates sample texel (0, 0).
glm::vec4 sampleTexture(const Texture& texture, glm::vec2 st);

/// The texture function for an RGBA texture: cf the fragment's primary colour, ct the texel.
glm::vec4 applyTexEnv(TexEnvMode mode, const glm::vec4& cf, const glm::vec4& ct);

}  // namespace lightlab::raster
