// Texture sampling and texture environment of OpenGL 1.x (GL 2.1 §3.8.8–§3.8.13): nearest and
// bilinear filtering with repeat, clamp-to-edge or clamp (with the border colour) wrapping,
// mipmaps with the level of detail llvmpipe computes (per 2×2 quad of fragments), and the
// MODULATE, REPLACE, DECAL, BLEND and ADD functions that combine the fragment's primary colour
// with the texel. (Textures themselves are fixed-function data: fixed/texture.h.)
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "lightlab/fixed/texture.h"

namespace lightlab::raster {

/// The filtered texel at texture coordinates (s, t) of level 0 under the magnification filter,
/// as floats in [0, 1]. Non-finite coordinates sample texel (0, 0).
glm::vec4 sampleTexture(const Texture& texture, glm::vec2 st);

/// The level of detail of one 2×2 quad of fragments (llvmpipe's lp_build_lod_selector): the
/// levels to sample, the weight between them and whether the quad is minified.
struct TextureLod {
  int level0 = 0;
  int level1 = 0;
  float fraction = 0.0f;  ///< weight of level1 (GL_*_MIPMAP_LINEAR), in [0, 1)
  bool minified = false;
};

/// The level of detail from a quad's texture coordinate differences: ddx = st(x+1, y) −
/// st(x, y), ddy = st(x, y+1) − st(x, y) (window pixels). Non-finite differences give level 0.
TextureLod textureLod(const Texture& texture, glm::vec2 ddx, glm::vec2 ddy);

/// The texel at (s, t) under the level of detail `lod`, its image filter chosen by `minified`
/// (llvmpipe decides it for 4×2 fragments at once: the caller passes that decision).
glm::vec4 sampleTexture(const Texture& texture, glm::vec2 st, const TextureLod& lod, bool minified);

/// Whether llvmpipe samples the texture in 8-bit fixed point (lp_bld_sample_aos.c: both wraps
/// REPEAT or CLAMP_TO_EDGE, a format of at most 8 bits a component), not in floats
/// (lp_bld_sample_soa.c: GL_CLAMP, or Texture::floatPath).
inline bool sampledInFixedPoint(const Texture& t) {
  return t.wrapS != TextureWrap::Clamp && t.wrapT != TextureWrap::Clamp && !t.floatPath;
}

/// The level of detail and the sample at pixel (x, y) of a framebuffer `height` rows high,
/// with stAt(x, y) the texture coordinates at pixel centre (x + ½, y + ½), defined outside the
/// primitive too. llvmpipe shades 2×2 quads aligned in its rows counted from the top (OSMesa
/// flips the image), and decides minification for the 4×2 block of its first quad.
template <class StAt>
glm::vec4 sampleTextureAt(const Texture& texture, glm::vec2 st, int x, int y, int height,
                          const StAt& stAt) {
  const int top = height - 1 - ((height - 1 - y) & ~1);  // the quad's upper row, window y
  auto quadLod = [&](int qx) {
    const glm::vec2 a = stAt(qx, top);
    return textureLod(texture, stAt(qx + 1, top) - a, stAt(qx, top - 1) - a);
  };
  const TextureLod lod = quadLod(x & ~1);
  // (Its float path, for GL_CLAMP, decides per quad.)
  const bool blockDecides = texture.minFilter && *texture.minFilter != texture.filter &&
                            sampledInFixedPoint(texture) && (x & 2) != 0;
  const bool minified = blockDecides ? quadLod(x & ~3).minified : lod.minified;
  return sampleTexture(texture, st, lod, minified);
}

/// The texture function for an RGBA texture: cf the fragment's primary colour, ct the texel.
glm::vec4 applyTexEnv(TexEnvMode mode, const glm::vec4& cf, const glm::vec4& ct);

/// applyTexEnv(mode, colour[i], sampleTexture(texture, st[i])) into colour[i] for each i of
/// index[0 … n): the two in one loop, for the renderers that texture their hits in batches of
/// one object (the ray tracer). The same values as the calls one by one.
void textureInPlace(const Texture& texture, TexEnvMode mode, const glm::vec2* st, glm::vec4* colour,
                    const std::uint32_t* index, std::size_t n);

/// Whether textureLanes can texture fragments under `texture` and texture function `mode`: the
/// 8-bit fixed-point path (sampledInFixedPoint) without a level of detail (not needsLod), and
/// MODULATE, REPLACE or DECAL.
bool texturesInLanes(const Texture& texture, TexEnvMode mode);

/// For each fragment i < n: (rgba[0][i], … rgba[3][i]) = applyTexEnv(mode, texture.format, that
/// colour, sampleTexture(texture, {s[i], t[i]}), ·), in SIMD lanes with the same bits (the
/// per-pixel fragment loops' textured batches). Only where texturesInLanes(texture, mode).
void textureLanes(const Texture& texture, TexEnvMode mode, const float* s, const float* t,
                  float* const rgba[4], std::size_t n);

/// The texture function (GL 2.1 table 3.22, GL_ADD from GL 1.3) for a texture of base format
/// `format`: cf the fragment's primary colour, ct the texel, cc GL_TEXTURE_ENV_COLOR (BLEND).
/// DECAL, undefined for formats other than RGB and RGBA, leaves cf as Mesa does; ADD's sum is
/// clamped to 1.
glm::vec4 applyTexEnv(TexEnvMode mode, TextureFormat format, const glm::vec4& cf,
                      const glm::vec4& ct, const glm::vec4& cc);

}  // namespace lightlab::raster
