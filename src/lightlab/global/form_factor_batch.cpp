#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/global/form_factor_batch.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <hwy/contrib/math/math-inl.h>

#include <numbers>

#include "lightlab/global/form_factor_batch.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::global::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;

void TriangleFormFactorsKernel(const ReceiverArrays& r, std::size_t count,
                               const std::array<glm::dvec3, 3>& corner, const glm::dvec3& front,
                               double* F) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  const V zero = hn::Zero(d), minusOne = hn::Set(d, -1.0);
  const V halfPi = hn::Set(d, std::numbers::pi / 2.0);
  const V inv2Pi = hn::Set(d, 1.0 / (2.0 * std::numbers::pi));
  const V fx = hn::Set(d, front.x), fy = hn::Set(d, front.y), fz = hn::Set(d, front.z);
  V cx[3], cy[3], cz[3];
  for (int k = 0; k < 3; ++k) {
    cx[k] = hn::Set(d, corner[std::size_t(k)].x);
    cy[k] = hn::Set(d, corner[std::size_t(k)].y);
    cz[k] = hn::Set(d, corner[std::size_t(k)].z);
  }
  for (std::size_t i = 0; i < count; i += lanes) {
    const V px = hn::LoadU(d, r.x + i), py = hn::LoadU(d, r.y + i), pz = hn::LoadU(d, r.z + i);
    const V nx = hn::LoadU(d, r.nx + i), ny = hn::LoadU(d, r.ny + i), nz = hn::LoadU(d, r.nz + i);
    V ax[3], ay[3], az[3], h[3];
    for (int k = 0; k < 3; ++k) {
      ax[k] = cx[k] - px;
      ay[k] = cy[k] - py;
      az[k] = cz[k] - pz;
      h[k] = nx * ax[k] + ny * ay[k] + nz * az[k];  // the corner's height over p's tangent plane
    }
    // In front: front · (p − c0) > 0, that is front · a0 < 0.
    const auto inFront = hn::Lt(fx * ax[0] + fy * ay[0] + fz * az[0], zero);
    const auto allAbove =
        hn::And(hn::And(hn::Ge(h[0], zero), hn::Ge(h[1], zero)), hn::Ge(h[2], zero));
    const auto allBelow =
        hn::And(hn::And(hn::Lt(h[0], zero), hn::Lt(h[1], zero)), hn::Lt(h[2], zero));
    V sum = zero;
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3;
      const V crossX = ay[k] * az[j] - az[k] * ay[j];
      const V crossY = az[k] * ax[j] - ax[k] * az[j];
      const V crossZ = ax[k] * ay[j] - ay[k] * ax[j];
      const V len2 = crossX * crossX + crossY * crossY + crossZ * crossZ;
      const auto some = hn::Gt(len2, zero);  // an edge through p, or collinear: no solid angle
      const V len = hn::Sqrt(hn::IfThenElse(some, len2, hn::Set(d, 1.0)));
      const V dot = ax[k] * ax[j] + ay[k] * ay[j] + az[k] * az[j];
      // γ = atan2(len, dot) = π/2 − atan(dot / len) for len > 0.
      const V gamma = halfPi - hn::Atan(d, dot / len);
      const V term = gamma * (nx * crossX + ny * crossY + nz * crossZ) / len;
      sum = sum + hn::IfThenElseZero(some, term);
    }
    V f = hn::Abs(sum) * inv2Pi;
    f = hn::IfThenElse(allAbove, f, hn::IfThenElseZero(hn::Not(allBelow), minusOne));
    f = hn::IfThenElseZero(inFront, f);
    hn::StoreU(f, d, F + i);
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::global::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::global::detail {
HWY_EXPORT(TriangleFormFactorsKernel);

void triangleFormFactors(const ReceiverArrays& r, std::size_t count,
                         const std::array<glm::dvec3, 3>& corner, const glm::dvec3& front,
                         double* F) {
  HWY_DYNAMIC_DISPATCH(TriangleFormFactorsKernel)(r, count, corner, front, F);
}
}  // namespace lightlab::global::detail
#endif  // HWY_ONCE
