// The depth and colour of the covered pixels of many small triangles at once: one SIMD lane per
// triangle, a triangle's k-th covered pixel in pass k. It computes what the pipeline's
// rasterizeSmall computes for one triangle (the same IEEE operations in the same order, lane by
// lane, no fused multiply-add): the depth from the exact edge values, the perspective-correct
// weights from the unsnapped window positions, the Gouraud colour converted to 8 bits. The depth
// test and the writes stay with the caller, in the triangles' order.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lightlab::raster::detail {

inline constexpr std::size_t kSmallBatch = 16;  ///< triangles per batch (at most)
inline constexpr int kSmallPixels = 12;         ///< pixels per triangle (at most)

/// A batch of triangles, lane i for the batch's triangle i, as the pipeline fills it.
struct SmallBatch {
  alignas(64) std::int32_t x[3][kSmallBatch];  ///< FixedTriangle's snapped vertices (1/256 px)
  alignas(64) std::int32_t y[3][kSmallBatch];  ///< (counter-clockwise)
  /// The pixel bounds' corner: mask bit 3·r + c is pixel (minX + c, minY + r).
  alignas(64) std::int32_t minX[kSmallBatch];
  alignas(64) std::int32_t minY[kSmallBatch];
  alignas(64) std::int32_t area2[kSmallBatch];      ///< FixedTriangle::area2 (exact in int32 here)
  alignas(64) std::uint32_t mask[kSmallBatch];      ///< the pixels to shade (coverageMask bits)
  alignas(64) std::uint32_t flatWord[kSmallBatch];  ///< flat: every pixel's RGBA8 word
  /// Per vertex (in x/y's order): window x, y, z, 1/w, then the primary colour RGBA.
  alignas(64) float vertex[3][8][kSmallBatch];
};

/// For triangle i of the batch and its j-th covered pixel (mask bits ascending):
/// depth[j·kSmallBatch + i] and word[j·kSmallBatch + i] (RGBA8, little-endian).
struct SmallShaded {
  alignas(64) float depth[kSmallPixels * kSmallBatch];
  alignas(64) std::uint32_t word[kSmallPixels * kSmallBatch];
};

/// Shades triangles [0, n) of `batch` (n ≤ kSmallBatch): smooth (their vertices' colours,
/// interpolated) or flat (flatWord).
void shadeSmall(const SmallBatch& batch, std::size_t n, bool smooth, SmallShaded& out);

}  // namespace lightlab::raster::detail
