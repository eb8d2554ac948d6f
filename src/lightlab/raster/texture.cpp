#include "lightlab/raster/texture.h"

#include <algorithm>
#include <cmath>

namespace lightlab::raster {
namespace {

int wrapIndex(int i, int size, TextureWrap wrap) {
  if (wrap == TextureWrap::ClampToEdge) return std::clamp(i, 0, size - 1);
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

glm::vec4 texel(const Texture& t, int i, int j) {
  const glm::u8vec4 c = t.texels[std::size_t(j) * std::size_t(t.width) + std::size_t(i)];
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

}  // namespace

glm::vec4 sampleTexture(const Texture& t, glm::vec2 st) {
  const float u = scaled(st.x, t.width, t.wrapS), v = scaled(st.y, t.height, t.wrapT);
  if (t.filter == TextureFilter::Nearest) {
    return texel(t, wrapIndex(int(floorOf(u)), t.width, t.wrapS),
                 wrapIndex(int(floorOf(v)), t.height, t.wrapT));
  }
  // GL 2.1 eq. 3.25: i0 = floor(u − ½), α = frac(u − ½); likewise j0, β. The blend runs in
  // 8-bit fixed point with α, β rounded to 1/256, as llvmpipe's sampler for RGBA8 textures does
  // (the exact formula differs from it by at most 1/255, on ~20% of pixels).
  const float uu = u - 0.5f, vv = v - 0.5f;
  const float fu = floorOf(uu), fv = floorOf(vv);
  const int wu = int(std::lrint((uu - fu) * 256.0f)), wv = int(std::lrint((vv - fv) * 256.0f));
  const int i0 = wrapIndex(int(fu), t.width, t.wrapS),
            i1 = wrapIndex(int(fu) + 1, t.width, t.wrapS);
  const int j0 = wrapIndex(int(fv), t.height, t.wrapT),
            j1 = wrapIndex(int(fv) + 1, t.height, t.wrapT);
  auto at = [&](int i, int j) {
    return glm::ivec4(t.texels[std::size_t(j) * std::size_t(t.width) + std::size_t(i)]);
  };
  auto lerp8 = [](const glm::ivec4& x, const glm::ivec4& y, int w) {
    return (x * (256 - w) + y * w + 128) >> 8;
  };
  const glm::ivec4 c =
      lerp8(lerp8(at(i0, j0), at(i1, j0), wu), lerp8(at(i0, j1), at(i1, j1), wu), wv);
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
  }
  return cf;
}

// (flatten: both calls inlined into the loop, so that no vec4 goes through memory between them.)
[[gnu::flatten]] void textureInPlace(const Texture& texture, TexEnvMode mode, const glm::vec2* st,
                                     glm::vec4* colour, const std::uint32_t* index, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    glm::vec4& c = colour[index[k]];
    c = applyTexEnv(mode, c, sampleTexture(texture, st[index[k]]));
  }
}

}  // namespace lightlab::raster
