// Texture sampling and texture environment of OpenGL 1.x (GL 2.1 §3.8.8, §3.8.13): nearest and
// bilinear filtering with repeat or clamp-to-edge wrapping, and the MODULATE, REPLACE and DECAL
// functions that combine the fragment's primary colour with the texel. Procedural checker and
// image-loaded textures for scenes and tests.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "lightlab/image/image.h"
#include "lightlab/scene/scene.h"

namespace lightlab::raster {

/// The filtered texel at texture coordinates (s, t), as floats in [0, 1]. Non-finite
/// coordinates sample texel (0, 0).
glm::vec4 sampleTexture(const Texture& texture, glm::vec2 st);

/// The texture function for an RGBA texture: cf the fragment's primary colour, ct the texel.
glm::vec4 applyTexEnv(TexEnvMode mode, const glm::vec4& cf, const glm::vec4& ct);

/// A checkerboard of `squares` × `squares` cells over `size` × `size` texels, starting with `a`
/// at (0, 0). Throws std::invalid_argument unless 1 ≤ squares ≤ size ≤ 4096.
Texture checkerTexture(int size, int squares, glm::u8vec4 a, glm::u8vec4 b);

/// An image (top row first) as a texture (bottom row first, as glTexImage2D takes it).
Texture textureFromImage(const Image& image);

}  // namespace lightlab::raster
