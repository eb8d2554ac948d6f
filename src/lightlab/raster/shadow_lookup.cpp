// The shadow-map lookup of many points in one view, in SIMD lanes (Highway, dispatched per CPU):
// what shadow_map.cpp's lookup() computes for the PCF filter (taps one texel apart), with the
// texels gathered. See shadow_lookup.h.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/shadow_lookup.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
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
HWY_INLINE VF lookupVector(const ShadowViewParams& q, const VF& x, const VF& y, const VF& z) {
  const DF df;
  const DI di;
  auto s = [&](float v) { return hn::Set(df, v); };
  const VF one = s(1.0f), half = s(0.5f), size = s(float(q.size));
  const VF qx = (s(q.m[0]) * x + (s(q.m[4]) * y + (s(q.m[8]) * z + s(q.m[12]))));
  const VF qy = (s(q.m[1]) * x + (s(q.m[5]) * y + (s(q.m[9]) * z + s(q.m[13]))));
  const VF qz = (s(q.m[2]) * x + (s(q.m[6]) * y + (s(q.m[10]) * z + s(q.m[14]))));
  const VF qw = (s(q.m[3]) * x + (s(q.m[7]) * y + (s(q.m[11]) * z + s(q.m[15]))));
  const VF inv = one / qw;
  const VF px = (qx * inv * half + half) * size;
  const VF py = (qy * inv * half + half) * size;
  const VF pz = (qz * inv * half + half);
  const VF zero = hn::Zero(df);
  const MF onMap = hn::And(hn::And(hn::And(qw > zero, px >= zero), hn::And(px < size, py >= zero)),
                           hn::And(hn::And(py < size, pz >= zero), pz <= one));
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
  const VF start = s(0.5f * float(n - 1));
  const VF fi0 = hn::Floor(px - start), fj0 = hn::Floor(py - start);
  const VI i0 = hn::ConvertTo(di, hn::IfThenElseZero(onMap, fi0));
  const VI j0 = hn::ConvertTo(di, hn::IfThenElseZero(onMap, fj0));
  const VI last = hn::Set(di, q.size - 1), izero = hn::Zero(di), stride = hn::Set(di, q.size);
  // The plane at texel (i0, j0)'s centre.
  const VF base = gx * (fi0 + half - px) + (gy * (fj0 + half - py) + zRef);
  VF lit = zero;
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

HWY_INLINE VF lookupLight(ShadowLightParams& q, const VF& x, const VF& y, const VF& z,
                          const float* nx, const float* ny, const float* nz) {
  const DF df;
  const DI di;
  auto s = [&](float v) { return hn::Set(df, v); };
  const VF one = s(1.0f), zero = hn::Zero(df);
  MF reached = hn::FirstN(df, hn::Lanes(df));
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
    if (hn::AllFalse(df, reached)) return one;
  }
  // Each lane's view.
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
  std::size_t i = 0;
  for (; i + lanes <= count; i += lanes) {
    hn::StoreU(lookupLight(q, hn::LoadU(df, x + i), hn::LoadU(df, y + i), hn::LoadU(df, z + i),
                           q.reachFacing ? nx + i : nullptr, q.reachFacing ? ny + i : nullptr,
                           q.reachFacing ? nz + i : nullptr),
               df, out + i);
  }
  if (i < count) {
    // The tail through a full vector (the unused lanes repeat the last point).
    HWY_ALIGN float t[7][hn::MaxLanes(df)];
    const float* from[6] = {x, y, z, nx, ny, nz};
    for (std::size_t k = 0; k < lanes; ++k) {
      const std::size_t at = std::min(i + k, count - 1);
      for (int c = 0; c < 6; ++c) t[c][k] = from[c] != nullptr ? from[c][at] : 0.0f;
    }
    hn::Store(lookupLight(q, hn::Load(df, t[0]), hn::Load(df, t[1]), hn::Load(df, t[2]), t[3], t[4],
                          t[5]),
              df, t[6]);
    std::copy(t[6], t[6] + (count - i), out + i);
  }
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
