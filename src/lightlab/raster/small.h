// The depth and colour of the covered pixels of many small triangles at once: one SIMD lane per
// triangle, a triangle's k-th covered pixel in pass k. It computes what the pipeline's narrow
// path (TriangleRasterizer::rasterizeNarrow) computes for one triangle (the same IEEE operations
// in the same order, lane by lane, no fused multiply-add): the depth from the exact edge values,
// the perspective-correct weights from the unsnapped window positions, the Gouraud colour
// converted to 8 bits (fogged first in a fogged batch). The depth test and the writes stay with
// the caller, in the triangles' order.
// Private to raster/ (not installed).
#pragma once

#include <cstddef>
#include <cstdint>

#include "lightlab/raster/fog.h"

namespace lightlab::raster::detail {

/// Triangles per batch (at most): 16 a vector on AVX-512. Batches of 64 rather than 16 drew
/// `vertex` and `flat` 1.5–2.5 % faster (session 42: fewer calls, and the batch's records are
/// stored well before the kernel reads them back); 128 gained no more.
inline constexpr std::size_t kSmallBatch = 64;
inline constexpr int kSmallPixels = 16;  ///< pixels per triangle (at most)

/// A batch of triangles as the pipeline fills it: four 32-bit words per triangle in each
/// array (triangle i at [4·i, 4·i + 4)), copied whole from the pipeline's records.
struct SmallBatch {
  /// FixedTriangle's first eight words: the snapped vertices x0, x1, x2, y0 | y1, y2 (1/256 px,
  /// counter-clockwise) and the pixel bounds' corner minX, minY (mask bit 4·r + c is pixel
  /// (minX + c, minY + r)).
  alignas(64) std::int32_t edges[2][4 * kSmallBatch];
  /// FixedTriangle::area2 (exact in int32 here), the pixels to shade (coverageMask bits), the
  /// flat RGBA8 word (flat only), unused.
  alignas(64) std::int32_t rest[4 * kSmallBatch];
  /// Per vertex (in x/y's order): window x, y, z, 1/w | the primary colour RGBA (smooth only).
  alignas(64) float vertex[3][2][4 * kSmallBatch];
  /// Fogged batches (smooth only): per vertex (in x/y's order) the eye-space z, triangle i at [i].
  alignas(64) float fogZ[3][kSmallBatch];
};

/// A fogged batch's fog: its factor's constants and colour (fog.h).
struct SmallFog {
  FogConstants constants;
  float color[3];
};

/// For triangle i of the batch and its j-th covered pixel (mask bits ascending):
/// depth[j·kSmallBatch + i] and word[j·kSmallBatch + i] (RGBA8, little-endian).
struct SmallShaded {
  alignas(64) float depth[kSmallPixels * kSmallBatch];
  alignas(64) std::uint32_t word[kSmallPixels * kSmallBatch];
};

/// Shades triangles [0, n) of `batch` (n ≤ kSmallBatch): smooth (their vertices' colours,
/// interpolated) or flat (flatWord). With `fog` (smooth only), each colour is fogged as the
/// narrow path fogs it (fog.h: the factor of the interpolated |z_eye|, then fogged).
void shadeSmall(const SmallBatch& batch, std::size_t n, bool smooth, SmallShaded& out,
                const SmallFog* fog = nullptr);

}  // namespace lightlab::raster::detail
