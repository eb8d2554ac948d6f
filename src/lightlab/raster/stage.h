// The SIMD staging of small triangles: for many triangles of one draw at once, the facing test,
// culling, the fixed-point setup and the coverage mask of the pipeline's one-triangle staging
// (faceAndCull, setupTriangle, coverageMask), for the triangles that need no clipping and whose
// pixel bounds are small (hasSmallBounds). Every other triangle is left to the one-triangle
// staging, which decides it as before.
// Private to raster/ (not installed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

namespace lightlab::raster::detail {

/// The pool's Projected records, as the kernel reads them: kProjectedWords 64-bit words per
/// vertex, (fx, fy) first and (wx, wy) as float bits next; fx is kOutsideFx for a vertex outside
/// a clip plane.
inline constexpr int kProjectedWords = 2;
inline constexpr std::int32_t kOutsideFx = std::numeric_limits<std::int32_t>::min();

/// What staging a draw depends on besides its indices.
struct StageParams {
  std::uint32_t base;         ///< pool index of the draw's vertex 0 (added to every index)
  std::uint32_t vertexCount;  ///< indices must be below it (at least 1)
  bool ccwFront;              ///< counter-clockwise polygons face front
  bool cullFront, cullBack;   ///< which facing is culled (both for front-and-back)
  bool twoSide;               ///< back-facing polygons take the back colours
  /// The triangle's flag word (the pipeline's layout): for the vertex order kept and for the
  /// flipped one, and the bits that a back-facing colour choice and the coverage mask add.
  std::uint32_t flags, flagsFlipped, backFlag;
  int maskShift;
  /// The framebuffer's size and its tiles' (1 << tileShift pixels square): a ready triangle's
  /// tile rectangle is found here.
  std::int32_t width, height;
  int tileShift;
};

/// A triangle's verdict, in stageSmall's `code`.
enum StageCode : std::int32_t {
  kStageSlow = 0,     ///< not decided here: stage it one at a time
  kStageDropped = 1,  ///< culled, zero area or no pixel centre covered
  kStageBad = 2,      ///< an index is not below vertexCount
  kStageReady = 4,    ///< set up: the planes hold the triangle
};

/// Per triangle (indexed as in the block): its code and, where ready, its record as the
/// pipeline's 64-byte Triangle lays it out, in four quarters of four 32-bit words each
/// (quarter[q][4·i + k] is word 4q + k of triangle i's record): the FixedTriangle (x0, x1, x2,
/// y0, y1, y2 in counter-clockwise order; the pixel bounds minX, minY, maxX, maxY; twice the area
/// as an int64, low word first), its pool indices in that order and its flag word.
struct StagedPlanes {
  std::int32_t* kept;  ///< in order, the triangles not dropped (n + 16 entries of room)
  std::int32_t* code;
  std::int32_t* quarter[4];  ///< 4·n words each
  /// Per ready triangle, the tiles its pixel bounds touch, as the pipeline's TileRect lays them
  /// out (four int16: x0, y0, x1, y1, inclusive, within the framebuffer; {1, 1, 0, 0} for none):
  /// words 2·i and 2·i + 1.
  std::int32_t* tiles;
};
inline constexpr int kRecordWords = 16;

/// Stages triangles [0, n) of `indices` (three per triangle) against `projected`, the pool's
/// Projected records (kProjectedWords). Returns how many it decided: a multiple of the lanes, the
/// rest is left to the caller. `keptCount`: how many of those it did not drop (listed in kept).
/// `rowMin` and `rowMax` take in the tile rows of the ready triangles' rectangles.
std::size_t stageSmall(const StageParams& params, const std::int64_t* projected,
                       const std::uint32_t* indices, std::size_t n, const StagedPlanes& out,
                       std::size_t& keptCount, int& rowMin, int& rowMax);

}  // namespace lightlab::raster::detail
