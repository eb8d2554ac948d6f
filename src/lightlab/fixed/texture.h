// Textures as the fixed-function pipeline holds them: an RGBA8 image bottom row first (as
// glTexImage2D takes it), its filter and wrap modes, and the texture environment that combines
// it with the fragment colour. In: sizes, colours or an Image. Out: Texture values.
#pragma once

#include <optional>
#include <vector>

#include <glm/gtc/type_precision.hpp>

#include "lightlab/image/image.h"

namespace lightlab {

enum class TextureFilter { Nearest, Linear };
/// Clamp is OpenGL's GL_CLAMP (coordinates clamped to [0, 1], the border colour blended in at
/// the edges under linear filtering): liblightlab-gl's only; scene files, the GPU renderer and
/// the ray tracer know Repeat and ClampToEdge (kTextureWrapNames).
enum class TextureWrap { Repeat, ClampToEdge, Clamp };
/// How minification chooses among mipmap levels (GL_*_MIPMAP_NEAREST / _LINEAR; None: level 0).
enum class MipmapFilter { None, Nearest, Linear };
/// glTexEnv(GL_TEXTURE_ENV_MODE) (GL 2.1 table 3.22). Blend and Add are liblightlab-gl's only
/// (not in kTexEnvNames: scene files, the GPU renderer and the ray tracer have the first three).
enum class TexEnvMode { Modulate, Replace, Decal, Blend, Add };
/// A texture's base internal format (GL 2.1 table 3.15): which of R, G, B, A its texels hold
/// (texels store L as R = G = B, I as R = G = B = A, and 255 for what a format lacks).
enum class TextureFormat { Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba };

/// One mipmap level: width × height RGBA8 texels, row 0 at t = 0.
struct TextureLevel {
  int width = 0;
  int height = 0;
  std::vector<glm::u8vec4> texels;
};

/// A 2D RGBA8 texture as glTexImage2D stores it: texels[j·width + i] is at s = (i+½)/width,
/// t = (j+½)/height — row 0 is t = 0, the bottom of an image. Scene files give one filter for
/// minification and magnification and no mipmaps; liblightlab-gl sets the rest.
struct Texture {
  int width = 0;
  int height = 0;
  std::vector<glm::u8vec4> texels;
  TextureFilter filter = TextureFilter::Linear;  ///< magnification (and minification unless set)
  TextureWrap wrapS = TextureWrap::Repeat;
  TextureWrap wrapT = TextureWrap::Repeat;
  /// GL_TEXTURE_MIN_FILTER's image filter where it differs from `filter`.
  std::optional<TextureFilter> minFilter;
  MipmapFilter mipmap = MipmapFilter::None;
  /// Levels 1, 2, ... down to 1 × 1 (GL 2.1 §3.8.8) when mipmap is not None.
  std::vector<TextureLevel> mipmaps;
  /// GL_TEXTURE_BORDER_COLOR in [0, 1], as the texture's base format reads it (GL_CLAMP).
  glm::vec4 border{0.0f};
  TextureFormat format = TextureFormat::Rgba;  ///< the texture function reads it
  bool oneDimensional = false;  ///< a GL_TEXTURE_1D texture (height 1; t is not used)
  /// Sampled on llvmpipe's float path whatever the wraps (liblightlab-gl: an internal format
  /// wider than 8 bits a component, e.g. GL_RGBA16).
  bool floatPath = false;

  /// Whether sampling depends on the level of detail (so on the coordinates' derivatives).
  bool needsLod() const {
    return mipmap != MipmapFilter::None || (minFilter && *minFilter != filter);
  }
};

/// A checkerboard of `squares` × `squares` cells over `size` × `size` texels, starting with `a`
/// at (0, 0). Throws std::invalid_argument unless 1 ≤ squares ≤ size ≤ 16384.
Texture checkerTexture(int size, int squares, glm::u8vec4 a, glm::u8vec4 b);

/// An image (top row first) as a texture (bottom row first, as glTexImage2D takes it).
Texture textureFromImage(const Image& image);

}  // namespace lightlab
