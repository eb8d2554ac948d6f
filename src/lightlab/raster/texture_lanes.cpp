// textureLanes (texture.h): a batch of fragments textured in SIMD lanes, as texture.cpp's
// sampleTexture (the 8-bit fixed-point path, GL_NEAREST or GL_LINEAR, level 0) and applyTexEnv
// (MODULATE, REPLACE, DECAL) compute it one fragment at a time: the same float operations in the
// same order (no fused multiply-add: the module builds with -ffp-contract=off), the texel
// indices and the bilinear blend in the same integers.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/texture_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "lightlab/raster/texture.h"

#ifndef LIGHTLAB_RASTER_TEXTURE_LANES_ONCE
#define LIGHTLAB_RASTER_TEXTURE_LANES_ONCE
namespace lightlab::raster::detail {
// What the kernel needs of the texture and the texture function, decided once a batch.
struct LaneTexture {
  const std::int32_t* texels;  // level 0's RGBA8 texels as words (byte 0 = R)
  int width, height;
  bool repeatS, repeatT;  // else ClampToEdge (the fixed-point path knows no other)
  bool linear;
  TexEnvMode mode;  // Modulate, Replace or Decal
  TextureFormat format;
};
}  // namespace lightlab::raster::detail
#endif

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;

// texture.cpp's scaled(): non-finite → 0, repeat reduced by its floor, clamped to [−1, 2], then
// times the size. (Its floorOf is floor for every finite float; the sign of a zero it returns
// changes no index or weight below.)
HWY_INLINE VF scaledLanes(VF c, VF size, bool repeat) {
  const DF df;
  c = hn::IfThenElse(hn::IsFinite(c), c, hn::Zero(df));
  if (repeat) c = hn::Sub(c, hn::Floor(c));
  return hn::Mul(hn::Min(hn::Max(c, hn::Set(df, -1.0f)), hn::Set(df, 2.0f)), size);
}

// wrapIndex() for the indices the callers produce: under repeat the scaled coordinate is in
// [0, size], so an index (its floor, or floor(u − ½) and the next) is in [−1, size] and one
// correction each way is i mod size.
HWY_INLINE VI wrapLanes(VI i, VI size, bool repeat) {
  const DI di;
  if (!repeat) return hn::Min(hn::Max(i, hn::Zero(di)), hn::Sub(size, hn::Set(di, 1)));
  i = hn::IfThenElse(hn::Lt(i, hn::Zero(di)), hn::Add(i, size), i);
  return hn::IfThenElse(hn::Lt(i, size), i, hn::Sub(i, size));
}

HWY_INLINE VI channel(VI word, int k) {
  const DI di;
  const VI mask = hn::Set(di, 0xff);
  switch (k) {
    case 0:
      return hn::And(word, mask);
    case 1:
      return hn::And(hn::ShiftRight<8>(word), mask);
    case 2:
      return hn::And(hn::ShiftRight<16>(word), mask);
    default:
      return hn::And(hn::ShiftRight<24>(word), mask);
  }
}

// sampleFixed's lerp8: (x·(256 − w) + y·w + 128) >> 8.
HWY_INLINE VI lerp8(VI x, VI y, VI w) {
  const DI di;
  return hn::ShiftRight<8>(
      hn::Add(hn::Add(hn::Mul(x, hn::Sub(hn::Set(di, 256), w)), hn::Mul(y, w)), hn::Set(di, 128)));
}

// One vector of fragments: the texel's four channels as sampleTexture returns them (k / 255).
HWY_INLINE void sampleLanes(const LaneTexture& t, VF s, VF r, VF ct[4]) {
  const DF df;
  const DI di;
  const VI w = hn::Set(di, t.width), h = hn::Set(di, t.height);
  const VF u = scaledLanes(s, hn::ConvertTo(df, w), t.repeatS);
  const VF v = scaledLanes(r, hn::ConvertTo(df, h), t.repeatT);
  const VF k255 = hn::Set(df, 255.0f);
  if (!t.linear) {
    const VI i = wrapLanes(hn::ConvertTo(di, hn::Floor(u)), w, t.repeatS);
    const VI j = wrapLanes(hn::ConvertTo(di, hn::Floor(v)), h, t.repeatT);
    const VI word = hn::GatherIndex(di, t.texels, hn::Add(hn::Mul(j, w), i));
    for (int k = 0; k < 4; ++k) ct[k] = hn::Div(hn::ConvertTo(df, channel(word, k)), k255);
    return;
  }
  // GL 2.1 eq. 3.25 in sampleFixed's fixed point: α, β rounded to 1/256 (lrint: to nearest,
  // ties to even, as NearestInt).
  const VF half = hn::Set(df, 0.5f), k256 = hn::Set(df, 256.0f);
  const VF uu = hn::Sub(u, half), vv = hn::Sub(v, half);
  const VF fu = hn::Floor(uu), fv = hn::Floor(vv);
  const VI wu = hn::NearestInt(hn::Mul(hn::Sub(uu, fu), k256));
  const VI wv = hn::NearestInt(hn::Mul(hn::Sub(vv, fv), k256));
  const VI iu = hn::ConvertTo(di, fu), iv = hn::ConvertTo(di, fv), one = hn::Set(di, 1);
  const VI i0 = wrapLanes(iu, w, t.repeatS), i1 = wrapLanes(hn::Add(iu, one), w, t.repeatS);
  const VI r0 = hn::Mul(wrapLanes(iv, h, t.repeatT), w);
  const VI r1 = hn::Mul(wrapLanes(hn::Add(iv, one), h, t.repeatT), w);
  const VI a = hn::GatherIndex(di, t.texels, hn::Add(r0, i0));
  const VI b = hn::GatherIndex(di, t.texels, hn::Add(r0, i1));
  const VI c = hn::GatherIndex(di, t.texels, hn::Add(r1, i0));
  const VI d = hn::GatherIndex(di, t.texels, hn::Add(r1, i1));
  for (int k = 0; k < 4; ++k) {
    const VI bottom = lerp8(channel(a, k), channel(b, k), wu);
    const VI top = lerp8(channel(c, k), channel(d, k), wu);
    ct[k] = hn::Div(hn::ConvertTo(df, lerp8(bottom, top, wv)), k255);
  }
}

// applyTexEnv(mode, format, cf, ct, ·) for MODULATE, REPLACE and DECAL, in place on cf.
HWY_INLINE void environmentLanes(const LaneTexture& t, VF cf[4], const VF ct[4]) {
  const DF df;
  const TextureFormat f = t.format;
  const bool hasColor = f != TextureFormat::Alpha;
  const bool hasAlpha = f == TextureFormat::Alpha || f == TextureFormat::LuminanceAlpha ||
                        f == TextureFormat::Intensity || f == TextureFormat::Rgba;
  switch (t.mode) {
    case TexEnvMode::Replace:
      if (hasColor) {
        for (int k = 0; k < 3; ++k) cf[k] = ct[k];
      }
      if (hasAlpha) cf[3] = ct[3];
      break;
    case TexEnvMode::Modulate:
      if (hasColor) {
        for (int k = 0; k < 3; ++k) cf[k] = hn::Mul(cf[k], ct[k]);
      }
      if (hasAlpha) cf[3] = hn::Mul(cf[3], ct[3]);
      break;
    case TexEnvMode::Decal:
      if (f == TextureFormat::Rgb) {
        for (int k = 0; k < 3; ++k) cf[k] = ct[k];
      } else if (f == TextureFormat::Rgba) {
        const VF keep = hn::Sub(hn::Set(df, 1.0f), ct[3]);
        for (int k = 0; k < 3; ++k) cf[k] = hn::Add(hn::Mul(cf[k], keep), hn::Mul(ct[k], ct[3]));
      }
      break;
    default:
      break;  // (texturesInLanes admits no other)
  }
}

void TextureLanes(const LaneTexture& t, const float* s, const float* r, float* const rgba[4],
                  std::size_t n) {
  const DF df;
  const std::size_t lanes = hn::Lanes(df);
  for (std::size_t i = 0; i < n; i += lanes) {
    // The last vector's lanes past n read coordinate 0 (a texel in range) and are not stored.
    const auto m = hn::FirstN(df, n - i);
    VF ct[4], cf[4];
    sampleLanes(t, hn::MaskedLoad(m, df, s + i), hn::MaskedLoad(m, df, r + i), ct);
    for (int k = 0; k < 4; ++k) cf[k] = hn::MaskedLoad(m, df, rgba[k] + i);
    environmentLanes(t, cf, ct);
    for (int k = 0; k < 4; ++k) hn::BlendedStore(cf[k], m, df, rgba[k] + i);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::raster {
namespace detail {
HWY_EXPORT(TextureLanes);
}  // namespace detail

bool texturesInLanes(const Texture& t, TexEnvMode mode) {
  return sampledInFixedPoint(t) && !t.needsLod() &&
         (mode == TexEnvMode::Modulate || mode == TexEnvMode::Replace ||
          mode == TexEnvMode::Decal) &&
         t.width > 0 && t.height > 0 &&
         t.texels.size() == std::size_t(t.width) * std::size_t(t.height);
}

void textureLanes(const Texture& t, TexEnvMode mode, const float* s, const float* r,
                  float* const rgba[4], std::size_t n) {
  // (The texels read as 32-bit words: glm::u8vec4 is four bytes, R first, and the gathers load
  // them whole.)
  static_assert(sizeof(glm::u8vec4) == sizeof(std::int32_t));
  const detail::LaneTexture lt{reinterpret_cast<const std::int32_t*>(t.texels.data()),
                               t.width,
                               t.height,
                               t.wrapS == TextureWrap::Repeat,
                               t.wrapT == TextureWrap::Repeat,
                               t.filter == TextureFilter::Linear,
                               mode,
                               t.format};
  HWY_DYNAMIC_DISPATCH(detail::TextureLanes)(lt, s, r, rgba, n);
}
}  // namespace lightlab::raster
#endif  // HWY_ONCE
