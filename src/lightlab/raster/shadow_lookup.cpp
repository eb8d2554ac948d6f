// The shadow-map lookup of many points in one view, in SIMD lanes (Highway, dispatched per CPU):
// what shadow_map.cpp's lookup() computes for the PCF filter (taps one texel apart), each lane's
// row of up to 4 taps in one 128-bit load (else the texels gathered). See shadow_lookup.h.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/shadow_lookup.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "lightlab/raster/shadow_lookup.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using VI = hn::Vec<DI>;
using MF = hn::Mask<DF>;

// Multiplies and adds apart (no fused multiply-add, and -ffp-contract=off): every target gives the
// same bits.

// Points in a view's texel coordinates (px, py), window depth pz, clip w, 1/w; onMap: on the map
// and within its depth range.
struct MapPoints {
  VF px, py, pz, qw, inv;
  MF onMap;
};
HWY_INLINE MapPoints project(const ShadowViewParams& q, const VF& x, const VF& y, const VF& z) {
  const DF df;
  auto s = [&](float v) { return hn::Set(df, v); };
  const VF one = s(1.0f), half = s(0.5f), size = s(float(q.size));
  const VF qx = (s(q.m[0]) * x + (s(q.m[4]) * y + (s(q.m[8]) * z + s(q.m[12]))));
  const VF qy = (s(q.m[1]) * x + (s(q.m[5]) * y + (s(q.m[9]) * z + s(q.m[13]))));
  const VF qz = (s(q.m[2]) * x + (s(q.m[6]) * y + (s(q.m[10]) * z + s(q.m[14]))));
  const VF qw = (s(q.m[3]) * x + (s(q.m[7]) * y + (s(q.m[11]) * z + s(q.m[15]))));
  MapPoints p;
  p.qw = qw;
  p.inv = one / qw;
  p.px = (qx * p.inv * half + half) * size;
  p.py = (qy * p.inv * half + half) * size;
  p.pz = (qz * p.inv * half + half);
  const VF zero = hn::Zero(df);
  p.onMap = hn::And(hn::And(hn::And(qw > zero, p.px >= zero), hn::And(p.px < size, p.py >= zero)),
                    hn::And(hn::And(p.py < size, p.pz >= zero), p.pz <= one));
  return p;
}

// The first tap's texel (i0, j0) of n × n taps one texel apart around (px, py); 0 off the map.
HWY_INLINE void firstTap(const MapPoints& p, int n, VF& fi0, VF& fj0, VI& i0, VI& j0) {
  const DF df;
  const DI di;
  const VF start = hn::Set(df, 0.5f * float(n - 1));
  fi0 = hn::Floor(p.px - start), fj0 = hn::Floor(p.py - start);
  i0 = hn::ConvertTo(di, hn::IfThenElseZero(p.onMap, fi0));
  j0 = hn::ConvertTo(di, hn::IfThenElseZero(p.onMap, fj0));
}

// Whether rows of 4 texels can be loaded 128 bits at a time and transposed into lanes.
constexpr bool kRowLoads =
    !HWY_HAVE_SCALABLE && HWY_TARGET != HWY_SCALAR && hn::MaxLanes(DF()) % 4 == 0;

// t[c], lane l: the texel at depth[offset[l] + c] for c < 4. The lanes' rows are loaded 128 bits
// at a time (lane 4q + k's into block q of A_k), then each block's 4 × 4 is transposed.
HWY_INLINE void rowTexels(const float* depth, const VI& offset, VF* t) {
#if HWY_TARGET == HWY_SCALAR || HWY_HAVE_SCALABLE
  (void)depth, (void)offset, (void)t;
#else
  const DF df;
  const DI di;
  constexpr std::size_t kMax = hn::MaxLanes(DF());
  HWY_ALIGN std::int32_t at[kMax];
  hn::Store(offset, di, at);
  const std::size_t blocks = hn::Lanes(df) / 4;
  VF a[4];
  for (std::size_t k = 0; k < 4; ++k) {
    if constexpr (kMax == 4) {
      a[k] = hn::LoadU(df, depth + at[k]);
    } else {
      a[k] = hn::LoadDup128(df, depth + at[k]);
      for (std::size_t q = 1; q < blocks; ++q) {
        const MF block = hn::RebindMask(
            df, hn::Eq(hn::ShiftRight<2>(hn::Iota(di, 0)), hn::Set(di, std::int32_t(q))));
        a[k] = hn::IfThenElse(block, hn::LoadDup128(df, depth + at[4 * q + k]), a[k]);
      }
    }
  }
  const hn::Repartition<std::uint64_t, DF> d64;
  const VF t0 = hn::InterleaveLower(df, a[0], a[1]), t1 = hn::InterleaveLower(df, a[2], a[3]);
  const VF t2 = hn::InterleaveUpper(df, a[0], a[1]), t3 = hn::InterleaveUpper(df, a[2], a[3]);
  t[0] = hn::BitCast(df, hn::InterleaveLower(d64, hn::BitCast(d64, t0), hn::BitCast(d64, t1)));
  t[1] = hn::BitCast(df, hn::InterleaveUpper(d64, hn::BitCast(d64, t0), hn::BitCast(d64, t1)));
  t[2] = hn::BitCast(df, hn::InterleaveLower(d64, hn::BitCast(d64, t2), hn::BitCast(d64, t3)));
  t[3] = hn::BitCast(df, hn::InterleaveUpper(d64, hn::BitCast(d64, t2), hn::BitCast(d64, t3)));
#endif
}

HWY_INLINE VF lookupVector(const ShadowViewParams& q, const VF& x, const VF& y, const VF& z) {
  const DF df;
  const DI di;
  auto s = [&](float v) { return hn::Set(df, v); };
  const VF one = s(1.0f), half = s(0.5f);
  const MapPoints mp = project(q, x, y, z);
  const VF px = mp.px, py = mp.py, pz = mp.pz, qw = mp.qw, inv = mp.inv;
  const MF onMap = mp.onMap;
  const VF zero = hn::Zero(df);
  // The receiver's light depth, moved `bias` towards the light along the ray.
  VF a, aBiased, depthPerTexel;
  const VF zA = s(q.zA), zB = s(q.zB);
  if (q.perspective) {
    a = qw;
    const VF dx = x - s(q.light[0]), dy = y - s(q.light[1]), dz = z - s(q.light[2]);
    const VF r = hn::Sqrt((dx * dx + (dy * dy + dz * dz)));
    aBiased = hn::IfThenElse(r > zero, a * (one - s(q.bias) / r), a);
    depthPerTexel = s(0.5f * std::abs(q.zB) * q.texel) * inv;  // (a = w)
  } else {
    a = ((s(2.0f) * pz + s(-1.0f)) - zA) / zB;
    aBiased = a - s(q.bias);
    depthPerTexel = s(0.5f * std::abs(q.zB) * q.texel);
  }
  aBiased = hn::Max(aBiased, s(q.near));
  const VF ndc = q.perspective ? zA + zB / aBiased : (zB * aBiased + zA);
  const VF zBiased = (ndc * half + half);
  const VF maxSlope = s(10.0f) * depthPerTexel;
  VF gx = maxSlope, gy = maxSlope;
  if (!q.edgeOn) {
    gx = hn::Clamp(s(q.gx), hn::Neg(maxSlope), maxSlope);
    gy = hn::Clamp(s(q.gy), hn::Neg(maxSlope), maxSlope);
  }
  const VF zRef = zBiased - s(q.slopeBias) * hn::Max(hn::Abs(gx), hn::Abs(gy));
  // Taps one texel apart: texels i0 … i0 + n − 1 (clamped to the map) by j0 … j0 + n − 1, the
  // receiver plane's depth at each texel's centre against the texel's.
  const int n = std::max(q.taps, 1);
  VF fi0, fj0;
  VI i0, j0;
  firstTap(mp, n, fi0, fj0, i0, j0);
  const VI last = hn::Set(di, q.size - 1), izero = hn::Zero(di), stride = hn::Set(di, q.size);
  // The plane at texel (i0, j0)'s centre.
  const VF base = gx * (fi0 + half - px) + (gy * (fj0 + half - py) + zRef);
  VF lit = zero;
  // Up to 4 taps per row, every lane's first tap at least 4 texels from the map's right edge: each
  // lane's row of taps in one 128-bit load (the same texels as the gathers read).
  if (kRowLoads && n <= 4 &&
      hn::AllTrue(di, hn::Or(hn::RebindMask(di, hn::Not(onMap)),
                             hn::And(i0 > hn::Set(di, -1), i0 < hn::Set(di, q.size - 3))))) {
    for (int b = 0; b < n; ++b) {
      const VI j = hn::Clamp(j0 + hn::Set(di, b), izero, last);
      VF t[4];
      rowTexels(q.depth, j * stride + i0, t);
      const VF rowZ = (gy * s(float(b)) + base);
      for (int c = 0; c < n; ++c) {
        const VF receiver = (gx * s(float(c)) + rowZ);
        lit = lit + hn::IfThenElseZero(receiver <= t[c], one);
      }
    }
    return hn::IfThenElse(onMap, lit * s(1.0f / float(n * n)), one);
  }
  for (int b = 0; b < n; ++b) {
    const VI j = hn::Clamp(j0 + hn::Set(di, b), izero, last);
    const VI row = j * stride;
    const VF rowZ = (gy * s(float(b)) + base);
    for (int c = 0; c < n; ++c) {
      const VI i = hn::Clamp(i0 + hn::Set(di, c), izero, last);
      const VF d = hn::GatherIndex(df, q.depth, row + i);
      const VF receiver = (gx * s(float(c)) + rowZ);
      lit = lit + hn::IfThenElseZero(receiver <= d, one);
    }
  }
  return hn::IfThenElse(onMap, lit * s(1.0f / float(n * n)), one);
}

// The lanes the light reaches (the others' light terms are zero whatever the visibility).
HWY_INLINE MF reachedLanes(const ShadowLightParams& q, const VF& x, const VF& y, const VF& z,
                           const float* nx, const float* ny, const float* nz, const MF& valid) {
  const DF df;
  auto s = [&](float v) { return hn::Set(df, v); };
  const VF zero = hn::Zero(df);
  MF reached = valid;
  if (q.reachSpot || q.reachFacing) {
    VF lx, ly, lz;
    if (q.directional) {
      lx = s(q.towards[0]), ly = s(q.towards[1]), lz = s(q.towards[2]);
    } else {
      lx = s(q.light[0]) - x, ly = s(q.light[1]) - y, lz = s(q.light[2]) - z;
    }
    if (q.reachSpot) {
      const VF d = hn::Neg((lx * s(q.spotDir[0]) + (ly * s(q.spotDir[1]) + lz * s(q.spotDir[2]))));
      const VF len2 = (lx * lx + (ly * ly + lz * lz));
      reached = hn::And(reached, hn::And(d >= zero, d * d >= s(q.cos2) * len2));
    }
    if (q.reachFacing) {
      const VF n = (hn::LoadU(df, nx) * lx + (hn::LoadU(df, ny) * ly + hn::LoadU(df, nz) * lz));
      reached = hn::And(reached, s(q.sign) * n > zero);
    }
  }
  return reached;
}

// Each lane's view.
HWY_INLINE VI viewIndex(const ShadowLightParams& q, const VF& x, const VF& y, const VF& z) {
  const DF df;
  const DI di;
  auto s = [&](float v) { return hn::Set(df, v); };
  const VF zero = hn::Zero(df);
  VI k = hn::Zero(di);
  if (q.select == ShadowLightParams::Select::Cascades) {
    const VF depth = hn::Neg(z);
    for (int c = 0; c + 1 < q.viewCount; ++c) {
      k = k + hn::IfThenElseZero(hn::RebindMask(di, depth > s(q.cascadeEnd[c])), hn::Set(di, 1));
    }
  } else if (q.select == ShadowLightParams::Select::Cube) {
    const VF px = x - s(q.light[0]), py = y - s(q.light[1]), pz = z - s(q.light[2]);
    const float* w = q.worldFromEye;
    const VF dx = (s(w[0]) * px + (s(w[3]) * py + s(w[6]) * pz));
    const VF dy = (s(w[1]) * px + (s(w[4]) * py + s(w[7]) * pz));
    const VF dz = (s(w[2]) * px + (s(w[5]) * py + s(w[8]) * pz));
    const VF ax = hn::Abs(dx), ay = hn::Abs(dy), az = hn::Abs(dz);
    const MF xMajor = hn::And(ax >= ay, ax >= az), yMajor = ay >= az;
    auto pick = [&](const MF& positive, int face) {
      return hn::IfThenElse(hn::RebindMask(di, positive), hn::Set(di, face), hn::Set(di, face + 1));
    };
    k = hn::IfThenElse(
        hn::RebindMask(di, xMajor), pick(dx >= zero, 0),
        hn::IfThenElse(hn::RebindMask(di, yMajor), pick(dy >= zero, 2), pick(dz >= zero, 4)));
  }
  return k;
}

// `valid`: the lanes that hold points (the others are not looked up).
HWY_INLINE VF lookupLight(ShadowLightParams& q, const VF& x, const VF& y, const VF& z,
                          const float* nx, const float* ny, const float* nz, const MF& valid) {
  const DF df;
  const DI di;
  const VF one = hn::Set(df, 1.0f);
  const MF reached = reachedLanes(q, x, y, z, nx, ny, nz, valid);
  if (hn::AllFalse(df, reached)) return one;
  const VI k = viewIndex(q, x, y, z);
  VF result = one;
  for (int v = 0; v < q.viewCount; ++v) {
    const MF mine = hn::And(reached, hn::RebindMask(df, hn::Eq(k, hn::Set(di, v))));
    if (hn::AllFalse(df, mine)) continue;
    if (!q.slopeKnown[v]) {
      HWY_ALIGN float lx[hn::MaxLanes(df)], ly[hn::MaxLanes(df)], lz[hn::MaxLanes(df)];
      hn::Store(x, df, lx), hn::Store(y, df, ly), hn::Store(z, df, lz);
      const std::size_t first = std::size_t(hn::FindKnownFirstTrue(df, mine));
      const float point[3] = {lx[first], ly[first], lz[first]};
      q.slope(q.view[v], point, q.plane, q.planePoint);
      q.slopeKnown[v] = true;
    }
    result = hn::IfThenElse(mine, lookupVector(q.view[v], x, y, z), result);
  }
  return result;
}

void ShadowLookupKernel(ShadowLightParams& q, std::size_t count, const float* x, const float* y,
                        const float* z, const float* nx, const float* ny, const float* nz,
                        float* out) {
  const DF df;
  const std::size_t lanes = hn::Lanes(df);
  const std::size_t full = count - count % lanes;
  auto normals = [&](std::size_t i, const float* n) { return q.reachFacing ? n + i : nullptr; };
  const MF all = hn::FirstN(df, lanes);
  for (std::size_t i = 0; i < full; i += lanes) {
    hn::StoreU(lookupLight(q, hn::LoadU(df, x + i), hn::LoadU(df, y + i), hn::LoadU(df, z + i),
                           normals(i, nx), normals(i, ny), normals(i, nz), all),
               df, out + i);
  }
  if (full == count) return;
  const MF valid = hn::FirstN(df, count - full);
  if (q.padded) {
    // The arrays hold whole vectors: the tail's lanes past `count` are read and left out.
    hn::BlendedStore(
        lookupLight(q, hn::LoadU(df, x + full), hn::LoadU(df, y + full), hn::LoadU(df, z + full),
                    normals(full, nx), normals(full, ny), normals(full, nz), valid),
        valid, df, out + full);
    return;
  }
  // The tail through a full vector (the unused lanes repeat the last point, and are left out).
  HWY_ALIGN float t[7][hn::MaxLanes(df)];
  const float* from[6] = {x, y, z, nx, ny, nz};
  for (std::size_t k = 0; k < lanes; ++k) {
    const std::size_t at = std::min(full + k, count - 1);
    for (int c = 0; c < 6; ++c) t[c][k] = from[c] != nullptr ? from[c][at] : 0.0f;
  }
  hn::Store(lookupLight(q, hn::Load(df, t[0]), hn::Load(df, t[1]), hn::Load(df, t[2]), t[3], t[4],
                        t[5], valid),
            df, t[6]);
  std::copy(t[6], t[6] + (count - full), out + full);
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::raster::detail {
HWY_EXPORT(ShadowLookupKernel);

void shadowLookup(ShadowLightParams& params, std::size_t count, const float* x, const float* y,
                  const float* z, const float* nx, const float* ny, const float* nz, float* out) {
  HWY_DYNAMIC_DISPATCH(ShadowLookupKernel)(params, count, x, y, z, nx, ny, nz, out);
}
}  // namespace lightlab::raster::detail
#endif  // HWY_ONCE
