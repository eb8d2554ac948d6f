// The contract between the pipeline's stages (private to raster/): what each stage hands on
// to the next, in the order data flows — the vertex pool (a draw's vertices, their projected
// and rasterizer records), the staged triangles, lines and points, the staged chunks binning
// reads, the per-tile bins the tile loop reads, and the clears that wait for the flush. One
// Frame holds all of it between two flushes (llvmpipe's lp_scene); pipeline.cpp owns it.
//
//   draw.cpp      draws → vertex stage → triangle setup → staged chunks (and clipped pieces)
//   vertex.cpp    projection into the pool's records; deferred lighting of marked vertices
//   clip.cpp      Sutherland–Hodgman and segment clipping (pure: vertices in, vertices out)
//   bins.cpp      staged chunks, lines, points → per-tile bins, in submission order
//   tiles.cpp     bins → each tile's primitives on one thread, in order
//   triangles.cpp, perpixel.cpp, lines.cpp, pixels.cpp   the rasterizers; fragments.h their
//                 fragment ops
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <optional>
#include <vector>

#include <glm/gtc/type_precision.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/raster/pipeline.h"
#include "lightlab/raster/setup.h"
#include "lightlab/raster/stage.h"

namespace lightlab::raster {

constexpr int kTileShift = 6;
constexpr int kTileSize = 1 << kTileShift;
// Guard band: triangles are clipped against |x|, |y| ≤ kGuardBand · w, so window coordinates
// stay within a few viewports of the screen and the 64-bit edge functions cannot overflow.
constexpr float kGuardBand = kClipGuardBand;
constexpr int kMaxViewportSize = 16384;
constexpr int kMaxViewportOffset = 32768;

// Buffered work is rasterized before it would pass these: bounded memory at any scene size, and
// a flush's working set — 8 MiB of triangle records, 1 MiB of tile rectangles, 23 MiB of pool
// vertices and their projected and raster records at the most — near the size of a last-level
// cache, so that the tiles read back what staging wrote while it is still there. (At 2^19 and
// 2^18, 80 MiB, the `vertex` bench scene's frame took 29.4 ms on one thread against 28.0, and
// its whole-draw groups were 31 spheres and then a spread tail; docs/performance.md, session 39.)
constexpr std::size_t kMaxBufferedTriangles = std::size_t{1} << 17;
constexpr std::size_t kMaxPoolVertices = std::size_t{1} << 17;
// Below these counts the submitting thread works alone.
constexpr std::size_t kParallelVertices = 4096;
constexpr std::size_t kParallelTriangles = 4096;
// (Stored vertices of a lit draw: lighting costs far more per vertex than projection.)
constexpr std::size_t kParallelLighting = 1024;
// Staging keeps what stays of each chunk of this many triangles at the front of its slots.
constexpr std::size_t kStageChunk = 1024;
// Triangles at least this many pixels wide (in the tile) go to the SIMD span kernel.
constexpr int kSpanMinWidth = 3;
// Binning counts, per tile, the triangles each of the first kOwners threads staged (they are
// in its cache): the tile goes to the thread with the most, first.
constexpr std::uint32_t kOwners = 4;

using Vertex = PipelineVertex;

inline bool validViewport(const PixelRect& v) {
  return v.width >= 1 && v.height >= 1 && v.width <= kMaxViewportSize &&
         v.height <= kMaxViewportSize && std::abs(v.x) <= kMaxViewportOffset &&
         std::abs(v.y) <= kMaxViewportOffset;
}

// Where a pool vertex lies against the planes triangles are clipped to (bit k: outside plane k),
// or kUnusable for one no triangle can use: non-finite, or projected far outside the viewport
// where float precision was lost (a triangle using it is dropped, so the fixed-point setup
// never overflows).
enum Outcode : std::uint8_t {
  kOutNear = 1,
  kOutFar = 2,
  kOutRight = 4,
  kOutLeft = 8,
  kOutTop = 16,
  kOutBottom = 32,
  kUnusable = 128,
};

// What staging reads of a pool vertex: its snapped window position (coverage; |window| stays
// below 2^23, project's limit), the unsnapped one's x and y (the facing test's: a copy of
// RasterVertex's, so that staging reads one line per vertex) and where it lies against the clip
// planes (the outcode, kept apart: only the one-triangle staging reads it). The positions are
// only valid when the outcode is 0 (inside every plane); otherwise fx is kOutsideFx, which no
// position snaps to. The SIMD staging (detail::stageSmall) reads the record as two 64-bit words:
// (fx, fy) and (wx, wy).
struct alignas(16) Projected {
  std::int32_t fx, fy;
  float wx, wy;
};
static_assert(sizeof(Projected) == 8 * detail::kProjectedWords && offsetof(Projected, wx) == 8);
constexpr std::int32_t kOutsideFx = detail::kOutsideFx;

// What rasterizing a triangle reads of each vertex, two to a cache line: its unsnapped window
// position (attributes interpolate from it, as llvmpipe's setup does), 1/w for perspective
// correction and its front primary colour (as in the pool, once lit). Tiny triangles, whose
// vertices a tile visits in scattered order, would otherwise miss two or three lines per vertex
// (a pool vertex is 120 bytes).
struct alignas(32) RasterVertex {
  glm::vec3 window;
  float invW;
  glm::vec4 front;
};
static_assert(sizeof(RasterVertex) == 32);

// project()'s result, stored apart as Projected and RasterVertex.
struct Projection {
  glm::vec3 window;
  float invW;
  Projected fixed;
  std::uint32_t outcode;
};

// A triangle ready to rasterize: fixed-point edges and its vertices in the pool. One cache line
// (the buffer is line-aligned): staging writes, and rasterization reads, hundreds of thousands.
struct alignas(64) Triangle {
  FixedTriangle fixed;
  std::uint32_t v[3];  // pool indices, in the (counter-clockwise) order of `fixed`
  // The state index (low kStateBits), which of v[] is the vertex whose colours flat shading
  // uses, whether two-sided colour selection picks the back colours, and for a triangle with
  // small bounds (hasSmallBounds) the pixels it covers (coverageMask, 16 bits) and a flag.
  std::uint32_t bits;

  static constexpr int kStateBits = 12;
  static constexpr std::uint32_t kStateMask = (std::uint32_t{1} << kStateBits) - 1;
  static constexpr int kMaskShift = kStateBits + 3;
  static constexpr std::uint32_t kHasMask = std::uint32_t{1} << 31;
  void set(std::uint32_t stateIndex, int provokingSlot, bool back, std::uint32_t mask = 0,
           bool hasMask = false) {
    bits = stateIndex | std::uint32_t(provokingSlot) << kStateBits |
           std::uint32_t(back) << (kStateBits + 2) | mask << kMaskShift | (hasMask ? kHasMask : 0);
  }
  std::uint32_t state() const { return bits & kStateMask; }
  std::uint32_t provoking() const { return v[(bits >> kStateBits) & 3]; }
  bool backFacing() const { return (bits >> (kStateBits + 2) & 1) != 0; }
  bool hasMask() const { return (bits & kHasMask) != 0; }
  std::uint32_t mask() const { return bits >> kMaskShift & 0xffff; }
};
static_assert(sizeof(Triangle) == 64);

// A line as llvmpipe draws it (lp_setup_line.c): a parallelogram round(width) pixels across the
// minor axis, its ends moved so that the diamond-exit rule of GL 2.1 §3.4.1 decides the end
// pixels, rasterized with the triangle fill rule — or, for a smooth line or point, the quad of
// Mesa's draw-module stage (draw_pipe_aaline.c, draw_pipe_aapoint.c), its coverage in alpha.
// Coordinates are llvmpipe's: y down (gallium framebuffers put row 0 at the top), in 1/256
// pixel, shifted by half a pixel so that pixel (i, j) is sampled at (i, j)·256.
struct Line {
  enum class Kind : std::uint8_t { Aliased, Smooth, SmoothPoint };
  std::int64_t c[4], dcdx[4], dcdy[4];  // edge k: c − dcdx·X + dcdy·Y > 0 inside
  int minX, minY, maxX, maxY;           // GL pixel bounds (y up), inclusive
  Vertex v[2];
  Kind kind;
  bool xMajor;
  float major[2];  // the endpoints' major-axis coordinate (x; or y down), unsplit by pieces
  float z[2];
  float invW[2];
  // Smooth: the quad's centre, unit direction along it (y down), and the coverage's half width
  // and half length (aaline's generic attribute); SmoothPoint: the planes of its attribute
  // (s = centre.x + along.x·X, t = centre.y + along.y·Y) and its radius (halfWidth).
  glm::vec2 centre, along;
  float halfWidth, halfLength, length;
  std::uint32_t state;
};

// An aliased point: the square of pixels [minX, maxX] × [minY, maxY] (GL, y up), inclusive.
struct Point {
  int minX, minY, maxX, maxY;
  Vertex v;
  float z;
  std::uint32_t state;
};

// Bin entries: primitive index in the low 30 bits, kind in the top two.
constexpr std::uint32_t kKindShift = 30;
constexpr std::uint32_t kIndexMask = (std::uint32_t{1} << kKindShift) - 1;
enum Kind : std::uint32_t { kTriangle = 0, kLine = 1, kPoint = 2, kPixels = 3 };

// A rectangle of pixel fragments (Pipeline::pixels) with its state index.
struct PixelRectangle {
  std::shared_ptr<const PixelFragments> fragments;
  std::uint32_t state;
};

// Per triangle, the tiles its bounds touch (what binning reads, kept apart from the triangle).
struct TileRect {
  std::int16_t x0, y0, x1, y1;  // inclusive; x0 > x1 when no tile
};
// The tile rectangle of a kept slot whose triangle waits for clipping (real ones have y0 ≥ 0).
constexpr TileRect kToClip{1, -1, 0, -2};

// A clear of the whole framebuffer waits for the flush, where each tile clears its own pixels
// just before its primitives (in cache, on the thread that draws there) instead of a pass of
// its own over all of memory.
struct PendingClear {
  bool color = false, depth = false;
  glm::u8vec4 rgba{0};
  float z = 1.0f;
  bool any() const { return color || depth; }
};

// A chunk of staged triangles not binned yet: binning waits for the flush (or for a line or
// point), so that it runs once over many draws, in one run of chunks per thread (each into a
// bin set of its own: Frame::laterBins).
struct StagedChunk {
  std::uint32_t first;          // its first slot in `triangles`
  std::uint32_t kept;           // the slots it kept, from `first`
  std::uint32_t clippedFirst;   // the clippedRanges entry of its first slot to clip
  std::int16_t rowMin, rowMax;  // the tile rows its triangles touch (rowMin > rowMax: none)
  std::uint32_t owner = 0;      // the thread that staged it (rasterization prefers it)
};

struct ClippedRange {
  std::uint32_t begin, end;  // the pieces of a clipped triangle in `triangles`
};

// Deferred lighting's mark of a pool vertex: whether a triangle left after culling uses it.
enum LightMark : std::uint8_t { kUnneeded = 0, kNeeded = 1 };

// Everything buffered between two flushes. The vectors only grow, so that a frame like the last
// one neither reallocates nor clears them; the counts say what is in use.
struct Frame {
  explicit Frame(Framebuffer& framebuffer);

  Framebuffer& fb;
  int tilesX, tilesY;

  // Every distinct state submitted since the last flush; the last one is current. Primitives
  // name theirs by index (Triangle::kStateBits).
  std::vector<PipelineState> states;
  bool stateUsed = false;  // whether a buffered primitive refers to states.back()
  const PipelineState& current() const { return states.back(); }
  std::uint32_t currentIndex() {
    stateUsed = true;
    return std::uint32_t(states.size() - 1);
  }

  // The vertex pool: the vertices of buffered primitives, the first poolUsed of each vector.
  std::vector<Vertex, BufferAllocator<Vertex>> vertexPool;
  std::size_t poolUsed = 0;
  std::vector<Projected, BufferAllocator<Projected>> projected;             // per vertex
  std::vector<std::uint8_t, BufferAllocator<std::uint8_t>> outcodes;        // per vertex
  std::vector<RasterVertex, BufferAllocator<RasterVertex>> rasterVertices;  // per vertex
  // Room for n vertices at the end of the pool; returns the first one's index.
  std::size_t growPool(std::size_t n);

  // Deferred lighting: per pool vertex (of the draws being staged), kUnneeded or kNeeded (what
  // staging stores, without reading it: a read-modify-write would chain the triangles that share
  // a vertex through memory), and whether it was lit (so that a vertex that a later part of its
  // draw marks again is lit once).
  std::vector<std::uint8_t> lightMarks, lightDone;
  // Room for the marks of pool vertices [0, n) (only grows; not while staging runs).
  void growLightMarks(std::size_t n) {
    if (lightMarks.size() < n) lightMarks.resize(n), lightDone.resize(n);
  }
  // Pool vertices [base, base + n): unneeded and unlit.
  void clearLightMarks(std::size_t base, std::size_t n) {
    std::fill_n(lightMarks.begin() + std::ptrdiff_t(base), n, kUnneeded);
    std::fill_n(lightDone.begin() + std::ptrdiff_t(base), n, 0);
  }

  // The staged triangles: the first triangleCount of `triangles` and of tileRects.
  std::vector<Triangle, BufferAllocator<Triangle>> triangles;
  std::vector<TileRect, BufferAllocator<TileRect>> tileRects;
  std::size_t triangleCount = 0;
  // Room for n more triangles; returns the first one's index.
  std::size_t addTriangles(std::size_t n) {
    const std::size_t first = triangleCount;
    triangleCount += n;
    if (triangles.size() < triangleCount) {
      triangles.resize(triangleCount);
      tileRects.resize(triangleCount);
    }
    return first;
  }
  bool toClip(std::size_t slot) const { return tileRects[slot].y0 == kToClip.y0; }
  // The staged chunks of triangles not binned yet, in submission order, and the pieces of the
  // clipped ones (binning takes them where their triangle was).
  std::vector<StagedChunk> stagedChunks;
  std::vector<ClippedRange> clippedRanges;
  std::vector<Line> lines;
  std::vector<Point> points;
  std::vector<PixelRectangle> pixelRectangles;

  // The tiles of the framebuffer that pixel bounds touch.
  TileRect tileRect(int minX, int minY, int maxX, int maxY) const {
    if (maxX < 0 || maxY < 0 || minX >= fb.width || minY >= fb.height) return {1, 1, 0, 0};
    // (Shifts of values known to be non-negative here.)
    return {std::int16_t(unsigned(std::max(minX, 0)) >> kTileShift),
            std::int16_t(unsigned(std::max(minY, 0)) >> kTileShift),
            std::int16_t(unsigned(std::min(maxX, fb.width - 1)) >> kTileShift),
            std::int16_t(unsigned(std::min(maxY, fb.height - 1)) >> kTileShift)};
  }
  // Per tile, its bin: the entries (index | kind << kKindShift) of the primitives that touch it,
  // in submission order; busyTiles lists the tiles with a non-empty bin in first-use order
  // (listBusy; `listed` marks them).
  std::vector<std::vector<std::uint32_t>> bins;
  std::vector<int> busyTiles;
  std::vector<std::uint8_t> listed;
  // Parallel binning's later parts (Binner::binPending): while binSets > 1, tile t's entries are
  // bins[t], then laterBins[(s − 1) · tiles + t] for s = 1 … binSets − 1, in submission order.
  std::vector<std::vector<std::uint32_t>> laterBins;
  int binSets = 1;
  // Per bin set, per tile, kOwners counts: the triangles binned there that each thread staged
  // (set s at s · tiles · kOwners; the sets are summed into set 0 by mergeVotes).
  std::vector<std::uint32_t> tileVotes;

  int tileCount() const { return tilesX * tilesY; }
  void listBusy(int tile) {
    if (listed[std::size_t(tile)] == 0) listed[std::size_t(tile)] = 1, busyTiles.push_back(tile);
  }
  // Appends tile's later bins to its bin (one thread per tile at a time).
  void mergeBins(int tile);
  // Adds tile's later sets' votes to set 0's.
  void mergeVotes(int tile);
  // Merges every busy tile's later bins and votes: binSets is 1 after.
  void mergeAllBins();

  PendingClear pendingClear;
};

// The part of `rect` (nullopt: everything) inside the framebuffer, as [x0, x1) × [y0, y1).
struct ClampedRect {
  int x0, y0, x1, y1;
};
ClampedRect clampRect(const Framebuffer& fb, const std::optional<PixelRect>& rect);

}  // namespace lightlab::raster
