// Textures as the fixed-function pipeline holds them: an RGBA8 image bottom row first (as
// glTexImage2D takes it), its filter and wrap modes, and the texture environment that combines
// it with the fragment colour. In: sizes, colours or an Image. Out: Texture values.
#pragma once

#include <vector>

#include <glm/gtc/type_precision.hpp>

#include "lightlab/image/image.h"

namespace lightlab {

enum class TextureFilter { Nearest, Linear };
enum class TextureWrap { Repeat, ClampToEdge };
/// glTexEnv(GL_TEXTURE_ENV_MODE) for an RGBA texture (GL 2.1 table 3.22).
enum class TexEnvMode { Modulate, Replace, Decal };

/// A 2D RGBA8 texture as glTexImage2D stores it: texels[j·width + i] is at s = (i+½)/width,
/// t = (j+½)/height — row 0 is t = 0, the bottom of an image. No mipmaps: one filter serves
/// minification and magnification.
struct Texture {
  int width = 0;
  int height = 0;
  std::vector<glm::u8vec4> texels;
  TextureFilter filter = TextureFilter::Linear;
  TextureWrap wrapS = TextureWrap::Repeat;
  TextureWrap wrapT = TextureWrap::Repeat;
};

/// A checkerboard of `squares` × `squares` cells over `size` × `size` texels, starting with `a`
/// at (0, 0). Throws std::invalid_argument unless 1 ≤ squares ≤ size ≤ 16384.
Texture checkerTexture(int size, int squares, glm::u8vec4 a, glm::u8vec4 b);

/// An image (top row first) as a texture (bottom row first, as glTexImage2D takes it).
Texture textureFromImage(const Image& image);

}  // namespace lightlab
