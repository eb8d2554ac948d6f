// The fragment operations every rasterizer shares (GL 2.1 chapter 4 as far as lightlab goes):
// a fragment's colours from its vertices' (flat, smooth or lit per pixel), texturing and the
// colour sum, the depth test and the colour write with its masks, and the conversion to 8 bits.
// Inline: they are the rasterizers' innermost steps.
// Private to raster/ (not installed).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include <glm/geometric.hpp>

#include "lightlab/lighting/shade.h"
#include "lightlab/raster/frame.h"
#include "lightlab/raster/texcoords.h"
#include "lightlab/raster/texture.h"
#include "lightlab/raster/x86.h"

namespace lightlab::raster {

inline std::uint8_t toUnorm8(float c) {
  // Clamp then round to nearest, as GL 2.1 §2.14.9 converts colours to fixed point (ties to
  // even: lrint in the default rounding mode, which SSE's conversion uses inline).
  return static_cast<std::uint8_t>(x86::roundNearest(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

// The fragment stage over one framebuffer; the rasterizers derive from it.
struct Fragments {
  Framebuffer& fb;

  // Relative to the first vertex, as llvmpipe's plane equations are (a0 + dadx·x + dady·y):
  // an attribute equal at every vertex comes out exactly, with no rounding of Σ b_k·a.
  template <int N, class T, class V>
  [[gnu::always_inline]] static T interp(const V* const* v, const float* b, T V::*member) {
    const T a0 = v[0]->*member;
    T r = a0;
    for (int k = 1; k < N; ++k) r = r + (v[k]->*member - a0) * b[k];
    return r;
  }

  // interp<3> of an RGBA colour and its 8-bit conversion (toUnorm8), four channels at once: the
  // same IEEE operations per channel. (A NaN channel gives 0 as in toUnorm8.)
  [[gnu::always_inline]] static glm::u8vec4 interpBytes(const glm::vec4* const* c, const float* b) {
    const std::uint32_t word = x86::interpUnorm8Word(&c[0]->x, &c[1]->x, &c[2]->x, b[1], b[2]);
    glm::u8vec4 rgba;
    std::memcpy(&rgba, &word, sizeof rgba);
    return rgba;
  }

  // The depth test at pixel p; writes the depth when it passes (and the mask allows).
  [[gnu::always_inline]] bool depthTest(const PipelineState& s, std::size_t p, float z) {
    if (!s.depthTest) return true;
    if (!depthPasses(s.depthFunc, z, fb.depth[p])) return false;
    if (s.depthMask) fb.depth[p] = z;
    return true;
  }

  // The colour sum and the conversion to 8 bits (GL 2.1 §3.9, §2.14.9).
  [[gnu::always_inline]] static glm::u8vec4 colorBytes(const PipelineState& s,
                                                       const glm::vec4& primary,
                                                       const glm::vec3& secondary) {
    const glm::vec4 c = s.colorSum ? primary + glm::vec4(secondary, 0.0f) : primary;
    return {toUnorm8(c.r), toUnorm8(c.g), toUnorm8(c.b), toUnorm8(c.a)};
  }

  // The texture function's colour at pixel p from the primary colour cf. A mipmapped texture's
  // level of detail needs the triangle's coordinates at the pixel's quad (`field`); lines and
  // points (no field) sample as magnified. Out of line: the untextured callers' loops stay as
  // small as before (the bench's perpixel row).
  [[gnu::noinline]] glm::vec4 textured(const PipelineState& s, std::size_t p, const glm::vec4& cf,
                                       const glm::vec2& st, const TexCoordField* field) const {
    const Texture& t = *s.texture;
    glm::vec4 ct;
    if (!t.needsLod()) {
      ct = sampleTexture(t, st);
    } else if (field == nullptr) {
      ct = sampleTexture(t, st, TextureLod{}, false);
    } else {
      const auto w = std::size_t(fb.width);
      ct = sampleTextureAt(t, st, int(p % w), int(p / w), fb.height,
                           [field](int x, int y) { return field->at(x, y); });
    }
    return applyTexEnv(s.texEnv, t.format, cf, ct, s.texEnvColor);
  }

  // Texturing combines with the primary colour; the secondary colour is added after it
  // (GL 2.1 §3.9: colour sum), which keeps highlights white over a texture.
  void writeColor(const PipelineState& s, std::size_t p, glm::vec4 primary,
                  const glm::vec3& secondary, const glm::vec2& st,
                  const TexCoordField* field = nullptr) {
    if (s.texture) primary = textured(s, p, primary, st, field);
    const glm::u8vec4 rgba = colorBytes(s, primary, secondary);
    if (glm::all(s.colorMask)) {
      fb.color[p] = rgba;
    } else {
      for (int k = 0; k < 4; ++k) {
        if (s.colorMask[k]) fb.color[p][k] = rgba[k];
      }
    }
  }

  template <int N>
  void shadeFragment(const PipelineState& s, int x, int y, float z, const Vertex* const* v,
                     const float* b, const glm::vec4& flatPrimary, const glm::vec3& flatSecondary,
                     bool backFacing) {
    const std::size_t p = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
    if (!depthTest(s, p, z)) return;
    shadeColor<N>(s, p, v, b, flatPrimary, flatSecondary, backFacing);
  }

  // A fragment's colours at pixel p (which passed the depth test), then the colour write.
  template <int N>
  void shadeColor(const PipelineState& s, std::size_t p, const Vertex* const* v, const float* b,
                  const glm::vec4& flatPrimary, const glm::vec3& flatSecondary, bool backFacing,
                  const TexCoordField* field = nullptr) {
    glm::vec4 primary(0.0f);
    glm::vec3 secondary(0.0f);
    switch (s.shadeMode) {
      case ShadeMode::Flat:
        primary = flatPrimary;
        secondary = flatSecondary;
        break;
      case ShadeMode::Smooth:
        primary = backFacing ? interp<N>(v, b, &Vertex::back) : interp<N>(v, b, &Vertex::front);
        secondary = backFacing ? interp<N>(v, b, &Vertex::backSecondary)
                               : interp<N>(v, b, &Vertex::frontSecondary);
        break;
      case ShadeMode::PerPixel: {
        static const LightingState kDefaultLighting;
        const glm::vec3 n = interp<N>(v, b, &Vertex::nEye);
        const float len = glm::length(n);
        const ShadeResult r =
            shade(s.lighting ? *s.lighting : kDefaultLighting, interp<N>(v, b, &Vertex::pEye),
                  len > 0.0f ? n / len : n, interp<N>(v, b, &Vertex::color), s.variant);
        const SideColors& side = backFacing ? r.back : r.front;
        primary = side.primary;
        secondary = glm::vec3(side.secondary);
        break;
      }
    }
    writeColor(s, p, primary, secondary, s.texture ? interp<N>(v, b, &Vertex::st) : glm::vec2(0.0f),
               field);
  }
};

}  // namespace lightlab::raster
