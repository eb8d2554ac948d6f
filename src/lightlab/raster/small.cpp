#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/raster/small.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "lightlab/raster/fog-inl.h"
#include "lightlab/raster/rgba8-inl.h"
#include "lightlab/raster/setup.h"
#include "lightlab/raster/small.h"

HWY_BEFORE_NAMESPACE();
namespace lightlab::raster::detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DI = hn::ScalableTag<std::int32_t>;
using DF = hn::RebindToFloat<DI>;
using VI = hn::Vec<DI>;
using VF = hn::Vec<DF>;

// Edge k from vertex j = (k+1)%3 to l = (k+2)%3 at the centre of pixel (minX, minY) (x, y:
// the vertices in subpixels), and its change per pixel right and per row up.
HWY_INLINE void edgeFunctions(const VI (&x)[3], const VI (&y)[3], VI minX, VI minY, VF (&edge)[3],
                              VF (&stepX)[3], VF (&stepY)[3]) {
  const DI di;
  const DF df;
  const VF zeroF = hn::Zero(df);
  const VF sub = hn::Set(df, float(kSubpixelOne));
  const VI px = hn::ShiftLeft<kSubpixelBits>(minX) + hn::Set(di, std::int32_t(kSubpixelOne / 2));
  const VI py = hn::ShiftLeft<kSubpixelBits>(minY) + hn::Set(di, std::int32_t(kSubpixelOne / 2));
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3, l = (k + 2) % 3;
    const VF dx = hn::ConvertTo(df, x[l] - x[j]), dy = hn::ConvertTo(df, y[l] - y[j]);
    edge[k] = hn::ConvertTo(df, py - y[j]) * dx - hn::ConvertTo(df, px - x[j]) * dy;
    stepX[k] = (zeroF - dy) * sub;
    stepY[k] = dx * sub;
  }
}

// Smooth shading's setup for the triangles from `first`: the weights' planes (edgePlanesOf) from
// the window positions (wx, wy), and vertex 0's colour with the other two relative to it.
HWY_INLINE void smoothSetup(const SmallBatch& batch, std::size_t first, const VF (&wx)[3],
                            const VF (&wy)[3], VF (&plane)[3][3], VF (&a0)[4], VF (&d1)[4],
                            VF (&d2)[4]) {
  const DF df;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    plane[k][0] = wy[a] - wy[b];
    plane[k][1] = wx[b] - wx[a];
    plane[k][2] = wx[a] * wy[b] - wx[b] * wy[a];
  }
  VF color[3][4];
  for (int k = 0; k < 3; ++k) {
    hn::LoadInterleaved4(df, batch.vertex[k][1] + 4 * first, color[k][0], color[k][1], color[k][2],
                         color[k][3]);
  }
  for (int c = 0; c < 4; ++c) {
    a0[c] = color[0][c];
    d1[c] = color[1][c] - color[0][c];
    d2[c] = color[2][c] - color[0][c];
  }
}

// The perspective-correct colour, packed RGBA8, at the centre of pixel (xs - ½, ys - ½): the
// planes' weights divided by w (invW), normalised, blending a0 + d1·b1 + d2·b2; with `fog`, the
// colour clamped and fogged by the factor of the fog coordinate |z0 + dz1·b1 + dz2·b2| (z0 in
// fz[0], dz1 in fz[1], dz2 in fz[2]), as Fragments::writeColor fogs it.
HWY_INLINE VI smoothWord(VF xs, VF ys, const VF (&plane)[3][3], const VF (&invW)[3],
                         const VF (&a0)[4], const VF (&d1)[4], const VF (&d2)[4],
                         const SmallFog* fog = nullptr, const VF (*fz)[3] = nullptr) {
  const DI di;
  const DF df;
  VF b[3];
  for (int k = 0; k < 3; ++k) {
    b[k] = (plane[k][0] * xs + plane[k][1] * ys + plane[k][2]) * invW[k];
  }
  const VF sum = hn::Set(df, 1.0f) / (b[0] + b[1] + b[2]);
  b[1] = b[1] * sum;
  b[2] = b[2] * sum;
  VF v[4];
  for (int c = 0; c < 4; ++c) v[c] = a0[c] + d1[c] * b[1] + d2[c] * b[2];
  if (fog != nullptr) {
    const VF f =
        fogFactorLanes(df, fog->constants, hn::Abs((*fz)[0] + (*fz)[1] * b[1] + (*fz)[2] * b[2]));
    const VF g = hn::Set(df, 1.0f) - f;
    const VF zero = hn::Zero(df), one = hn::Set(df, 1.0f);
    for (int c = 0; c < 3; ++c) {
      v[c] = hn::Min(hn::Max(v[c], zero), one) * f + hn::Set(df, fog->color[c]) * g;
    }
    v[3] = hn::Min(hn::Max(v[3], zero), one);
  }
  return hn::BitCast(di, packRgba8(df, v[0], v[1], v[2], v[3]));
}

// The edge functions (smallEdges) and every product below are exact integers in float: a
// triangle with small bounds spans under 5 pixels across and 5 up, so in 1/256 pixel each value
// within its bounds stays below 2^23. The rest follows the narrow path (rasterizeNarrow)
// operation for operation.
void ShadeSmallKernel(const SmallBatch& batch, std::size_t n, bool smooth, SmallShaded& out,
                      const SmallFog* fog) {
  const DI di;
  const DF df;
  const std::size_t lanes = hn::Lanes(di);
  const VI zero = hn::Zero(di);
  const VF oneF = hn::Set(df, 1.0f), half = hn::Set(df, 0.5f);
  for (std::size_t first = 0; first < n; first += lanes) {
    const std::size_t here = std::min(lanes, n - first);
    auto quad = [&](const std::int32_t* p, VI& a, VI& b, VI& c, VI& d) {
      hn::LoadInterleaved4(di, p + 4 * first, a, b, c, d);
    };
    VI x[3], y[3], minX, minY, area2, mask, flat, unused;
    quad(batch.edges[0], x[0], x[1], x[2], y[0]);
    quad(batch.edges[1], y[1], y[2], minX, minY);
    quad(batch.rest, area2, mask, flat, unused);
    (void)unused;
    // Lanes past n shade nothing.
    mask = hn::IfThenElseZero(hn::FirstN(di, here), mask);
    VF edge[3], stepX[3], stepY[3];
    edgeFunctions(x, y, minX, minY, edge, stepX, stepY);
    VF wx[3], wy[3], z[3], invW[3];
    for (int k = 0; k < 3; ++k) {
      hn::LoadInterleaved4(df, batch.vertex[k][0] + 4 * first, wx[k], wy[k], z[k], invW[k]);
    }
    const VF invArea2 = oneF / hn::ConvertTo(df, area2);
    VF plane[3][3], a0[4], d1[4], d2[4];
    if (smooth) smoothSetup(batch, first, wx, wy, plane, a0, d1, d2);
    VF fz[3];  // a fogged batch's z_eye at vertex 0, and the other two relative to it
    if (fog != nullptr) {
      for (int k = 0; k < 3; ++k) fz[k] = hn::LoadU(df, batch.fogZ[k] + first);
      fz[1] = fz[1] - fz[0];
      fz[2] = fz[2] - fz[0];
    }
    for (int pass = 0; !hn::AllTrue(di, hn::Eq(mask, zero)); ++pass) {
      // The lowest bit left: its index from the exponent of its value in float.
      const VI low = hn::And(mask, zero - mask);
      mask = hn::AndNot(low, mask);
      const VI bit = hn::ShiftRight<23>(hn::BitCast(di, hn::ConvertTo(df, low))) - hn::Set(di, 127);
      const VI row = hn::ShiftRight<2>(bit), col = hn::And(bit, hn::Set(di, 3));
      const VF rowF = hn::ConvertTo(df, row), colF = hn::ConvertTo(df, col);
      VF e[3];
      // (Exact integers: fused or not, the same values.)
      for (int k = 0; k < 3; ++k)
        e[k] = hn::MulAdd(rowF, stepY[k], hn::MulAdd(colF, stepX[k], edge[k]));
      const VF depth = (e[0] * z[0] + e[1] * z[1] + e[2] * z[2]) * invArea2;
      hn::Store(depth, df, out.depth + std::size_t(pass) * kSmallBatch + first);
      VI words = flat;
      if (smooth) {
        const VF xs = hn::ConvertTo(df, minX + col) + half;
        const VF ys = hn::ConvertTo(df, minY + row) + half;
        words = smoothWord(xs, ys, plane, invW, a0, d1, d2, fog, fog != nullptr ? &fz : nullptr);
      }
      hn::Store(
          words, di,
          reinterpret_cast<std::int32_t*>(out.word) + std::size_t(pass) * kSmallBatch + first);
    }
  }
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab::raster::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab::raster::detail {
HWY_EXPORT(ShadeSmallKernel);

void shadeSmall(const SmallBatch& batch, std::size_t n, bool smooth, SmallShaded& out,
                const SmallFog* fog) {
  HWY_DYNAMIC_DISPATCH(ShadeSmallKernel)(batch, n, smooth, out, fog);
}
}  // namespace lightlab::raster::detail
#endif  // HWY_ONCE
