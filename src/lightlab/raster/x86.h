// The few SSE2 instructions the rasterizer's scalar paths use, behind named helpers: conversions
// that round as the default rounding mode does (to nearest, ties to even) without a library call,
// four colour channels to 8 bits at once, a 64-byte fill, a rectangle test and a spin-wait's
// pause. Each has a portable fallback with the same results. The SIMD kernels are Highway's
// (transform, project, stage, small, span); this header is for what stays scalar around them.
// Private to raster/ (not installed).
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>
#endif
#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

namespace lightlab::raster::x86 {

/// Whether the CPU has PREFETCHW (CPUID 0x80000001, ECX bit 8: AMD since K8, Intel since
/// Broadwell).
inline bool hasPrefetchWrite() {
#if defined(__x86_64__) || defined(__i386__)
  static const bool has = [] {
    unsigned a = 0, b = 0, c = 0, d = 0;
    return __get_cpuid(0x80000001u, &a, &b, &c, &d) != 0 && (c & (1u << 8)) != 0;
  }();
  return has;
#else
  return false;
#endif
}

/// A spin-wait's pause (PAUSE; nothing elsewhere).
inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

/// Asks for the cache line at p in the state a write needs (owned, other cores' copies
/// invalidated) without waiting: PREFETCHW, where hasPrefetchWrite() (the caller checks).
/// Never faults.
inline void prefetchWrite(const void* p) {
#if defined(__x86_64__) || defined(__i386__)
  asm volatile("prefetchw %0" ::"m"(*static_cast<const char*>(p)));
#else
  __builtin_prefetch(p, 1);
#endif
}

/// x rounded to the nearest integer, ties to even (lrint in the default rounding mode).
inline std::int32_t roundNearest(float x) {
#if defined(__SSE2__)
  return _mm_cvtss_si32(_mm_set_ss(x));
#else
  return std::int32_t(std::lrint(x));
#endif
}

/// The same for a double, to 64 bits (llrint).
inline std::int64_t roundNearest(double x) {
#if defined(__SSE2__) && defined(__x86_64__)
  return _mm_cvtsd_si64(_mm_set_sd(x));
#else
  return std::llrint(x);
#endif
}

#if defined(__SSE2__)
namespace detail {
// unorm8Word of the four lanes of c.
inline std::uint32_t packUnorm8(__m128 c) {
  const __m128 clamped = _mm_min_ps(_mm_max_ps(c, _mm_setzero_ps()), _mm_set1_ps(1.0f));
  const __m128i i = _mm_cvtps_epi32(_mm_mul_ps(clamped, _mm_set1_ps(255.0f)));
  return std::uint32_t(
      _mm_cvtsi128_si32(_mm_packus_epi16(_mm_packs_epi32(i, i), _mm_setzero_si128())));
}
// Lane k of v in every lane.
template <int k>
inline __m128 lane(__m128 v) {
  return _mm_shuffle_ps(v, v, _MM_SHUFFLE(k, k, k, k));
}
}  // namespace detail
#endif

/// The RGBA8 word (little-endian: r in the low byte) of four channels, each clamped to [0, 1],
/// scaled by 255 and rounded to nearest even (GL 2.1 §2.14.9); a NaN channel gives 0.
/// `rgba`: four floats; `add`: null, or three added to r, g, b first (the colour sum).
inline std::uint32_t unorm8Word(const float* rgba, const float* add = nullptr) {
#if defined(__SSE2__)
  __m128 c = _mm_loadu_ps(rgba);
  if (add != nullptr) c = _mm_add_ps(c, _mm_setr_ps(add[0], add[1], add[2], 0.0f));
  return detail::packUnorm8(c);
#else
  std::uint32_t word = 0;
  for (int k = 0; k < 4; ++k) {
    const float c = add != nullptr && k < 3 ? rgba[k] + add[k] : rgba[k];
    const float clamped = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;  // NaN → 0
    word |= std::uint32_t(roundNearest(clamped * 255.0f)) << (8 * k);
  }
  return word;
#endif
}

/// unorm8Word of c0 + (c1 − c0)·b1 + (c2 − c0)·b2, channel by channel in that order.
inline std::uint32_t interpUnorm8Word(const float* c0, const float* c1, const float* c2, float b1,
                                      float b2) {
#if defined(__SSE2__)
  const __m128 a0 = _mm_loadu_ps(c0);
  __m128 r = _mm_add_ps(a0, _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(c1), a0), _mm_set1_ps(b1)));
  r = _mm_add_ps(r, _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(c2), a0), _mm_set1_ps(b2)));
  return detail::packUnorm8(r);
#else
  float c[4];
  for (int k = 0; k < 4; ++k) c[k] = c0[k] + (c1[k] - c0[k]) * b1 + (c2[k] - c0[k]) * b2;
  return unorm8Word(c);
#endif
}

/// n copies of `word` from p, 64 bytes a step.
inline void fillWords(std::uint32_t* p, std::size_t n, std::uint32_t word) {
  std::size_t i = 0;
#if defined(__SSE2__)
  const __m128i v = _mm_set1_epi32(std::int32_t(word));
  for (; i + 16 <= n; i += 16) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + i), v);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + i + 4), v);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + i + 8), v);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + i + 12), v);
  }
#endif
  for (; i < n; ++i) p[i] = word;
}

/// Four RGBA colours from four planes (r[0..3], g[0..3], b[0..3], a[0..3]) into 16 floats,
/// colour by colour (a 4×4 transpose).
inline void interleave4(const float* r, const float* g, const float* b, const float* a, float* to0,
                        float* to1, float* to2, float* to3) {
#if defined(__SSE2__)
  __m128 vr = _mm_loadu_ps(r), vg = _mm_loadu_ps(g), vb = _mm_loadu_ps(b), va = _mm_loadu_ps(a);
  _MM_TRANSPOSE4_PS(vr, vg, vb, va);
  _mm_storeu_ps(to0, vr), _mm_storeu_ps(to1, vg);
  _mm_storeu_ps(to2, vb), _mm_storeu_ps(to3, va);
#else
  float* const to[4] = {to0, to1, to2, to3};
  for (int k = 0; k < 4; ++k) to[k][0] = r[k], to[k][1] = g[k], to[k][2] = b[k], to[k][3] = a[k];
#endif
}

#if defined(__SSE2__)
/// The 4×4 coverage of a triangle by the pixel centres from (px, py) (fixed point, `one` units a
/// pixel), bit 4·r + c for the centre c pixels right and r up: where every edge function plus its
/// tie-breaking bias is ≥ 0. Edge k runs from vertex (k+1)%3 to (k+2)%3 (x, y: the snapped
/// vertices, counter-clockwise); it owns the centres on it when dy < 0, or dy = 0 and dx > 0
/// (setup.h's ownsEdge). In float, and exact: the triangle has small bounds, so every value is an
/// integer below 2^23.
inline std::uint32_t coverage4x4(const std::int32_t* x, const std::int32_t* y, std::int32_t px,
                                 std::int32_t py, float one) {
  const __m128i vx = _mm_setr_epi32(x[0], x[1], x[2], x[0]);
  const __m128i vy = _mm_setr_epi32(y[0], y[1], y[2], y[0]);
  const __m128i xj = _mm_shuffle_epi32(vx, _MM_SHUFFLE(0, 0, 2, 1));
  const __m128i xl = _mm_shuffle_epi32(vx, _MM_SHUFFLE(0, 1, 0, 2));
  const __m128i yj = _mm_shuffle_epi32(vy, _MM_SHUFFLE(0, 0, 2, 1));
  const __m128i yl = _mm_shuffle_epi32(vy, _MM_SHUFFLE(0, 1, 0, 2));
  const __m128i dxi = _mm_sub_epi32(xl, xj), dyi = _mm_sub_epi32(yl, yj);
  const __m128i zeroi = _mm_setzero_si128();
  const __m128i owns =
      _mm_or_si128(_mm_cmplt_epi32(dyi, zeroi),
                   _mm_and_si128(_mm_cmpeq_epi32(dyi, zeroi), _mm_cmpgt_epi32(dxi, zeroi)));
  const __m128 dx = _mm_cvtepi32_ps(dxi), dy = _mm_cvtepi32_ps(dyi);
  const __m128 pxj = _mm_cvtepi32_ps(_mm_sub_epi32(_mm_set1_epi32(px), xj));
  const __m128 pyj = _mm_cvtepi32_ps(_mm_sub_epi32(_mm_set1_epi32(py), yj));
  const __m128 unit = _mm_set1_ps(one);
  // The values at (px, py) plus the bias (0 or −1), and their change per pixel right and up.
  const __m128 at = _mm_add_ps(_mm_sub_ps(_mm_mul_ps(dx, pyj), _mm_mul_ps(dy, pxj)),
                               _mm_cvtepi32_ps(_mm_xor_si128(owns, _mm_set1_epi32(-1))));
  const __m128 stepX = _mm_mul_ps(_mm_sub_ps(_mm_setzero_ps(), dy), unit);
  const __m128 stepY = _mm_mul_ps(dx, unit);
  const __m128 columns = _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f);
  using detail::lane;
  __m128 e0 = _mm_add_ps(lane<0>(at), _mm_mul_ps(lane<0>(stepX), columns));
  __m128 e1 = _mm_add_ps(lane<1>(at), _mm_mul_ps(lane<1>(stepX), columns));
  __m128 e2 = _mm_add_ps(lane<2>(at), _mm_mul_ps(lane<2>(stepX), columns));
  const __m128 s0 = lane<0>(stepY), s1 = lane<1>(stepY), s2 = lane<2>(stepY);
  const __m128 zero = _mm_setzero_ps();
  std::uint32_t bits = 0;
  for (int r = 0; r < 4; ++r) {
    const __m128 in = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(e0, zero), _mm_cmpge_ps(e1, zero)),
                                 _mm_cmpge_ps(e2, zero));
    bits |= std::uint32_t(_mm_movemask_ps(in)) << (4 * r);
    e0 = _mm_add_ps(e0, s0);
    e1 = _mm_add_ps(e1, s1);
    e2 = _mm_add_ps(e2, s2);
  }
  return bits;
}
#endif

/// Whether the bounds minX, minY, maxX, maxY (four consecutive int32 at `bounds`) lie within the
/// rectangle [x0, x1] × [y0, y1].
class RectTest {
 public:
  RectTest(int x0, int y0, int x1, int y1)
#if defined(__SSE2__)
      // Outside: minX < x0, minY < y0 (compared as ~minX > ~x0), maxX > x1, maxY > y1.
      : rect_(_mm_xor_si128(_mm_setr_epi32(x0, y0, x1, y1), flip())){}
#else
      : x0_(x0), y0_(y0), x1_(x1), y1_(y1) {
  }
#endif
        bool inside(const std::int32_t* bounds) const {
#if defined(__SSE2__)
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bounds));
    return _mm_movemask_epi8(_mm_cmpgt_epi32(_mm_xor_si128(b, flip()), rect_)) == 0;
#else
    return bounds[0] >= x0_ && bounds[1] >= y0_ && bounds[2] <= x1_ && bounds[3] <= y1_;
#endif
  }

 private:
#if defined(__SSE2__)
  static __m128i flip() {
    return _mm_setr_epi32(-1, -1, 0, 0);
  }
  __m128i rect_;
#else
  int x0_, y0_, x1_, y1_;
#endif
};

}  // namespace lightlab::raster::x86
