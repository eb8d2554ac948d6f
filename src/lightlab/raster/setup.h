// Triangle setup and coverage in fixed point, OpenGL's rasterization rules: window coordinates
// (y up) snapped to 1/256 pixel (8 sub-pixel bits, as llvmpipe), pixel centres at (x+½, y+½),
// and a tie-breaking rule so that an edge shared by two triangles covers each pixel exactly once.
// Private to raster/ (not installed).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>

#include "lightlab/raster/x86.h"

namespace lightlab::raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelOne = std::int64_t{1} << kSubpixelBits;

/// Window coordinate → fixed point, rounding to nearest (llvmpipe's subpixel_snap).
inline std::int64_t toFixed(float w) {
  return x86::roundNearest(double{w} * double(kSubpixelOne));  // ties to even, as llrint
}

/// A counter-clockwise (positive area) triangle in fixed-point window coordinates, y up. The
/// coordinates fit 32 bits (the pipeline keeps window positions within a few viewports of
/// ±32768 pixels: below 2^27 in 1/256 pixel); edge functions are evaluated in 64 bits. Small,
/// because a frame may buffer a hundred thousand of them.
struct FixedTriangle {
  std::int32_t x[3], y[3];
  int minX, minY, maxX, maxY;  ///< pixel bounds (inclusive), before any clamping
  std::int64_t area2;          ///< twice the signed area, > 0
  /// Edge k runs from vertex (k+1)%3 to (k+2)%3 (it is opposite vertex k): 0 when it owns the
  /// pixel centres on it (ownsEdge), −1 otherwise. Computed, not stored: it costs two compares.
  int bias(int k) const;
};
static_assert(sizeof(FixedTriangle) == 48);

/// Tie-breaking for pixel centres exactly on an edge. With y up and counter-clockwise winding
/// the interior lies left of each directed edge; an edge "owns" a pixel centre lying on it when
/// it is a left edge (going down, dy < 0) or a horizontal edge with the interior above it
/// (dx > 0) — the top-left rule as seen in a y-down image, which is Mesa's choice for GL
/// window coordinates (verified by the pixel tests against Mesa).
inline bool ownsEdge(std::int64_t dx, std::int64_t dy) {
  return dy < 0 || (dy == 0 && dx > 0);
}

inline int FixedTriangle::bias(int k) const {
  const int j = (k + 1) % 3, l = (k + 2) % 3;
  return ownsEdge(std::int64_t{x[l]} - x[j], std::int64_t{y[l]} - y[j]) ? 0 : -1;
}

/// Builds the fixed-point triangle from snapped coordinates; returns false for zero area.
/// Reorders to counter-clockwise; `flipped` tells whether it did (the caller's vertex order is
/// then 0, 2, 1).
inline bool setupTriangle(const std::int64_t (&x)[3], const std::int64_t (&y)[3], FixedTriangle& t,
                          bool& flipped) {
  const std::int64_t a = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  if (a == 0) return false;
  flipped = a < 0;
  const int order[3] = {0, flipped ? 2 : 1, flipped ? 1 : 2};
  for (int i = 0; i < 3; ++i) {
    t.x[i] = std::int32_t(x[order[i]]);
    t.y[i] = std::int32_t(y[order[i]]);
  }
  t.area2 = flipped ? -a : a;
  const auto [mnx, mxx] = std::minmax({t.x[0], t.x[1], t.x[2]});
  const auto [mny, mxy] = std::minmax({t.y[0], t.y[1], t.y[2]});
  // Pixels whose centre (p + ½) can lie inside: ceil((min − ½)) .. floor((max − ½)).
  auto lo = [](std::int64_t v) {
    return int((v - kSubpixelOne / 2 + kSubpixelOne - 1) >> kSubpixelBits);
  };
  auto hi = [](std::int64_t v) { return int((v - kSubpixelOne / 2) >> kSubpixelBits); };
  t.minX = lo(mnx);
  t.maxX = hi(mxx);
  t.minY = lo(mny);
  t.maxY = hi(mxy);
  return true;
}

/// Edge k's function at a fixed-point point: twice the area of the sub-triangle opposite vertex
/// k, ≥ 0 inside. Exact in 64-bit integers.
inline std::int64_t edgeValue(const FixedTriangle& t, int k, std::int64_t px, std::int64_t py) {
  const int j = (k + 1) % 3, l = (k + 2) % 3;
  return (std::int64_t{t.x[l]} - t.x[j]) * (py - t.y[j]) -
         (std::int64_t{t.y[l]} - t.y[j]) * (px - t.x[j]);
}

/// Narrows [x0, x1] × [y0, y1] to the triangle's pixel bounds; false when nothing is left.
inline bool clampToBounds(const FixedTriangle& t, int& x0, int& y0, int& x1, int& y1) {
  x0 = std::max(x0, t.minX);
  y0 = std::max(y0, t.minY);
  x1 = std::min(x1, t.maxX);
  y1 = std::min(y1, t.maxY);
  return x0 <= x1 && y0 <= y1;
}

/// Calls f(x, y, e0, e1, e2) for every pixel of [x0, x1] × [y0, y1] whose centre the triangle
/// covers, row by row, with the three edge values at that centre.
template <class F>
void forEachCoveredPixel(const FixedTriangle& t, int x0, int y0, int x1, int y1, F&& f) {
  if (!clampToBounds(t, x0, y0, x1, y1)) return;
  const std::int64_t half = kSubpixelOne / 2;
  const int bias[3] = {t.bias(0), t.bias(1), t.bias(2)};
  for (int y = y0; y <= y1; ++y) {
    const std::int64_t py = (std::int64_t{y} << kSubpixelBits) + half;
    std::int64_t px = (std::int64_t{x0} << kSubpixelBits) + half;
    std::int64_t e[3];
    for (int k = 0; k < 3; ++k) e[k] = edgeValue(t, k, px, py);
    // Stepping one pixel right changes edge k by −dy_k · 256.
    std::int64_t step[3];
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3, l = (k + 2) % 3;
      step[k] = -(std::int64_t{t.y[l]} - t.y[j]) * kSubpixelOne;
    }
    for (int x = x0; x <= x1; ++x) {
      if (e[0] + bias[0] >= 0 && e[1] + bias[1] >= 0 && e[2] + bias[2] >= 0) {
        f(x, y, e[0], e[1], e[2]);
      }
      for (int k = 0; k < 3; ++k) e[k] += step[k];
    }
  }
}

/// forEachCoveredPixel for a box at most three pixels wide (x1 − x0 < 3), in the same order: the
/// coverage of four rows at a time comes first, as bits, without a branch per pixel (whether a
/// tiny triangle covers a pixel centre is as good as random: a branch on it is mispredicted
/// often).
template <class F>
void forEachCoveredPixelNarrow(const FixedTriangle& t, int x0, int y0, int x1, int y1, F&& f) {
  if (!clampToBounds(t, x0, y0, x1, y1)) return;
  const std::int64_t half = kSubpixelOne / 2;
  const std::int64_t px = (std::int64_t{x0} << kSubpixelBits) + half;
  std::int64_t py = (std::int64_t{y0} << kSubpixelBits) + half;
  std::int64_t bias[3], stepX[3], stepY[3];
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3, l = (k + 2) % 3;
    bias[k] = t.bias(k);
    stepX[k] = -(std::int64_t{t.y[l]} - t.y[j]) * kSubpixelOne;
    stepY[k] = (std::int64_t{t.x[l]} - t.x[j]) * kSubpixelOne;
  }
  // Bit 4·r + c: pixel (x0 + c, y + r).
  constexpr std::uint32_t kRows[5] = {0x0, 0x1, 0x11, 0x111, 0x1111};
  const std::uint32_t columns = (1u << (x1 - x0 + 1)) - 1;
  for (int y = y0; y <= y1; y += 4, py += 4 * kSubpixelOne) {
    std::int64_t e[3];
    for (int k = 0; k < 3; ++k) e[k] = edgeValue(t, k, px, py);
    std::uint32_t bits = 0;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 3; ++c) {
        // Inside when every e + bias ≥ 0: when the sign bit of none is set.
        const std::int64_t any = (e[0] + bias[0] + c * stepX[0] + r * stepY[0]) |
                                 (e[1] + bias[1] + c * stepX[1] + r * stepY[1]) |
                                 (e[2] + bias[2] + c * stepX[2] + r * stepY[2]);
        bits |= std::uint32_t(any >= 0) << (4 * r + c);
      }
    }
    bits &= columns * kRows[std::min(4, y1 - y + 1)];
    for (; bits != 0; bits &= bits - 1) {
      const int i = __builtin_ctz(bits), c = i & 3, r = i >> 2;
      f(x0 + c, y + r, e[0] + c * stepX[0] + r * stepY[0], e[1] + c * stepX[1] + r * stepY[1],
        e[2] + c * stepX[2] + r * stepY[2]);
    }
  }
}

/// A coverageMask's bits for rows [0, n) of column 0, n = 0..4 (a row is 4 bits).
inline constexpr std::uint32_t kMaskRows[5] = {0x0, 0x1, 0x11, 0x111, 0x1111};

/// Bounds small enough for coverageMask: not empty, at most four pixels wide and four tall.
inline bool hasSmallBounds(const FixedTriangle& t) {
  const int w = t.maxX - t.minX, h = t.maxY - t.minY;
  return w >= 0 && w < 4 && h >= 0 && h < 4;  // (empty bounds hold no pixel centre)
}

/// The pixel centres within the bounds of a triangle with small bounds (hasSmallBounds) that it
/// covers, as 16 bits: bit 4·r + c is pixel (minX + c, minY + r). The edge test of
/// forEachCoveredPixel (in float: smallEdges).
[[gnu::always_inline]] inline std::uint32_t coverageMask(const FixedTriangle& t) {
  const int w = t.maxX - t.minX, h = t.maxY - t.minY;
  const std::uint32_t inBounds = ((1u << (w + 1)) - 1) * kMaskRows[h + 1];
#if defined(__SSE2__)
  const std::int64_t half = kSubpixelOne / 2;
  const auto px = std::int32_t((std::int64_t{t.minX} << kSubpixelBits) + half);
  const auto py = std::int32_t((std::int64_t{t.minY} << kSubpixelBits) + half);
  return x86::coverage4x4(t.x, t.y, px, py, float(kSubpixelOne)) & inBounds;
#else
  const std::int64_t half = kSubpixelOne / 2;
  const std::int64_t px = (std::int64_t{t.minX} << kSubpixelBits) + half;
  const std::int64_t py = (std::int64_t{t.minY} << kSubpixelBits) + half;
  std::uint32_t bits = 0;
  for (int r = 0; r <= h; ++r) {
    for (int c = 0; c <= w; ++c) {
      bool in = true;
      for (int k = 0; k < 3; ++k) {
        in = in && edgeValue(t, k, px + c * kSubpixelOne, py + r * kSubpixelOne) + t.bias(k) >= 0;
      }
      bits |= std::uint32_t(in) << (4 * r + c);
    }
  }
  return bits & inBounds;
#endif
}

/// The bits of a coverageMask within [x0, x1] × [y0, y1].
inline std::uint32_t clipMask(const FixedTriangle& t, std::uint32_t mask, int x0, int y0, int x1,
                              int y1) {
  if (!clampToBounds(t, x0, y0, x1, y1)) return 0;
  const int c0 = x0 - t.minX, r0 = y0 - t.minY;
  return mask & (((1u << (x1 - x0 + 1)) - 1) << c0) * (kMaskRows[y1 - y0 + 1] << (4 * r0));
}

/// forEachCoveredPixel for a triangle with small bounds, from its coverageMask: the same pixels
/// within [x0, x1] × [y0, y1], in the same order, with the same edge values.
template <class F>
void forEachMaskedPixel(const FixedTriangle& t, std::uint32_t mask, int x0, int y0, int x1, int y1,
                        F&& f) {
  mask = clipMask(t, mask, x0, y0, x1, y1);
  if (mask == 0) return;
  const std::int64_t half = kSubpixelOne / 2;
  const std::int64_t px = (std::int64_t{t.minX} << kSubpixelBits) + half;
  const std::int64_t py = (std::int64_t{t.minY} << kSubpixelBits) + half;
  std::int64_t e[3], stepX[3], stepY[3];
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3, l = (k + 2) % 3;
    e[k] = edgeValue(t, k, px, py);
    stepX[k] = -(std::int64_t{t.y[l]} - t.y[j]) * kSubpixelOne;
    stepY[k] = (std::int64_t{t.x[l]} - t.x[j]) * kSubpixelOne;
  }
  for (; mask != 0; mask &= mask - 1) {
    const int i = __builtin_ctz(mask), r = i >> 2, c = i & 3;
    f(t.minX + c, t.minY + r, e[0] + c * stepX[0] + r * stepY[0],
      e[1] + c * stepX[1] + r * stepY[1], e[2] + c * stepX[2] + r * stepY[2]);
  }
}

/// The edges of a triangle over a rectangle, as forEachCoveredRow walks them: the rectangle
/// clamped to the triangle's bounds, and the `active` edges whose sign changes inside it (an edge
/// that passes at all four corners passes everywhere), each as its value + bias at (x0, y0) and
/// its steps per pixel right (stepX) and per row up (stepY). The entries past `active` are 0.
struct RowEdges {
  int x0, y0, x1, y1;
  int active = 0;
  std::int64_t value[3] = {}, stepX[3] = {}, stepY[3] = {};
};

/// RowEdges of triangle t over [x0, x1] × [y0, y1]; false when it covers no pixel there.
inline bool rowEdgesOf(const FixedTriangle& t, int x0, int y0, int x1, int y1, RowEdges& r) {
  if (!clampToBounds(t, x0, y0, x1, y1)) return false;
  r.x0 = x0, r.y0 = y0, r.x1 = x1, r.y1 = y1;
  const std::int64_t half = kSubpixelOne / 2;
  const std::int64_t px = (std::int64_t{x0} << kSubpixelBits) + half;
  const std::int64_t py = (std::int64_t{y0} << kSubpixelBits) + half;
  const std::int64_t width = x1 - x0, height = y1 - y0;
  for (int k = 0; k < 3; ++k) {
    const int j = (k + 1) % 3, l = (k + 2) % 3;
    const std::int64_t v = edgeValue(t, k, px, py) + t.bias(k);
    const std::int64_t sx = -(std::int64_t{t.y[l]} - t.y[j]) * kSubpixelOne;
    const std::int64_t sy = (std::int64_t{t.x[l]} - t.x[j]) * kSubpixelOne;
    const std::int64_t lo =
        v + std::min<std::int64_t>(0, sx * width) + std::min<std::int64_t>(0, sy * height);
    const std::int64_t hi =
        v + std::max<std::int64_t>(0, sx * width) + std::max<std::int64_t>(0, sy * height);
    if (lo >= 0) continue;
    if (hi < 0) return false;
    r.value[r.active] = v;
    r.stepX[r.active] = sx;
    r.stepY[r.active] = sy;
    ++r.active;
  }
  return true;
}

/// forEachCoveredRow over RowEdges: f(y, first, last) for each row with covered pixels. Where the
/// rectangle is narrow (x1 − x0 < 8, most triangles of a dense mesh) the edges are stepped along
/// the row, cheaper than dividing; elsewhere each row's ends come from one exact integer division
/// for each active edge.
template <class F>
void forEachCoveredRowOf(RowEdges r, F&& f) {
  const int x0 = r.x0, x1 = r.x1;
  if (x1 - x0 < 8) {
    for (int y = r.y0; y <= r.y1; ++y) {
      int first = x1 + 1, last = x0 - 1;
      std::int64_t e[3] = {r.value[0], r.value[1], r.value[2]};
      for (int x = x0; x <= x1; ++x) {
        bool in = true;
        for (int k = 0; k < r.active; ++k) {
          in = in && e[k] >= 0;
          e[k] += r.stepX[k];
        }
        if (in) {
          first = std::min(first, x);
          last = x;
        } else if (last >= x0) {
          break;  // past the run: a triangle covers one run per row
        }
      }
      for (int k = 0; k < r.active; ++k) r.value[k] += r.stepY[k];
      if (first <= last) f(y, first, last);
    }
    return;
  }
  for (int y = r.y0; y <= r.y1; ++y) {
    std::int64_t first = x0, last = x1;
    for (int k = 0; k < r.active; ++k) {
      const std::int64_t v = r.value[k], sx = r.stepX[k];
      r.value[k] += r.stepY[k];
      // Covered where v + sx·(x − x0) ≥ 0.
      if (sx > 0) {
        if (v < 0) first = std::max(first, x0 + (-v + sx - 1) / sx);
      } else if (sx < 0) {
        last = v < 0 ? x0 - 1 : std::min(last, x0 + v / -sx);
      } else if (v < 0) {
        last = x0 - 1;
      }
    }
    if (first <= last) f(y, int(first), int(last));
  }
}

/// Calls f(y, xFirst, xLast) for every row of [x0, x1] × [y0, y1] with covered pixels: exactly
/// the pixels forEachCoveredPixel visits (a triangle is convex: one run per row), found per row
/// with one exact integer division for each edge that crosses the rectangle (stepping along the
/// row where the rectangle is narrow).
template <class F>
void forEachCoveredRow(const FixedTriangle& t, int x0, int y0, int x1, int y1, F&& f) {
  RowEdges r;
  if (rowEdgesOf(t, x0, y0, x1, y1, r)) forEachCoveredRowOf(r, f);
}

/// A row's covered pixels: [first, last] of row y.
struct CoveredRun {
  int y, first, last;
};

/// forEachCoveredRowOf's runs, stored in `runs` (room for r.y1 − r.y0 + 1 of them) in row order;
/// returns their count. For the SIMD kernels, which are compiled for other targets than this
/// header: a lambda of theirs, called by forEachCoveredRow (baseline code), cannot be inlined
/// and costs a call per row; this one is, and costs a call per block of rows.
[[gnu::flatten]] inline int coveredRunsOf(const RowEdges& r, CoveredRun* runs) {
  // (Flattened, and a pointer stepped rather than a count: else the compiler reloads and stores
  // the lambda's state at every row.)
  CoveredRun* end = runs;
  forEachCoveredRowOf(r, [&end](int y, int first, int last) { *end++ = {y, first, last}; });
  return int(end - runs);
}

/// coveredRunsOf the triangle's RowEdges over [x0, x1] × [y0, y1].
inline int coveredRuns(const FixedTriangle& t, int x0, int y0, int x1, int y1, CoveredRun* runs) {
  RowEdges r;
  return rowEdgesOf(t, x0, y0, x1, y1, r) ? coveredRunsOf(r, runs) : 0;
}

/// Depth over the pixel centres of a triangle: the plane through its snapped vertices (the edge
/// functions' barycentrics, computed in double relative to vertex 0, so a constant depth comes
/// out exactly), evaluated in float from the reference pixel (refX, refY):
/// z = dx·(x − refX) + (dy·(y − refY) + c). Every path that draws a triangle's pixels uses it.
struct DepthPlane {
  float dx, dy, c;
  int refX, refY;
};

inline DepthPlane depthPlane(const FixedTriangle& t, const float (&z)[3], int refX, int refY) {
  const std::int64_t half = kSubpixelOne / 2;
  const std::int64_t px = (std::int64_t{refX} << kSubpixelBits) + half;
  const std::int64_t py = (std::int64_t{refY} << kSubpixelBits) + half;
  const double inv = 1.0 / double(t.area2);
  double dx = 0.0, dy = 0.0, c = 0.0;
  for (int k = 1; k < 3; ++k) {
    const int j = (k + 1) % 3, l = (k + 2) % 3;
    const double dz = double(z[k]) - double(z[0]);
    dx += dz * double(-(std::int64_t{t.y[l]} - t.y[j]) * kSubpixelOne);
    dy += dz * double((std::int64_t{t.x[l]} - t.x[j]) * kSubpixelOne);
    c += dz * double(edgeValue(t, k, px, py));
  }
  return {float(dx * inv), float(dy * inv), float(double(z[0]) + c * inv), refX, refY};
}

/// The row part of depthAt, shared by the one-pixel path and the SIMD kernel.
inline float depthRow(const DepthPlane& p, int y) {
  return p.dy * float(y - p.refY) + p.c;
}

inline float depthAt(const DepthPlane& p, int x, int y) {
  return p.dx * float(x - p.refX) + depthRow(p, y);
}

}  // namespace lightlab::raster
