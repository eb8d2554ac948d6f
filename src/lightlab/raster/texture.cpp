#include "lightlab/raster/texture.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/common.hpp>

namespace lightlab::raster {
namespace {

int wrapIndex(int i, int size, TextureWrap wrap) {
  if (wrap != TextureWrap::Repeat) return std::clamp(i, 0, size - 1);
  const int m = i % size;
  return m < 0 ? m + size : m;
}

// std::floor of a finite float without the library call (x86-64's baseline has no rounding
// instruction): the same value for every finite c, −0 included (a float of magnitude ≥ 2²³ is an
// integer already).
float floorOf(float c) {
  if (!(std::abs(c) < 8388608.0f)) return c;
  const float t = float(int(c));
  const float f = t > c ? t - 1.0f : t;
  return f == 0.0f ? c * 0.0f : f;  // floor(−0) = −0, floor(−0.3) = −1, floor(0.3) = +0
}

// k / 255 for each byte k (the same quotients, looked up).
struct ByteFractions {
  float of[256];
  ByteFractions() {
    for (int k = 0; k < 256; ++k) of[k] = float(k) / 255.0f;
  }
};
const ByteFractions kByteFractions;

// One level's texels, whichever the level.
struct Image {
  int width, height;
  const glm::u8vec4* texels;
  [[gnu::always_inline]] glm::u8vec4 at(int i, int j) const {
    return texels[std::size_t(j) * std::size_t(width) + std::size_t(i)];
  }
};

[[gnu::always_inline]] inline Image levelOf(const Texture& t, int level) {
  if (level <= 0 || t.mipmaps.empty()) return {t.width, t.height, t.texels.data()};
  const TextureLevel& l = t.mipmaps[std::size_t(std::min<int>(level, int(t.mipmaps.size())) - 1)];
  return {l.width, l.height, l.texels.data()};
}

glm::vec4 toFloat(glm::u8vec4 c) {
  const float* f = kByteFractions.of;
  return {f[c.r], f[c.g], f[c.b], f[c.a]};
}

// A coordinate scaled to texels, kept in a range where the float → int conversion is defined
// (repeat is periodic, so reducing it first changes nothing).
float scaled(float c, int size, TextureWrap wrap) {
  if (!std::isfinite(c)) return 0.0f;
  if (wrap == TextureWrap::Repeat) c -= floorOf(c);
  return std::clamp(c, -1.0f, 2.0f) * float(size);
}

[[gnu::always_inline]] inline glm::ivec4 sampleFixed(const Image& m, const Texture& t,
                                                     TextureFilter filter, glm::vec2 st) {
  const float u = scaled(st.x, m.width, t.wrapS), v = scaled(st.y, m.height, t.wrapT);
  if (filter == TextureFilter::Nearest) {
    return glm::ivec4(m.at(wrapIndex(int(floorOf(u)), m.width, t.wrapS),
                           wrapIndex(int(floorOf(v)), m.height, t.wrapT)));
  }
  // GL 2.1 eq. 3.25: i0 = floor(u − ½), α = frac(u − ½); likewise j0, β. The blend runs in
  // 8-bit fixed point with α, β rounded to 1/256, as llvmpipe's sampler for RGBA8 textures does
  // (the exact formula differs from it by at most 1/255, on ~20% of pixels).
  const float uu = u - 0.5f, vv = v - 0.5f;
  const float fu = floorOf(uu), fv = floorOf(vv);
  const int wu = int(std::lrint((uu - fu) * 256.0f)), wv = int(std::lrint((vv - fv) * 256.0f));
  const int i0 = wrapIndex(int(fu), m.width, t.wrapS),
            i1 = wrapIndex(int(fu) + 1, m.width, t.wrapS);
  const int j0 = wrapIndex(int(fv), m.height, t.wrapT),
            j1 = wrapIndex(int(fv) + 1, m.height, t.wrapT);
  auto at = [&](int i, int j) { return glm::ivec4(m.at(i, j)); };
  auto lerp8 = [](const glm::ivec4& x, const glm::ivec4& y, int w) {
    return (x * (256 - w) + y * w + 128) >> 8;
  };
  return lerp8(lerp8(at(i0, j0), at(i1, j0), wu), lerp8(at(i0, j1), at(i1, j1), wu), wv);
}

// A linear filter's two texels along one axis and the weight of the second, as llvmpipe's float
// path wraps them (lp_build_sample_wrap_linear): GL_CLAMP clamps u to [0, size] first, and its
// texels outside [0, size − 1] are the border's (index −1 here).
struct LinearTaps {
  int i0, i1;
  float weight;
};

LinearTaps linearTaps(float c, int size, TextureWrap wrap) {
  if (!std::isfinite(c)) c = 0.0f;
  const float n = float(size);
  float u = 0.0f;
  switch (wrap) {
    case TextureWrap::Repeat:
      u = (c - floorOf(c)) * n - 0.5f;
      break;
    case TextureWrap::ClampToEdge:
      u = std::max(std::min(c * n, n) - 0.5f, 0.0f);
      break;
    case TextureWrap::Clamp:
      u = std::clamp(c * n, 0.0f, n) - 0.5f;
      break;
  }
  const float f = floorOf(u);
  int i0 = int(f), i1 = i0 + 1;
  if (wrap == TextureWrap::Repeat) {
    i0 = wrapIndex(i0, size, wrap);
    i1 = wrapIndex(i1, size, wrap);
  } else if (wrap == TextureWrap::ClampToEdge) {
    i1 = std::min(i1, size - 1);
  } else {
    if (i0 < 0 || i0 >= size) i0 = -1;
    if (i1 < 0 || i1 >= size) i1 = -1;
  }
  return {i0, i1, u - f};
}

glm::vec4 sampleFloat(const Image& m, const Texture& t, TextureFilter filter, glm::vec2 st) {
  if (filter == TextureFilter::Nearest) {
    // GL_CLAMP samples as GL_CLAMP_TO_EDGE under GL_NEAREST (no border texel is ever chosen).
    auto index = [](float c, int size, TextureWrap wrap) {
      if (!std::isfinite(c)) return 0;
      if (wrap == TextureWrap::Repeat) {
        return wrapIndex(int(floorOf((c - floorOf(c)) * float(size))), size, wrap);
      }
      return std::clamp(int(std::clamp(c * float(size), -1.0f, float(size) + 1.0f)), 0, size - 1);
    };
    return toFloat(m.at(index(st.x, m.width, t.wrapS), index(st.y, m.height, t.wrapT)));
  }
  const LinearTaps s = linearTaps(st.x, m.width, t.wrapS);
  const LinearTaps r = linearTaps(st.y, m.height, t.wrapT);
  auto at = [&](int i, int j) { return i < 0 || j < 0 ? t.border : toFloat(m.at(i, j)); };
  auto lerp = [](const glm::vec4& a, const glm::vec4& b, float w) { return a + w * (b - a); };
  return lerp(lerp(at(s.i0, r.i0), at(s.i1, r.i0), s.weight),
              lerp(at(s.i0, r.i1), at(s.i1, r.i1), s.weight), r.weight);
}

// ⌊log2 x⌋ for a positive finite float, from its exponent bits (llvmpipe's
// lp_build_extract_exponent); a denormal or zero counts as 2^−127.
int exponentOf(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return int((bits >> 23) & 0xffu) - 127;
}

// llvmpipe's lp_build_fast_log2: exponent plus mantissa − 1, exact at powers of two.
float fastLog2(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int e = int((bits >> 23) & 0xffu) - 127;
  const std::uint32_t mbits = (bits & 0x007fffffu) | 0x3f800000u;
  float m;
  std::memcpy(&m, &mbits, sizeof m);
  return float(e) + (m - 1.0f);
}

}  // namespace

glm::vec4 sampleTexture(const Texture& t, glm::vec2 st) {
  const Image m = levelOf(t, 0);
  if (!sampledInFixedPoint(t)) return sampleFloat(m, t, t.filter, st);
  return glm::vec4(sampleFixed(m, t, t.filter, st)) / 255.0f;
}

TextureLod textureLod(const Texture& t, glm::vec2 ddx, glm::vec2 ddy) {
  // lp_build_rho without its approximation (GALLIVM_PERF's rho_approx is off by default): the
  // squared scale factor ρ² = max((w·∂s/∂x)² + (h·∂t/∂x)², (w·∂s/∂y)² + (h·∂t/∂y)²) of level 0.
  // A 1D texture takes the approximate form, ρ = w·max(|∂s/∂x|, |∂s/∂y|), squared here.
  const float w = float(t.width), h = float(t.height);
  float rho2;
  if (t.oneDimensional) {
    const float r = std::max(std::abs(ddx.x), std::abs(ddy.x)) * w;
    rho2 = r * r;
  } else {
    const float sx = ddx.x * w, tx = ddx.y * h, sy = ddy.x * w, ty = ddy.y * h;
    rho2 = std::max(sx * sx + tx * tx, sy * sy + ty * ty);
  }
  TextureLod lod;
  if (!std::isfinite(rho2)) return lod;
  const int last = int(t.mipmaps.size());
  // GL 3.1's switch-over point c = 0, which llvmpipe keeps: λ > 0 is minified.
  lod.minified = rho2 > 1.0f;
  switch (t.mipmap) {
    case MipmapFilter::None:
      break;
    case MipmapFilter::Nearest: {
      // round(log2 ρ) = ⌊(⌊log2 ρ²⌋ + 1) / 2⌋ (lp_build_ilog2_sqrt), exact in the exponent.
      const int ipart = (exponentOf(rho2) + 1) >> 1;
      lod.level0 = lod.level1 = std::clamp(ipart, 0, last);
      break;
    }
    case MipmapFilter::Linear: {
      // λ = ½·log2(ρ²) with the piecewise-linear log2; levels ⌊λ⌋ and ⌊λ⌋ + 1, clamped with a
      // zero weight at either end (lp_build_linear_mip_levels).
      const float lambda = 0.5f * fastLog2(rho2);
      const float f = floorOf(lambda);
      const int ipart = int(std::max(f, -1000.0f));
      if (ipart < 0) {
        lod.level0 = lod.level1 = 0;
      } else if (ipart >= last) {
        lod.level0 = lod.level1 = last;
      } else {
        lod.level0 = ipart;
        lod.level1 = ipart + 1;
        lod.fraction = lambda - f;
      }
      break;
    }
  }
  return lod;
}

glm::vec4 sampleTexture(const Texture& t, glm::vec2 st, const TextureLod& lod, bool minified) {
  // Magnification samples level lod.level0 (0 unless another quad of the block is minified)
  // with the magnification filter and no mipmap blend (lp_build_sample_aos).
  // (With equal image filters llvmpipe takes the minification path everywhere.)
  const TextureFilter minFilter = t.minFilter.value_or(t.filter);
  const bool useMin = minified || minFilter == t.filter;
  const TextureFilter filter = useMin ? minFilter : t.filter;
  const Image m0 = levelOf(t, lod.level0);
  const bool blend = useMin && t.mipmap == MipmapFilter::Linear && lod.level1 != lod.level0;
  if (!sampledInFixedPoint(t)) {
    const glm::vec4 c0 = sampleFloat(m0, t, filter, st);
    if (!blend || lod.fraction <= 0.0f) return c0;
    const glm::vec4 c1 = sampleFloat(levelOf(t, lod.level1), t, filter, st);
    return c0 + lod.fraction * (c1 - c0);
  }
  glm::ivec4 c = sampleFixed(m0, t, filter, st);
  // The levels' blend in 8 bits, its weight truncated to 1/256.
  const int w = blend ? int(lod.fraction * 256.0f) : 0;
  if (w > 0) {
    const glm::ivec4 c1 = sampleFixed(levelOf(t, lod.level1), t, filter, st);
    c = (c * (256 - w) + c1 * w + 128) >> 8;
  }
  return glm::vec4(c) / 255.0f;
}

glm::vec4 applyTexEnv(TexEnvMode mode, const glm::vec4& cf, const glm::vec4& ct) {
  switch (mode) {
    case TexEnvMode::Modulate:
      return cf * ct;
    case TexEnvMode::Replace:
      return ct;
    case TexEnvMode::Decal:
      return {glm::vec3(cf) * (1.0f - ct.a) + glm::vec3(ct) * ct.a, cf.a};
    case TexEnvMode::Blend:
    case TexEnvMode::Add:
      return applyTexEnv(mode, TextureFormat::Rgba, cf, ct, glm::vec4(0.0f));
  }
  return cf;
}

namespace {

// sampleFixed's nearest texel (the 8-bit path's GL_NEAREST), forced inline into the loop below.
[[gnu::always_inline]] inline glm::u8vec4 nearestTexel(const Image& m, TextureWrap wrapS,
                                                       TextureWrap wrapT, glm::vec2 st) {
  const float u = scaled(st.x, m.width, wrapS), v = scaled(st.y, m.height, wrapT);
  return m.at(wrapIndex(int(floorOf(u)), m.width, wrapS),
              wrapIndex(int(floorOf(v)), m.height, wrapT));
}

// textureInPlace for a texture sampled in 8-bit fixed point under GL_NEAREST (the ray tracer's
// common case: a checker floor), its tests on the texture's state and the texture function made
// once, not per hit: the texel as sampleTexture converts it (k / 255, looked up), then
// applyTexEnv's MODULATE (cf·ct) or REPLACE (ct).
template <TexEnvMode kMode, TextureWrap kWrapS, TextureWrap kWrapT>
void nearestInPlace(const Image& m, const glm::vec2* st, glm::vec4* colour,
                    const std::uint32_t* index, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    glm::vec4& c = colour[index[k]];
    const glm::vec4 ct = toFloat(nearestTexel(m, kWrapS, kWrapT, st[index[k]]));
    c = kMode == TexEnvMode::Modulate ? c * ct : ct;
  }
}

template <TexEnvMode kMode>
void nearestInPlace(const Texture& t, const glm::vec2* st, glm::vec4* colour,
                    const std::uint32_t* index, std::size_t n) {
  const Image m = levelOf(t, 0);
  const bool repeatS = t.wrapS == TextureWrap::Repeat, repeatT = t.wrapT == TextureWrap::Repeat;
  constexpr TextureWrap kR = TextureWrap::Repeat, kE = TextureWrap::ClampToEdge;
  if (repeatS && repeatT) return nearestInPlace<kMode, kR, kR>(m, st, colour, index, n);
  if (repeatS) return nearestInPlace<kMode, kR, kE>(m, st, colour, index, n);
  if (repeatT) return nearestInPlace<kMode, kE, kR>(m, st, colour, index, n);
  nearestInPlace<kMode, kE, kE>(m, st, colour, index, n);
}

}  // namespace

// (flatten: both calls inlined into the loop, so that no vec4 goes through memory between them.)
[[gnu::flatten]] void textureInPlace(const Texture& texture, TexEnvMode mode, const glm::vec2* st,
                                     glm::vec4* colour, const std::uint32_t* index, std::size_t n) {
  // (sampledInFixedPoint: both wraps Repeat or ClampToEdge.)
  if (sampledInFixedPoint(texture) && texture.filter == TextureFilter::Nearest) {
    if (mode == TexEnvMode::Modulate) {
      return nearestInPlace<TexEnvMode::Modulate>(texture, st, colour, index, n);
    }
    if (mode == TexEnvMode::Replace) {
      return nearestInPlace<TexEnvMode::Replace>(texture, st, colour, index, n);
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    glm::vec4& c = colour[index[k]];
    c = applyTexEnv(mode, c, sampleTexture(texture, st[index[k]]));
  }
}

glm::vec4 applyTexEnv(TexEnvMode mode, TextureFormat format, const glm::vec4& cf,
                      const glm::vec4& ct, const glm::vec4& cc) {
  // Which of the texel's colour and alpha the format has (L and I read as colour here).
  const bool hasColor = format != TextureFormat::Alpha;
  const bool hasAlpha = format == TextureFormat::Alpha || format == TextureFormat::LuminanceAlpha ||
                        format == TextureFormat::Intensity || format == TextureFormat::Rgba;
  const glm::vec3 f(cf), t(ct), c(cc);
  glm::vec3 rgb = f;
  float a = cf.a;
  switch (mode) {
    case TexEnvMode::Replace:
      if (hasColor) rgb = t;
      if (hasAlpha) a = ct.a;
      break;
    case TexEnvMode::Modulate:
      if (hasColor) rgb = f * t;
      if (hasAlpha) a = cf.a * ct.a;
      break;
    case TexEnvMode::Decal:
      if (format == TextureFormat::Rgb) rgb = t;
      if (format == TextureFormat::Rgba) rgb = f * (1.0f - ct.a) + t * ct.a;
      break;
    case TexEnvMode::Blend:
      if (hasColor) rgb = f * (1.0f - t) + c * t;
      if (format == TextureFormat::Intensity) {
        a = cf.a * (1.0f - ct.a) + cc.a * ct.a;
      } else if (hasAlpha) {
        a = cf.a * ct.a;
      }
      break;
    case TexEnvMode::Add:
      if (hasColor) rgb = f + t;
      if (format == TextureFormat::Intensity) {
        a = cf.a + ct.a;
      } else if (hasAlpha) {
        a = cf.a * ct.a;
      }
      break;
  }
  if (mode == TexEnvMode::Add) return glm::min(glm::vec4(rgb, a), 1.0f);
  return {rgb, a};
}

}  // namespace lightlab::raster
