#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/span.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <bit>
#include <cstdint>

#include "lightlab/lighting/simd.h"
#include "lightlab/raster/blend-inl.h"
#include "lightlab/raster/compress-inl.h"
#include "lightlab/raster/fog-inl.h"
#include "lightlab/raster/rgba8-inl.h"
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

// Blending or the logical operation (ops) of the words `src` for the lanes `pass` of the pixels
// at p, whose words are read (the lanes of a group are inside the framebuffer's row).
HWY_INLINE hn::Vec<DU> withOps(const FragmentOps& ops, hn::Vec<DU> src, hn::Mask<DU> pass,
                               const std::uint32_t* p) {
  const DU du;
  const hn::Vec<DU> dst = hn::AllTrue(du, pass) ? hn::LoadU(du, p) : hn::MaskedLoad(pass, du, p);
  return ops.logicOpEnabled ? logicOpWords(du, ops.logicOp, src, dst)
                            : blendWords(du, ops.blend, src, dst);
}

// The depth tests the group loop is specialized on: the usual functions get their comparison
// inlined, the rest (and no test) a switch per group.
// Owner: no depth test or write; the pixels whose owner entry is the job's (SpanJob::owner).
enum class DepthMode { Less, LessEqual, Any, Owner };

template <DepthMode kMode>
HWY_INLINE MF depthPassesIn(DepthFunc f, const VF& z, const VF& stored) {
  if constexpr (kMode == DepthMode::Less) {
    return z < stored;
  } else if constexpr (kMode == DepthMode::LessEqual) {
    return z <= stored;
  } else {
    return depthPasses(f, z, stored);
  }
}

// One row's groups for forEachGroup: the covered run [first, last] of row y, depth from the
// plane, the depth test and write, then `row.group(x, xs, pass, b1, b2)` for the pixels from x
// (xs: their x in float) whose passing lanes are `pass` (b1, b2: the renormalized perspective
// weights, computed when `kWeighted`), where `row = shade->row(y)` is made first. Adds the run's
// pixels to `count`.
//
// Codegen: it works on locals only — the job's fields, the planes and the shade's row state are
// copied in — because a store through the depth or colour pointer could alias anything reached
// through a reference, and the compiler would reload it after every store. (kWeighted is a
// template parameter: as a capture of the row lambda, it was tested at every group.) Forced
// inline (LIGHTLAB_KERNEL_INLINE) as the lambda it was.
template <DepthMode kMode, bool kWeighted, class Shade>
LIGHTLAB_KERNEL_INLINE inline void groupsOfRow(const SpanJob* job, Shade* shadePtr, int y,
                                               int first, int last, std::size_t& count) {
  const DF df;
  const std::size_t lanes = hn::Lanes(df);
  const SpanJob& jr = *job;
  count += std::size_t(last - first + 1);
  const bool depthTest = kMode != DepthMode::Owner && (kMode != DepthMode::Any || jr.depthTest);
  const bool depthWrite = jr.depthWrite;
  const DepthFunc depthFunc = jr.depthFunc;
  const VF iota = hn::Iota(df, 0.0f);
  const VF zdx = hn::Set(df, jr.depthPlane.dx);
  const VF rowZ = hn::Set(df, depthRow(jr.depthPlane, y));
  const int refX = jr.depthPlane.refX;
  float* const depthRowAt = jr.depth + std::size_t(y) * jr.stride;
  const std::uint32_t* const ownerRowAt =
      kMode == DepthMode::Owner ? jr.owner + std::size_t(y - jr.ownerY0) * jr.ownerStride : nullptr;
  const int ownerX0 = jr.ownerX0;
  const std::uint32_t ownerId = jr.ownerId;
  VF px[3], yTerm[3], invW[3];
  if constexpr (kWeighted) {
    const float cy = float(y) + 0.5f;
    for (int k = 0; k < 3; ++k) {
      px[k] = hn::Set(df, jr.plane[k].x);
      // Added in the order of the one-pixel path: (px·cx + py·cy) + pz.
      yTerm[k] = hn::Set(df, jr.plane[k].y * cy);
      invW[k] = hn::Set(df, jr.invW[k]);
    }
  }
  const float pz[3] = {jr.plane[0].z, jr.plane[1].z, jr.plane[2].z};
  auto row = shadePtr->row(y);
  // Small integers, exact in float: the pixels' x (stepped by the lanes: still
  // exact) and so fx = x − refX in every lane, as the one-pixel path's
  // float(x − refX) (docs/performance.md: why they are stepped, not converted).
  const VF step = hn::Set(df, float(lanes));
  const VF depthRef = hn::Set(df, float(refX));
  VF xs = hn::Set(df, float(first)) + iota;
  // The group at x: whole (every lane covered) or the row's last, partial one.
  auto group = [&](int x, bool full) LIGHTLAB_KERNEL_INLINE {
    const MF covered = hn::FirstN(df, full ? lanes : std::size_t(last - x + 1));
    const VF fx = xs - depthRef;
    const VF z = zdx * fx + rowZ;
    MF pass = covered;
    if constexpr (kMode == DepthMode::Owner) {
      const DU du;
      const std::uint32_t* at = ownerRowAt + (x - ownerX0);
      const auto ids =
          full ? hn::LoadU(du, at) : hn::MaskedLoad(hn::RebindMask(du, covered), du, at);
      const MF mine = hn::RebindMask(df, hn::Eq(ids, hn::Set(du, ownerId)));
      pass = full ? mine : hn::And(covered, mine);
      if (hn::AllFalse(df, pass)) return;
    }
    if (depthTest) {
      float* depthAt = depthRowAt + x;
      const VF stored = full ? hn::LoadU(df, depthAt) : hn::MaskedLoad(covered, df, depthAt);
      const MF passed = depthPassesIn<kMode>(depthFunc, z, stored);
      pass = full ? passed : hn::And(pass, passed);
      if (hn::AllFalse(df, pass)) return;
      if (depthWrite) storePassed(df, z, pass, depthAt);
    }
    VF b1 = hn::Zero(df), b2 = hn::Zero(df);
    if constexpr (kWeighted) {
      const VF cx = xs + hn::Set(df, 0.5f);
      VF b[3];
      for (int k = 0; k < 3; ++k) {
        b[k] = (px[k] * cx + yTerm[k] + hn::Set(df, pz[k])) * invW[k];
      }
      const VF sum = hn::Set(df, 1.0f) / (b[0] + b[1] + b[2]);
      b1 = b[1] * sum;
      b2 = b[2] * sum;
    }
    row.group(x, xs, pass, b1, b2);
  };
  int x = first;
  for (; x + int(lanes) - 1 <= last; x += int(lanes), xs = xs + step) group(x, true);
  if (x <= last) group(x, false);
}

// coveredRuns for the kernels, the same runs: where the rectangle is at most 8 pixels wide,
// each row's coverage comes as 8 bits from its edge values in 64-bit lanes (the value at pixel
// c is value + c·stepX, stepped by stepY per row, as the scalar walk adds them), without a
// branch per pixel (whether a small triangle covers a pixel centre is as good as random: a
// branch on it is mispredicted often); wider ones by setup.h's divisions. An inactive edge is 0
// and never negative. (A triangle is convex: the covered bits of a row are one run.)
HWY_INLINE int CoveredRunsKernel(const FixedTriangle& t, int x0, int y0, int x1, int y1,
                                 CoveredRun* runs) {
  RowEdges r;
  if (!rowEdgesOf(t, x0, y0, x1, y1, r)) return 0;
  if (r.x1 - r.x0 >= 8) return coveredRunsOf(r, runs);
  const hn::CappedTag<std::int64_t, 8> d;
  using V = hn::Vec<decltype(d)>;
  constexpr std::size_t kLanes = hn::MaxLanes(d), kVectors = (8 + kLanes - 1) / kLanes;
  V e[3][kVectors], dy[3];
  for (int k = 0; k < 3; ++k) {
    HWY_ALIGN std::int64_t lane[kVectors * kLanes];
    for (std::size_t c = 0; c < kVectors * kLanes; ++c) {
      lane[c] = r.value[k] + std::int64_t(c) * r.stepX[k];
    }
    for (std::size_t v = 0; v < kVectors; ++v) e[k][v] = hn::Load(d, lane + v * kLanes);
    dy[k] = hn::Set(d, r.stepY[k]);
  }
  const std::uint32_t columns = (2u << (r.x1 - r.x0)) - 1;
  const V zero = hn::Zero(d);
  CoveredRun* end = runs;
  for (int y = r.y0; y <= r.y1; ++y) {
    std::uint32_t outside = 0;
    for (std::size_t v = 0; v < kVectors; ++v) {
      std::uint8_t bits[8];  // (StoreMaskBits may write up to 8 bytes)
      hn::StoreMaskBits(d, hn::Lt(hn::Or(hn::Or(e[0][v], e[1][v]), e[2][v]), zero), bits);
      outside |= std::uint32_t(bits[0]) << (v * kLanes);
      for (int k = 0; k < 3; ++k) e[k][v] = hn::Add(e[k][v], dy[k]);
    }
    const std::uint32_t in = ~outside & columns;
    if (in != 0) {
      *end++ = {y, r.x0 + std::countr_zero(in), r.x0 + 31 - std::countl_zero(in)};
    }
  }
  return int(end - runs);
}

// The group loop shared by both kernels: groupsOfRow for each row of the job's covered runs.
// Returns the number of covered pixels.
template <DepthMode kMode, bool kWeighted, class Shade>
HWY_INLINE std::size_t forEachGroup(const SpanJob& j, Shade& shade) {
  std::size_t count = 0;
  // The rows' covered runs, 64 rows at a time (CoveredRunsKernel), then each row here: setup.h's
  // row walk is baseline code, which cannot inline the row's SIMD body (docs/performance.md).
  constexpr int kRows = 64;
  CoveredRun runs[kRows];
  for (int y0 = j.y0; y0 <= j.y1; y0 += kRows) {
    const int n =
        CoveredRunsKernel(*j.triangle, j.x0, y0, j.x1, std::min(j.y1, y0 + kRows - 1), runs);
    for (int r = 0; r < n; ++r) {
      groupsOfRow<kMode, kWeighted>(&j, &shade, runs[r].y, runs[r].first, runs[r].last, count);
    }
  }
  return count;
}

// Gouraud colours, for `kChannels` channels (4: RGBA; 7: and the secondary RGB, added); with
// kOps blended (or the logical operation) as SpanJob::ops says.
template <bool kPerspective, int kChannels, bool kOps = false>
struct SmoothShade {
  explicit SmoothShade(const SpanJob& j)
      : s(j.colors), color(j.color), stride(j.stride), ops(kOps ? *j.ops : FragmentOps{}) {}
  // A row's state, by value (the loop keeps it in registers).
  struct Row {
    VF dx[kChannels], rowC[kChannels], base[kChannels];
    VF ddx, rowD;
    VF refXs;  // refX in every lane
    std::uint32_t* color;
    const FragmentOps* ops;
    void group(int x, const VF& xs, const MF& pass, const VF&, const VF&) const {
      const DF df;
      const DU du;
      const VF fx = xs - refXs;  // (exact, as float(x − refX) in each lane)
      VF c[kChannels];
      if constexpr (kPerspective) {
        const VF r = hn::Set(df, 1.0f) / (ddx * fx + rowD);
        for (int k = 0; k < kChannels; ++k) c[k] = base[k] + (dx[k] * fx + rowC[k]) * r;
      } else {
        for (int k = 0; k < kChannels; ++k) c[k] = dx[k] * fx + rowC[k];
      }
      if constexpr (kChannels > 4) {
        for (int k = 0; k < 3; ++k) c[k] = c[k] + c[4 + k];
      }
      hn::Vec<DU> words = packRgba8(df, c[0], c[1], c[2], c[3]);
      if constexpr (kOps) words = withOps(*ops, words, hn::RebindMask(du, pass), color + x);
      storePassed(du, words, hn::RebindMask(du, pass), color + x);
    }
  };
  Row row(int y) const {
    const DF df;
    Row r;
    const int fy = y - s.refY;
    for (int k = 0; k < kChannels; ++k) {
      r.dx[k] = hn::Set(df, s.dx[k]);
      r.rowC[k] = hn::Set(df, s.row(k, fy));
      r.base[k] = hn::Set(df, kPerspective ? s.base[k] : 0.0f);
    }
    r.ddx = hn::Set(df, s.ddx);
    r.rowD = hn::Set(df, s.denominatorRow(fy));
    r.color = color + std::size_t(y) * stride;
    r.refXs = hn::Set(df, float(s.refX));
    r.ops = &ops;
    return r;
  }
  const SmoothColors s;
  std::uint32_t* const color;
  const std::size_t stride;
  const FragmentOps ops;
};

template <bool kOps = false>
struct FlatShade {
  explicit FlatShade(const SpanJob& j)
      : word(j.flatColor), color(j.color), stride(j.stride), ops(kOps ? *j.ops : FragmentOps{}) {}
  struct Row {
    hn::Vec<DU> rgba;
    std::uint32_t* color;
    const FragmentOps* ops;
    void group(int x, const VF&, const MF& pass, const VF&, const VF&) const {
      const DU du;
      if constexpr (kOps) {
        storePassed(du, withOps(*ops, rgba, hn::RebindMask(du, pass), color + x),
                    hn::RebindMask(du, pass), color + x);
      } else {
        storePassed(du, rgba, hn::RebindMask(du, pass), color + x);
      }
    }
  };
  Row row(int y) const { return Row{hn::Set(DU(), word), color + std::size_t(y) * stride, &ops}; }
  const std::uint32_t word;
  std::uint32_t* const color;
  const std::size_t stride;
  const FragmentOps ops;
};

// Fogged flat and Gouraud colours (SpanJob::fog): each pixel's colour as FlatShade or
// SmoothShade computes it (the colour sum added), clamped and blended toward the fog colour by
// the factor of its fog coordinate, with the operations of Fragments::writeColor and fog.h's
// fogFactor and fogged, lane by lane.
struct FogShade {
  explicit FogShade(const SpanJob& j)
      : s(j.colors), flat(j.flat), c(*j.fog), color(j.color), stride(j.stride) {
    const DF df;
    for (int k = 0; k < 4; ++k) flatSum[k] = hn::Set(df, j.flatSum[k]);
    for (int k = 0; k < 3; ++k) fogColor[k] = hn::Set(df, j.fogColor[k]);
    z0 = hn::Set(df, j.fogZ[0]);
    dz1 = hn::Set(df, j.fogZ[1] - j.fogZ[0]);
    dz2 = hn::Set(df, j.fogZ[2] - j.fogZ[0]);
  }
  struct Row {
    const FogShade* shade;
    int fy;
    std::uint32_t* color;
    void group(int x, const VF& xs, const MF& pass, const VF& b1, const VF& b2) const {
      shade->group(color, fy, x, xs, pass, b1, b2);
    }
  };
  Row row(int y) const { return Row{this, y - s.refY, color + std::size_t(y) * stride}; }
  void group(std::uint32_t* rowColor, int fy, int x, const VF& xs, const MF& pass, const VF& b1,
             const VF& b2) const {
    const DF df;
    const DU du;
    VF ch[SmoothColors::kMaxChannels];
    if (flat) {
      for (int k = 0; k < 4; ++k) ch[k] = flatSum[k];
    } else {
      const VF fx = xs - hn::Set(df, float(s.refX));  // (exact, as float(x − refX))
      if (s.perspective) {
        const VF r =
            hn::Set(df, 1.0f) / (hn::Set(df, s.ddx) * fx + hn::Set(df, s.denominatorRow(fy)));
        for (int k = 0; k < s.channels; ++k) {
          ch[k] =
              hn::Set(df, s.base[k]) + (hn::Set(df, s.dx[k]) * fx + hn::Set(df, s.row(k, fy))) * r;
        }
      } else {
        for (int k = 0; k < s.channels; ++k) {
          ch[k] = hn::Set(df, s.dx[k]) * fx + hn::Set(df, s.row(k, fy));
        }
      }
      if (s.channels > 4) {
        for (int k = 0; k < 3; ++k) ch[k] = ch[k] + ch[4 + k];
      }
    }
    // The fog coordinate as fogCoordinate<3> interpolates it, and its factor.
    const VF f = fogFactorLanes(df, c, hn::Abs(z0 + dz1 * b1 + dz2 * b2));
    const VF g = hn::Set(df, 1.0f) - f;
    const VF zero = hn::Zero(df), one = hn::Set(df, 1.0f);
    for (int k = 0; k < 3; ++k) ch[k] = hn::Min(hn::Max(ch[k], zero), one) * f + fogColor[k] * g;
    ch[3] = hn::Min(hn::Max(ch[3], zero), one);
    storePassed(du, packRgba8(df, ch[0], ch[1], ch[2], ch[3]), hn::RebindMask(du, pass),
                rowColor + x);
  }
  const SmoothColors s;
  const bool flat;
  const FogConstants c;
  std::uint32_t* const color;
  const std::size_t stride;
  VF flatSum[4], fogColor[3], z0, dz1, dz2;
};

template <class Shade>
HWY_INLINE std::size_t forEachGroupOf(const SpanJob& j, Shade& shade) {
  if (j.depthTest && j.depthFunc == DepthFunc::Less) {
    return forEachGroup<DepthMode::Less, false>(j, shade);
  }
  if (j.depthTest && j.depthFunc == DepthFunc::LessEqual) {
    return forEachGroup<DepthMode::LessEqual, false>(j, shade);
  }
  return forEachGroup<DepthMode::Any, false>(j, shade);
}

template <bool kPerspective, bool kOps>
std::size_t smoothSpans(const SpanJob& j) {
  if (j.colors.channels > 4) {  // (rare: the secondary colour added; no depth specialization)
    SmoothShade<kPerspective, 7, kOps> shade(j);
    return forEachGroup<DepthMode::Any, false>(j, shade);
  }
  SmoothShade<kPerspective, 4, kOps> shade(j);
  return forEachGroupOf(j, shade);
}

template <bool kOps>
std::size_t spans(const SpanJob& job) {
  if (job.flat) {
    FlatShade<kOps> shade(job);
    return forEachGroupOf(job, shade);
  }
  return job.colors.perspective ? smoothSpans<true, kOps>(job) : smoothSpans<false, kOps>(job);
}

std::size_t SpanKernel(const SpanJob& job) {
  if (job.fog != nullptr) {  // (the fog factor outweighs a switch per group; never with ops)
    FogShade shade(job);
    return forEachGroup<DepthMode::Any, true>(job, shade);
  }
  return job.ops != nullptr ? spans<true>(job) : spans<false>(job);
}

// The depth pre-pass of visible-only shading: the job's id written where the test passed.
struct OwnerMark {
  explicit OwnerMark(const SpanJob& j)
      : owner(const_cast<std::uint32_t*>(j.owner)),
        x0(j.ownerX0),
        y0(j.ownerY0),
        stride(j.ownerStride),
        id(j.ownerId) {}
  struct Row {
    hn::Vec<DU> id;
    std::uint32_t* owner;  // the row's pixel x0
    int x0;
    void group(int x, const VF&, const MF& pass, const VF&, const VF&) const {
      const DU du;
      storePassed(du, id, hn::RebindMask(du, pass), owner + (x - x0));
    }
  };
  Row row(int y) const { return Row{hn::Set(DU(), id), owner + std::size_t(y - y0) * stride, x0}; }
  std::uint32_t* const owner;
  const int x0, y0;
  const std::size_t stride;
  const std::uint32_t id;
};

std::size_t OwnerKernel(const SpanJob& job) {
  OwnerMark mark(job);
  return forEachGroupOf(job, mark);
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
  struct Row {
    PerPixelShade* shade;
    int y;
    void group(int x, const VF&, const MF& pass, const VF& b1, const VF& b2) const {
      shade->group(y, x, pass, b1, b2);
    }
  };
  Row row(int y) { return Row{this, y}; }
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
  // (The lighting of each fragment outweighs a switch per group.)
  if (j.span.owner != nullptr) return forEachGroup<DepthMode::Owner, true>(j.span, shade);
  return forEachGroup<DepthMode::Any, true>(j.span, shade);
}

void WritePlainKernel(const float* const primary[4], const float* const secondary[3], bool colorSum,
                      const std::uint32_t* pixel, std::size_t n, std::uint32_t* color) {
  const DF df;
  const DU du;
  const std::size_t lanes = hn::Lanes(df);
  HWY_ALIGN std::uint32_t words[FragmentSink::kCapacity + FragmentSink::kPadding];
  for (std::size_t i = 0; i < n; i += lanes) {
    // (The planes end at n: the last vector's lanes past it read 0.)
    const MF m = hn::FirstN(df, n - i);
    VF c[4];
    for (int k = 0; k < 4; ++k) c[k] = hn::MaskedLoad(m, df, primary[k] + i);
    if (colorSum) {  // colorBytes: primary + (secondary, 0)
      for (int k = 0; k < 3; ++k) c[k] = hn::Add(c[k], hn::MaskedLoad(m, df, secondary[k] + i));
      c[3] = hn::Add(c[3], hn::Zero(df));
    }
    hn::Store(packRgba8(df, c[0], c[1], c[2], c[3]), du, words + i);
  }
  for (std::size_t i = 0; i < n; ++i) color[pixel[i]] = words[i];
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::raster::detail {
HWY_EXPORT(SpanKernel);
HWY_EXPORT(PerPixelSpanKernel);
HWY_EXPORT(OwnerKernel);
HWY_EXPORT(WritePlainKernel);

void writePlainSpan(const float* const primary[4], const float* const secondary[3], bool colorSum,
                    const std::uint32_t* pixel, std::size_t n, std::uint32_t* color) {
  HWY_DYNAMIC_DISPATCH(WritePlainKernel)(primary, secondary, colorSum, pixel, n, color);
}

std::size_t markOwnersSpan(const SpanJob& job) {
  return HWY_DYNAMIC_DISPATCH(OwnerKernel)(job);
}

HWY_EXPORT(CoveredRunsKernel);

int kernelCoveredRuns(const FixedTriangle& t, int x0, int y0, int x1, int y1, CoveredRun* runs) {
  return HWY_DYNAMIC_DISPATCH(CoveredRunsKernel)(t, x0, y0, x1, y1, runs);
}

std::size_t rasterizeSpan(const SpanJob& job) {
  return HWY_DYNAMIC_DISPATCH(SpanKernel)(job);
}

std::size_t rasterizePerPixelSpan(const PerPixelJob& job, FragmentSink& sink) {
  return HWY_DYNAMIC_DISPATCH(PerPixelSpanKernel)(job, sink);
}
}  // namespace lightlab::raster::detail
#endif  // HWY_ONCE
