// The fragment operations every rasterizer shares (GL 2.1 chapter 4): a fragment's colours from
// its vertices' (flat, smooth or lit per pixel), texturing and the colour sum, the conversion to
// 8 bits, then in the spec's order the alpha test, the stencil test, the depth test with the
// stencil operations, blending or the logical operation, and the write under the colour masks.
// Without the alpha and stencil tests the depth test comes first (depthTest, before any colour is
// computed: the same result); with either, depthTest defers to writeColor, which runs them all.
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
#include "lightlab/raster/fog.h"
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

  // Whether the state writes a fragment's bytes as they are: no fragment operation, no channel
  // masked (the rasterizers' fast paths store them directly).
  static bool plainWrite(const PipelineState& s) { return s.ops.none() && glm::all(s.colorMask); }

  // The depth test at pixel p; writes the depth when it passes (and the mask allows). Under the
  // alpha or stencil test it passes: writeColor tests the depth after them.
  [[gnu::always_inline]] bool depthTest(const PipelineState& s, std::size_t p, float z) {
    if (!s.depthTest || s.ops.beforeDepth()) return true;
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
  // (GL 2.1 §3.9: colour sum), which keeps highlights white over a texture. z: the fragment's
  // window depth (read only under the alpha or stencil test, when depthTest deferred). Fog
  // (fog.h), with the fragment's factor `fog`, follows the colour sum. field: the texture
  // coordinates around the fragment, for a mipmapped texture's level of detail.
  void writeColor(const PipelineState& s, std::size_t p, float z, glm::vec4 primary,
                  const glm::vec3& secondary, const glm::vec2& st, float fog = 1.0f,
                  const TexCoordField* field = nullptr, float coverage = 1.0f) {
    if (s.texture) primary = textured(s, p, primary, st, field);
    // Smooth lines and points: Mesa's draw module multiplies the fragment program's alpha by
    // the coverage (fog leaves alpha alone, the secondary colour adds none).
    primary.a *= coverage;
    glm::u8vec4 rgba;
    if (s.fog) {
      const glm::vec4 c =
          fogged(*s.fog, s.colorSum ? primary + glm::vec4(secondary, 0.0f) : primary, fog);
      rgba = {toUnorm8(c.r), toUnorm8(c.g), toUnorm8(c.b), toUnorm8(c.a)};
    } else {
      rgba = colorBytes(s, primary, secondary);
    }
    if (!s.ops.none()) {
      writeWithOps(s, p, z, rgba);
      return;
    }
    writeMasked(s, p, rgba);
  }

  // writeColor under a plain state without fog (plainWrite, no fog, full coverage), inline:
  // the per-pixel write loops' common case. writeColor itself has grown too large for GCC to
  // inline it (fog, fragment operations, coverage), and a call per fragment cost the `perpixel`
  // bench row 14 % and `default` 17 % of a frame (docs/performance.md, session 38).
  [[gnu::always_inline]] void writePlain(const PipelineState& s, std::size_t p, glm::vec4 primary,
                                         const glm::vec3& secondary, const glm::vec2& st,
                                         const TexCoordField* field) {
    if (s.texture) primary = textured(s, p, primary, st, field);
    fb.color[p] = colorBytes(s, primary, secondary);
  }

  void writeMasked(const PipelineState& s, std::size_t p, const glm::u8vec4& rgba) {
    if (glm::all(s.colorMask)) {
      fb.color[p] = rgba;
    } else {
      for (int k = 0; k < 4; ++k) {
        if (s.colorMask[k]) fb.color[p][k] = rgba[k];
      }
    }
  }

  // The operations of GL 2.1 §4.1.4–§4.1.10 on the fragment of colour `rgba` and window depth z
  // at pixel p. Out of line: only states with an operation on come here.
  [[gnu::noinline]] void writeWithOps(const PipelineState& s, std::size_t p, float z,
                                      glm::u8vec4 rgba) {
    const FragmentOps& o = s.ops;
    if (o.beforeDepth()) {
      // The alpha test compares 8-bit levels, as llvmpipe does for an RGBA8 buffer.
      if (o.alphaTest && !depthPasses(o.alphaFunc, float(rgba.a), float(o.alphaRef))) return;
      const bool depthPass = !s.depthTest || depthPasses(s.depthFunc, z, fb.depth[p]);
      if (o.stencilTest && !fb.stencil.empty()) {
        std::uint8_t& stored = fb.stencil[p];
        const std::uint8_t ref = o.stencilRef;
        const auto write = [&](StencilOp op) {
          const std::uint8_t v = fragment::stencilOp(op, stored, ref);
          stored = std::uint8_t((stored & ~o.stencilWriteMask) | (v & o.stencilWriteMask));
        };
        // GL_LESS passes when (ref & mask) < (stored & mask) (GL 2.1 §4.1.5).
        if (!depthPasses(o.stencilFunc, float(ref & o.stencilValueMask),
                         float(stored & o.stencilValueMask))) {
          write(o.stencilFail);
          return;
        }
        write(depthPass ? o.depthPass : o.depthFail);
      }
      if (!depthPass) return;
      if (s.depthTest && s.depthMask) fb.depth[p] = z;
    }
    if (o.logicOpEnabled) {
      const glm::u8vec4 d = fb.color[p];
      for (int k = 0; k < 4; ++k)
        rgba[k] = std::uint8_t(fragment::logicOp(o.logicOp, rgba[k], d[k]));
    } else if (o.blend.enabled) {
      const glm::u8vec4 d = fb.color[p];
      fragment::blendLevels(o.blend, &rgba[0], &d[0], &rgba[0]);
    }
    writeMasked(s, p, rgba);
  }

  template <int N>
  void shadeFragment(const PipelineState& s, int x, int y, float z, const Vertex* const* v,
                     const float* b, const glm::vec4& flatPrimary, const glm::vec3& flatSecondary,
                     bool backFacing, float coverage = 1.0f) {
    const std::size_t p = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
    if (!depthTest(s, p, z)) return;
    shadeColor<N>(s, p, z, v, b, flatPrimary, flatSecondary, backFacing, nullptr, coverage);
  }

  // A fragment's colours at pixel p (which passed depthTest), then the colour write.
  template <int N>
  void shadeColor(const PipelineState& s, std::size_t p, float z, const Vertex* const* v,
                  const float* b, const glm::vec4& flatPrimary, const glm::vec3& flatSecondary,
                  bool backFacing, const TexCoordField* field = nullptr, float coverage = 1.0f) {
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
    writeColor(s, p, z, primary, secondary,
               s.texture ? interp<N>(v, b, &Vertex::st) : glm::vec2(0.0f),
               s.fog ? fogFactor(*s.fog, fogCoordinate<N>(v, b)) : 1.0f, field, coverage);
  }
};

}  // namespace lightlab::raster
