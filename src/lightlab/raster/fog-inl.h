// The fog factor (fog.h's fogExp2 and fogFactor) in SIMD lanes for Highway kernels, the same
// float operations in the same order, lane by lane (the module builds without fused
// multiply-add). A Highway -inl header: include it after <hwy/highway.h>, outside any
// namespace, in each target's pass.
// Private to raster/ (not installed).

#if defined(LIGHTLAB_RASTER_FOG_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef LIGHTLAB_RASTER_FOG_INL_H_
#undef LIGHTLAB_RASTER_FOG_INL_H_
#else
#define LIGHTLAB_RASTER_FOG_INL_H_
#endif

#include <hwy/highway.h>

#include "lightlab/raster/fog.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// fogExp2 in each lane.
template <class DF>
HWY_INLINE hn::Vec<DF> fogExp2Lanes(DF df, hn::Vec<DF> x) {
  const hn::RebindToSigned<DF> di;
  const auto low = hn::Set(df, -126.0f);
  x = hn::IfThenElse(hn::Gt(x, low), x, low);  // (NaN too: as fogExp2)
  const auto bias = hn::Set(df, kRoundBias);
  const auto n = hn::Sub(hn::Add(x, bias), bias);
  const auto r = hn::Sub(x, n);
  auto p = hn::Set(df, kFogExp2[7]);
  for (int i = 6; i >= 0; --i) p = hn::Add(hn::Mul(p, r), hn::Set(df, kFogExp2[i]));
  const auto bits = hn::ShiftLeft<23>(hn::Add(hn::ConvertTo(di, n), hn::Set(di, 127)));
  return hn::Mul(p, hn::BitCast(df, bits));
}

/// fogFactor(c, z) in each lane (z ≥ 0, the fog coordinate).
template <class DF>
HWY_INLINE hn::Vec<DF> fogFactorLanes(DF df, const FogConstants& c, hn::Vec<DF> z) {
  hn::Vec<DF> f;
  switch (c.mode) {
    case FogMode::Linear:
      f = hn::Add(hn::Mul(z, hn::Set(df, c.scale)), hn::Set(df, c.bias));
      break;
    case FogMode::Exp:
      f = fogExp2Lanes(df, hn::Neg(hn::Mul(z, hn::Set(df, c.k))));
      break;
    default: {
      const auto t = hn::Mul(z, hn::Set(df, c.k));
      f = fogExp2Lanes(df, hn::Neg(hn::Mul(t, t)));
      break;
    }
  }
  return hn::Min(hn::Max(f, hn::Zero(df)), hn::Set(df, 1.0f));
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#endif  // LIGHTLAB_RASTER_FOG_INL_H_
