#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/cluster_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "lightlab/raster/cluster_lanes.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<double>;
using DI = hn::RebindToSigned<D>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;

// ClusterBounds' fields, in doubles from its start.
static_assert(sizeof(glm::dvec3) == 3 * sizeof(double));
constexpr std::size_t kCenter = offsetof(ClusterBounds, center) / sizeof(double);
constexpr std::size_t kRadius = offsetof(ClusterBounds, radius) / sizeof(double);
constexpr std::size_t kAxis = offsetof(ClusterBounds, axis) / sizeof(double);
constexpr std::size_t kCosCone = offsetof(ClusterBounds, cosCone) / sizeof(double);
constexpr std::size_t kSinCone = offsetof(ClusterBounds, sinCone) / sizeof(double);
constexpr std::size_t kMinNormal = offsetof(ClusterBounds, minNormal) / sizeof(double);
constexpr std::size_t kThickness = offsetof(ClusterBounds, thickness) / sizeof(double);
constexpr std::size_t kMaxEdge = offsetof(ClusterBounds, maxEdge) / sizeof(double);

// std::max(a, b) as <algorithm> defines it (a unless a < b), NaN operands included; hn::Max
// is the instruction's choice.
HWY_INLINE V maxOf(V a, V b) {
  return hn::IfThenElse(hn::Lt(a, b), b, a);
}

// The lanes' clusterVerdict, operation for operation (clusters.cpp): every branch's values are
// computed in every lane, and each lane takes its own branch's verdict.
void ClusterVerdictsKernel(const ClusterFrame& f, BoundsTable table, const std::uint32_t* indices,
                           const bool* knownInside, std::size_t n, Verdict* out) {
  const D d;
  const DI di;
  const std::size_t lanes = hn::Lanes(d);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
  auto at = [&](const glm::dvec4& r, const V(&p)[3]) {
    return hn::Set(d, r.x) * p[0] + hn::Set(d, r.y) * p[1] + hn::Set(d, r.z) * p[2] +
           hn::Set(d, r.w);
  };
  auto verdict = [&](Verdict v) { return hn::Set(d, double(int(v))); };
  HWY_ALIGN std::int64_t index[HWY_MAX_BYTES / sizeof(double)];
  HWY_ALIGN double verdicts[HWY_MAX_BYTES / sizeof(double)];
  HWY_ALIGN double known[HWY_MAX_BYTES / sizeof(double)];
  for (std::size_t first = 0; first < n; first += lanes) {
    const std::size_t here = std::min(lanes, n - first);
    // Lanes past n repeat the chunk's first item.
    for (std::size_t j = 0; j < lanes; ++j) {
      const std::size_t k = first + (j < here ? j : 0);
      index[j] = std::int64_t((indices != nullptr ? std::size_t(indices[k]) : k) * table.stride);
      known[j] = knownInside != nullptr && knownInside[k] ? 1.0 : 0.0;
    }
    const hn::Vec<DI> at0 = hn::Load(di, index);
    auto field = [&](std::size_t offset) { return hn::GatherIndex(d, table.base + offset, at0); };
    const V o[3] = {field(kCenter), field(kCenter + 1), field(kCenter + 2)};
    const V r = field(kRadius);
    const V x = at(f.rx, o), y = at(f.ry, o), w = at(f.rw, o);
    const V dx = r * hn::Set(d, f.lx), dy = r * hn::Set(d, f.ly), dw = r * hn::Set(d, f.lw);
    // errorOf: |projection|·|modelview| · (|o| + r, 1) (glm's order: columns 0 + 1, 2 + 3),
    // and 32u of it.
    V bound[4], err[4];
    {
      const V a[3] = {hn::Abs(o[0]) + r, hn::Abs(o[1]) + r, hn::Abs(o[2]) + r};
      const V e = hn::Set(d, 32.0 * kU);
      for (int k = 0; k < 4; ++k) {
        const V m0 = hn::Set(d, f.absolute[0][k]) * a[0];
        const V m1 = hn::Set(d, f.absolute[1][k]) * a[1];
        const V m2 = hn::Set(d, f.absolute[2][k]) * a[2];
        const V m3 = hn::Set(d, f.absolute[3][k]) * one;
        bound[k] = (m0 + m1) + (m2 + m3);
        err[k] = e * bound[k];
      }
    }
    // The outcode planes, where no group said inside.
    const M unknown = hn::Eq(hn::Load(d, known), zero);
    M outside = hn::MaskFromVec(zero), straddle = hn::MaskFromVec(zero);
    if (!hn::AllFalse(d, unknown)) {
      const V z = at(f.rz, o);
      const V four = hn::Set(d, 4.0 * kU), G = hn::Set(d, f.G);
      const V zw = (err[2] + err[3]) + four * (bound[2] + bound[3]);
      const V gx = (G * err[3] + err[0]) + four * (G * bound[3] + bound[0]);
      const V gy = (G * err[3] + err[1]) + four * (G * bound[3] + bound[1]);
      const V centre[6] = {z + w, w - z, G * w - x, G * w + x, G * w - y, G * w + y};
      const V slack[6] = {zw, zw, gx, gx, gy, gy};
      M notInside = hn::MaskFromVec(zero);
      for (int k = 0; k < 6; ++k) {
        const V spread = r * hn::Set(d, f.planeLength[k]);
        outside = hn::Or(outside, hn::Lt((centre[k] + spread) + slack[k], zero));
        notInside = hn::Or(notInside, hn::Not(hn::Gt((centre[k] - spread) - slack[k], zero)));
      }
      outside = hn::And(outside, unknown);
      straddle = hn::AndNot(outside, hn::And(notInside, unknown));
    }
    V result;
    if (!f.facing) {
      result = verdict(Verdict::kKeepAll);
    } else {
      // The facing test: n̂·(ū − u₃·p0) on the culled side, from along the axis and across it.
      const V axis[3] = {field(kAxis), field(kAxis + 1), field(kAxis + 2)};
      const V cosCone = field(kCosCone), sinCone = field(kSinCone);
      const V minNormal = field(kMinNormal), thickness = field(kThickness);
      const V maxEdge = field(kMaxEdge);
      const V u3 = hn::Set(d, f.u3), minusTau = hn::Set(d, -f.tau);
      const V v[3] = {minusTau * (hn::Set(d, f.uBar.x) - u3 * o[0]),
                      minusTau * (hn::Set(d, f.uBar.y) - u3 * o[1]),
                      minusTau * (hn::Set(d, f.uBar.z) - u3 * o[2])};
      const V along = axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2];
      const V wobble = hn::Set(d, std::abs(f.u3)) * thickness;
      // along ≤ 0 (or NaN): kept whole where no normal of the cone reaches the culled side.
      const V vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      const V acrossAway = hn::Sqrt(maxOf(zero, vv - along * along) + hn::Set(d, 1e-12) * vv);
      const M keepAll = hn::Lt(along * cosCone + acrossAway * sinCone + wobble, zero);
      // along > 0: culled where the area's lower bound clears the float area's margin.
      const V c[3] = {axis[1] * v[2] - v[1] * axis[2], axis[2] * v[0] - v[2] * axis[0],
                      axis[0] * v[1] - v[0] * axis[1]};
      const V across = hn::Sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      const V g = along * cosCone - across * sinCone - wobble;
      const V wMin = w - dw - err[3], wMax = w + dw + err[3];
      const V lower = hn::Set(d, f.W * f.H * 0.25) * minNormal * g;
      const V invW = one / wMin;
      const V ndcX = (hn::Abs(x) + dx) * invW, ndcY = (hn::Abs(y) + dy) * invW;
      const V half = hn::Set(d, 0.5);
      const V mx = hn::Set(d, f.vx) + hn::Set(d, f.W) * (ndcX + one) * half;
      const V my = hn::Set(d, f.vy) + hn::Set(d, f.H) * (ndcY + one) * half;
      const V big = maxOf(mx, my);
      const V lw = hn::Set(d, f.lw);
      const V edge = (hn::Set(d, f.W * 0.5) * (hn::Set(d, f.lx) + ndcX * lw) +
                      hn::Set(d, f.H * 0.5) * (hn::Set(d, f.ly) + ndcY * lw)) *
                     maxEdge * invW;
      const V ndcMax = maxOf(ndcX, ndcY);
      const V ndcError =
          (maxOf(err[0], err[1]) + ndcMax * err[3]) * invW + hn::Set(d, 4.0 * kU) * ndcMax;
      const V delta = hn::Set(d, (f.W + f.H) * 0.5) * ndcError +
                      hn::Set(d, 8.0 * kU) * (hn::Set(d, f.W + f.H + f.vx + f.vy) + big);
      const V margin =
          hn::Set(d, 1.01 * kU) * (hn::Set(d, 6.0) * mx * my + hn::Set(d, 18.0) * big * edge) +
          hn::Set(d, 12.0) * edge * delta;
      const M culled =
          hn::And(hn::And(hn::And(hn::Gt(g, zero), hn::Gt(minNormal, zero)), hn::Gt(wMin, zero)),
                  hn::And(hn::Gt(lower, margin * wMax * wMax * wMax), hn::IsFinite(lower)));
      const M towards = hn::Gt(along, zero);
      result = hn::IfThenElse(hn::And(towards, culled), verdict(Verdict::kCulled),
                              verdict(Verdict::kInside));
      result = hn::IfThenElse(hn::AndNot(towards, keepAll), verdict(Verdict::kKeepAll), result);
      result = hn::IfThenElse(hn::Gt(cosCone, zero), result, verdict(Verdict::kInside));
    }
    result = hn::IfThenElse(straddle, verdict(Verdict::kStraddle), result);
    result = hn::IfThenElse(outside, verdict(Verdict::kOutside), result);
    hn::Store(result, d, verdicts);
    for (std::size_t j = 0; j < here; ++j) out[first + j] = Verdict(int(verdicts[j]));
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::raster::detail {
HWY_EXPORT(ClusterVerdictsKernel);

void clusterVerdicts(const ClusterFrame& f, BoundsTable table, const std::uint32_t* indices,
                     const bool* knownInside, std::size_t n, Verdict* out) {
  if (n != 0) HWY_DYNAMIC_DISPATCH(ClusterVerdictsKernel)(f, table, indices, knownInside, n, out);
}
}  // namespace lightlab::raster::detail
#endif  // HWY_ONCE
