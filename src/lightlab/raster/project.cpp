#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/project.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cstring>

#include "lightlab/raster/compress-inl.h"
#include "lightlab/raster/project.h"
#include "lightlab/raster/setup.h"
#include "lightlab/raster/stage.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using MF = hn::Mask<DF>;

// One vector of positions projected.
struct ProjectedV {
  VI code, fx, fy;
  VF wx, wy, wz, invW;
};

// Every operation is the scalar project()'s, in its order (no fused multiply-add): the results
// are the same bits.
HWY_INLINE ProjectedV projectVector(const ProjectParams& q, const VF& x, const VF& y, const VF& z,
                                    const VF& w) {
  const DF df;
  const DI di;
  const VF zero = hn::Zero(df), half = hn::Set(df, 0.5f), guard = hn::Set(df, q.guardBand);
  auto bit = [&](const MF& m, std::uint8_t b) {
    return hn::IfThenElseZero(hn::RebindMask(di, m), hn::Set(di, b));
  };
  const MF finite =
      hn::And(hn::And(hn::IsFinite(x), hn::IsFinite(y)), hn::And(hn::IsFinite(z), hn::IsFinite(w)));
  const VF gw = guard * w;
  VI code =
      hn::Or(hn::Or(bit(z + w < zero, q.outsideBits[0]), bit(w - z < zero, q.outsideBits[1])),
             hn::Or(bit(gw - x < zero, q.outsideBits[2]), bit(gw + x < zero, q.outsideBits[3])));
  code = hn::Or(code,
                hn::Or(bit(gw - y < zero, q.outsideBits[4]), bit(gw + y < zero, q.outsideBits[5])));
  const MF inside = hn::And(finite, hn::RebindMask(df, hn::Eq(code, hn::Zero(di))));
  // The viewport transform of GL 2.1 §2.11.1.
  const VF nx = x / w, ny = y / w, nz = z / w;
  const VF vx = hn::Set(df, q.x), vy = hn::Set(df, q.y);
  const VF wx = (nx * half + half) * hn::Set(df, q.width) + vx;
  const VF wy = (ny * half + half) * hn::Set(df, q.height) + vy;
  const VF wz = hn::Set(df, q.depthNear) + hn::Set(df, q.depthSpan) * (nz * half + half);
  const VF limit = hn::Set(df, q.limit);
  const MF close =
      hn::And(hn::And(hn::Abs(wx - vx) <= limit, hn::Abs(wy - vy) <= limit), hn::IsFinite(wz));
  const MF usable = hn::And(inside, close);
  const VI unusable = hn::Set(di, q.unusable);
  code = hn::IfThenElse(hn::RebindMask(di, finite), code, unusable);
  code = hn::IfThenElse(hn::RebindMask(di, hn::AndNot(close, inside)), unusable, code);
  ProjectedV r;
  r.code = code;
  r.wx = hn::IfThenElseZero(inside, wx);
  r.wy = hn::IfThenElseZero(inside, wy);
  r.wz = hn::IfThenElseZero(inside, wz);
  r.invW = hn::IfThenElseZero(usable, hn::Set(df, 1.0f) / w);
  // × kSubpixelOne (256) is exact in float here (|window| < 2^23): rounding it to the nearest
  // integer, ties to even, is toFixed's llrint of the same product in double.
  const VF scale = hn::Set(df, float(kSubpixelOne));
  r.fx = hn::NearestInt(hn::IfThenElseZero(usable, wx * scale));
  r.fy = hn::NearestInt(hn::IfThenElseZero(usable, wy * scale));
  return r;
}

void ProjectKernel(const ProjectParams& q, const ProjectPlanes& p, std::size_t count) {
  const DF df;
  const DI di;
  const std::size_t lanes = hn::Lanes(df);
  for (std::size_t i = 0; i < count; i += lanes) {
    const ProjectedV r = projectVector(q, hn::LoadU(df, p.cx + i), hn::LoadU(df, p.cy + i),
                                       hn::LoadU(df, p.cz + i), hn::LoadU(df, p.cw + i));
    hn::StoreU(r.code, di, p.outcode + i);
    hn::StoreU(r.wx, df, p.wx + i);
    hn::StoreU(r.wy, df, p.wy + i);
    hn::StoreU(r.wz, df, p.wz + i);
    hn::StoreU(r.invW, df, p.invW + i);
    hn::StoreU(r.fx, di, p.fx + i);
    hn::StoreU(r.fy, di, p.fy + i);
  }
}

#if HWY_TARGET != HWY_SCALAR
// The 128-bit blocks of v, each a 16-byte record, to `at` and every `stride` floats after: block
// b of the k-th transposed vector is record k + 4b.
template <class D>
HWY_INLINE void storeBlocks(D d, hn::Vec<D> v, std::int32_t* at, std::size_t stride) {
  if constexpr (hn::MaxLanes(d) <= 4) {
    hn::StoreU(v, d, at);
  } else {
    const hn::Half<D> dh;
    storeBlocks(dh, hn::LowerHalf(dh, v), at, stride);
    storeBlocks(dh, hn::UpperHalf(dh, v), at + hn::MaxLanes(d) / 2 * stride, stride);
  }
}

#endif

// Lanes' records of four 32-bit planes: record k is (v0[k], v1[k], v2[k], v3[k]), at out + k ·
// stride (int32 words), for the first n lanes.
HWY_INLINE void storeRecords(const VI& v0, const VI& v1, const VI& v2, const VI& v3,
                             std::int32_t* out, std::size_t stride, std::size_t n) {
  const DI di;
  constexpr std::size_t kLanes = hn::MaxLanes(DI());
#if HWY_TARGET != HWY_SCALAR
  if constexpr (kLanes >= 4) {
    const hn::RepartitionToWide<DI> dw;
    const auto v10L = hn::ZipLower(dw, v0, v1), v32L = hn::ZipLower(dw, v2, v3);
    const auto v10U = hn::ZipUpper(dw, v0, v1), v32U = hn::ZipUpper(dw, v2, v3);
    const VI t[4] = {hn::BitCast(di, hn::InterleaveLower(dw, v10L, v32L)),
                     hn::BitCast(di, hn::InterleaveUpper(dw, v10L, v32L)),
                     hn::BitCast(di, hn::InterleaveLower(dw, v10U, v32U)),
                     hn::BitCast(di, hn::InterleaveUpper(dw, v10U, v32U))};
    if (n == kLanes) {
#if HWY_TARGET == HWY_AVX3
      if (stride == 4) {
        // Records next to each other: t[k] holds records k, k + 4, k + 8, k + 12, one to a
        // 128-bit block. A 4×4 transpose of the blocks (8 shuffles) gives records 4j … 4j + 3
        // in vector j: 4 whole stores instead of 12 extracts and 16 block stores.
        const __m512i a = _mm512_shuffle_i32x4(t[0].raw, t[1].raw, _MM_SHUFFLE(2, 0, 2, 0));
        const __m512i b = _mm512_shuffle_i32x4(t[2].raw, t[3].raw, _MM_SHUFFLE(2, 0, 2, 0));
        const __m512i c = _mm512_shuffle_i32x4(t[0].raw, t[1].raw, _MM_SHUFFLE(3, 1, 3, 1));
        const __m512i e = _mm512_shuffle_i32x4(t[2].raw, t[3].raw, _MM_SHUFFLE(3, 1, 3, 1));
        auto* const at = reinterpret_cast<__m512i*>(out);
        _mm512_storeu_si512(at, _mm512_shuffle_i32x4(a, b, _MM_SHUFFLE(2, 0, 2, 0)));
        _mm512_storeu_si512(at + 1, _mm512_shuffle_i32x4(c, e, _MM_SHUFFLE(2, 0, 2, 0)));
        _mm512_storeu_si512(at + 2, _mm512_shuffle_i32x4(a, b, _MM_SHUFFLE(3, 1, 3, 1)));
        _mm512_storeu_si512(at + 3, _mm512_shuffle_i32x4(c, e, _MM_SHUFFLE(3, 1, 3, 1)));
        return;
      }
#endif
      for (std::size_t k = 0; k < 4; ++k) storeBlocks(di, t[k], out + k * stride, stride);
      return;
    }
    alignas(64) std::int32_t buffer[4 * kLanes];
    for (std::size_t k = 0; k < 4; ++k) storeBlocks(di, t[k], buffer + 4 * k, 4);
    for (std::size_t k = 0; k < n; ++k) std::memcpy(out + k * stride, buffer + 4 * k, 16);
    return;
  }
#endif
  {
    alignas(64) std::int32_t planes[4][kLanes];
    hn::Store(v0, di, planes[0]);
    hn::Store(v1, di, planes[1]);
    hn::Store(v2, di, planes[2]);
    hn::Store(v3, di, planes[3]);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t c = 0; c < 4; ++c) out[k * stride + c] = planes[c][k];
    }
  }
}

void ProjectRecordsKernel(const ProjectParams& q, const ProjectPlanes& p, std::size_t count,
                          const ProjectRecords& out) {
  const DF df;
  const DI di;
  const std::size_t lanes = hn::Lanes(df);
  const VI outsideFx = hn::Set(di, kOutsideFx);
  auto* const raster = reinterpret_cast<std::int32_t*>(out.raster);
  for (std::size_t i = 0; i < count; i += lanes) {
    const std::size_t n = std::min(lanes, count - i);
    const VF x = hn::LoadU(df, p.cx + i), y = hn::LoadU(df, p.cy + i);
    const VF z = hn::LoadU(df, p.cz + i), w = hn::LoadU(df, p.cw + i);
    const ProjectedV r = projectVector(q, x, y, z, w);
    const VI fx = hn::IfThenElse(hn::Eq(r.code, hn::Zero(di)), r.fx, outsideFx);
    storeRecords(fx, r.fy, hn::BitCast(di, r.wx), hn::BitCast(di, r.wy), out.projected + 4 * i, 4,
                 n);
    storeRecords(hn::BitCast(di, r.wx), hn::BitCast(di, r.wy), hn::BitCast(di, r.wz),
                 hn::BitCast(di, r.invW), raster + i * out.rasterStride, out.rasterStride, n);
    // The codes fit a byte (ProjectParams' bits and `unusable`): truncated, a vector a store.
    const hn::RebindToUnsigned<DI> du;
    const hn::Rebind<std::uint8_t, DI> d8;
    const auto codes = hn::TruncateTo(d8, hn::BitCast(du, r.code));
    if (n == lanes) {
      hn::StoreU(codes, d8, out.outcodes + i);
    } else {
      alignas(64) std::uint8_t tail[hn::MaxLanes(d8)];
      hn::Store(codes, d8, tail);
      std::memcpy(out.outcodes + i, tail, n);
    }
  }
}

// A vector of marks a step, as 32-bit lanes: the picked vertices' indices compressed out.
std::size_t TakeMarkedKernel(const std::uint8_t* marks, std::uint8_t* done, std::size_t first,
                             std::size_t n, std::uint8_t want, std::uint32_t* out) {
  const hn::ScalableTag<std::uint32_t> du;
  const hn::Rebind<std::uint8_t, decltype(du)> d8;
  const std::size_t lanes = hn::Lanes(du);  // (16 divides by it)
  const auto wanted = hn::Set(du, want), zero = hn::Zero(du);
  std::size_t count = 0;
  std::size_t v = first;
  // Where the byte vectors are four of the index vectors wide (AVX2, AVX-512), the marks are
  // tested and the done bytes set a whole byte vector at a time, and only the parts with hits
  // are compressed (a fifth of the vertex scene's pick before, per 16 marks, was widening them).
#if HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3
  {
    const hn::ScalableTag<std::uint8_t> dw;
    const std::size_t wide = hn::Lanes(dw);
    static_assert(hn::MaxLanes(dw) == 4 * hn::MaxLanes(du));
    const auto wantedW = hn::Set(dw, want), zeroW = hn::Zero(dw), oneW = hn::Set(dw, 1);
    for (; v + wide <= first + n; v += wide) {
      const auto m = hn::LoadU(dw, marks + v), dv = hn::LoadU(dw, done + v);
      const auto hit = hn::And(hn::Eq(m, wantedW), hn::Eq(dv, zeroW));
      if (hn::AllFalse(dw, hit)) continue;
      hn::StoreU(hn::IfThenElse(hit, oneW, dv), dw, done + v);
      // (StoreMaskBits may write, and LoadMaskBits read, 8 bytes from where they start.)
      alignas(16) std::uint8_t bits[hn::MaxLanes(dw) / 8 + 8] = {};
      hn::StoreMaskBits(dw, hit, bits);
      for (std::size_t part = 0; part < 4; ++part) {
        const auto picks = hn::LoadMaskBits(du, bits + part * lanes / 8);
        if (hn::AllFalse(du, picks)) continue;
        const CompressLanes<decltype(du)> picked(du, picks);
        picked.store(du, hn::Iota(du, std::uint32_t(v + part * lanes)), out + count);
        count += picked.count();
      }
    }
  }
#endif
  const auto wanted8 = hn::Set(d8, want), zero8 = hn::Zero(d8), one8 = hn::Set(d8, 1);
  for (; v < first + n; v += lanes) {
    const auto m8 = hn::LoadU(d8, marks + v), d8v = hn::LoadU(d8, done + v);
    // (The same test on the bytes, for their store, and on 32-bit lanes, for the indices.)
    const auto hit =
        hn::And(hn::Eq(hn::PromoteTo(du, m8), wanted), hn::Eq(hn::PromoteTo(du, d8v), zero));
    if (hn::AllFalse(du, hit)) continue;
    const auto hit8 = hn::And(hn::Eq(m8, wanted8), hn::Eq(d8v, zero8));
    hn::StoreU(hn::IfThenElse(hit8, one8, d8v), d8, done + v);
    const CompressLanes<decltype(du)> picked(du, hit);
    picked.store(du, hn::Iota(du, std::uint32_t(v)), out + count);
    count += picked.count();
  }
  return count;
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::raster::detail {
HWY_EXPORT(ProjectKernel);
HWY_EXPORT(ProjectRecordsKernel);
HWY_EXPORT(TakeMarkedKernel);

std::size_t takeMarked(const std::uint8_t* marks, std::uint8_t* done, std::size_t first,
                       std::size_t n, std::uint8_t want, std::uint32_t* out) {
  return HWY_DYNAMIC_DISPATCH(TakeMarkedKernel)(marks, done, first, n, want, out);
}

void projectPlanes(const ProjectParams& params, const ProjectPlanes& planes, std::size_t count) {
  HWY_DYNAMIC_DISPATCH(ProjectKernel)(params, planes, count);
}

void projectRecords(const ProjectParams& params, const ProjectPlanes& planes, std::size_t count,
                    const ProjectRecords& records) {
  HWY_DYNAMIC_DISPATCH(ProjectRecordsKernel)(params, planes, count, records);
}
}  // namespace lightlab::raster::detail
#endif  // HWY_ONCE
