#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/span.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>

#include "lightlab/raster/compress-inl.h"
#include "lightlab/raster/span.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<DF>;
using DU = hn::RebindToUnsigned<DF>;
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

// The group loop shared by both kernels: the covered run of each row, depth from the plane, the
// depth test and write, then `shade.group(y, x, pass, b1, b2)` for the pixels from x whose
// passing lanes are `pass` (b1, b2: the renormalized perspective weights, computed when
// `weighted`). `shade.row(y)` comes before a row's groups.
// The lanes that passed, stored: a whole vector by a plain store when all did (the usual case
// inside a triangle; AVX2's masked store is slow on some CPUs, AMD's Zen 1-3 among them), else
// masked.
template <class D>
HWY_INLINE void storePassed(D d, hn::Vec<D> v, hn::Mask<D> pass, hn::TFromD<D>* p) {
  if (hn::AllTrue(d, pass)) {
    hn::StoreU(v, d, p);
  } else {
    hn::BlendedStore(v, pass, d, p);
  }
}

template <class Shade>
HWY_INLINE std::size_t forEachGroup(const SpanJob& j, bool weighted, Shade& shade) {
  const DF df;
  const DI di;
  const std::size_t lanes = hn::Lanes(df);
  const VF iota = hn::Iota(df, 0.0f);
  const VF zdx = hn::Set(df, j.depthPlane.dx);
  VF px[3], pz[3], invW[3];
  for (int k = 0; k < 3; ++k) {
    px[k] = hn::Set(df, j.plane[k].x);
    pz[k] = hn::Set(df, j.plane[k].z * 1.0f);
    invW[k] = hn::Set(df, j.invW[k]);
  }
  const VF zero = hn::Zero(df), half = hn::Set(df, 0.5f), one = hn::Set(df, 1.0f);
  const int refX = j.depthPlane.refX;
  std::size_t count = 0;
  forEachCoveredRow(*j.triangle, j.x0, j.y0, j.x1, j.y1, [&](int y, int first, int last) {
    count += std::size_t(last - first + 1);
    const VF rowZ = hn::Set(df, depthRow(j.depthPlane, y));
    shade.row(y);
    const float cy = float(y) + 0.5f;
    VF yTerm[3];
    for (int k = 0; k < 3; ++k) yTerm[k] = hn::Set(df, j.plane[k].y * cy);
    float* depthRowAt = j.depth + std::size_t(y) * j.stride;
    for (int x = first; x <= last; x += int(lanes)) {
      const std::size_t n = std::min(lanes, std::size_t(last - x + 1));
      const MF covered = hn::FirstN(df, n);
      // Small integers: fx is exact in every lane, as the one-pixel path's float(x − refX).
      const VF fx = hn::Set(df, float(x - refX)) + iota;
      const VF z = zdx * fx + rowZ;
      MF pass = covered;
      if (j.depthTest) {
        float* depthAt = depthRowAt + x;
        const VF stored = hn::MaskedLoad(covered, df, depthAt);
        pass = hn::And(pass, depthPasses(j.depthFunc, z, stored));
        if (hn::AllFalse(df, pass)) continue;
        if (j.depthWrite) storePassed(df, z, pass, depthAt);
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
      shade.group(y, x, pass, b1, b2);
    }
  });
  return count;
}

template <bool kPerspective>
struct SmoothShade {
  explicit SmoothShade(const SpanJob& job) : j(job) {
    const DF df;
    const SmoothColors& s = j.colors;
    for (int c = 0; c < s.channels; ++c) {
      dx[c] = hn::Set(df, s.dx[c]);
      base[c] = hn::Set(df, s.base[c]);
    }
    ddx = hn::Set(df, s.ddx);
  }
  void row(int y) {
    const DF df;
    const SmoothColors& s = j.colors;
    const int fy = y - s.refY;
    for (int c = 0; c < s.channels; ++c) rowC[c] = hn::Set(df, s.row(c, fy));
    rowD = hn::Set(df, s.denominatorRow(fy));
  }
  void group(int y, int x, const MF& pass, const VF&, const VF&) {
    const DF df;
    const DU du;
    const VF fx = hn::Set(df, float(x - j.colors.refX)) + hn::Iota(df, 0.0f);
    VF color[SmoothColors::kMaxChannels];
    const int channels = j.colors.channels;
    if (kPerspective) {
      const VF r = hn::Set(df, 1.0f) / (ddx * fx + rowD);
      for (int c = 0; c < channels; ++c) color[c] = base[c] + (dx[c] * fx + rowC[c]) * r;
    } else {
      for (int c = 0; c < channels; ++c) color[c] = dx[c] * fx + rowC[c];
    }
    if (channels > 4) {
      for (int c = 0; c < 3; ++c) color[c] = color[c] + color[4 + c];
    }
    const auto rgba =
        hn::Or(hn::Or(unorm8(color[0]), hn::ShiftLeft<8>(unorm8(color[1]))),
               hn::Or(hn::ShiftLeft<16>(unorm8(color[2])), hn::ShiftLeft<24>(unorm8(color[3]))));
    storePassed(du, rgba, hn::RebindMask(du, pass),
                j.color + std::size_t(y) * j.stride + std::size_t(x));
  }
  const SpanJob& j;
  VF dx[SmoothColors::kMaxChannels], base[SmoothColors::kMaxChannels];
  VF rowC[SmoothColors::kMaxChannels];
  VF ddx, rowD;
};

struct FlatShade {
  explicit FlatShade(const SpanJob& job) : j(job), rgba(hn::Set(DU(), job.flatColor)) {}
  void row(int) {}
  void group(int y, int x, const MF& pass, const VF&, const VF&) {
    const DU du;
    storePassed(du, rgba, hn::RebindMask(du, pass),
                j.color + std::size_t(y) * j.stride + std::size_t(x));
  }
  const SpanJob& j;
  hn::Vec<DU> rgba;
};

std::size_t SpanKernel(const SpanJob& job) {
  // Everything loop-invariant in registers (the job is not reread: stores to the buffers could
  // alias it as far as the compiler knows).
  const SpanJob j = job;
  if (j.flat) {
    FlatShade shade(j);
    return forEachGroup(j, false, shade);
  }
  if (j.colors.perspective) {
    SmoothShade<true> shade(j);
    return forEachGroup(j, false, shade);
  }
  SmoothShade<false> shade(j);
  return forEachGroup(j, false, shade);
}

struct PerPixelShade {
  PerPixelShade(const PerPixelJob& job, FragmentSink& fragments)
      : j(job), sink(fragments), attributes(job.textured ? 12 : 10) {
    const DF df;
    for (int c = 0; c < attributes; ++c) {
      a0[c] = hn::Set(df, j.attributes[0][c]);
      d1[c] = hn::Set(df, j.attributes[1][c] - j.attributes[0][c]);
      d2[c] = hn::Set(df, j.attributes[2][c] - j.attributes[0][c]);
    }
  }
  void row(int) {}
  void group(int y, int x, const MF& pass, const VF& b1, const VF& b2) {
    const DF df;
    const DU du;
    const DI di;
    VF a[12];
    for (int c = 0; c < attributes; ++c) a[c] = a0[c] + d1[c] * b1 + d2[c] * b2;
    // The normal renormalized: n / |n|, unless |n| is 0.
    const VF len = hn::Sqrt(a[3] * a[3] + a[4] * a[4] + a[5] * a[5]);
    const auto positive = len > hn::Zero(df);
    for (int c = 3; c < 6; ++c) a[c] = hn::IfThenElse(positive, a[c] / len, a[c]);
    const std::size_t at = sink.count;
    const auto pixel = hn::BitCast(
        du, hn::Iota(di, std::int32_t(std::size_t(y) * j.span.stride + std::size_t(x))));
    const CompressLanes<DF> passed(df, pass);
    passed.store(du, pixel, sink.pixel + at);
    const std::size_t added = passed.count();
    for (int c = 0; c < 10; ++c) passed.store(df, a[c], sink.in[c] + at);
    if (j.textured) {
      for (int c = 0; c < 2; ++c) passed.store(df, a[10 + c], sink.st[c] + at);
    }
    sink.count = at + added;
    if (sink.count + hn::Lanes(df) > FragmentSink::kCapacity) sink.full(sink.context);
  }
  const PerPixelJob& j;
  FragmentSink& sink;
  const int attributes;
  VF a0[12], d1[12], d2[12];
};

std::size_t PerPixelSpanKernel(const PerPixelJob& job, FragmentSink& sink) {
  const PerPixelJob j = job;
  PerPixelShade shade(j, sink);
  return forEachGroup(j.span, true, shade);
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
