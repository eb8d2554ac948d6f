// Texture sampling and texture environment of OpenGL 1.x (GL 2.1 §3.8.8, §3.8.13): nearest and
// bilinear filtering with repeat or clamp-to-edge wrapping, and the MODULATE, REPLACE and DECAL
// functions that combine the fragment's primary colour with the texel. (Textures themselves are
// fixed-function data: fixed/texture.h makes checker and image textures.)
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "lightlab/fixed/texture.h"

namespace lightlab::raster {

/// The filtered texel at texture coordinates (s, t), as floats in [0, 1]. Non-finite
/// coordinates sample texel (0, 0).
glm::vec4 sampleTexture(const Texture& texture, glm::vec2 st);

/// The texture function for an RGBA texture: cf the fragment's primary colour, ct the texel.
glm::vec4 applyTexEnv(TexEnvMode mode, const glm::vec4& cf, const glm::vec4& ct);

/// applyTexEnv(mode, colour[i], sampleTexture(texture, st[i])) into colour[i] for each i of
/// index[0 … n): the two in one loop, for the renderers that texture their hits in batches of
/// one object (the ray tracer). The same values as the calls one by one.
void textureInPlace(const Texture& texture, TexEnvMode mode, const glm::vec2* st, glm::vec4* colour,
                    const std::uint32_t* index, std::size_t n);

}  // namespace lightlab::raster
