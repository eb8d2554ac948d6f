// fogFactors (fog.h) in SIMD lanes: fogFactor's float operations, lane by lane, in its order
// (fog-inl.h; no fused multiply-add: the module builds with -ffp-contract=off).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/fog.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "lightlab/raster/fog-inl.h"
#include "lightlab/raster/fog.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void FogFactors(const FogConstants& c, const float* zEye, std::size_t n, float* f) {
  const hn::ScalableTag<float> df;
  const std::size_t lanes = hn::Lanes(df);
  for (std::size_t i = 0; i < n; i += lanes) {
    hn::StoreU(fogFactorLanes(df, c, hn::Abs(hn::LoadU(df, zEye + i))), df, f + i);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::raster {
namespace detail {
HWY_EXPORT(FogFactors);
static void dispatchFogFactors(const FogConstants& c, const float* zEye, std::size_t n, float* f) {
  HWY_DYNAMIC_DISPATCH(FogFactors)(c, zEye, n, f);
}
}  // namespace detail

void fogFactors(const FogConstants& c, const float* zEye, std::size_t n, float* f) {
  detail::dispatchFogFactors(c, zEye, n, f);
}
}  // namespace lightlab::raster
#endif  // HWY_ONCE
