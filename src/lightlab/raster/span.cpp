#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/span.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cstring>

#include "lightlab/raster/span.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Edge values in double lanes, everything else in float lanes of the same count.
using DD = hn::ScalableTag<double>;
using DF = hn::Rebind<float, DD>;
using DI = hn::Rebind<std::int32_t, DD>;
using DU = hn::Rebind<std::uint32_t, DD>;
using VF = hn::Vec<DF>;
using MF = hn::Mask<DF>;

HWY_INLINE MF depthPasses(DepthFunc f, const VF& z, const VF& stored) {
  const DF df;
  switch (f) {
    case DepthFunc::Never:
      return hn::FirstN(df, 0);
    case DepthFunc::Less:
      return z < stored;
    case DepthFunc::Equal:
      return z == stored;
    case DepthFunc::LessEqual:
      return z <= stored;
    case DepthFunc::Greater:
      return z > stored;
    case DepthFunc::NotEqual:
      return z != stored;
    case DepthFunc::GreaterEqual:
      return z >= stored;
    case DepthFunc::Always:
      break;
  }
  return hn::FirstN(df, hn::Lanes(df));
}

// std::clamp(c, 0, 1) · 255 rounded to nearest even, as toUnorm8's lrint: adding 1.5·2^23 leaves
// that integer in the low mantissa bits (whose low byte is 0 for 1.5·2^23 itself). A NaN channel
// gives 0, as the scalar conversion's low byte: Max(NaN, 0) is 0 on x86, and where a target keeps
// the NaN, NaN's low mantissa byte is 0 too.
HWY_INLINE hn::Vec<DU> unorm8(const VF& c) {
  const DF df;
  const VF clamped = hn::Min(hn::Max(c, hn::Zero(df)), hn::Set(df, 1.0f));
  return hn::And(hn::BitCast(DU(), clamped * hn::Set(df, 255.0f) + hn::Set(df, 12582912.0f)),
                 hn::Set(DU(), 0xffu));
}

// The group loop shared by both kernels: coverage from the edge values, depth, the depth test and
// write, then `shade(x, n, pass, b1, b2)` for the group of n pixels from x whose passing lanes
// are `pass` (b1, b2: the renormalized perspective weights, computed when `weighted`).
template <class Shade>
HWY_INLINE std::size_t forEachGroup(const SpanJob& j, bool weighted, Shade&& shade) {
  const DD dd;
  const DF df;
  const DI di;
  using VD = hn::Vec<DD>;
  const std::size_t lanes = hn::Lanes(dd);
  const VD iota = hn::Iota(dd, 0.0);
  VD stepLanes[3], bias[3];
  VF zk[3], px[3], pz[3], invW[3];
  for (int k = 0; k < 3; ++k) {
    stepLanes[k] = iota * hn::Set(dd, j.stepX[k]);
    bias[k] = hn::Set(dd, j.bias[k]);
    zk[k] = hn::Set(df, j.z[k]);
    px[k] = hn::Set(df, j.plane[k].x);
    pz[k] = hn::Set(df, j.plane[k].z * 1.0f);
    invW[k] = hn::Set(df, j.invW[k]);
  }
  const VF invArea2 = hn::Set(df, j.invArea2);
  const VF zero = hn::Zero(df), half = hn::Set(df, 0.5f), one = hn::Set(df, 1.0f);
  std::size_t count = 0;
  HWY_ALIGN float depthBuffer[hn::MaxLanes(df)];
  for (int y = j.y0; y <= j.y1; ++y) {
    const double dy = double(y - j.y0);
    const double rowEdge[3] = {j.edge[0] + j.stepY[0] * dy, j.edge[1] + j.stepY[1] * dy,
                               j.edge[2] + j.stepY[2] * dy};
    const float cy = float(y) + 0.5f;
    VF yTerm[3];
    for (int k = 0; k < 3; ++k) yTerm[k] = hn::Set(df, j.plane[k].y * cy);
    float* depthRow = j.depth + std::size_t(y) * j.stride;
    for (int x = j.x0; x <= j.x1; x += int(lanes)) {
      const std::size_t n = std::min(lanes, std::size_t(j.x1 - x + 1));
      const double dx = double(x - j.x0);
      VD e[3];
      auto covered = hn::FirstN(dd, n);
      for (int k = 0; k < 3; ++k) {
        e[k] = hn::Set(dd, rowEdge[k] + j.stepX[k] * dx) + stepLanes[k];
        covered = hn::And(covered, e[k] + bias[k] >= hn::Zero(dd));
      }
      if (hn::AllFalse(dd, covered)) continue;
      count += hn::CountTrue(dd, covered);
      const MF coveredF = hn::DemoteTo(df, hn::IfThenElseZero(covered, hn::Set(dd, 1.0))) > zero;
      const VF z = (hn::DemoteTo(df, e[0]) * zk[0] + hn::DemoteTo(df, e[1]) * zk[1] +
                    hn::DemoteTo(df, e[2]) * zk[2]) *
                   invArea2;
      float* depthAt = depthRow + x;
      const bool full = n == lanes;
      MF pass = coveredF;
      if (j.depthTest) {
        if (!full) std::memcpy(depthBuffer, depthAt, n * sizeof(float));
        const VF stored = full ? hn::LoadU(df, depthAt) : hn::Load(df, depthBuffer);
        pass = hn::And(pass, depthPasses(j.depthFunc, z, stored));
        if (hn::AllFalse(df, pass)) continue;
        if (j.depthWrite) {
          const VF written = hn::IfThenElse(pass, z, stored);
          if (full) {
            hn::StoreU(written, df, depthAt);
          } else {
            hn::Store(written, df, depthBuffer);
            std::memcpy(depthAt, depthBuffer, n * sizeof(float));
          }
        }
      }
      VF b1 = zero, b2 = zero;
      if (weighted) {
        const VF cx = hn::ConvertTo(df, hn::Iota(di, x)) + half;
        VF b[3];
        for (int k = 0; k < 3; ++k) b[k] = (px[k] * cx + yTerm[k] + pz[k]) * invW[k];
        const VF sum = one / (b[0] + b[1] + b[2]);
        b1 = b[1] * sum;
        b2 = b[2] * sum;
      }
      shade(y, x, n, pass, b1, b2);
    }
  }
  return count;
}

std::size_t SpanKernel(const SpanJob& job) {
  const DF df;
  const DU du;
  // Everything loop-invariant in registers (the job is not reread: stores to the buffers could
  // alias it as far as the compiler knows).
  const SpanJob j = job;
  // Colours as a0 + (a1 − a0)·b1 + (a2 − a0)·b2, the one-pixel path's order.
  VF a0[7], d1[7], d2[7];
  for (int c = 0; c < 7; ++c) {
    const float v0 = c < 4 ? j.primary[0][c] : j.secondary[0][c - 4];
    const float v1 = c < 4 ? j.primary[1][c] : j.secondary[1][c - 4];
    const float v2 = c < 4 ? j.primary[2][c] : j.secondary[2][c - 4];
    a0[c] = hn::Set(df, v0);
    d1[c] = hn::Set(df, v1 - v0);
    d2[c] = hn::Set(df, v2 - v0);
  }
  const VF zero = hn::Zero(df);
  // A secondary colour that is zero at every vertex adds exactly zero (up to the sign of a zero
  // primary channel, which the 8-bit conversion does not see): skip it.
  bool secondary = false;
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < 3; ++c) secondary = secondary || j.secondary[k][c] != 0.0f;
  }
  const bool colorSum = j.colorSum && secondary;
  const int channels = colorSum ? 7 : 4;
  HWY_ALIGN std::uint32_t colorBuffer[hn::MaxLanes(du)];
  return forEachGroup(
      j, !j.flat, [&](int y, int x, std::size_t n, const MF& pass, const VF& b1, const VF& b2) {
        VF color[7];
        if (j.flat) {
          for (int c = 0; c < channels; ++c) color[c] = a0[c];
        } else {
          for (int c = 0; c < channels; ++c) color[c] = a0[c] + d1[c] * b1 + d2[c] * b2;
        }
        if (colorSum) {
          for (int c = 0; c < 3; ++c) color[c] = color[c] + color[4 + c];
          color[3] = color[3] + zero;
        }
        const auto rgba = hn::Or(
            hn::Or(unorm8(color[0]), hn::ShiftLeft<8>(unorm8(color[1]))),
            hn::Or(hn::ShiftLeft<16>(unorm8(color[2])), hn::ShiftLeft<24>(unorm8(color[3]))));
        std::uint32_t* colorAt = j.color + std::size_t(y) * j.stride + std::size_t(x);
        const auto passU = hn::RebindMask(du, pass);
        if (n == hn::Lanes(du)) {
          hn::StoreU(hn::IfThenElse(passU, rgba, hn::LoadU(du, colorAt)), du, colorAt);
        } else {
          std::memcpy(colorBuffer, colorAt, n * sizeof(std::uint32_t));
          hn::Store(hn::IfThenElse(passU, rgba, hn::Load(du, colorBuffer)), du, colorBuffer);
          std::memcpy(colorAt, colorBuffer, n * sizeof(std::uint32_t));
        }
      });
}

std::size_t PerPixelSpanKernel(const PerPixelJob& job, FragmentSink& sink) {
  const DF df;
  const DU du;
  const DI di;
  const PerPixelJob j = job;
  const int attributes = j.textured ? 12 : 10;
  VF a0[12], d1[12], d2[12];
  for (int c = 0; c < attributes; ++c) {
    a0[c] = hn::Set(df, j.attributes[0][c]);
    d1[c] = hn::Set(df, j.attributes[1][c] - j.attributes[0][c]);
    d2[c] = hn::Set(df, j.attributes[2][c] - j.attributes[0][c]);
  }
  const VF zero = hn::Zero(df);
  const std::size_t lanes = hn::Lanes(df);
  return forEachGroup(
      j.span, true, [&](int y, int x, std::size_t, const MF& pass, const VF& b1, const VF& b2) {
        VF a[12];
        for (int c = 0; c < attributes; ++c) a[c] = a0[c] + d1[c] * b1 + d2[c] * b2;
        // The normal renormalized: n / |n|, unless |n| is 0.
        const VF len = hn::Sqrt(a[3] * a[3] + a[4] * a[4] + a[5] * a[5]);
        const auto positive = len > zero;
        for (int c = 3; c < 6; ++c) a[c] = hn::IfThenElse(positive, a[c] / len, a[c]);
        const std::size_t at = sink.count;
        const auto pixel = hn::BitCast(
            du, hn::Iota(di, std::int32_t(std::size_t(y) * j.span.stride + std::size_t(x))));
        const std::size_t added =
            hn::CompressStore(pixel, hn::RebindMask(du, pass), du, sink.pixel + at);
        for (int c = 0; c < 10; ++c) hn::CompressStore(a[c], pass, df, sink.in[c] + at);
        if (j.textured) {
          for (int c = 0; c < 2; ++c) hn::CompressStore(a[10 + c], pass, df, sink.st[c] + at);
        }
        sink.count = at + added;
        if (sink.count + lanes > FragmentSink::kCapacity) sink.full(sink.context);
      });
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::raster::detail {
HWY_EXPORT(SpanKernel);
HWY_EXPORT(PerPixelSpanKernel);

std::size_t rasterizeSpan(const SpanJob& job) {
  return HWY_DYNAMIC_DISPATCH(SpanKernel)(job);
}

std::size_t rasterizePerPixelSpan(const PerPixelJob& job, FragmentSink& sink) {
  return HWY_DYNAMIC_DISPATCH(PerPixelSpanKernel)(job, sink);
}
}  // namespace lightlab::raster::detail
#endif  // HWY_ONCE
