// The SIMD projection of clip-space positions to window space, the same arithmetic as the
// pipeline's one-vertex project(): view-volume outcodes, the viewport transform, 1/w and the
// fixed-point snap, several vertices at a time.
// Private to raster/ (not installed).
#pragma once

#include <cstddef>
#include <cstdint>

namespace lightlab::raster::detail {

/// What a projection depends on besides the positions (all as the scalar code computes them).
struct ProjectParams {
  float guardBand;              ///< clip planes |x|, |y| ≤ guardBand · w
  float width, height;          ///< viewport size, as float
  float x, y;                   ///< viewport origin, as float
  float depthNear, depthSpan;   ///< n and f − n, both clamped to [0, 1] first
  float limit;                  ///< window positions farther than this from the origin are unusable
  std::uint8_t outsideBits[6];  ///< outcode bits: near, far, right, left, top, bottom
  std::uint8_t unusable;        ///< the outcode of a vertex no triangle can use
};

/// Planes of `count` positions (count a multiple of 16: pad with w = 1) in, planes out: where the
/// outcode is 0 the window position, 1/w and the snapped position (1/256 pixel); where a clip
/// plane bit is set, zeros; where non-finite, `unusable` and zeros; where finite but farther
/// than `limit`, `unusable` with the window position kept and zeros for the rest.
struct ProjectPlanes {
  const float *cx, *cy, *cz, *cw;
  float *wx, *wy, *wz, *invW;
  std::int32_t *fx, *fy, *outcode;
};
void projectPlanes(const ProjectParams& params, const ProjectPlanes& planes, std::size_t count);

/// The same projection of the first `count` positions (the planes `cx`..`cw` padded to a
/// multiple of 16 with w = 1; the output planes are not used) written as the pipeline's
/// per-vertex records, several at a time instead of transposed one by one:
///  - `projected`: 16-byte records fx (kOutsideFx where the outcode is not 0), fy, then wx, wy as
///    float bits (stage.h's layout);
///  - `raster`: window x, y, z and 1/w at raster + k · rasterStride floats;
///  - `outcodes`: one byte a vertex.
struct ProjectRecords {
  std::int32_t* projected;
  float* raster;
  std::size_t rasterStride;
  std::uint8_t* outcodes;
};
void projectRecords(const ProjectParams& params, const ProjectPlanes& planes, std::size_t count,
                    const ProjectRecords& records);

/// Deferred lighting's pick: of the vertices [first, first + n) (n a multiple of 16), those
/// with marks[v] == want and done[v] == 0, ascending into `out` (room for n); done[v] becomes 1
/// there. Returns how many. (Bytes of [first, first + n) only are read and written.)
std::size_t takeMarked(const std::uint8_t* marks, std::uint8_t* done, std::size_t first,
                       std::size_t n, std::uint8_t want, std::uint32_t* out);

}  // namespace lightlab::raster::detail
