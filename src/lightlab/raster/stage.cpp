#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/stage.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <limits>

#include "lightlab/raster/compress-inl.h"
#include "lightlab/raster/setup.h"
#include "lightlab/raster/stage.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DI = hn::ScalableTag<std::int32_t>;
using DU = hn::RebindToUnsigned<DI>;
using DF = hn::RebindToFloat<DI>;
using VI = hn::Vec<DI>;
using MI = hn::Mask<DI>;

// Words k and k + 1 of each lane's vertex record (vertex v's record at projected +
// kProjectedWords·v): (fx, fy) or (wx, wy), one 64-bit gather per pair of 32-bit lanes (half as
// many loads as gathering each 32-bit word).
HWY_INLINE void recordPair(const std::int64_t* projected, const VI& v, int k, VI& first,
                           VI& second) {
  const DI di;
#if HWY_TARGET == HWY_SCALAR
  const auto* words = reinterpret_cast<const std::int32_t*>(projected);
  const VI w = v * hn::Set(di, 2 * kProjectedWords) + hn::Set(di, 2 * k);
  first = hn::GatherIndex(di, words, w);
  second = hn::GatherIndex(di, words, w + hn::Set(di, 1));
#else
  const hn::Half<DI> dh;
  const hn::Repartition<std::int64_t, DI> dw;
  const VI w = v * hn::Set(di, kProjectedWords) + hn::Set(di, k);
  const VI lo =
      hn::BitCast(di, hn::GatherIndex(dw, projected, hn::PromoteTo(dw, hn::LowerHalf(dh, w))));
  const VI hi =
      hn::BitCast(di, hn::GatherIndex(dw, projected, hn::PromoteTo(dw, hn::UpperHalf(dh, w))));
  first = hn::ConcatEven(di, hi, lo);
  second = hn::ConcatOdd(di, hi, lo);
#endif
}

// A vertex's whole record (fx, fy, wx, wy) for each lane (v: the vertex of each lane). With
// AVX2's 8 lanes and AVX-512's 16: one 128-bit load per lane and a transpose, four records to a
// 128-bit block (Zen 2/3 run the 64-bit gathers slowly, and on Zen 4 and 5 twelve gathers of 8
// cost more than these loads, inserts and interleaves); elsewhere the gathers.
HWY_INLINE void corner(const std::int64_t* projected, const VI& v, VI& fx, VI& fy, VI& wx, VI& wy) {
#if HWY_TARGET == HWY_AVX2 || HWY_TARGET == HWY_AVX3
  static_assert(kProjectedWords == 2);
  const DI di;
  const DU du;
  constexpr int kLanes = HWY_TARGET == HWY_AVX2 ? 8 : 16;
  // Each lane's record at projected + 16·v bytes: the lanes hold 2·v, unsigned, so that the
  // load's address is base + 8·lane (x86's largest scale) with no sign extension or shift.
  alignas(64) std::uint32_t at[kLanes];
  hn::Store(hn::BitCast(du, hn::ShiftLeft<1>(v)), du, at);
  const hn::Full128<std::int32_t> d4;
  const auto* words = reinterpret_cast<const std::int64_t*>(projected);
  auto record = [&](int lane) {
    return hn::LoadU(d4, reinterpret_cast<const std::int32_t*>(words + at[lane]));
  };
  // Vector k holds the records of lanes k, k + 4 (and k + 8, k + 12), one to a 128-bit block.
  auto blocks = [&](int k) {
#if HWY_TARGET == HWY_AVX2
    return hn::Combine(di, record(k + 4), record(k));
#else
    const hn::Full256<std::int32_t> d8;
    return hn::Combine(di, hn::Combine(d8, record(k + 12), record(k + 8)),
                       hn::Combine(d8, record(k + 4), record(k)));
#endif
  };
  const VI a = blocks(0), b = blocks(1), c = blocks(2), d = blocks(3);
  // Per 128-bit block: (fx fx fy fy) of lanes k, k + 1 and (wx wx wy wy), then 64-bit pairs.
  const hn::Repartition<std::int64_t, DI> dq;
  const auto ab = hn::BitCast(dq, hn::InterleaveLower(di, a, b));
  const auto cd = hn::BitCast(dq, hn::InterleaveLower(di, c, d));
  const auto abw = hn::BitCast(dq, hn::InterleaveUpper(di, a, b));
  const auto cdw = hn::BitCast(dq, hn::InterleaveUpper(di, c, d));
  fx = hn::BitCast(di, hn::InterleaveLower(dq, ab, cd));
  fy = hn::BitCast(di, hn::InterleaveUpper(dq, ab, cd));
  wx = hn::BitCast(di, hn::InterleaveLower(dq, abw, cdw));
  wy = hn::BitCast(di, hn::InterleaveUpper(dq, abw, cdw));
#else
  recordPair(projected, v, 0, fx, fy);
  recordPair(projected, v, 1, wx, wy);
#endif
}

// setupTriangle's pixel bounds of each lane's triangle (x, y: its vertices in subpixels):
// centres (p + ½) within [min, max] of the vertices; w, h the bounds' size less one.
struct Bounds {
  VI minX, maxX, minY, maxY, w, h;
  MI empty;  // no pixel centre within the bounds
  MI small;  // not empty, at most 4 pixels across and 4 up
};

HWY_INLINE Bounds pixelBounds(const VI& x0, const VI& y0, const VI& x1, const VI& y1, const VI& x2,
                              const VI& y2) {
  const DI di;
  const VI zero = hn::Zero(di);
  Bounds b;
  const VI mnx = hn::Min(hn::Min(x0, x1), x2), mxx = hn::Max(hn::Max(x0, x1), x2);
  const VI mny = hn::Min(hn::Min(y0, y1), y2), mxy = hn::Max(hn::Max(y0, y1), y2);
  const VI up = hn::Set(di, std::int32_t(kSubpixelOne / 2 - 1));
  const VI down = hn::Set(di, std::int32_t(kSubpixelOne / 2));
  b.minX = hn::ShiftRight<kSubpixelBits>(mnx + up);
  b.maxX = hn::ShiftRight<kSubpixelBits>(mxx - down);
  b.minY = hn::ShiftRight<kSubpixelBits>(mny + up);
  b.maxY = hn::ShiftRight<kSubpixelBits>(mxy - down);
  b.w = b.maxX - b.minX, b.h = b.maxY - b.minY;
  b.empty = hn::Or(hn::Lt(b.w, zero), hn::Lt(b.h, zero));
  b.small =
      hn::And(hn::Not(b.empty), hn::And(hn::Lt(b.w, hn::Set(di, 4)), hn::Lt(b.h, hn::Set(di, 4))));
  return b;
}

// faceAndCull for each lane: the window-space signed area of (wx, wy) (float bits), summed as
// it sums it; the lanes culled, and in backFacing those whose back faces the viewer.
HWY_INLINE MI culledLanes(const StageParams& q, const VI& wx0, const VI& wy0, const VI& wx1,
                          const VI& wy1, const VI& wx2, const VI& wy2, MI& backFacing) {
  const DI di;
  const DF df;
  const MI none = hn::MaskFromVec(hn::Zero(di)), all = hn::Not(none);
  const auto ax = hn::BitCast(df, wx0), ay = hn::BitCast(df, wy0);
  const auto bx = hn::BitCast(df, wx1), by = hn::BitCast(df, wy1);
  const auto cx = hn::BitCast(df, wx2), cy = hn::BitCast(df, wy2);
  auto area = hn::Zero(df) + (ax * by - bx * ay);
  area = area + (bx * cy - cx * by);
  area = area + (cx * ay - ax * cy);
  const MI ccw = hn::RebindMask(di, hn::Gt(area, hn::Zero(df)));
  backFacing = q.ccwFront ? hn::Not(ccw) : ccw;
  return hn::Or(hn::And(backFacing, q.cullBack ? all : none),
                hn::AndNot(backFacing, q.cullFront ? all : none));
}

// coverageMask for each lane's small triangle (x0 y0, X1 Y1, X2 Y2: its vertices counter-
// clockwise, in subpixels): bit 4r + c set where pixel (minX + c, minY + r)'s centre is inside.
HWY_INLINE VI coverageMask(const VI& x0, const VI& y0, const VI& X1, const VI& Y1, const VI& X2,
                           const VI& Y2, const Bounds& b) {
  const DI di;
  const DU du;
  const VI zero = hn::Zero(di), one = hn::Set(di, 1);
  const VI down = hn::Set(di, std::int32_t(kSubpixelOne / 2));
  // Edge k from vertex j = (k+1)%3 to l = (k+2)%3, at the centre of pixel (minX, minY), plus
  // the tie-breaking bias (−1 where the edge does not own its centres).
  const VI px = hn::ShiftLeft<kSubpixelBits>(b.minX) + down;
  const VI py = hn::ShiftLeft<kSubpixelBits>(b.minY) + down;
  auto edge = [&](const VI& xj, const VI& yj, const VI& xl, const VI& yl, VI& stepX, VI& stepY) {
    const VI dx = xl - xj, dy = yl - yj;
    const MI owns = hn::Or(hn::Lt(dy, zero), hn::And(hn::Eq(dy, zero), hn::Gt(dx, zero)));
    stepX = zero - hn::ShiftLeft<kSubpixelBits>(dy);
    stepY = hn::ShiftLeft<kSubpixelBits>(dx);
    return dx * (py - yj) - dy * (px - xj) - hn::IfThenZeroElse(owns, one);
  };
  VI sx0, sy0, sx1, sy1, sx2, sy2;
  VI e0 = edge(X1, Y1, X2, Y2, sx0, sy0);
  VI e1 = edge(X2, Y2, x0, y0, sx1, sy1);
  VI e2 = edge(x0, y0, X1, Y1, sx2, sy2);
  // (No test against the bounds: a pixel centre beyond them lies outside the vertices' box, so
  // outside some edge. So the fourth column and row, beyond every lane's bounds in most
  // blocks, are tested only where a small lane reaches them.)
  const bool wide = !hn::AllFalse(di, hn::And(b.small, hn::Eq(b.w, hn::Set(di, 3))));
  const bool tall = !hn::AllFalse(di, hn::And(b.small, hn::Eq(b.h, hn::Set(di, 3))));
  // Bit 4r + c: pixel (minX + c, minY + r)'s centre is outside an edge (some edge value < 0:
  // the sign bit of their OR).
  VI missed = zero;
  auto test = [&](const VI& f0, const VI& f1, const VI& f2, int bit) {
    const hn::Vec<DU> sign = hn::ShiftRight<31>(hn::BitCast(du, hn::Or(hn::Or(f0, f1), f2)));
    missed = hn::Or(missed, hn::BitCast(di, hn::ShiftLeftSame(sign, bit)));
  };
  auto row = [&](int r) {
    VI f0 = e0, f1 = e1, f2 = e2;
    for (int c = 0; c < 3; ++c) {
      test(f0, f1, f2, 4 * r + c);
      f0 = f0 + sx0, f1 = f1 + sx1, f2 = f2 + sx2;
    }
    if (wide) test(f0, f1, f2, 4 * r + 3);
    e0 = e0 + sy0, e1 = e1 + sy1, e2 = e2 + sy2;
  };
  row(0), row(1), row(2);
  if (tall) row(3);
  const std::int32_t tested =
      0x777 | (wide ? 0x888 : 0) | (tall ? 0x7000 : 0) | (wide && tall ? 0x8000 : 0);
  return hn::AndNot(missed, hn::Set(di, tested));
}

// The pipeline's tileRect for each lane: the tiles of the bounds within the framebuffer, or none,
// stored as (x0 | y0 << 16, x1 | y1 << 16) pairs at tiles; the tile rows of the lanes whose code
// is kStageReady widen [rowLow, rowHigh].
HWY_INLINE void storeTiles(const StageParams& q, const VI& lastX, const VI& lastY, const Bounds& b,
                           const VI& code, std::int32_t* tiles, VI& rowLow, VI& rowHigh) {
  const DI di;
  const VI zero = hn::Zero(di);
  const MI off = hn::Or(hn::Or(hn::Lt(b.maxX, zero), hn::Lt(b.maxY, zero)),
                        hn::Or(hn::Gt(b.minX, lastX), hn::Gt(b.minY, lastY)));
  const VI tx0 = hn::ShiftRightSame(hn::Max(b.minX, zero), q.tileShift);
  const VI ty0 = hn::ShiftRightSame(hn::Max(b.minY, zero), q.tileShift);
  const VI tx1 = hn::ShiftRightSame(hn::Min(b.maxX, lastX), q.tileShift);
  const VI ty1 = hn::ShiftRightSame(hn::Min(b.maxY, lastY), q.tileShift);
  const VI lowWord =
      hn::IfThenElse(off, hn::Set(di, 1 | 1 << 16), hn::Or(tx0, hn::ShiftLeft<16>(ty0)));
  const VI highWord = hn::IfThenZeroElse(off, hn::Or(tx1, hn::ShiftLeft<16>(ty1)));
  hn::StoreInterleaved2(lowWord, highWord, di, tiles);
  const MI rowed = hn::AndNot(off, hn::Eq(code, hn::Set(di, kStageReady)));
  rowLow = hn::IfThenElse(rowed, hn::Min(rowLow, ty0), rowLow);
  rowHigh = hn::IfThenElse(rowed, hn::Max(rowHigh, ty1), rowHigh);
}

// One lane per triangle. The facing test is faceAndCull's float sum, operation for operation (no
// fused multiply-add). The rest is exact integer arithmetic: a triangle with small bounds spans
// less than 5 pixels across and 5 up, so in 1/256 pixel its area and every edge value within its
// bounds stay below 2^23, and int32 holds what setupTriangle and coverageMask compute in int64.
std::size_t StageKernel(const StageParams& q, const std::int64_t* projected,
                        const std::uint32_t* indices, std::size_t n, const StagedPlanes& out,
                        std::size_t& keptCount, int& rowMin, int& rowMax) {
  const DI di;
  const DU du;
  const std::size_t lanes = hn::Lanes(di);
  const auto last = hn::Set(du, q.vertexCount - 1);
  const VI base = hn::Set(di, std::int32_t(q.base)), zero = hn::Zero(di);
  const MI none = hn::MaskFromVec(zero);
  const VI one = hn::Set(di, 1);
  const VI lastX = hn::Set(di, q.width) - one, lastY = hn::Set(di, q.height) - one;
  VI rowLow = hn::Set(di, std::numeric_limits<std::int32_t>::max());
  VI rowHigh = hn::Set(di, std::numeric_limits<std::int32_t>::min());
  std::size_t i = 0, kept = 0;
  for (; i + lanes <= n; i += lanes) {
    hn::Vec<DU> u0, u1, u2;
    hn::LoadInterleaved3(du, indices + 3 * i, u0, u1, u2);
    // A bad index is clamped so that the gathers stay inside the pool.
    const hn::Vec<DU> c0 = hn::Min(u0, last), c1 = hn::Min(u1, last), c2 = hn::Min(u2, last);
    const MI bad =
        hn::RebindMask(di, hn::Or(hn::Or(hn::Ne(c0, u0), hn::Ne(c1, u1)), hn::Ne(c2, u2)));
    const VI v0 = hn::BitCast(di, c0) + base, v1 = hn::BitCast(di, c1) + base;
    const VI v2 = hn::BitCast(di, c2) + base;
    VI x0, y0, x1, y1, x2, y2, wx0, wy0, wx1, wy1, wx2, wy2;
    corner(projected, v0, x0, y0, wx0, wy0);
    corner(projected, v1, x1, y1, wx1, wy1);
    corner(projected, v2, x2, y2, wx2, wy2);
    const VI outside = hn::Set(di, kOutsideFx);
    const MI clipped =
        hn::Or(hn::Or(hn::Eq(x0, outside), hn::Eq(x1, outside)), hn::Eq(x2, outside));
    const Bounds b = pixelBounds(x0, y0, x1, y1, x2, y2);
    MI backFacing;
    const MI culled = culledLanes(q, wx0, wy0, wx1, wy1, wx2, wy2, backFacing);
    const MI useBack = q.twoSide ? backFacing : none;
    // A block all of whose triangles are culled (and need no clipping, their indices good) is
    // decided here: common where a mesh turns away.
    if (hn::AllTrue(di, hn::AndNot(hn::Or(bad, clipped), culled))) {
      hn::StoreU(hn::Set(di, kStageDropped), di, out.code + i);
      continue;
    }
    // setupTriangle's twice the signed area (exact here for small bounds) and the
    // counter-clockwise order.
    const VI a = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    const MI flipped = hn::Lt(a, zero);
    const VI X1 = hn::IfThenElse(flipped, x2, x1), X2 = hn::IfThenElse(flipped, x1, x2);
    const VI Y1 = hn::IfThenElse(flipped, y2, y1), Y2 = hn::IfThenElse(flipped, y1, y2);
    const VI mask = coverageMask(x0, y0, X1, Y1, X2, Y2, b);
    // The verdict: whatever is clipped, or not small and not culled, is left to the caller.
    const MI dropped = hn::Or(hn::Or(b.empty, culled),
                              hn::And(b.small, hn::Or(hn::Eq(a, zero), hn::Eq(mask, zero))));
    VI code = hn::IfThenElse(b.small, hn::Set(di, kStageReady), hn::Set(di, kStageSlow));
    code = hn::IfThenElse(dropped, hn::Set(di, kStageDropped), code);
    code = hn::IfThenElse(clipped, hn::Set(di, kStageSlow), code);
    code = hn::IfThenElse(bad, hn::Set(di, kStageBad), code);
    hn::StoreU(code, di, out.code + i);
    storeTiles(q, lastX, lastY, b, code, out.tiles + 2 * i, rowLow, rowHigh);
    const CompressLanes<DI> keptLanes(di, hn::Not(hn::Eq(code, hn::Set(di, kStageDropped))));
    keptLanes.store(di, hn::Iota(di, std::int32_t(i)), out.kept + kept);
    kept += keptLanes.count();
    const VI f1 = hn::IfThenElse(flipped, v2, v1), f2 = hn::IfThenElse(flipped, v1, v2);
    const auto flippedU = hn::RebindMask(du, flipped);
    const hn::Vec<DU> flags =
        hn::Or(hn::Or(hn::IfThenElse(flippedU, hn::Set(du, q.flagsFlipped), hn::Set(du, q.flags)),
                      hn::IfThenElseZero(hn::RebindMask(du, useBack), hn::Set(du, q.backFlag))),
               hn::ShiftLeftSame(hn::BitCast(du, mask), q.maskShift));
    // The records, four words of each at a time (the area's high word is 0: it is positive).
    hn::StoreInterleaved4(x0, X1, X2, y0, di, out.quarter[0] + 4 * i);
    hn::StoreInterleaved4(Y1, Y2, b.minX, b.minY, di, out.quarter[1] + 4 * i);
    hn::StoreInterleaved4(b.maxX, b.maxY, hn::IfThenElse(flipped, zero - a, a), zero, di,
                          out.quarter[2] + 4 * i);
    hn::StoreInterleaved4(v0, f1, f2, hn::BitCast(di, flags), di, out.quarter[3] + 4 * i);
  }
  keptCount = kept;
  rowMin = std::min(rowMin, int(hn::GetLane(hn::MinOfLanes(di, rowLow))));
  rowMax = std::max(rowMax, int(hn::GetLane(hn::MaxOfLanes(di, rowHigh))));
  return i;
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::raster::detail {
HWY_EXPORT(StageKernel);

std::size_t stageSmall(const StageParams& params, const std::int64_t* projected,
                       const std::uint32_t* indices, std::size_t n, const StagedPlanes& out,
                       std::size_t& keptCount, int& rowMin, int& rowMax) {
  return HWY_DYNAMIC_DISPATCH(StageKernel)(params, projected, indices, n, out, keptCount, rowMin,
                                           rowMax);
}
}  // namespace lightlab::raster::detail
#endif  // HWY_ONCE
