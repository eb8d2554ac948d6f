// Colours to RGBA8 in SIMD lanes for Highway kernels, exactly as the scalar toUnorm8 converts
// them (GL 2.1 §2.14.9: clamp to [0, 1], scale by 255, round to nearest even; NaN gives 0). A
// Highway -inl header: include it after <hwy/highway.h>, outside any namespace, in each target's
// pass.
// Private to raster/ (not installed).

#if defined(LIGHTLAB_RASTER_RGBA8_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LIGHTLAB_RASTER_RGBA8_INL_H_
#undef LIGHTLAB_RASTER_RGBA8_INL_H_
#else
#define LIGHTLAB_RASTER_RGBA8_INL_H_
#endif

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// std::clamp(c, 0, 1) · 255 rounded to nearest even, as toUnorm8's lrint: adding 1.5·2^23 leaves
// that integer in the low mantissa bits (whose low byte is 0 for 1.5·2^23 itself). A NaN channel
// gives 0, as the scalar conversion's low byte: Max(NaN, 0) is 0 on x86, and where a target keeps
// the NaN, NaN's low mantissa byte is 0 too.
template <class DF>
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> unorm8(DF df, hn::Vec<DF> c) {
  const hn::RebindToUnsigned<DF> du;
  const auto clamped = hn::Min(hn::Max(c, hn::Zero(df)), hn::Set(df, 1.0f));
  return hn::And(hn::BitCast(du, clamped * hn::Set(df, 255.0f) + hn::Set(df, 12582912.0f)),
                 hn::Set(du, 0xffu));
}

/// RGBA8 words (little-endian) of four channels, each converted as unorm8.
template <class DF>
HWY_INLINE hn::Vec<hn::RebindToUnsigned<DF>> packRgba8(DF df, hn::Vec<DF> r, hn::Vec<DF> g,
                                                       hn::Vec<DF> b, hn::Vec<DF> a) {
#if (HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3)
  using VF = hn::Vec<DF>;
  using DU = hn::RebindToUnsigned<DF>;
  // The same bytes in 16 operations instead of 26: min(1, c) · 255 converted to int32 (nearest
  // even, as lrint), then saturating packs to 8 bits and one byte shuffle per 128-bit block from
  // r0-3 g0-3 b0-3 a0-3 to r0 g0 b0 a0 r1 …. The packs clamp below 0; a NaN or huge negative
  // channel converts to INT32_MIN, which packs to 0 as the scalar path gives. min(1, c) keeps a
  // NaN (x86 returns the second operand when either is NaN).
  const VF one = hn::Set(df, 1.0f), k255 = hn::Set(df, 255.0f);
#if HWY_TARGET == HWY_AVX2
  // The raw conversion: Highway's NearestInt turns positive overflow and NaN into INT32_MAX.
  auto toInt = [&](const VF& c) { return _mm256_cvtps_epi32((hn::Min(one, c) * k255).raw); };
  const __m256i rg = _mm256_packus_epi32(toInt(r), toInt(g));
  const __m256i ba = _mm256_packus_epi32(toInt(b), toInt(a));
  const __m256i planar = _mm256_packus_epi16(rg, ba);
  const __m256i order = _mm256_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 0, 4,
                                         8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
  return hn::Vec<DU>{_mm256_shuffle_epi8(planar, order)};
#else
  auto toInt = [&](const VF& c) { return _mm512_cvtps_epi32((hn::Min(one, c) * k255).raw); };
  const __m512i rg = _mm512_packus_epi32(toInt(r), toInt(g));
  const __m512i ba = _mm512_packus_epi32(toInt(b), toInt(a));
  const __m512i planar = _mm512_packus_epi16(rg, ba);
  const __m512i order =
      _mm512_broadcast_i32x4(_mm_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15));
  return hn::Vec<DU>{_mm512_shuffle_epi8(planar, order)};
#endif
#else
  return hn::Or(hn::Or(unorm8(df, r), hn::ShiftLeft<8>(unorm8(df, g))),
                hn::Or(hn::ShiftLeft<16>(unorm8(df, b)), hn::ShiftLeft<24>(unorm8(df, a))));
#endif
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#endif  // LIGHTLAB_RASTER_RGBA8_INL_H_
