#include "lightlab/raster/pipeline.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstddef>
#include <cstring>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <fmt/format.h>
#include <hwy/targets.h>
#include <glm/geometric.hpp>

#include "lightlab/lighting/shade.h"
#include "lightlab/raster/project.h"
#include "lightlab/raster/setup.h"
#include "lightlab/raster/small.h"
#include "lightlab/raster/span.h"
#include "lightlab/raster/stage.h"
#include "lightlab/raster/texture.h"

namespace lightlab::raster {
namespace {

constexpr int kTileShift = 6;
constexpr int kTileSize = 1 << kTileShift;
// Guard band: triangles are clipped against |x|, |y| ≤ kGuardBand · w, so window coordinates
// stay within a few viewports of the screen and the 64-bit edge functions cannot overflow.
constexpr float kGuardBand = kClipGuardBand;
constexpr int kMaxViewportSize = 16384;
constexpr int kMaxViewportOffset = 32768;

using Vertex = PipelineVertex;

Vertex lerp(const Vertex& a, const Vertex& b, float t) {
  auto mix = [t](const auto& u, const auto& v) { return u + (v - u) * t; };
  Vertex v;
  v.clip = mix(a.clip, b.clip);
  v.front = mix(a.front, b.front);
  v.frontSecondary = mix(a.frontSecondary, b.frontSecondary);
  v.back = mix(a.back, b.back);
  v.backSecondary = mix(a.backSecondary, b.backSecondary);
  v.pEye = mix(a.pEye, b.pEye);
  v.nEye = mix(a.nEye, b.nEye);
  v.color = mix(a.color, b.color);
  v.st = mix(a.st, b.st);
  return v;
}

// Sutherland–Hodgman against one plane d(v) ≥ 0.
template <class Dist>
void clipPolygon(std::vector<Vertex>& poly, std::vector<Vertex>& scratch, Dist dist) {
  scratch.clear();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vertex& a = poly[i];
    const Vertex& b = poly[(i + 1) % poly.size()];
    const float da = dist(a.clip), db = dist(b.clip);
    if (da >= 0.0f) scratch.push_back(a);
    if ((da >= 0.0f) != (db >= 0.0f)) scratch.push_back(lerp(a, b, da / (da - db)));
  }
  poly.swap(scratch);
}

// The six planes of the view volume, d(v) ≥ 0 inside (GL 2.1 §2.12).
float viewVolumeDistance(const glm::vec4& c, int plane) {
  switch (plane) {
    case 0:
      return c.w + c.z;
    case 1:
      return c.w - c.z;
    case 2:
      return c.w - c.x;
    case 3:
      return c.w + c.x;
    case 4:
      return c.w - c.y;
    default:
      return c.w + c.y;
  }
}

std::uint8_t toUnorm8(float c) {
  // Clamp then round to nearest, as GL 2.1 §2.14.9 converts colours to fixed point (ties to
  // even: lrint in the default rounding mode, which SSE's conversion uses inline).
  const float scaled = std::clamp(c, 0.0f, 1.0f) * 255.0f;
#if defined(__SSE2__)
  return static_cast<std::uint8_t>(_mm_cvtss_si32(_mm_set_ss(scaled)));
#else
  return static_cast<std::uint8_t>(std::lrint(scaled));
#endif
}

bool depthPasses(DepthFunc f, float z, float stored) {
  switch (f) {
    case DepthFunc::Never:
      return false;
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
      return true;
  }
  return true;
}

bool validViewport(const PixelRect& v) {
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

// A 1-pixel line as llvmpipe draws it (lp_setup_line.c): a parallelogram one pixel across the
// minor axis, its ends moved so that the diamond-exit rule of GL 2.1 §3.4.1 decides the end
// pixels, rasterized with the triangle fill rule. Coordinates are llvmpipe's: y down (gallium
// framebuffers put row 0 at the top), in 1/256 pixel, shifted by half a pixel so that pixel
// (i, j) is sampled at (i, j)·256.
struct Line {
  std::int64_t c[4], dcdx[4], dcdy[4];  // edge k: c − dcdx·X + dcdy·Y > 0 inside
  int minX, minY, maxX, maxY;           // GL pixel bounds (y up), inclusive
  Vertex v[2];
  bool xMajor;
  float major[2];  // the endpoints' major-axis coordinate (x; or y down), unsnapped
  float z[2];
  float invW[2];
  std::uint32_t state;
};

struct Point {
  int x, y;  // the GL pixel
  Vertex v;
  float z;
  std::uint32_t state;
};

// Bin entries: primitive index in the low 30 bits, kind in the top two.
constexpr std::uint32_t kKindShift = 30;
constexpr std::uint32_t kIndexMask = (std::uint32_t{1} << kKindShift) - 1;
enum Kind : std::uint32_t { kTriangle = 0, kLine = 1, kPoint = 2 };

// Worker threads that live as long as the pipeline: run(f) calls f on every worker and on the
// caller, and returns when all have returned. A frame runs hundreds of short parallel steps, so
// both sides spin for a few tens of microseconds before they sleep on a condition variable
// (waking a sleeping thread costs more than many of the steps).
class WorkerPool {
 public:
  explicit WorkerPool(int workers) {
    for (int i = 0; i < workers; ++i) threads_.emplace_back([this, i] { loop(i + 1); });
  }
  ~WorkerPool() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_.store(true);
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Calls f(thread) on every worker (thread 1, 2, …) and on the caller (thread 0); returns when
  // all have returned.
  template <class F>
  void run(F& f) {
    run(&invoke<F>, &f);
  }

 private:
  static constexpr int kSpins = 40000;  // about half a millisecond of pause instructions

  template <class F>
  static void invoke(void* f, int thread) {
    (*static_cast<F*>(f))(thread);
  }

  static void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }

  void run(void (*job)(void*, int), void* context) {
    job_ = job;
    context_ = context;
    running_.store(int(threads_.size()), std::memory_order_relaxed);
    {
      // Under the mutex, so that a worker about to sleep sees the new generation.
      const std::lock_guard<std::mutex> lock(mutex_);
      generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    job(context, 0);
    for (int i = 0; i < kSpins && running_.load(std::memory_order_acquire) != 0; ++i) pause();
    if (running_.load(std::memory_order_acquire) != 0) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, [this] { return running_.load(std::memory_order_acquire) == 0; });
    }
  }

  void loop(int thread) {
    std::uint64_t seen = 0;
    for (;;) {
      auto changed = [&] {
        return stop_.load() || generation_.load(std::memory_order_acquire) != seen;
      };
      for (int i = 0; i < kSpins && !changed(); ++i) pause();
      if (!changed()) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, changed);
      }
      if (stop_.load()) return;
      seen = generation_.load(std::memory_order_acquire);
      job_(context_, thread);
      if (running_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        const std::lock_guard<std::mutex> lock(mutex_);
        done_.notify_one();
      }
    }
  }

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  // Written by run() before the release increment of generation_ that publishes them.
  void (*job_)(void*, int) = nullptr;
  void* context_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<int> running_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace

namespace detail {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::align_val_t kCacheLine{64}, kHugeAlignment{kHugePage};
std::size_t hugeRounded(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}
}  // namespace

void* allocateBuffer(std::size_t bytes) {
  if (bytes < kHugePage) return ::operator new(bytes, kCacheLine);
  const std::size_t rounded = hugeRounded(bytes);
  void* p = ::operator new(rounded, kHugeAlignment);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  (void)madvise(p, rounded, MADV_HUGEPAGE);  // advice: without it the pages are ordinary ones
#endif
  return p;
}

void freeBuffer(void* p, std::size_t bytes) noexcept {
  if (bytes < kHugePage) {
    ::operator delete(p, kCacheLine);
  } else {
    ::operator delete(p, kHugeAlignment);
  }
}
}  // namespace detail

Framebuffer::Framebuffer(int w, int h) : width(w), height(h) {
  if (w < 1 || h < 1 || w > 16384 || h > 16384) {
    throw std::invalid_argument(
        fmt::format("framebuffer {}x{} is invalid: expected sizes in [1, 16384]", w, h));
  }
  color.assign(std::size_t(w) * std::size_t(h), glm::u8vec4(0));
  depth.assign(color.size(), 1.0f);
}

namespace {
// rect ∩ the framebuffer as [x0, x1) × [y0, y1).
struct Span {
  int x0, y0, x1, y1;
};
Span clampRect(const Framebuffer& fb, const std::optional<PixelRect>& rect) {
  if (!rect) return {0, 0, fb.width, fb.height};
  const PixelRect& r = *rect;
  const auto x1 = std::int64_t{r.x} + std::max(r.width, 0);
  const auto y1 = std::int64_t{r.y} + std::max(r.height, 0);
  return {std::clamp(r.x, 0, fb.width), std::clamp(r.y, 0, fb.height),
          int(std::clamp<std::int64_t>(x1, 0, fb.width)),
          int(std::clamp<std::int64_t>(y1, 0, fb.height))};
}
}  // namespace

void Framebuffer::clearColor(const glm::vec4& rgba, std::optional<PixelRect> rect,
                             glm::bvec4 mask) {
  const glm::u8vec4 c(toUnorm8(rgba.r), toUnorm8(rgba.g), toUnorm8(rgba.b), toUnorm8(rgba.a));
  const Span s = clampRect(*this, rect);
  for (int y = s.y0; y < s.y1; ++y) {
    const std::size_t row = std::size_t(y) * std::size_t(width);
    if (glm::all(mask)) {
      std::fill_n(color.begin() + std::ptrdiff_t(row + std::size_t(s.x0)), std::max(s.x1 - s.x0, 0),
                  c);
      continue;
    }
    for (int x = s.x0; x < s.x1; ++x) {
      glm::u8vec4& p = color[row + std::size_t(x)];
      for (int k = 0; k < 4; ++k) {
        if (mask[k]) p[k] = c[k];
      }
    }
  }
}

void Framebuffer::clearDepth(float value, std::optional<PixelRect> rect, bool mask) {
  if (!mask) return;
  const float d = std::clamp(value, 0.0f, 1.0f);
  const Span s = clampRect(*this, rect);
  for (int y = s.y0; y < s.y1; ++y) {
    std::fill_n(
        depth.begin() + std::ptrdiff_t(std::size_t(y) * std::size_t(width) + std::size_t(s.x0)),
        std::max(s.x1 - s.x0, 0), d);
  }
}

Image Framebuffer::toImage() const {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.at(x, height - 1 - y) = color[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
  }
  return image;
}

struct Pipeline::Impl {
  Impl(Framebuffer& framebuffer, const PipelineOptions& options)
      : fb(framebuffer),
        tilesX((framebuffer.width + kTileSize - 1) / kTileSize),
        tilesY((framebuffer.height + kTileSize - 1) / kTileSize),
        threads(options.threads > 0 ? options.threads
                                    : int(std::max(1u, std::thread::hardware_concurrency()))),
        progress(options.progress),
        simd(options.simd),
        smallIsa(supportedIsa()) {
    states.push_back(PipelineState{});
    bins.resize(std::size_t(tilesX) * std::size_t(tilesY));
    tileVotes.assign(bins.size() * kOwners, 0);
  }

  Framebuffer& fb;
  int tilesX, tilesY, threads;
  std::function<void(int, int)> progress;
  bool simd;
  // The instruction sets the scalar hot loops may use (rasterizeSmall): those of the best SIMD
  // target Highway allows here.
  enum class Isa { kBase, kV3, kV4 };
  Isa smallIsa;
  static Isa supportedIsa() {
#if defined(__x86_64__)
    const std::int64_t targets = hwy::SupportedTargets();
    if ((targets & HWY_AVX3) != 0) return Isa::kV4;
    if ((targets & HWY_AVX2) != 0) return Isa::kV3;
#endif
    return Isa::kBase;
  }
  std::unique_ptr<WorkerPool> pool;

  // Every distinct state submitted since the last flush; the last one is current.
  std::vector<PipelineState> states;
  bool stateUsed = false;  // whether a buffered primitive refers to states.back()
  // The buffered triangles: the first triangleCount of `triangles` (and of tileRects), which only
  // grow, so that a frame like the last one neither reallocates nor clears them.
  std::vector<Triangle, BufferAllocator<Triangle>> triangles;
  std::size_t triangleCount = 0;
  // Per triangle, the tiles its bounds touch (what binning reads, kept apart from the triangle).
  struct TileRect {
    std::int16_t x0, y0, x1, y1;  // inclusive; x0 > x1 when no tile
  };
  std::vector<TileRect, BufferAllocator<TileRect>> tileRects;
  std::vector<Line> lines;
  std::vector<Point> points;
  std::vector<std::vector<std::uint32_t>> bins;
  std::vector<int> busyTiles;  // tiles with a non-empty bin, in first-use order
  // Clears of the whole framebuffer wait for the flush, where each tile clears its own pixels
  // just before its primitives (in cache, on the thread that draws there) instead of a pass of
  // their own over all of memory.
  struct PendingClear {
    bool color = false, depth = false;
    glm::u8vec4 rgba{0};
    float z = 1.0f;
    bool any() const { return color || depth; }
  } pendingClear;
  // The vertices of buffered triangles: the first poolUsed of vertexPool (which only grows, so
  // that a frame like the last one reuses the memory without touching it first).
  std::vector<Vertex, BufferAllocator<Vertex>> vertexPool;
  // The clip positions of the pool vertices of draws given by BatchDraw::fillClip (their pool
  // records' are not written; clipping copies them in where it needs them).
  std::vector<glm::vec4, BufferAllocator<glm::vec4>> clipStore;
  std::size_t poolUsed = 0;
  std::vector<Projected, BufferAllocator<Projected>> projected;             // per vertex
  std::vector<std::uint8_t, BufferAllocator<std::uint8_t>> outcodes;        // per vertex
  std::vector<RasterVertex, BufferAllocator<RasterVertex>> rasterVertices;  // per vertex
  // The staged chunks of triangles not binned yet, in submission order: binning waits for the
  // flush (or for a line or point), so that it runs once over many draws, in bands of tile rows
  // that skip the chunks outside them.
  struct StagedChunk {
    std::uint32_t first;          // its first slot in `triangles`
    std::uint32_t kept;           // the slots it kept, from `first`
    std::uint32_t clippedFirst;   // the clippedRanges entry of its first slot to clip
    std::int16_t rowMin, rowMax;  // the tile rows its triangles touch (rowMin > rowMax: none)
    std::uint32_t owner = 0;      // the thread that staged it (rasterization prefers it)
  };
  std::vector<StagedChunk> stagedChunks;
  // Deferred lighting: per pool vertex (of the draws being staged), kUnneeded or kNeeded (what
  // staging stores, without reading it: a read-modify-write would chain the triangles that share
  // a vertex through memory), and whether it was lit (lightRange's, so that a vertex that a later
  // part of its draw marks again is lit once).
  std::vector<std::uint8_t> lightMarks, lightDone;
  std::vector<int> jobs;
  struct ClippedRange {
    std::uint32_t begin, end;  // the pieces of a clipped triangle in `triangles`
  };
  std::vector<ClippedRange> clippedRanges;      // in submission order, for binPending
  std::vector<std::vector<int>> bandBusy;       // binPending's first-used tiles per band
  std::vector<int> bandRows;                    // binPending's band bounds (tile rows)
  std::vector<std::size_t> rowWork;             // binPending's triangles per tile row
  std::size_t storedBase = 0, storedCount = 0;  // vertexStorage's room in the pool
  std::atomic<std::size_t> storedProjected{0};  // of it, vertices projectStored projected
  std::vector<Vertex> poly, scratch;
  std::vector<std::uint32_t> polygon;
  PipelineStats stats;
  std::atomic<std::size_t> fragments{0};

  const PipelineState& current() const {
    return states.back();
  }
  std::uint32_t currentIndex() {
    stateUsed = true;
    return std::uint32_t(states.size() - 1);
  }

  // Bins a line or point (after the triangles staged before it).
  void binRect(std::uint32_t entry, int minX, int minY, int maxX, int maxY) {
    binPending();
    const TileRect r = tileRect(minX, minY, maxX, maxY);
    for (int ty = r.y0; ty <= r.y1; ++ty) {
      for (int tx = r.x0; tx <= r.x1; ++tx) {
        std::vector<std::uint32_t>& bin = bins[std::size_t(ty * tilesX + tx)];
        if (bin.empty()) busyTiles.push_back(ty * tilesX + tx);
        bin.push_back(entry);
      }
    }
  }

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

  // The tiles of the framebuffer that pixel bounds touch.
  TileRect tileRect(int minX, int minY, int maxX, int maxY) const {
    if (maxX < 0 || maxY < 0 || minX >= fb.width || minY >= fb.height) return {1, 1, 0, 0};
    // (Shifts of values known to be non-negative here.)
    return {std::int16_t(unsigned(std::max(minX, 0)) >> kTileShift),
            std::int16_t(unsigned(std::max(minY, 0)) >> kTileShift),
            std::int16_t(unsigned(std::min(maxX, fb.width - 1)) >> kTileShift),
            std::int16_t(unsigned(std::min(maxY, fb.height - 1)) >> kTileShift)};
  }

  // Bins triangle `index` into its tiles in rows [rowBegin, rowEnd) only.
  // `owner`: the thread that staged it (a vote for its tiles' rasterizing thread).
  void binTriangle(std::uint32_t index, int rowBegin, int rowEnd, std::vector<int>& busy,
                   std::uint32_t owner) {
    const TileRect& r = tileRects[index];
    const std::uint32_t entry = index | (kTriangle << kKindShift);
    const int y0 = std::max(int(r.y0), rowBegin), y1 = std::min(int(r.y1), rowEnd - 1);
    for (int ty = y0; ty <= y1; ++ty) {
      for (int tx = r.x0; tx <= r.x1; ++tx) {
        const auto tile = std::size_t(ty * tilesX + tx);
        std::vector<std::uint32_t>& bin = bins[tile];
        if (bin.empty()) busy.push_back(int(tile));
        bin.push_back(entry);
        if (owner < kOwners) ++tileVotes[tile * kOwners + owner];
      }
    }
  }
  // Per tile, the triangles binned there that each of the first kOwners threads staged (they
  // are in its cache): the tile goes to the thread with the most, first.
  static constexpr std::uint32_t kOwners = 4;
  std::vector<std::uint32_t> tileVotes;
  std::vector<int> ownJobs;      // busy tiles, grouped by owner
  std::vector<int> ownJobStart;  // owner k's tiles: ownJobs[ownJobStart[k], ownJobStart[k + 1])

  // Bins the staged chunks' triangles, and the pieces of those that were clipped, in submission
  // order; then forgets the chunks. Bands of whole tile rows go to every thread (one per
  // thread), each band the only writer of its bins and reading only the chunks whose rows reach
  // it. The bands split the rows by the triangles that reach them, not evenly: the draws of one
  // flush often fill a strip of the screen only. (Two bands per thread scanned twice as many
  // triangles of the chunks that cross a band's edge: a flush of the vertex bench spans ~6 tile
  // rows, its spheres 2–3 each; binning took 31 % more instructions than one band.)
  void binPending() {
    if (stagedChunks.empty()) return;
    std::size_t slots = 0;
    for (const StagedChunk& c : stagedChunks) slots += c.kept;
    const int bands = threads > 1 && slots >= kParallelTriangles ? std::min(threads, tilesY) : 1;
    if (bandBusy.size() < std::size_t(bands)) bandBusy.resize(std::size_t(bands));  // only grows
    // Band b has the rows [bandRows[b], bandRows[b + 1]).
    bandRows.assign(std::size_t(bands) + 1, tilesY);
    bandRows[0] = 0;
    if (bands > 1) {
      rowWork.assign(std::size_t(tilesY), 0);
      std::size_t total = 0;
      for (const StagedChunk& c : stagedChunks) {
        for (int r = std::max(0, int(c.rowMin)); r <= std::min(tilesY - 1, int(c.rowMax)); ++r) {
          rowWork[std::size_t(r)] += c.kept;
          total += c.kept;
        }
      }
      std::size_t sum = 0;
      int band = 1;
      for (int r = 0; r < tilesY && band < bands; ++r) {
        sum += rowWork[std::size_t(r)];
        while (band < bands && sum * std::size_t(bands) >= total * std::size_t(band)) {
          bandRows[std::size_t(band++)] = r + 1;
        }
      }
    }
    auto binBand = [&](int band, std::vector<int>& busy) {
      const int rowBegin = bandRows[std::size_t(band)], rowEnd = bandRows[std::size_t(band) + 1];
      if (rowBegin >= rowEnd) return;
      // Consecutive triangles mostly lie in one tile, the same one: a run of them is gathered
      // here and appended to the bin at once (appending one at a time chains each triangle to
      // the last through the bin's end pointer and the tile's vote count in memory). The run is
      // appended before anything else is binned, so every bin keeps submission order.
      constexpr std::size_t kRun = 64;
      std::uint32_t run[kRun];
      // The run's state in locals (a lambda capturing them by reference kept them in memory for
      // the whole loop); flushRun takes them by value.
      std::size_t runCount = 0, runTile = 0;
      std::uint32_t runOwner = kOwners;
      auto flushRun = [this, &busy, &run](std::size_t count, std::size_t tile,
                                          std::uint32_t owner) {
        if (count == 0) return;
        std::vector<std::uint32_t>& bin = bins[tile];
        if (bin.empty()) busy.push_back(int(tile));
        bin.insert(bin.end(), run, run + count);
        if (owner < kOwners) tileVotes[tile * kOwners + owner] += std::uint32_t(count);
      };
      const TileRect* const rects = tileRects.data();
      const int columns = tilesX;
      const auto bandHeight = unsigned(rowEnd - rowBegin);
      for (const StagedChunk& c : stagedChunks) {
        if (c.rowMax < rowBegin || c.rowMin >= rowEnd) continue;
        std::size_t next = c.clippedFirst;
        const std::uint32_t owner = c.owner, end = c.first + c.kept;
        if (owner != runOwner) {
          flushRun(runCount, runTile, runOwner);
          runCount = 0, runOwner = owner;
        }
        for (std::uint32_t i = c.first; i < end; ++i) {
          // The common case in a loop of its own, on locals: a triangle in one tile (a triangle
          // to clip has y0 > y1), appended to the run when that tile's row is in the band.
          for (; i < end; ++i) {
            const TileRect r = rects[i];
            if (r.x0 != r.x1 || r.y0 != r.y1) break;
            if (unsigned(r.y0 - rowBegin) >= bandHeight) continue;
            const auto tile = std::size_t(r.y0 * columns + r.x0);
            if (tile != runTile || runCount == kRun) {
              flushRun(runCount, runTile, runOwner);
              runCount = 0, runTile = tile;
            }
            run[runCount++] = i | (kTriangle << kKindShift);
          }
          if (i == end) break;
          flushRun(runCount, runTile, runOwner);
          runCount = 0;
          if (!toClip(i)) {
            binTriangle(i, rowBegin, rowEnd, busy, c.owner);
          } else {
            const ClippedRange& cr = clippedRanges[next++];
            for (std::uint32_t t = cr.begin; t < cr.end; ++t) {
              binTriangle(t, rowBegin, rowEnd, busy, kOwners);  // clipped on the submitting thread
            }
          }
        }
      }
      flushRun(runCount, runTile, runOwner);
    };
    if (bands == 1) {
      binBand(0, busyTiles);
    } else {
      parallelFor(
          std::size_t(bands), 1,
          [&](std::size_t begin, std::size_t end) {
            for (std::size_t b = begin; b < end; ++b) {
              bandBusy[b].clear();
              binBand(int(b), bandBusy[b]);
            }
          },
          1);
      for (int b = 0; b < bands; ++b) {
        busyTiles.insert(busyTiles.end(), bandBusy[std::size_t(b)].begin(),
                         bandBusy[std::size_t(b)].end());
      }
    }
    stagedChunks.clear();
    clippedRanges.clear();
  }

  // Window coordinates (y up) as raster::render always computed them.
  static glm::vec3 toWindow(const PipelineState& s, const glm::vec4& clip) {
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    // glDepthRange clamps both to [0, 1] (GL 2.1 §2.11.1).
    const float n = std::clamp(s.depthNear, 0.0f, 1.0f), f = std::clamp(s.depthFar, 0.0f, 1.0f);
    return {(ndc.x * 0.5f + 0.5f) * float(s.viewport.width) + float(s.viewport.x),
            (ndc.y * 0.5f + 0.5f) * float(s.viewport.height) + float(s.viewport.y),
            n + (f - n) * (ndc.z * 0.5f + 0.5f)};
  }

  // Buffered work is rasterized before it would pass these (bounded memory at any scene size).
  static constexpr std::size_t kMaxBufferedTriangles = std::size_t{1} << 19;
  static constexpr std::size_t kMaxPoolVertices = std::size_t{1} << 18;
  // Below these counts the submitting thread works alone.
  static constexpr std::size_t kParallelVertices = 4096;
  static constexpr std::size_t kParallelTriangles = 4096;
  // (Stored vertices of a lit draw: lighting costs far more per vertex than projection.)
  static constexpr std::size_t kParallelLighting = 1024;
  enum Staged : std::uint8_t { kDropped, kReady, kNeedsClipping };
  static constexpr std::size_t kStageChunk = 1024;
  // The tile rectangle of a kept slot whose triangle waits for clipping (real ones have y0 ≥ 0).
  static constexpr TileRect kToClip{1, -1, 0, -2};
  bool toClip(std::size_t slot) const {
    return tileRects[slot].y0 == kToClip.y0;
  }
  enum LightMark : std::uint8_t { kUnneeded = 0, kNeeded = 1 };
  // Room for the marks of pool vertices [0, n) (only grows; not while staging runs).
  void growLightMarks(std::size_t n) {
    if (lightMarks.size() < n) lightMarks.resize(n), lightDone.resize(n);
  }
  // Pool vertices [base, base + n): unneeded and unlit.
  void clearLightMarks(std::size_t base, std::size_t n) {
    std::fill_n(lightMarks.begin() + std::ptrdiff_t(base), n, kUnneeded);
    std::fill_n(lightDone.begin() + std::ptrdiff_t(base), n, 0);
  }
  // Triangles at least this many pixels wide (in the tile) go to the SIMD span kernel.
  static constexpr int kSpanMinWidth = 3;

  // Runs f(begin, end) over [0, count) in chunks (each starting at a multiple of kChunk), on
  // every thread when count ≥ `parallel`.
  // Thread k starts on the k-th of `threads` equal parts, then helps with the others' rest: the
  // steps of a draw split their vertices and triangles alike, so a thread mostly reads what it
  // wrote the step before (from its own cache, not the other core's).
  template <class F>
  void parallelFor(std::size_t count, std::size_t parallel, F&& f, std::size_t kChunk = 2048) {
    if (threads <= 1 || count < parallel) {
      f(std::size_t{0}, count);
      return;
    }
    ensurePool();
    // Parts of whole chunks: every chunk starts at a multiple of kChunk.
    const auto parts = std::size_t(threads);
    const std::size_t chunks = (count + kChunk - 1) / kChunk;
    for (std::size_t p = 0; p < parts; ++p) cursors[p].next.store(0, std::memory_order_relaxed);
    auto worker = [&](int thread) {
      for (std::size_t k = 0; k < parts; ++k) {
        const std::size_t p = (std::size_t(thread) + k) % parts;
        const std::size_t firstChunk = chunks * p / parts;
        const std::size_t size = chunks * (p + 1) / parts - firstChunk;
        for (std::size_t c; (c = cursors[p].next.fetch_add(1)) < size;) {
          const std::size_t begin = (firstChunk + c) * kChunk;
          f(begin, std::min(begin + kChunk, count));
        }
      }
    };
    pool->run(worker);
  }
  struct alignas(64) Cursor {
    std::atomic<std::size_t> next{0};
  };
  std::unique_ptr<Cursor[]> cursors;  // parallelFor's, one per part
  void ensurePool() {
    if (pool) return;
    pool = std::make_unique<WorkerPool>(threads - 1);
    cursors = std::make_unique<Cursor[]>(std::size_t(threads));
  }

  // `clipped`: a vertex of a clipped polygon, inside the planes up to rounding (no outcode).
  Projection project(const PipelineState& s, const glm::vec4& c, bool clipped) const {
    Projection p{};
    for (int k = 0; k < 4 && !clipped; ++k) {
      if (!std::isfinite(c[k])) {
        p.outcode = kUnusable;
        return p;
      }
    }
    // The planes of clipPolygon below, d(v) ≥ 0 inside.
    if (!clipped) {
      p.outcode =
          std::uint8_t((c.z + c.w < 0.0f ? kOutNear : 0) | (c.w - c.z < 0.0f ? kOutFar : 0) |
                       (kGuardBand * c.w - c.x < 0.0f ? kOutRight : 0) |
                       (kGuardBand * c.w + c.x < 0.0f ? kOutLeft : 0) |
                       (kGuardBand * c.w - c.y < 0.0f ? kOutTop : 0) |
                       (kGuardBand * c.w + c.y < 0.0f ? kOutBottom : 0));
      if (p.outcode != 0) return p;
    }
    p.window = toWindow(s, c);
    // Clipping keeps well-formed triangles inside the guard band; where float precision was lost
    // (coordinates near 1e30, w near 0) a vertex can still land far outside or be non-finite.
    const float limit =
        2.0f * kGuardBand * float(std::max(s.viewport.width, s.viewport.height)) + 16.0f;
    if (!(std::abs(p.window.x - float(s.viewport.x)) <= limit &&
          std::abs(p.window.y - float(s.viewport.y)) <= limit && std::isfinite(p.window.z))) {
      p.outcode = kUnusable;
      return p;
    }
    p.invW = 1.0f / c.w;
    // Within `limit` of the viewport's corner, itself within kMaxViewportOffset: in fixed point
    // (times 256) |window| fits 32 bits.
    static_assert((2 * std::int64_t(kGuardBand) * kMaxViewportSize + 16 + kMaxViewportOffset +
                   kMaxViewportSize) *
                      kSubpixelOne <
                  std::numeric_limits<std::int32_t>::max());
    p.fixed.fx = std::int32_t(toFixed(p.window.x));
    p.fixed.fy = std::int32_t(toFixed(p.window.y));
    return p;
  }

  // Appends vertices to the pool with their window positions; returns the first one's index.
  std::uint32_t addVertices(const PipelineState& s, const Vertex* v, std::size_t n,
                            bool clipped = false) {
    const std::size_t base = reserveVertices(n, false);
    std::copy(v, v + n, vertexPool.begin() + std::ptrdiff_t(base));
    projectVertices(s, base, n, clipped);
    return std::uint32_t(base);
  }

  // Room for n vertices at the end of the pool (flushing first if the pool is full).
  std::size_t reserveVertices(std::size_t n, bool mayFlush = true) {
    if (mayFlush && poolUsed > 0 && poolUsed + n > kMaxPoolVertices) flush();
    const std::size_t base = poolUsed;
    poolUsed += n;
    if (vertexPool.size() < poolUsed) vertexPool.resize(poolUsed);
    if (clipStore.size() < poolUsed) clipStore.resize(poolUsed);
    if (projected.size() < poolUsed) projected.resize(poolUsed);
    if (outcodes.size() < poolUsed) outcodes.resize(poolUsed);
    if (rasterVertices.size() < poolUsed) rasterVertices.resize(poolUsed);
    return base;
  }

  void projectVertices(const PipelineState& s, std::size_t base, std::size_t n, bool clipped) {
    parallelFor(n, kParallelVertices, [&](std::size_t begin, std::size_t end) {
      if (!clipped) {
        projectRange(s, base + begin, end - begin);
        return;
      }
      for (std::size_t i = begin; i < end; ++i) {
        store(base + i, project(s, vertexPool[base + i].clip, clipped));
      }
    });
  }

  // Pool vertex i's projection, and its colour for the rasterizer — unless `litLater`: deferred
  // lighting stores the colour of each vertex a triangle left after culling uses, and no other
  // vertex's is read.
  void store(std::size_t i, const Projection& p, bool litLater = false) {
    projected[i] = {p.outcode != 0 ? kOutsideFx : p.fixed.fx, p.fixed.fy, p.window.x, p.window.y};
    outcodes[i] = std::uint8_t(p.outcode);
    if (litLater) {
      rasterVertices[i].window = p.window;
      rasterVertices[i].invW = p.invW;
    } else {
      rasterVertices[i] = {p.window, p.invW, vertexPool[i].front};
    }
  }

  // project() of the pool vertices [first, first + n) (not clipped ones), by the SIMD kernel
  // unless SIMD is off: the same results.
  void projectRange(const PipelineState& s, std::size_t first, std::size_t n,
                    bool litLater = false) {
    if (!simd) {
      for (std::size_t i = first; i < first + n; ++i) {
        store(i, project(s, vertexPool[i].clip, false), litLater);
      }
      return;
    }
    const detail::ProjectParams params = projectParams(s);
    constexpr std::size_t kBlock = Pipeline::kClipBlock;  // a multiple of every target's lanes
    alignas(64) float in[4][kBlock];
    for (std::size_t done = 0; done < n; done += kBlock) {
      const std::size_t m = std::min(kBlock, n - done);
      for (std::size_t i = 0; i < m; ++i) {
        const glm::vec4& c = vertexPool[first + done + i].clip;
        in[0][i] = c.x, in[1][i] = c.y, in[2][i] = c.z, in[3][i] = c.w;
      }
      projectBlock(params, first + done, m, in, litLater);
    }
  }
  static detail::ProjectParams projectParams(const PipelineState& s) {
    const float nearDepth = std::clamp(s.depthNear, 0.0f, 1.0f);
    const float farDepth = std::clamp(s.depthFar, 0.0f, 1.0f);
    return {kGuardBand,
            float(s.viewport.width),
            float(s.viewport.height),
            float(s.viewport.x),
            float(s.viewport.y),
            nearDepth,
            farDepth - nearDepth,
            2.0f * kGuardBand * float(std::max(s.viewport.width, s.viewport.height)) + 16.0f,
            {kOutNear, kOutFar, kOutRight, kOutLeft, kOutTop, kOutBottom},
            kUnusable};
  }
  // The SIMD projection of pool vertices [first, first + m) (m ≤ kClipBlock) from their clip
  // positions' planes `in` (room for kClipBlock each; padded here).
  // With `clip`, the positions are also stored there as records (clipStore's).
  void projectBlock(const detail::ProjectParams& params, std::size_t first, std::size_t m,
                    float (&in)[4][Pipeline::kClipBlock], bool litLater,
                    glm::vec4* clip = nullptr) {
    constexpr std::size_t kBlock = Pipeline::kClipBlock;
    const std::size_t padded = (m + 15) / 16 * 16;
    for (std::size_t i = m; i < padded; ++i) in[0][i] = in[1][i] = in[2][i] = 0.0f, in[3][i] = 1.0f;
    if (litLater) {  // the records written by the kernel (the front colour comes later)
      static_assert(sizeof(RasterVertex) % sizeof(float) == 0 &&
                    offsetof(RasterVertex, invW) == 12);
      const detail::ProjectPlanes planes{in[0],   in[1],   in[2],   in[3],   nullptr, nullptr,
                                         nullptr, nullptr, nullptr, nullptr, nullptr};
      detail::projectRecords(params, planes, m,
                             {&projected[first].fx, &rasterVertices[first].window.x,
                              sizeof(RasterVertex) / sizeof(float), &outcodes[first],
                              clip != nullptr ? &clip->x : nullptr});
      return;
    }
    if (clip != nullptr) {
      for (std::size_t i = 0; i < m; ++i) clip[i] = {in[0][i], in[1][i], in[2][i], in[3][i]};
    }
    alignas(64) float out[4][kBlock];
    alignas(64) std::int32_t fixed[2][kBlock], codes[kBlock];
    const detail::ProjectPlanes planes{in[0],  in[1],  in[2],    in[3],    out[0], out[1],
                                       out[2], out[3], fixed[0], fixed[1], codes};
    detail::projectPlanes(params, planes, padded);
    for (std::size_t i = 0; i < m; ++i) {
      store(first + i,
            {{out[0][i], out[1][i], out[2][i]},
             out[3][i],
             {fixed[0][i], fixed[1][i], 0.0f, 0.0f},
             std::uint32_t(codes[i])},
            litLater);
    }
  }

  // Facing and culling from the window-space signed area of a polygon of pool vertices (GL 2.1
  // §2.14.1); false when culled. `useBack`: back-facing under two-sided colour selection.
  bool faceAndCull(const PipelineState& s, const std::uint32_t* idx, std::size_t n,
                   bool& useBack) const {
    float area = 0.0f;
    if (n == 3) {  // the same sum, unrolled, from the line staging reads anyway
      const Projected &a = projected[idx[0]], &b = projected[idx[1]], &c = projected[idx[2]];
      area += a.wx * b.wy - b.wx * a.wy;
      area += b.wx * c.wy - c.wx * b.wy;
      area += c.wx * a.wy - a.wx * c.wy;
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3& a = rasterVertices[idx[i]].window;
        const glm::vec3& b = rasterVertices[idx[(i + 1) % n]].window;
        area += a.x * b.y - b.x * a.y;
      }
    }
    const bool ccw = area > 0.0f;
    const bool backFacing = s.frontFace == FrontFace::CounterClockwise ? !ccw : ccw;
    if (s.cull == CullMode::FrontAndBack || (s.cull == CullMode::Back && backFacing) ||
        (s.cull == CullMode::Front && !backFacing)) {
      return false;
    }
    useBack = backFacing && s.twoSide;
    return true;
  }

  // The fixed-point setup of pool triangle idx; false for zero area or no pixel to cover.
  // `provoking`: which of idx flat shading takes the colours of. (The per-triangle and per-pixel
  // helpers are always inlined: the hot loops that call them outgrow GCC's inlining budget.)
  [[gnu::always_inline]] bool setup(const std::uint32_t (&idx)[3], int provoking, bool useBack,
                                    std::uint32_t state, Triangle& t) const {
    std::int64_t fx[3], fy[3];
    for (int k = 0; k < 3; ++k) {
      fx[k] = projected[idx[k]].fx;
      fy[k] = projected[idx[k]].fy;
    }
    bool flipped = false;
    if (!setupTriangle(fx, fy, t.fixed, flipped)) return false;
    // No pixel centre within the bounds (a sliver or a speck between centres): nothing to draw.
    if (t.fixed.minX > t.fixed.maxX || t.fixed.minY > t.fixed.maxY) return false;
    // Most triangles of a dense mesh have small bounds: their coverage is found here, once (and
    // one that covers no pixel centre is not kept).
    const bool small = hasSmallBounds(t.fixed);
    const std::uint32_t mask = small ? coverageMask(t.fixed) : 0;
    if (small && mask == 0) return false;
    t.v[0] = idx[0];
    t.v[1] = flipped ? idx[2] : idx[1];
    t.v[2] = flipped ? idx[1] : idx[2];
    t.set(state, flipped && provoking != 0 ? 3 - provoking : provoking, useBack, mask, small);
    return true;
  }

  // A triangle whose vertices are all inside the clip planes is set up straight away (any
  // thread); one that needs clipping waits for the submitting thread.
  [[gnu::always_inline]] Staged stage(const PipelineState& s, const std::uint32_t (&idx)[3],
                                      int provoking, std::uint32_t state, Triangle& t) const {
    const std::uint32_t o0 = outcodes[idx[0]], o1 = outcodes[idx[1]], o2 = outcodes[idx[2]];
    if (((o0 | o1 | o2) & kUnusable) != 0) return kDropped;
    if ((o0 & o1 & o2) != 0) return kDropped;  // all outside one plane: nothing is left
    if ((o0 | o1 | o2) != 0) return kNeedsClipping;
    bool useBack = false;
    if (!faceAndCull(s, idx, 3, useBack)) return kDropped;
    // Set up on the stack: the buffer is written only for a triangle that stays (many small ones
    // cover no pixel centre).
    Triangle local;
    if (!setup(idx, provoking, useBack, state, local)) return kDropped;
    t = local;
    return kReady;
  }

  // Clips pool triangle idx against the near and far planes and the guard band
  // (Sutherland–Hodgman), then sets up the pieces of the polygon left, after the buffered
  // triangles (the caller bins them). `provoking`: the pool index of the vertex whose colours
  // flat shading takes; they become every polygon vertex's.
  void clip(const PipelineState& s, const std::uint32_t (&idx)[3], std::uint32_t provoking,
            std::uint32_t state) {
    poly.clear();
    for (std::uint32_t i : idx) poly.push_back(vertexPool[i]);
    clipPolygon(poly, scratch, [](const glm::vec4& c) { return c.z + c.w; });  // near
    clipPolygon(poly, scratch, [](const glm::vec4& c) { return c.w - c.z; });  // far
    clipPolygon(poly, scratch, [](const glm::vec4& c) { return kGuardBand * c.w - c.x; });
    clipPolygon(poly, scratch, [](const glm::vec4& c) { return kGuardBand * c.w + c.x; });
    clipPolygon(poly, scratch, [](const glm::vec4& c) { return kGuardBand * c.w - c.y; });
    clipPolygon(poly, scratch, [](const glm::vec4& c) { return kGuardBand * c.w + c.y; });
    if (poly.size() < 3) return;
    if (s.shadeMode == ShadeMode::Flat) {
      const Vertex& pv = vertexPool[provoking];
      for (Vertex& u : poly) {
        u.front = pv.front;
        u.back = pv.back;
        u.frontSecondary = pv.frontSecondary;
        u.backSecondary = pv.backSecondary;
      }
    }
    // The clipped polygon's vertices join the pool (interpolated ones are new).
    const std::uint32_t base = addVertices(s, poly.data(), poly.size(), true);
    polygon.resize(poly.size());
    for (std::size_t i = 0; i < poly.size(); ++i) {
      polygon[i] = base + std::uint32_t(i);
      if (outcodes[polygon[i]] == kUnusable) return;
    }
    bool useBack = false;
    if (!faceAndCull(s, polygon.data(), polygon.size(), useBack)) return;
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
      const std::uint32_t piece[3] = {polygon[0], polygon[i], polygon[i + 1]};
      Triangle t;
      if (!setup(piece, 0, useBack, state, t)) continue;
      const std::size_t index = addTriangles(1);
      triangles[index] = t;
      tileRects[index] = tileRect(t.fixed.minX, t.fixed.minY, t.fixed.maxX, t.fixed.maxY);
      ++stats.trianglesDrawn;
    }
  }

  // Throws std::invalid_argument unless indices are whole triangles, each index below n (checked
  // on every thread; the first bad one is reported).
  void checkIndices(std::span<const std::uint32_t> indices, std::size_t n) {
    if (indices.size() % 3 != 0) {
      throw std::invalid_argument(
          fmt::format("{} triangle indices: expected a multiple of 3", indices.size()));
    }
    std::atomic<std::size_t> firstBad{indices.size()};
    parallelFor(indices.size(), kParallelTriangles, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        if (indices[i] < n) continue;
        keepLowest(firstBad, i);
        return;
      }
    });
    const std::size_t i = firstBad.load();
    if (i < indices.size()) throwIndexOutOfRange(i, indices[i], n);
  }
  // lowest = min(lowest, i), from any thread.
  static void keepLowest(std::atomic<std::size_t>& lowest, std::size_t i) {
    std::size_t seen = lowest.load();
    while (i < seen && !lowest.compare_exchange_weak(seen, i)) {
    }
  }
  [[noreturn]] static void throwIndexOutOfRange(std::size_t i, std::uint32_t index, std::size_t n) {
    throw std::invalid_argument(
        fmt::format("index {} = {} is out of range: expected [0, {})", i, index, n));
  }

  // Triangles over `vertices`: indices, three per triangle, all below vertices.size().
  void drawTriangles(const Vertex* vertices, std::size_t vertexCount, const std::uint32_t* indices,
                     std::size_t indexCount, int provokingIndex) {
    if (indexCount < 3 || !validViewport(current().viewport)) {
      stats.trianglesIn += indexCount / 3;
      return;
    }
    const std::size_t base = reserveVertices(vertexCount);
    std::copy(vertices, vertices + vertexCount, vertexPool.begin() + std::ptrdiff_t(base));
    drawPooled(base, vertexCount, indices, indexCount, provokingIndex, false, nullptr, true);
  }

  // What staging a piece of a draw needs — its triangles indices[0, 3n), their slots from
  // `start`, their chunks from `chunkBase` — and what staging found.
  struct StageJob {
    const PipelineState* s = nullptr;
    std::uint32_t state = 0;
    const std::uint32_t* indices = nullptr;
    std::size_t n = 0, start = 0, chunkBase = 0, chunks = 0;
    std::uint32_t base = 0;  // pool index of the draw's vertex 0
    std::size_t vertexCount = 0;
    int pv = 2;
    bool flat = false, checkWhileStaging = false, mark = false;
    bool clipFilled = false;  // the draw's clip positions are in clipStore (BatchDraw::fillClip)
    // Ranged: only the triangles in `ranges` (of the draw, whose triangle `offset` is this job's
    // first); a whole draw's job stages them into one chunk, as many slots as they are.
    bool ranged = false, whole = false;
    std::size_t offset = 0;
    std::span<const IndexRange> ranges;
    detail::StageParams params{};
    std::atomic<std::size_t> ready{0}, needsClipping{0}, firstBad{0};
  };

  // Reserves the slots and chunks of a piece of a draw (on the submitting thread).
  void prepareJob(StageJob& job, const PipelineState& s, std::uint32_t state,
                  const std::uint32_t* indices, std::size_t first, std::size_t n,
                  std::uint32_t base, std::size_t vertexCount, int pv, bool checkWhileStaging,
                  bool mark, bool ranged = false, std::span<const IndexRange> ranges = {},
                  bool whole = false) {
    job.s = &s;
    job.state = state;
    job.clipFilled = false;
    job.indices = indices + 3 * first;
    job.n = n;
    job.ranged = ranged;
    job.whole = ranged && whole;
    job.offset = first;
    job.ranges = ranges;
    std::size_t slots = n;
    if (job.whole) {
      slots = 0;
      for (const IndexRange& r : ranges) slots += r.end - r.begin;
    }
    job.start = addTriangles(slots);
    // Each chunk of kStageChunk triangles keeps what stays — triangles set up, and those to
    // clip (a marker in tileRects) — in order at the front of its slots, so that binning and
    // rasterization read dense memory. (A whole draw's job is one chunk.)
    job.chunks = job.whole ? 1 : (n + kStageChunk - 1) / kStageChunk;
    job.chunkBase = stagedChunks.size();
    stagedChunks.resize(job.chunkBase + job.chunks);  // reuses the capacity of earlier frames
    job.base = base;
    job.vertexCount = vertexCount;
    job.pv = pv;
    // Flat triangles read their provoking vertex's colours only (clipping interpolates all).
    job.flat = s.shadeMode == ShadeMode::Flat;
    job.checkWhileStaging = checkWhileStaging;
    job.mark = mark;
    Triangle flags, flipped, back;
    flags.set(state, pv, false, 0, true);
    flipped.set(state, pv != 0 ? 3 - pv : pv, false, 0, true);
    back.set(0, 0, true);
    job.params = {base,
                  std::uint32_t(vertexCount),
                  s.frontFace == FrontFace::CounterClockwise,
                  s.cull == CullMode::Front || s.cull == CullMode::FrontAndBack,
                  s.cull == CullMode::Back || s.cull == CullMode::FrontAndBack,
                  s.twoSide,
                  flags.bits,
                  flipped.bits,
                  back.bits,
                  Triangle::kMaskShift,
                  fb.width,
                  fb.height,
                  kTileShift};
    job.ready = 0;
    job.needsClipping = 0;
    job.firstBad = n;
  }

  // Stages the job's triangles [begin, end) into its slots from begin (begin a multiple of
  // kStageChunk; the range's first chunk records what it kept), on any thread. `owner`: the
  // thread whose cache holds what it read and wrote (rasterization prefers it for their tiles).
  void stageRange(StageJob& job, std::size_t begin, std::size_t end, std::uint32_t owner) {
    const PipelineState& s = *job.s;
    const int pv = job.pv;
    const auto* projectedWords = reinterpret_cast<const std::int64_t*>(projected.data());
    // The draw's light marks, by draw vertex (null without deferred lighting; in a register:
    // the byte stores could alias the vector's pointer as far as the compiler knows).
    std::uint8_t* const marks = job.mark ? lightMarks.data() + job.base : nullptr;
    const bool flat = job.flat;
    // The vertices a kept triangle lights: its provoking one (flat) or all three. (Everything
    // by value: the loop below keeps it in registers.)
    auto markOf = [](std::uint8_t* m, bool flatOnly, int provoking, const std::uint32_t* tri) {
      auto mark = [m](std::uint32_t v) {
        std::atomic_ref<std::uint8_t>(m[v]).store(kNeeded, std::memory_order_relaxed);
      };
      if (flatOnly) {
        mark(tri[provoking]);
      } else {
        mark(tri[0]), mark(tri[1]), mark(tri[2]);
      }
    };
    std::size_t kept = job.start + begin, readyHere = 0, clippingHere = 0;
    int rowMin = tilesY, rowMax = -1;
    // A triangle set up in triangles[kept] with its tiles r (whose rows rowMin, rowMax already
    // take in): the vertices it lights.
    auto keep = [&](const TileRect& r, const std::uint32_t* tri) {
      tileRects[kept] = r;
      ++readyHere;
      ++kept;
      if (marks != nullptr) markOf(marks, flat, pv, tri);
    };
    // The same, its tiles found here.
    auto keepReady = [&](const Triangle& t, const std::uint32_t* tri) {
      const TileRect r = tileRect(t.fixed.minX, t.fixed.minY, t.fixed.maxX, t.fixed.maxY);
      if (r.x0 <= r.x1) rowMin = std::min(rowMin, int(r.y0)), rowMax = std::max(rowMax, int(r.y1));
      keep(r, tri);
    };
    // One triangle at a time.
    auto one = [&](std::size_t i) {
      const std::uint32_t* tri = job.indices + 3 * i;
      if (job.checkWhileStaging &&
          (tri[0] >= job.vertexCount || tri[1] >= job.vertexCount || tri[2] >= job.vertexCount)) {
        keepLowest(job.firstBad, i);
        return;
      }
      const std::uint32_t idx[3] = {job.base + tri[0], job.base + tri[1], job.base + tri[2]};
      Triangle& t = triangles[kept];
      const Staged staged = stage(s, idx, pv, job.state, t);
      if (staged == kDropped) return;
      if (staged == kReady) {
        keepReady(t, tri);
        return;
      }
      std::copy(idx, idx + 3, t.v);  // clipped later, in order, on this thread
      t.set(job.state, pv, false);
      tileRects[kept] = kToClip;
      ++clippingHere;
      ++kept;
      if (marks != nullptr) markOf(marks, false, pv, tri);
    };
    // The triangles [from, to).
    auto piece = [&](std::size_t from, std::size_t to) {
      if (!simd || to - from < 16) {  // (fewer than a vector of lanes: one at a time)
        for (std::size_t i = from; i < to; ++i) one(i);
        return;
      }
      // Blocks of triangles through the SIMD staging; what it leaves, one at a time.
      constexpr std::size_t kBlock = 256;
      alignas(64) std::int32_t quarter[4][4 * kBlock];
      alignas(64) std::int32_t code[kBlock];
      alignas(64) std::int32_t keptList[kBlock + 16];
      alignas(64) std::int32_t rects[2 * kBlock];  // TileRect's layout
      const detail::StagedPlanes planes{
          keptList, code, {quarter[0], quarter[1], quarter[2], quarter[3]}, rects};
      static_assert(sizeof(TileRect) == 8 && offsetof(TileRect, y0) == 2 &&
                    offsetof(TileRect, x1) == 4 && offsetof(TileRect, y1) == 6);
      static_assert(sizeof(Triangle) == 4 * detail::kRecordWords &&
                    offsetof(Triangle, fixed) == 0 && offsetof(FixedTriangle, area2) == 40 &&
                    offsetof(Triangle, v) == 48 && offsetof(Triangle, bits) == 60);
      for (std::size_t i = from; i < to;) {
        const std::size_t m = std::min(kBlock, to - i);
        std::size_t listed = 0;
        const std::size_t decided = detail::stageSmall(
            job.params, projectedWords, job.indices + 3 * i, m, planes, listed, rowMin, rowMax);
        // The ready ones, as keep() would keep them, with what the loop changes in registers
        // (kept and readyHere live in memory while the lambdas above may change them).
        auto* const records = reinterpret_cast<unsigned char*>(triangles.data());
        TileRect* const slots = tileRects.data();
        const std::uint32_t* const tris = job.indices + 3 * i;
        // (Copies: the captured ones were reread through the closure for every triangle.)
        std::uint8_t* const blockMarks = marks;
        const bool blockFlat = flat;
        const int blockPv = pv;
        std::size_t at = kept, ready = 0;
        for (std::size_t j = 0; j < listed; ++j) {
          const auto k = std::size_t(keptList[j]);
          if (code[k] != detail::kStageReady) [[unlikely]] {
            kept = at, readyHere += ready, ready = 0;
            if (code[k] == detail::kStageSlow) {
              one(i + k);
            } else {
              keepLowest(job.firstBad, i + k);
            }
            at = kept;
            continue;
          }
          unsigned char* record = records + sizeof(Triangle) * at;
          for (int q = 0; q < 4; ++q) std::memcpy(record + 16 * q, quarter[q] + 4 * k, 16);
          std::memcpy(slots + at, rects + 2 * k, sizeof(TileRect));  // (its rows taken in)
          ++at, ++ready;
          if (blockMarks != nullptr) markOf(blockMarks, blockFlat, blockPv, tris + 3 * k);
        }
        kept = at, readyHere += ready;
        for (std::size_t k = decided; k < m; ++k) one(i + k);
        i += m;
      }
    };
    if (job.ranged) {
      forEachIn(job.ranges, job.offset + begin, job.offset + end,
                [&](std::size_t a, std::size_t b) { piece(a - job.offset, b - job.offset); });
    } else {
      piece(begin, end);
    }
    stagedChunks[job.chunkBase + begin / kStageChunk] = {std::uint32_t(job.start + begin),
                                                         std::uint32_t(kept - job.start - begin),
                                                         0,
                                                         std::int16_t(rowMin),
                                                         std::int16_t(rowMax),
                                                         owner};
    job.ready += readyHere;
    job.needsClipping += clippingHere;
  }

  // After staging (on the submitting thread): the triangles to clip, in order, their pieces
  // after the buffered triangles (binning takes them where their triangle was).
  void finishJob(StageJob& job) {
    stats.trianglesDrawn += job.ready.load();
    if (job.needsClipping.load() == 0) return;
    for (std::size_t c = job.chunkBase; c < job.chunkBase + job.chunks; ++c) {
      StagedChunk& chunk = stagedChunks[c];
      chunk.clippedFirst = std::uint32_t(clippedRanges.size());
      for (std::uint32_t i = chunk.first; i < chunk.first + chunk.kept; ++i) {
        if (!toClip(i)) continue;
        const Triangle& t = triangles[i];
        const std::uint32_t idx[3] = {t.v[0], t.v[1], t.v[2]};
        if (job.clipFilled) {
          for (std::uint32_t v : idx) vertexPool[v].clip = clipStore[v];
        }
        if (job.mark) {  // (DeferredLighting::lightFront left the lit front colour there only)
          for (std::uint32_t v : idx) vertexPool[v].front = rasterVertices[v].front;
        }
        const auto begin = std::uint32_t(triangleCount);
        clip(*job.s, idx, t.provoking(), job.state);
        clippedRanges.push_back({begin, std::uint32_t(triangleCount)});
        for (std::uint32_t piece = begin; piece < triangleCount; ++piece) {
          const TileRect& r = tileRects[piece];
          if (r.x0 > r.x1) continue;
          chunk.rowMin = std::min(chunk.rowMin, r.y0);
          chunk.rowMax = std::max(chunk.rowMax, r.y1);
        }
      }
    }
  }

  // A chunk that kept nothing needs no binning (and leaves nothing for a flush to do).
  void dropEmptyChunks(std::size_t from) {
    stagedChunks.erase(
        std::remove_if(stagedChunks.begin() + std::ptrdiff_t(from), stagedChunks.end(),
                       [](const StagedChunk& c) { return c.kept == 0; }),
        stagedChunks.end());
  }

  // Triangles over the pool's vertices [base, base + vertexCount), projected unless
  // `preProjected` (then projectStored did it), lit after culling by `deferred` if given.
  // `checked`: the indices are known to be whole triangles, each below vertexCount. Otherwise a
  // draw that fits the triangle buffer checks its indices while it stages them (one pass less)
  // and, finding a bad one, throws as checkIndices does, leaving nothing drawn; any other draw
  // is checked first.
  void drawPooled(std::size_t poolBase, std::size_t vertexCount, const std::uint32_t* indices,
                  std::size_t indexCount, int provokingIndex, bool preProjected,
                  const Pipeline::DeferredLighting* deferred, bool checked, bool ranged = false,
                  std::span<const IndexRange> ranges = {}, bool clipFilled = false) {
    const std::size_t count = indexCount / 3;
    const bool drawable = count > 0 && validViewport(current().viewport);
    const bool checkWhileStaging = !checked && drawable && indexCount % 3 == 0 &&
                                   triangleCount + count <= kMaxBufferedTriangles;
    if (!checked && !checkWhileStaging) checkIndices({indices, indexCount}, vertexCount);
    stats.trianglesIn += count;
    if (!drawable) return;
    if (!preProjected) projectVertices(current(), poolBase, vertexCount, false);
    const auto base = std::uint32_t(poolBase);
    const int pv = std::clamp(provokingIndex, 0, 2);
    if (deferred != nullptr) {
      // Marks by pool index (only grows).
      growLightMarks(poolBase + vertexCount);
      clearLightMarks(poolBase, vertexCount);
    }
    for (std::size_t first = 0; first < count;) {
      if (triangleCount >= kMaxBufferedTriangles) rasterizeBuffered(true);
      const std::size_t n = std::min(count - first, kMaxBufferedTriangles - triangleCount);
      const PipelineState& s = current();
      const std::uint32_t state = currentIndex();
      StageJob job;
      prepareJob(job, s, state, indices, first, n, base, vertexCount, pv, checkWhileStaging,
                 deferred != nullptr, ranged, ranges);
      job.clipFilled = clipFilled;
      // Thread k starts on the k-th part of the chunks (parallelFor): its tiles' likely owner.
      const std::size_t parts = std::size_t(threads);
      auto ownerOf = [&](std::size_t begin) {
        if (parts <= 1 || n < kParallelTriangles) return std::uint32_t(0);
        const std::size_t c = begin / kStageChunk;
        std::size_t p = parts - 1;
        while (p > 0 && job.chunks * p / parts > c) --p;
        return std::uint32_t(p);
      };
      parallelFor(
          n, kParallelTriangles,
          [&](std::size_t begin, std::size_t end) { stageRange(job, begin, end, ownerOf(begin)); },
          kStageChunk);
      if (const std::size_t bad = job.firstBad.load(); bad < n) {
        // Nothing of the draw stays (it is the only piece: nothing was binned yet).
        triangleCount = job.start;
        stagedChunks.resize(job.chunkBase);
        stats.trianglesIn -= count;
        const std::uint32_t* tri = indices + 3 * (first + bad);
        const int k = tri[0] >= vertexCount ? 0 : tri[1] >= vertexCount ? 1 : 2;
        throwIndexOutOfRange(3 * (first + bad) + std::size_t(k), tri[k], vertexCount);
      }
      if (deferred != nullptr) lightMarked(*deferred, poolBase, vertexCount);
      // Clipping (rare) on this thread; binning waits for the flush.
      finishJob(job);
      dropEmptyChunks(job.chunkBase);
      first += n;
    }
  }

  void setState(const PipelineState& state) {
    if (state == states.back()) return;
    // Triangles name their state in kStateBits: past that many distinct states, flush first.
    if (stateUsed && states.size() > Triangle::kStateMask) flush();
    if (stateUsed) {
      states.push_back(state);
      stateUsed = false;
    } else {
      states.back() = state;
    }
  }

  // f(a, b) for each non-empty [a, b) = [begin, end) ∩ a range of `ranges` (ascending), in order.
  template <class F>
  static void forEachIn(std::span<const IndexRange> ranges, std::size_t begin, std::size_t end,
                        F&& f) {
    auto it = std::partition_point(ranges.begin(), ranges.end(),
                                   [&](const IndexRange& r) { return r.end <= begin; });
    for (; it != ranges.end() && it->begin < end; ++it) {
      const std::size_t a = std::max<std::size_t>(it->begin, begin);
      const std::size_t b = std::min<std::size_t>(it->end, end);
      if (a < b) f(a, b);
    }
  }

  // The vertex stage of batch draw `draw` (d) for its stored vertices [from, to), pool index
  // base + i: the caller's fill, then the projection — of a ranged draw only the vertices in
  // its ranges, which are all its triangles left to stage read.
  void fillAndProject(const Pipeline::BatchDraw& d, Pipeline::FillVertices fill, void* context,
                      std::size_t draw, std::span<PipelineVertex> storage, const PipelineState& s,
                      std::size_t base, std::size_t from, std::size_t to,
                      std::atomic<std::int64_t>& projectionNs) {
    auto vertices = [&](std::size_t begin, std::size_t end) {
      if (d.fillClip != nullptr) {  // the clip positions alone, projected from their planes
        const detail::ProjectParams params = projectParams(s);
        constexpr std::size_t kBlock = Pipeline::kClipBlock;
        alignas(64) float in[4][kBlock];
        std::int64_t ns = 0;
        for (std::size_t first = begin; first < end; first += kBlock) {
          const std::size_t m = std::min(kBlock, end - first);
          d.fillClip(context, draw, first, first + m, in[0], in[1], in[2], in[3]);
          const auto start = std::chrono::steady_clock::now();
          glm::vec4* kept = clipStore.data() + base + first;
          if (simd) {
            projectBlock(params, base + first, m, in, true, kept);
          } else {
            for (std::size_t i = 0; i < m; ++i) kept[i] = {in[0][i], in[1][i], in[2][i], in[3][i]};
            for (std::size_t i = 0; i < m; ++i)
              store(base + first + i, project(s, kept[i], false), true);
          }
          ns += (std::chrono::steady_clock::now() - start).count();
        }
        projectionNs.fetch_add(ns, std::memory_order_relaxed);
        return;
      }
      fill(context, draw, begin, end, storage);
      const auto start = std::chrono::steady_clock::now();
      projectRange(s, base + begin, end - begin, d.lighting != nullptr);
      projectionNs.fetch_add((std::chrono::steady_clock::now() - start).count(),
                             std::memory_order_relaxed);
    };
    if (d.ranged) {
      forEachIn(d.vertices, from, to, vertices);
    } else {
      vertices(from, to);
    }
  }

  // A ranged draw's ranges: ascending, disjoint, within its triangles and vertices.
  static void checkRanges(const Pipeline::BatchDraw& d) {
    auto check = [](std::span<const IndexRange> ranges, std::size_t limit, const char* what) {
      std::size_t at = 0;
      for (const IndexRange& r : ranges) {
        if (r.begin < at || r.end < r.begin || r.end > limit) {
          throw std::invalid_argument(
              fmt::format("drawBatch: {} range [{}, {}) is not ascending within [{}, {})", what,
                          r.begin, r.end, at, limit));
        }
        at = r.end;
      }
    };
    check(d.triangles, d.indices.size() / 3, "triangle");
    check(d.vertices, d.vertexCount, "vertex");
  }

  // Pipeline::drawBatch: groups of draws that fit the buffers together.
  static constexpr std::size_t kMaxGroupDraws = 1024;
  void drawBatch(std::span<const Pipeline::BatchDraw> draws, Pipeline::FillVertices fill,
                 void* context) {
    for (const Pipeline::BatchDraw& d : draws) {
      if (d.ranged) checkRanges(d);  // (before anything is drawn)
      if (d.fillClip != nullptr &&
          (d.lighting == nullptr || d.state.texture || d.state.shadeMode == ShadeMode::PerPixel)) {
        throw std::invalid_argument(
            "drawBatch: fillClip needs deferred lighting, no texture and per-vertex shading");
      }
    }
    for (std::size_t i = 0; i < draws.size();) {
      std::size_t vertices = 0, count = 0, largest = 0, j = i;
      for (; j < draws.size() && j - i < kMaxGroupDraws; ++j) {
        const std::size_t v = draws[j].vertexCount, t = draws[j].indices.size() / 3;
        if (vertices + v > kMaxPoolVertices || count + t > kMaxBufferedTriangles) break;
        vertices += v, count += t, largest = std::max(largest, t);
      }
      // Whole draws per thread pay when each thread gets several and none outweighs the rest.
      const auto parts = std::size_t(threads);
      if (parts > 1 && j - i >= 4 * parts && largest * 4 * parts <= count) {
        drawWhole(draws, i, j, fill, context, vertices, count);
        i = j;
      } else {
        drawSpread(draws, i, fill, context);
        ++i;
      }
    }
  }

  // One draw over every thread (as the separate calls would draw it).
  void drawSpread(std::span<const Pipeline::BatchDraw> draws, std::size_t k,
                  Pipeline::FillVertices fill, void* context) {
    const Pipeline::BatchDraw& d = draws[k];
    setState(d.state);
    const std::size_t n = d.vertexCount;
    const std::size_t base = reserveVertices(n);
    const std::span<PipelineVertex> storage(vertexPool.data() + base, n);
    const PipelineState& s = current();
    std::atomic<std::int64_t> projectionNs{0};
    parallelFor(
        n, 1,
        [&](std::size_t begin, std::size_t end) {
          fillAndProject(d, fill, context, k, storage, s, base, begin, end, projectionNs);
        },
        512);
    stats.projectionSeconds += double(projectionNs.load()) * 1e-9 / double(threads);
    try {
      drawPooled(base, n, d.indices.data(), d.indices.size(), d.provoking, true, d.lighting, false,
                 d.ranged, d.triangles, d.fillClip != nullptr);
    } catch (const std::invalid_argument&) {
      poolUsed = base;  // the stored vertices are dropped with the draw
      throw;
    }
  }

  // Draws [i, j) (together within the buffers), each on one thread from its vertices to its
  // staged and lit triangles; then clipping, in order, on this thread.
  std::unique_ptr<StageJob[]> groupJobs;
  std::size_t groupJobCapacity = 0;
  std::vector<std::size_t> groupBases;
  void drawWhole(std::span<const Pipeline::BatchDraw> draws, std::size_t i, std::size_t j,
                 Pipeline::FillVertices fill, void* context, std::size_t vertices,
                 std::size_t count) {
    const std::size_t g = j - i;
    if (poolUsed + vertices > kMaxPoolVertices || triangleCount + count > kMaxBufferedTriangles ||
        states.size() + g > Triangle::kStateMask) {
      flush();
    }
    if (groupJobCapacity < g) {  // only grows
      groupJobs = std::make_unique<StageJob[]>(g);
      groupJobCapacity = g;
    }
    groupBases.resize(g);
    // States first (the vector may grow), then the room of every draw, in order.
    for (std::size_t k = 0; k < g; ++k) {
      setState(draws[i + k].state);
      groupJobs[k].state = currentIndex();
      groupBases[k] = reserveVertices(draws[i + k].vertexCount, false);
    }
    growLightMarks(poolUsed);
    const std::size_t firstTriangle = triangleCount, firstChunk = stagedChunks.size();
    for (std::size_t k = 0; k < g; ++k) {
      const Pipeline::BatchDraw& d = draws[i + k];
      const PipelineState& s = states[groupJobs[k].state];
      const std::size_t n = validViewport(s.viewport) ? d.indices.size() / 3 : 0;
      prepareJob(groupJobs[k], s, groupJobs[k].state, d.indices.data(), 0, n,
                 std::uint32_t(groupBases[k]), d.vertexCount, std::clamp(d.provoking, 0, 2), true,
                 d.lighting != nullptr, d.ranged && n > 0, d.triangles, true);
      groupJobs[k].clipFilled = d.fillClip != nullptr;
      stats.trianglesIn += d.indices.size() / 3;
    }
    std::atomic<std::size_t> lit{0};
    std::atomic<std::int64_t> lightingNs{0}, projectionNs{0};
    ensurePool();
    // Thread t starts on the t-th part of the draws, then helps with the others' rest (as
    // parallelFor): the same draws, pool slots and screen region stay with the same thread from
    // frame to frame.
    const auto parts = std::size_t(threads);
    for (std::size_t p = 0; p < parts; ++p) cursors[p].next.store(0, std::memory_order_relaxed);
    auto worker = [&](int thread) {
      for (std::size_t t = 0; t < parts; ++t) {
        const std::size_t p = (std::size_t(thread) + t) % parts;
        const std::size_t partBegin = g * p / parts, partSize = g * (p + 1) / parts - partBegin;
        for (std::size_t c; (c = cursors[p].next.fetch_add(1)) < partSize;) {
          drawOneWhole(draws, i, partBegin + c, fill, context, thread, lit, lightingNs,
                       projectionNs);
        }
      }
    };
    pool->run(worker);
    finishWhole(draws, i, g, firstTriangle, firstChunk, lit, lightingNs, projectionNs);
  }

  // One draw of a group of whole draws, on thread `thread`.
  void drawOneWhole(std::span<const Pipeline::BatchDraw> draws, std::size_t i, std::size_t k,
                    Pipeline::FillVertices fill, void* context, int thread,
                    std::atomic<std::size_t>& lit, std::atomic<std::int64_t>& lightingNs,
                    std::atomic<std::int64_t>& projectionNs) {
    const Pipeline::BatchDraw& d = draws[i + k];
    StageJob& job = groupJobs[k];
    const std::size_t base = groupBases[k], n = d.vertexCount;
    const std::span<PipelineVertex> storage(vertexPool.data() + base, n);
    fillAndProject(d, fill, context, i + k, storage, *job.s, base, 0, n, projectionNs);
    if (job.mark) clearLightMarks(base, n);
    if (job.n > 0) stageRange(job, 0, job.n, std::uint32_t(thread));
    if (d.lighting != nullptr && job.firstBad.load() == job.n) {
      const auto start = std::chrono::steady_clock::now();
      lit.fetch_add(lightRange(*d.lighting, base, n, 0, n), std::memory_order_relaxed);
      lightingNs.fetch_add((std::chrono::steady_clock::now() - start).count(),
                           std::memory_order_relaxed);
    }
  }

  // After a group of whole draws (on the submitting thread): bad indices, clipping in order,
  // the statistics.
  void finishWhole(std::span<const Pipeline::BatchDraw> draws, std::size_t i, std::size_t g,
                   std::size_t firstTriangle, std::size_t firstChunk,
                   const std::atomic<std::size_t>& lit, const std::atomic<std::int64_t>& lightingNs,
                   const std::atomic<std::int64_t>& projectionNs) {
    for (std::size_t k = 0; k < g; ++k) {
      StageJob& job = groupJobs[k];
      if (const std::size_t bad = job.firstBad.load(); bad < job.n) {
        // Nothing of the group stays (nothing of it was binned yet).
        triangleCount = firstTriangle;
        stagedChunks.resize(firstChunk);
        poolUsed = groupBases[0];
        for (std::size_t d = 0; d < g; ++d) stats.trianglesIn -= draws[i + d].indices.size() / 3;
        const std::uint32_t* tri = job.indices + 3 * bad;
        const std::size_t vc = job.vertexCount;
        const int c = tri[0] >= vc ? 0 : tri[1] >= vc ? 1 : 2;
        throwIndexOutOfRange(3 * bad + std::size_t(c), tri[c], vc);
      }
    }
    for (std::size_t k = 0; k < g; ++k) finishJob(groupJobs[k]);
    dropEmptyChunks(firstChunk);
    stats.verticesLit += lit.load();
    // Thread-seconds over the threads: a wall-clock share, as lightMarked reports.
    stats.lightingSeconds += double(lightingNs.load()) * 1e-9 / double(threads);
    stats.projectionSeconds += double(projectionNs.load()) * 1e-9 / double(threads);
  }

  // Lights the vertices marked kNeeded among [poolBase + begin, poolBase + end) of a draw's
  // stored vertices [poolBase, poolBase + n), in batches; returns how many it lit.
  std::size_t lightRange(const Pipeline::DeferredLighting& deferred, std::size_t poolBase,
                         std::size_t n, std::size_t begin, std::size_t end) {
    const std::span<PipelineVertex> storage(vertexPool.data() + poolBase, n);
    constexpr std::size_t kChunk = 256;
    std::size_t lit = 0;
    for (std::size_t first = begin; first < end; first += kChunk) {
      std::uint32_t marked[kChunk];
      std::size_t count = 0;
      const std::size_t last = std::min(end, first + kChunk);
      std::uint8_t* const marks = lightMarks.data() + poolBase;
      std::uint8_t* const done = lightDone.data() + poolBase;
      std::size_t v = first;
#if defined(__SSE2__)
      // Sixteen marks at a time: the needed ones not lit yet, by a bit mask.
      for (; v + 16 <= last; v += 16) {
        const __m128i m = _mm_loadu_si128(reinterpret_cast<const __m128i*>(marks + v));
        const __m128i d = _mm_loadu_si128(reinterpret_cast<const __m128i*>(done + v));
        const __m128i want = _mm_and_si128(_mm_cmpeq_epi8(m, _mm_set1_epi8(char(kNeeded))),
                                           _mm_cmpeq_epi8(d, _mm_setzero_si128()));
        auto bits = std::uint32_t(_mm_movemask_epi8(want));
        if (bits == 0) continue;
        _mm_storeu_si128(reinterpret_cast<__m128i*>(done + v),
                         _mm_or_si128(d, _mm_and_si128(want, _mm_set1_epi8(1))));
        for (; bits != 0; bits &= bits - 1) {
          marked[count++] = std::uint32_t(v) + std::uint32_t(std::countr_zero(bits));
        }
      }
#endif
      for (; v < last; ++v) {
        if (marks[v] != kNeeded || done[v] != 0) continue;
        marked[count++] = std::uint32_t(v);
        done[v] = 1;
      }
      if (count == 0) continue;
      if (deferred.lightFront != nullptr) {
        glm::vec4 front[kChunk];
        deferred.lightFront(deferred.context, storage, {marked, count}, front);
        for (std::size_t i = 0; i < count; ++i)
          rasterVertices[poolBase + marked[i]].front = front[i];
      } else {
        deferred.light(deferred.context, storage, {marked, count});
        for (std::size_t i = 0; i < count; ++i) {
          rasterVertices[poolBase + marked[i]].front = storage[marked[i]].front;
        }
      }
      lit += count;
    }
    return lit;
  }

  // Lights the stored vertices [poolBase, poolBase + n) marked kNeeded, on every thread: each
  // chunk of vertices collects its own marked ones (the scan is part of the parallel step) and
  // lights them, so that a thread mostly reads the vertices it transformed.
  void lightMarked(const Pipeline::DeferredLighting& deferred, std::size_t poolBase,
                   std::size_t n) {
    const auto start = std::chrono::steady_clock::now();
    std::atomic<std::size_t> lit{0};
    parallelFor(
        n, kParallelLighting,
        [&](std::size_t begin, std::size_t end) {
          // (One thread alone gets the whole range.)
          lit.fetch_add(lightRange(deferred, poolBase, n, begin, end), std::memory_order_relaxed);
        },
        256);
    stats.verticesLit += lit.load();
    stats.lightingSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  // Mesa's viewport transform for lines and points into llvmpipe's y-down frame: the state
  // tracker flips window-system framebuffers (a negative y scale, st_atom_viewport.c) and asks
  // for the bottom-left fill convention (bottom_edge_rule) so that GL's rules still hold; draw
  // then computes ndc · scale + translate.
  glm::vec3 toMesaWindow(const PipelineState& s, const glm::vec4& clip) const {
    const float invW = 1.0f / clip.w;
    const float halfW = float(s.viewport.width) * 0.5f, halfH = float(s.viewport.height) * 0.5f;
    const float n = std::clamp(s.depthNear, 0.0f, 1.0f), f = std::clamp(s.depthFar, 0.0f, 1.0f);
    const float halfZ = (f - n) * 0.5f;
    // llvmpipe's draw stage runs JIT code that fuses each multiply-add (FMA); matching that
    // rounding decides lines whose ends lie on the half-pixel grid.
    const float tx = float(s.viewport.x) + halfW;
    const float ty = float(fb.height) - (float(s.viewport.y) + halfH);
    const float x = std::fma(clip.x * invW, halfW, tx);
    const float y = std::fma(clip.y * invW, -halfH, ty);
    return {x, y, std::fma(clip.z * invW, halfZ, n + halfZ)};
  }

  // Whether a window position (llvmpipe's frame) lies within a few pixels of the viewport.
  bool nearViewport(const PipelineState& s, const glm::vec3& w) const {
    const float x0 = float(s.viewport.x) - 16.0f,
                x1 = float(s.viewport.x + s.viewport.width) + 16.0f;
    const float y0 = float(fb.height - s.viewport.y - s.viewport.height) - 16.0f;
    const float y1 = float(fb.height - s.viewport.y) + 16.0f;
    return w.x >= x0 && w.x <= x1 && w.y >= y0 && w.y <= y1;
  }

  // Clips the segment to the view volume (GL 2.1 §2.12: lines are clipped, not culled).
  static bool clipLine(Vertex& a, Vertex& b) {
    float t0 = 0.0f, t1 = 1.0f;
    for (int plane = 0; plane < 6; ++plane) {
      const float da = viewVolumeDistance(a.clip, plane), db = viewVolumeDistance(b.clip, plane);
      if (da < 0.0f && db < 0.0f) return false;
      if (da < 0.0f) t0 = std::max(t0, da / (da - db));
      if (db < 0.0f) t1 = std::min(t1, da / (da - db));
    }
    if (t0 > t1) return false;
    const Vertex a0 = a;
    if (t0 > 0.0f) a = lerp(a0, b, t0);
    if (t1 < 1.0f) b = lerp(a0, b, t1);
    return true;
  }

  void line(Vertex v1, Vertex v2) {
    ++stats.linesIn;
    const PipelineState& s = current();
    if (!validViewport(s.viewport)) return;
    for (const Vertex* v : {&v1, &v2}) {
      for (int k = 0; k < 4; ++k) {
        if (!std::isfinite(v->clip[k])) return;
      }
    }
    if (!clipLine(v1, v2)) return;
    const glm::vec3 w1 = toMesaWindow(s, v1.clip), w2 = toMesaWindow(s, v2.clip);
    // A clipped segment lies in the viewport; one far outside (or not finite) means float
    // precision was lost (coordinates near 1e30, w near 0): dropped, so fixed point cannot
    // overflow.
    if (!nearViewport(s, w1) || !nearViewport(s, w2)) return;
    Line l;
    l.v[0] = v1;
    l.v[1] = v2;
    l.z[0] = w1.z;
    l.z[1] = w2.z;
    l.invW[0] = 1.0f / v1.clip.w;
    l.invW[1] = 1.0f / v2.clip.w;
    l.state = currentIndex();
    // llvmpipe's try_setup_line (Mesa 22.3) for width 1, non-rectangular lines, pixel centres
    // at ½, in its y-down frame with the bottom-left fill convention. After each end's
    // diamond-exit decision it asks whether the parallelogram already covers that end pixel
    // (an end on a pixel boundary counts as covered: Mesa 22.3's sign tests) and, where the two
    // disagree, moves the end half a pixel along the line. x1diff… keep naming the endpoints as
    // given, also after the swap that orders them along the major axis.
    glm::vec2 p1(w1), p2(w2);
    const float dx = p1.x - p2.x, dy = p1.y - p2.y;
    if (dx * dx + dy * dy == 0.0f) return;
    const float x1diff = p1.x - std::floor(p1.x) - 0.5f, y1diff = p1.y - std::floor(p1.y) - 0.5f;
    float x2diff = p2.x - std::floor(p2.x) - 0.5f, y2diff = p2.y - std::floor(p2.y) - 0.5f;
    auto sign = [](float v) { return v >= 0.0f; };
    auto fracf = [](float v) { return v - std::floor(v); };
    float xOffset = 0.0f, yOffset = 0.0f, xOffsetEnd = 0.0f, yOffsetEnd = 0.0f;
    std::int64_t x[4], y[4];
    constexpr std::int64_t halfWidth = kSubpixelOne / 2;
    bool drawStart = false, drawEnd = false;
    l.xMajor = std::abs(dx) >= std::abs(dy);
    if (l.xMajor) {
      const float dydx = dy / dx;
      if (y2diff == -0.5f && dy < 0.0f) y2diff = 0.5f;
      // Diamond exit rule for the starting point.
      if (std::abs(x1diff) + std::abs(y1diff) < 0.5f) {
        drawStart = true;
      } else if (sign(x1diff) == sign(-dx)) {
        drawStart = false;
      } else if (sign(-y1diff) != sign(dy)) {
        drawStart = true;
      } else {
        const float yIntersect = fracf(p1.y) + x1diff * dydx;
        drawStart = yIntersect < 1.0f && yIntersect > 0.0f;
      }
      // ... and for the end point.
      if (std::abs(x2diff) + std::abs(y2diff) < 0.5f) {
        drawEnd = false;
      } else if (sign(x2diff) != sign(-dx)) {
        drawEnd = false;
      } else if (sign(-y2diff) == sign(dy)) {
        drawEnd = true;
      } else {
        const float yIntersect = fracf(p2.y) + x2diff * dydx;
        drawEnd = yIntersect < 1.0f && yIntersect > 0.0f;
      }
      if (dx < 0.0f) {
        std::swap(p1, p2);
        if ((x1diff <= 0.0f) != drawStart) {
          xOffsetEnd = -x1diff - 0.5f;
          yOffsetEnd = xOffsetEnd * dydx;
        }
        if ((x2diff >= 0.0f) != drawEnd) {
          xOffset = -x2diff - 0.5f;
          yOffset = xOffset * dydx;
        }
      } else {
        if ((x1diff > 0.0f) != drawStart) {
          xOffset = -x1diff + 0.5f;
          yOffset = xOffset * dydx;
        }
        if ((x2diff <= 0.0f) != drawEnd) {
          xOffsetEnd = -x2diff + 0.5f;
          yOffsetEnd = xOffsetEnd * dydx;
        }
      }
      x[0] = x[3] = toFixed(p1.x + xOffset - 0.5f);
      x[1] = x[2] = toFixed(p2.x + xOffsetEnd - 0.5f);
      const std::int64_t ya = toFixed(p1.y + yOffset - 0.5f);
      const std::int64_t yb = toFixed(p2.y + yOffsetEnd - 0.5f);
      y[0] = ya - halfWidth;
      y[1] = yb - halfWidth;
      y[2] = yb + halfWidth;
      y[3] = ya + halfWidth;
    } else {
      const float dxdy = dx / dy;
      if (x2diff == -0.5f && dx < 0.0f) x2diff = 0.5f;
      if (std::abs(x1diff) + std::abs(y1diff) < 0.5f) {
        drawStart = true;
      } else if (sign(-y1diff) == sign(dy)) {
        drawStart = false;
      } else if (sign(x1diff) != sign(-dx)) {
        drawStart = true;
      } else {
        const float xIntersect = fracf(p1.x) + y1diff * dxdy;
        drawStart = xIntersect < 1.0f && xIntersect > 0.0f;
      }
      if (std::abs(x2diff) + std::abs(y2diff) < 0.5f) {
        drawEnd = false;
      } else if (sign(-y2diff) != sign(dy)) {
        drawEnd = false;
      } else if (sign(x2diff) == sign(-dx)) {
        drawEnd = true;
      } else {
        const float xIntersect = fracf(p2.x) + y2diff * dxdy;
        drawEnd = xIntersect < 1.0f && xIntersect >= 0.0f;
      }
      if (dy > 0.0f) {
        std::swap(p1, p2);
        if ((y1diff >= 0.0f) != drawStart) {
          yOffsetEnd = -y1diff + 0.5f;
          xOffsetEnd = yOffsetEnd * dxdy;
        }
        if ((y2diff <= 0.0f) != drawEnd) {
          yOffset = -y2diff + 0.5f;
          xOffset = yOffset * dxdy;
        }
      } else {
        if ((y1diff < 0.0f) != drawStart) {
          yOffset = -y1diff - 0.5f;
          xOffset = yOffset * dxdy;
        }
        if ((y2diff >= 0.0f) != drawEnd) {
          yOffsetEnd = -y2diff - 0.5f;
          xOffsetEnd = yOffsetEnd * dxdy;
        }
      }
      const std::int64_t xa = toFixed(p1.x + xOffset - 0.5f);
      const std::int64_t xb = toFixed(p2.x + xOffsetEnd - 0.5f);
      x[0] = xa - halfWidth;
      x[1] = xb - halfWidth;
      x[2] = xb + halfWidth;
      x[3] = xa + halfWidth;
      y[0] = y[3] = toFixed(p1.y + yOffset - 0.5f);
      y[1] = y[2] = toFixed(p2.y + yOffsetEnd - 0.5f);
    }
    l.major[0] = l.xMajor ? w1.x : w1.y;
    l.major[1] = l.xMajor ? w2.x : w2.y;
    for (int k = 0; k < 4; ++k) {
      const int n = (k + 1) % 4;
      l.dcdx[k] = y[k] - y[n];
      l.dcdy[k] = x[k] - x[n];
      l.c[k] = l.dcdx[k] * x[k] - l.dcdy[k] * y[k];
      // Bottom-left fill convention in the y-down frame: left and bottom edges own their pixels.
      if (l.dcdx[k] < 0 || (l.dcdx[k] == 0 && l.dcdy[k] < 0)) ++l.c[k];
    }
    const auto [mnx, mxx] = std::minmax({x[0], x[1], x[2], x[3]});
    const auto [mny, mxy] = std::minmax({y[0], y[1], y[2], y[3]});
    const int gx0 = int((mnx + kSubpixelOne - 1) >> kSubpixelBits);
    const int gx1 = int((mxx + kSubpixelOne - 1) >> kSubpixelBits) - 1;
    l.minX = gx0;
    l.maxX = gx1;
    // Rows in the y-down frame (with the bottom-edge-rule adjustment), then GL's.
    const int gy0 = int((mny + kSubpixelOne) >> kSubpixelBits);
    const int gy1 = int((mxy + kSubpixelOne) >> kSubpixelBits) - 1;
    l.minY = fb.height - 1 - gy1;
    l.maxY = fb.height - 1 - gy0;
    const auto index = std::uint32_t(lines.size());
    lines.push_back(l);
    binRect(index | (kLine << kKindShift), l.minX, l.minY, l.maxX, l.maxY);
  }

  void point(const Vertex& v) {
    ++stats.pointsIn;
    const PipelineState& s = current();
    if (!validViewport(s.viewport)) return;
    for (int k = 0; k < 4; ++k) {
      if (!std::isfinite(v.clip[k])) return;
    }
    for (int plane = 0; plane < 6; ++plane) {
      if (viewVolumeDistance(v.clip, plane) < 0.0f) return;
    }
    const glm::vec3 w = toMesaWindow(s, v.clip);
    if (!nearViewport(s, w)) return;
    // GL 2.1 §3.3.1 for size 1: the pixel (⌊x⌋, ⌊y⌋), as llvmpipe's legacy points compute it
    // from the snapped position.
    Point p;
    p.x = int(toFixed(w.x) >> kSubpixelBits);
    p.y = fb.height - 1 - int((toFixed(w.y) - 1) >> kSubpixelBits);
    p.v = v;
    p.z = w.z;
    p.state = currentIndex();
    const auto index = std::uint32_t(points.size());
    points.push_back(p);
    binRect(index | (kPoint << kKindShift), p.x, p.y, p.x, p.y);
  }

  void flush() {
    rasterizeBuffered(false);
  }
  // Before a clear: only what was drawn needs rasterizing first (an empty flush would still
  // report progress).
  // Applies a pending clear now, everywhere (when a clear of part of the framebuffer follows it,
  // or at destruction).
  void resolvePendingClear() {
    if (pendingClear.color) std::fill(fb.color.begin(), fb.color.end(), pendingClear.rgba);
    if (pendingClear.depth) std::fill(fb.depth.begin(), fb.depth.end(), pendingClear.z);
    pendingClear = {};
  }
  void flushIfBuffered() {
    if (!busyTiles.empty() || !stagedChunks.empty()) flush();
  }

  // Rasterizes everything buffered, then forgets it; `keepVertices` keeps the vertex pool (a
  // draw in progress still refers to it).
  void rasterizeBuffered(bool keepVertices) {
    const auto start = std::chrono::steady_clock::now();
    binPending();
    stats.binningSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // With a progress callback every tile is a job, so that reports reach the total even for an
    // empty frame (raster::render's contract).
    if (!busyTiles.empty() || progress || pendingClear.any()) {
      jobs.clear();
      if (progress || pendingClear.any()) {
        for (int i = 0; i < tilesX * tilesY; ++i) jobs.push_back(i);
      } else {
        jobs.assign(busyTiles.begin(), busyTiles.end());
      }
      std::atomic<int> done{0};
      std::mutex progressMutex;
      const int jobCount = int(jobs.size());
      const int totalTiles = tilesX * tilesY;
      // Each thread first rasterizes the tiles whose triangles it mostly staged, then helps with
      // the others' (the order of tiles does not change a pixel: each is one thread's alone).
      const int owners = std::min(threads, int(kOwners));
      ownJobStart.assign(std::size_t(owners) + 1, 0);
      ownJobs.resize(jobs.size());
      auto ownerOf = [&](int tile) {
        std::uint32_t* v = &tileVotes[std::size_t(tile) * kOwners];
        int best = 0;
        for (int k = 1; k < owners; ++k) best = v[k] > v[best] ? k : best;
        return best;
      };
      for (int tile : jobs) ++ownJobStart[std::size_t(ownerOf(tile)) + 1];
      for (int k = 0; k < owners; ++k)
        ownJobStart[std::size_t(k) + 1] += ownJobStart[std::size_t(k)];
      {
        std::size_t fill[kOwners + 1];
        std::copy(ownJobStart.begin(), ownJobStart.end(), fill);
        for (int tile : jobs) ownJobs[fill[ownerOf(tile)]++] = tile;
      }
      for (int tile : jobs) std::fill_n(&tileVotes[std::size_t(tile) * kOwners], kOwners, 0u);
      std::atomic<int> cursor[kOwners];
      for (int k = 0; k < owners; ++k) cursor[k].store(ownJobStart[std::size_t(k)]);
      auto worker = [&](int thread) {
        for (int k = 0; k < owners; ++k) {
          const int owner = (thread + k) % owners;
          for (int j; (j = cursor[owner].fetch_add(1)) < ownJobStart[std::size_t(owner) + 1];) {
            rasterizeTile(ownJobs[std::size_t(j)]);
            const int finished = ++done;
            if (progress) {
              const std::lock_guard<std::mutex> lock(progressMutex);
              progress(finished, totalTiles);
            }
          }
        }
      };
      const int workers = std::min(threads, jobCount) - 1;
      if (workers <= 0) {
        worker(0);
      } else {
        ensurePool();
        pool->run(worker);
      }
    }
    pendingClear = {};
    clearBuffered(keepVertices);
    stats.rasterSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  void clearBuffered(bool keepVertices) {
    for (int tile : busyTiles) bins[std::size_t(tile)].clear();
    busyTiles.clear();
    triangleCount = 0;
    lines.clear();
    points.clear();
    if (!keepVertices) {
      poolUsed = 0;
      storedCount = 0;
    }
    if (states.size() > 1 || stateUsed) {
      PipelineState keep = std::move(states.back());
      states.clear();
      states.push_back(std::move(keep));
    }
    stateUsed = false;
  }

  // n copies of a word from p: 64 bytes a step (std::fill_n stored 16 bytes a loop iteration).
  static void fillWords(std::uint32_t* p, std::size_t n, std::uint32_t word) {
    std::size_t i = 0;
#if defined(__SSE2__)
    const __m128i v = _mm_set1_epi32(std::int32_t(word));
    for (; i + 16 <= n; i += 16) {
      _mm_storeu_si128(reinterpret_cast<__m128i*>(p + i), v);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(p + i + 4), v);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(p + i + 8), v);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(p + i + 12), v);
    }
#endif
    for (; i < n; ++i) p[i] = word;
  }
  static void prefetchLines(const void* p, std::size_t bytes) {
    for (std::size_t o = 0; o < bytes; o += 64) __builtin_prefetch(static_cast<const char*>(p) + o);
  }
  void prefetchTriangle(std::uint32_t entry) const {
    if (Kind(entry >> kKindShift) == kTriangle) {
      __builtin_prefetch(&triangles[entry & kIndexMask]);  // one line
    }
  }
  // Every primitive of the tile in submission order: the result cannot depend on threads.
  void rasterizeTile(int tile) {
    const int tx = tile % tilesX, ty = tile / tilesX;
    const int tileX0 = tx * kTileSize, tileY0 = ty * kTileSize;
    const int tileX1 = std::min(tileX0 + kTileSize, fb.width) - 1;
    const int tileY1 = std::min(tileY0 + kTileSize, fb.height) - 1;
    std::size_t count = 0;
    const std::vector<std::uint32_t>& bin = bins[std::size_t(tile)];
    // The tile's colour and depth rows are not in cache when its first primitives arrive: a
    // pending clear writes them, else they are fetched.
    const auto width = std::size_t(tileX1 - tileX0 + 1);
    // Copies (the stores could alias the members as far as the compiler knows).
    const bool clearColor = pendingClear.color, clearDepth = pendingClear.depth;
    std::uint32_t word;
    std::memcpy(&word, &pendingClear.rgba, 4);
    const float z = pendingClear.z;
    auto* const colorWords = reinterpret_cast<std::uint32_t*>(fb.color.data());
    std::uint32_t depthWord;
    std::memcpy(&depthWord, &z, 4);
    for (int y = tileY0; y <= tileY1; ++y) {
      const std::size_t row = std::size_t(y) * std::size_t(fb.width) + std::size_t(tileX0);
      if (clearColor) {
        fillWords(colorWords + row, width, word);
      } else {
        prefetchLines(&fb.color[row], width * 4);
      }
      if (clearDepth) {
        fillWords(reinterpret_cast<std::uint32_t*>(fb.depth.data()) + row, width, depthWord);
      } else {
        prefetchLines(&fb.depth[row], width * 4);
      }
    }
    SmallQueue small;
    // What the last entry's state decided (consecutive entries mostly share one): its rectangle
    // within the tile (empty: x0 > x1) and whether its small triangles go to the batches.
    std::uint32_t lastState = std::numeric_limits<std::uint32_t>::max();
    const PipelineState* state = nullptr;
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    bool batches = false;
    for (std::size_t b = 0; b < bin.size(); ++b) {
      // Small triangles are latency-bound: fetch the triangles a few entries ahead.
      if (b + 8 < bin.size()) prefetchTriangle(bin[b + 8]);
      const std::uint32_t entry = bin[b];
      const std::uint32_t index = entry & kIndexMask;
      const Kind kind = Kind(entry >> kKindShift);
      const std::uint32_t stateIndex = kind == kTriangle ? triangles[index].state()
                                       : kind == kLine   ? lines[index].state
                                                         : points[index].state;
      if (stateIndex != lastState) {
        lastState = stateIndex;
        state = &states[stateIndex];
        x0 = tileX0, y0 = tileY0, x1 = tileX1, y1 = tileY1;
        if (state->scissor) {
          const PixelRect& r = *state->scissor;
          x0 = std::max(x0, r.x);
          y0 = std::max(y0, r.y);
          x1 = int(std::min<std::int64_t>(x1, std::int64_t{r.x} + r.width - 1));
          y1 = int(std::min<std::int64_t>(y1, std::int64_t{r.y} + r.height - 1));
        }
        batches = simd && takesSmallPath(*state);
      }
      if (x0 > x1 || y0 > y1) continue;
      const PipelineState& s = *state;
      if (kind == kTriangle && batches && triangles[index].hasMask()) {
        b = (s.shadeMode == ShadeMode::Smooth
                 ? queueSmallRun<true>(small, bin, b, stateIndex, s, x0, y0, x1, y1, count)
                 : queueSmallRun<false>(small, bin, b, stateIndex, s, x0, y0, x1, y1, count)) -
            1;  // (the loop steps to the entry after the run)
        continue;
      }
      if (small.n != 0) count += drawSmall(small);
      switch (kind) {
        case kTriangle:
          count += s.shadeMode == ShadeMode::PerPixel
                       ? rasterizePerPixel(triangles[index], s, x0, y0, x1, y1)
                       : rasterizeTriangle(triangles[index], s, x0, y0, x1, y1);
          break;
        case kLine:
          count += rasterizeLine(lines[index], s, x0, y0, x1, y1);
          break;
        default: {
          const Point& p = points[index];
          if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) {
            ++count;
            const float w[1] = {1.0f};
            const Vertex* v[1] = {&p.v};
            shadeFragment<1>(s, p.x, p.y, p.z, v, w, p.v.front, p.v.frontSecondary, false);
          }
        }
      }
    }
    if (small.n != 0) count += drawSmall(small);
    fragments += count;
  }

  // Triangles that rasterizeSmall would draw, queued in a tile's order: detail::shadeSmall
  // computes their pixels' depths and colours a batch at a time, drawSmall tests and writes them
  // in order (the same pixels as one triangle at a time).
  struct SmallQueue {
    detail::SmallBatch batch;
    const PipelineState* state[detail::kSmallBatch];
    bool lessWrite[detail::kSmallBatch];  // its state tests GL_LESS and writes depth
    std::size_t n = 0;
    bool smooth = false;
    detail::SmallShaded shaded;
  };
  // Whether rasterizeSmall (or, with SIMD, a batch) draws t: small bounds with their coverage
  // mask, flat or smooth without the colour sum, untextured, unmasked.
  static bool takesSmallPath(const Triangle& t, const PipelineState& s) {
    return t.hasMask() && takesSmallPath(s);
  }
  // The state's part of it.
  static bool takesSmallPath(const PipelineState& s) {
    return !s.texture && glm::all(s.colorMask) &&
           (s.shadeMode == ShadeMode::Flat || (s.shadeMode == ShadeMode::Smooth && !s.colorSum));
  }
  // The run of small triangles of state `stateIndex` from bin[b] (whose state takes the small
  // path, flat or smooth as kSmooth, its rectangle [x0, x1] × [y0, y1] within the tile not empty),
  // by a loop of its own: everything it reads stays in registers,
  // where the general loop keeps its state in memory. Returns the entry after the run; `count`
  // gains the pixels of the batches drawn.
  // (Not inlined: inside rasterizeTile its loop state lived on the stack.)
  template <bool kSmooth>
  [[gnu::noinline]] std::size_t queueSmallRun(SmallQueue& q, const std::vector<std::uint32_t>& bin,
                                              std::size_t b, std::uint32_t stateIndex,
                                              const PipelineState& s, int x0, int y0, int x1,
                                              int y1, std::size_t& count) {
    const std::uint32_t* const entries = bin.data();
    const std::size_t size = bin.size();
    const Triangle* const tris = triangles.data();
    const RasterVertex* const rv = rasterVertices.data();
    const Vertex* const stored = vertexPool.data();
    if (q.n != 0 && q.smooth != kSmooth) count += drawSmall(q);
    q.smooth = kSmooth;
    std::size_t n = q.n;
    detail::SmallBatch& d = q.batch;
    const bool lessWrite = s.depthTest && s.depthFunc == DepthFunc::Less && s.depthMask;
    constexpr std::uint32_t kRunBits = Triangle::kStateMask | Triangle::kHasMask;
#if defined(__SSE2__)
    // Outside the rectangle: minX < x0, minY < y0 (compared as ~minX > ~x0), maxX > x1, maxY > y1.
    const __m128i rect = _mm_setr_epi32(x0, y0, x1, y1), flip = _mm_setr_epi32(-1, -1, 0, 0);
#endif
    for (; b < size; ++b) {
      const std::uint32_t entry = entries[b];
      if (Kind(entry >> kKindShift) != kTriangle) break;
      const Triangle& t = tris[entry & kIndexMask];
      if ((t.bits & kRunBits) != (stateIndex | Triangle::kHasMask)) break;
      if (b + 8 < size) prefetchTriangle(entries[b + 8]);
#if defined(__SSE2__)
      // (minX, minY, maxX, maxY) against the rectangle in one vector compare: fewer registers
      // held across the loop (the scalar test kept four and spilled others).
      static_assert(offsetof(FixedTriangle, minX) == 24 && offsetof(FixedTriangle, maxY) == 36);
      const __m128i bounds = _mm_loadu_si128(reinterpret_cast<const __m128i*>(&t.fixed.minX));
      const bool inside = _mm_movemask_epi8(_mm_cmpgt_epi32(_mm_xor_si128(bounds, flip),
                                                            _mm_xor_si128(rect, flip))) == 0;
#else
      const bool inside =
          t.fixed.minX >= x0 && t.fixed.maxX <= x1 && t.fixed.minY >= y0 && t.fixed.maxY <= y1;
#endif
      const std::uint32_t mask = inside ? t.mask() : clipMask(t.fixed, t.mask(), x0, y0, x1, y1);
      if (mask == 0) continue;
      // Whole 16-byte pieces of the triangle's and its vertices' records (SmallBatch's layout).
      const std::size_t i = 4 * n;
      std::memcpy(d.edges[0] + i, &t.fixed, 16);
      std::memcpy(d.edges[1] + i, t.fixed.y + 1, 16);
      const std::int32_t rest[4] = {std::int32_t(t.fixed.area2), std::int32_t(mask),
                                    kSmooth ? 0 : std::int32_t(flatWordOf(t, s)), 0};
      std::memcpy(d.rest + i, rest, 16);
      for (int k = 0; k < 3; ++k) std::memcpy(d.vertex[k][0] + i, &rv[t.v[k]], 16);
      if constexpr (kSmooth) {
        if (!t.backFacing()) {
          for (int k = 0; k < 3; ++k) std::memcpy(d.vertex[k][1] + i, &rv[t.v[k]].front, 16);
        } else {
          for (int k = 0; k < 3; ++k) std::memcpy(d.vertex[k][1] + i, &stored[t.v[k]].back, 16);
        }
      }
      q.state[n] = &s;
      q.lessWrite[n] = lessWrite;
      if (++n == detail::kSmallBatch) {
        q.n = n;
        count += drawSmall(q);
        n = 0;
      }
    }
    q.n = n;
    return b;
  }

  std::size_t drawSmall(SmallQueue& q) {
    const std::size_t n = q.n;
    q.n = 0;
    detail::shadeSmall(q.batch, n, q.smooth, q.shaded);
    // Locals only in the loops (a store to the buffers could alias anything else as far as the
    // compiler knows).
    auto* const color = reinterpret_cast<std::uint32_t*>(fb.color.data());
    float* const depth = fb.depth.data();
    const auto width = std::size_t(fb.width);
    // Mask bit b is pixel corner + offset[b].
    std::uint32_t offset[detail::kSmallPixels];
    for (std::size_t b = 0; b < detail::kSmallPixels; ++b) {
      offset[b] = std::uint32_t((b >> 2) * width + (b & 3));
    }
    // Triangle i's k-th pixel (by mask bit) is shaded value i + k·kSmallBatch: the pixels drawn
    // are counted from where the pointer ends (std::popcount is a library call on baseline
    // x86-64).
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto mask = std::uint32_t(q.batch.rest[4 * i + 1]);
      const std::size_t corner = std::size_t(q.batch.edges[1][4 * i + 3]) * width +
                                 std::size_t(q.batch.edges[1][4 * i + 2]);
      float* const depthAt = depth + corner;
      std::uint32_t* const colorAt = color + corner;
      const float* const z0 = q.shaded.depth + i;
      const float* z = z0;
      const std::uint32_t* word = q.shaded.word + i;
      if (q.lessWrite[i]) {
        // The usual depth state, GL_LESS with depth writes: its test inline.
        for (std::uint32_t bits = mask; bits != 0;
             bits &= bits - 1, z += detail::kSmallBatch, word += detail::kSmallBatch) {
          const std::uint32_t o = offset[unsigned(std::countr_zero(bits))];
          if (*z < depthAt[o]) depthAt[o] = *z, colorAt[o] = *word;
        }
      } else {
        const PipelineState& s = *q.state[i];
        for (std::uint32_t bits = mask; bits != 0;
             bits &= bits - 1, z += detail::kSmallBatch, word += detail::kSmallBatch) {
          const std::size_t p = corner + offset[unsigned(std::countr_zero(bits))];
          if (depthTest(s, p, *z)) color[p] = *word;
        }
      }
      count += std::size_t(z - z0) / detail::kSmallBatch;
    }
    return count;
  }

  // Every plane of a triangle is evaluated from one reference pixel of the triangle (not of the
  // tile): a pixel's values do not depend on which tile or path draws it.
  DepthPlane depthPlaneOf(const Triangle& t) const {
    const float z[3] = {rasterVertices[t.v[0]].window.z, rasterVertices[t.v[1]].window.z,
                        rasterVertices[t.v[2]].window.z};
    return depthPlane(t.fixed, z, t.fixed.minX, t.fixed.minY);
  }

  // The planes times the area (twice the signed area of the unsnapped triangle): perspective
  // weights renormalize, so the narrow path's need no division per plane.
  [[gnu::always_inline]] void edgePlanesOf(const Triangle& t, glm::vec3 (&plane)[3]) const {
    glm::vec2 v[3];
    for (int k = 0; k < 3; ++k) v[k] = glm::vec2(rasterVertices[t.v[k]].window);
    for (int k = 0; k < 3; ++k) {
      const glm::vec2& a = v[(k + 1) % 3];
      const glm::vec2& b = v[(k + 2) % 3];
      plane[k] = glm::vec3(a.y - b.y, b.x - a.x, a.x * b.y - b.x * a.y);
    }
  }

  // The barycentric planes λ_k(x, y) = plane[k]·(x, y, 1) from the unsnapped window positions
  // (computed where the triangle is rasterized: a small triangle is drawn in one tile, and the
  // triangle stays small in memory).
  [[gnu::always_inline]] void planesOf(const Triangle& t, glm::vec3 (&plane)[3]) const {
    edgePlanesOf(t, plane);
    const glm::vec2 v0(rasterVertices[t.v[0]].window), v1(rasterVertices[t.v[1]].window),
        v2(rasterVertices[t.v[2]].window);
    const float area = (v1.x - v0.x) * (v2.y - v0.y) - (v2.x - v0.x) * (v1.y - v0.y);
    for (int k = 0; k < 3; ++k) plane[k] /= area;
  }

  // A flat triangle's bytes (its provoking vertex's colours on the side it shows, summed and
  // converted), as one 32-bit word.
  std::uint32_t flatWordOf(const Triangle& t, const PipelineState& s) const {
#if defined(__SSE2__)
    // colorBytes in one SSE vector (as interpBytes converts): the same bytes, no branch per
    // channel; the secondary colour is read only for the colour sum.
    __m128 c = _mm_loadu_ps(&primaryOf(t, t.provoking()).x);
    if (s.colorSum) {
      const Vertex& provoking = vertexPool[t.provoking()];
      const glm::vec3& sum = t.backFacing() ? provoking.backSecondary : provoking.frontSecondary;
      c = _mm_add_ps(c, _mm_setr_ps(sum.x, sum.y, sum.z, 0.0f));
    }
    const __m128 clamped = _mm_min_ps(_mm_max_ps(c, _mm_setzero_ps()), _mm_set1_ps(1.0f));
    const __m128i i = _mm_cvtps_epi32(_mm_mul_ps(clamped, _mm_set1_ps(255.0f)));
    return std::uint32_t(
        _mm_cvtsi128_si32(_mm_packus_epi16(_mm_packs_epi32(i, i), _mm_setzero_si128())));
#else
    const Vertex& provoking = vertexPool[t.provoking()];
    const glm::u8vec4 rgba =
        colorBytes(s, primaryOf(t, t.provoking()),
                   t.backFacing() ? provoking.backSecondary : provoking.frontSecondary);
    std::uint32_t word;
    std::memcpy(&word, &rgba, sizeof word);
    return word;
#endif
  }

  // The primary colour of vertex v on the side triangle t shows.
  [[gnu::always_inline]] const glm::vec4& primaryOf(const Triangle& t, std::uint32_t v) const {
    return t.backFacing() ? vertexPool[v].back : rasterVertices[v].front;
  }

  // A smooth triangle's colours as planes (SmoothColors), from its unsnapped window positions
  // and the colours of the side it shows.
  detail::SmoothColors smoothColorsOf(const Triangle& t, bool colorSum) const {
    float a[3][detail::SmoothColors::kMaxChannels];  // per vertex: primary RGBA, secondary RGB
    double invW[3];
    glm::vec2 w[3];
    bool secondary = false;
    for (int k = 0; k < 3; ++k) {
      const Vertex& u = vertexPool[t.v[k]];
      const glm::vec4& p = primaryOf(t, t.v[k]);
      a[k][0] = p.r, a[k][1] = p.g, a[k][2] = p.b, a[k][3] = p.a;
      if (colorSum) {  // (without the colour sum the secondary colours are not read)
        const glm::vec3& q = t.backFacing() ? u.backSecondary : u.frontSecondary;
        a[k][4] = q.r, a[k][5] = q.g, a[k][6] = q.b;
        secondary = secondary || q != glm::vec3(0.0f);
      }
      invW[k] = rasterVertices[t.v[k]].invW;
      w[k] = glm::vec2(rasterVertices[t.v[k]].window);
    }
    detail::SmoothColors sc;
    // A secondary colour that is zero at every vertex adds exactly zero (up to the sign of a zero
    // primary channel, which the 8-bit conversion does not see): it is left out.
    sc.channels = colorSum && secondary ? 7 : 4;
    sc.perspective = !(invW[0] == invW[1] && invW[1] == invW[2]);
    if (!sc.perspective) {
      // Affine: from the pixel origin, with llvmpipe's float gradients relative to vertex 0 (its
      // rounding decides exact ties such as 127.5).
      const float dx01 = w[0].x - w[1].x, dy01 = w[0].y - w[1].y;
      const float dx20 = w[2].x - w[0].x, dy20 = w[2].y - w[0].y;
      const float oneOverArea = 1.0f / (dx01 * dy20 - dx20 * dy01);
      const double ox = 0.5 - double(w[0].x), oy = 0.5 - double(w[0].y);
      for (int c = 0; c < sc.channels; ++c) {
        const float da01 = a[0][c] - a[1][c], da20 = a[2][c] - a[0][c];
        const float dadx = (da01 * dy20 - dy01 * da20) * oneOverArea;
        const float dady = (da20 * dx01 - dx20 * da01) * oneOverArea;
        sc.dx[c] = dadx;
        sc.dy[c] = dady;
        sc.c[c] = float(double(a[0][c]) + double(dadx) * ox + double(dady) * oy);
        sc.base[c] = a[0][c];
      }
      return sc;
    }
    // Perspective (GL 2.1 eq. 3.6): c = a0 + Σ_{k=1,2} (a_k − a0)·invW_k·λ_k / Σ_k invW_k·λ_k,
    // the barycentrics λ_k of the unsnapped window positions in double, from the triangle's
    // corner pixel.
    sc.refX = t.fixed.minX;
    sc.refY = t.fixed.minY;
    const double cx = double(sc.refX) + 0.5, cy = double(sc.refY) + 0.5;
    const double x0 = w[0].x, y0 = w[0].y, x1 = w[1].x, y1 = w[1].y, x2 = w[2].x, y2 = w[2].y;
    const double inv = 1.0 / ((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0));
    // λ_k's change per pixel right (gx) and up (gy), and its value at the reference pixel, each
    // times invW_k.
    const double gx[3] = {(y1 - y2) * inv * invW[0], (y2 - y0) * inv * invW[1],
                          (y0 - y1) * inv * invW[2]};
    const double gy[3] = {(x2 - x1) * inv * invW[0], (x0 - x2) * inv * invW[1],
                          (x1 - x0) * inv * invW[2]};
    const double at[3] = {((x1 - cx) * (y2 - cy) - (x2 - cx) * (y1 - cy)) * inv * invW[0],
                          ((x2 - cx) * (y0 - cy) - (x0 - cx) * (y2 - cy)) * inv * invW[1],
                          ((x0 - cx) * (y1 - cy) - (x1 - cx) * (y0 - cy)) * inv * invW[2]};
    for (int c = 0; c < sc.channels; ++c) {
      const double d1 = double(a[1][c]) - double(a[0][c]);
      const double d2 = double(a[2][c]) - double(a[0][c]);
      sc.dx[c] = float(d1 * gx[1] + d2 * gx[2]);
      sc.dy[c] = float(d1 * gy[1] + d2 * gy[2]);
      sc.c[c] = float(d1 * at[1] + d2 * at[2]);
      sc.base[c] = a[0][c];
    }
    sc.ddx = float(gx[0] + gx[1] + gx[2]);
    sc.ddy = float(gy[0] + gy[1] + gy[2]);
    sc.dc = float(at[0] + at[1] + at[2]);
    return sc;
  }

  // The perspective-correct weights at pixel (x, y) (GL 2.1 eq. 3.6): barycentrics over w,
  // renormalized (per-pixel lighting and texture coordinates).
  struct Weights {
    float b[3];
  };
  [[gnu::always_inline]] static Weights weightsAt(const glm::vec3 (&plane)[3],
                                                  const float (&invW)[3], int x, int y) {
    Weights w;
    const glm::vec3 c(float(x) + 0.5f, float(y) + 0.5f, 1.0f);
    w.b[0] = glm::dot(plane[0], c) * invW[0];
    w.b[1] = glm::dot(plane[1], c) * invW[1];
    w.b[2] = glm::dot(plane[2], c) * invW[2];
    const float sum = 1.0f / (w.b[0] + w.b[1] + w.b[2]);
    w.b[0] *= sum, w.b[1] *= sum, w.b[2] *= sum;
    return w;
  }

  // The coverage, depth and weight part of a span job for the triangle within
  // [x0, x1] × [y0, y1].
  void spanCoverage(const Triangle& t, const PipelineState& s, int x0, int y0, int x1, int y1,
                    bool weighted, detail::SpanJob& j) {
    j.x0 = x0;
    j.y0 = y0;
    j.x1 = x1;
    j.y1 = y1;
    j.triangle = &t.fixed;
    j.depthPlane = depthPlaneOf(t);
    if (weighted) {
      planesOf(t, j.plane);
      for (int k = 0; k < 3; ++k) j.invW[k] = rasterVertices[t.v[k]].invW;
    }
    j.depthTest = s.depthTest;
    j.depthWrite = s.depthTest && s.depthMask;
    j.depthFunc = s.depthFunc;
    j.depth = fb.depth.data();
    static_assert(sizeof(glm::u8vec4) == sizeof(std::uint32_t));
    j.color = reinterpret_cast<std::uint32_t*>(fb.color.data());
    j.stride = std::size_t(fb.width);
  }

  // A flat or Gouraud triangle over at least a few pixels per row, untextured and without colour
  // masks, is drawn by the SIMD span kernel (the same arithmetic, several pixels at a time).
  std::size_t rasterizeSpans(const Triangle& t, const PipelineState& s, int x0, int y0, int x1,
                             int y1) {
    detail::SpanJob j;
    spanCoverage(t, s, x0, y0, x1, y1, false, j);
    j.flat = s.shadeMode == ShadeMode::Flat;
    if (j.flat) {
      j.flatColor = flatWordOf(t, s);
    } else {
      j.colors = smoothColorsOf(t, s.colorSum);
    }
    return detail::rasterizeSpan(j);
  }

  std::size_t rasterizeTriangle(const Triangle& t, const PipelineState& s, int x0, int y0, int x1,
                                int y1) {
    // Small bounds (up to four pixels wide): the narrow path draws from the coverage mask, with
    // the small-triangle batches' operations.
    if (t.hasMask()) return rasterizeNarrow(t, s, x0, y0, x1, y1);
    if (simd && s.shadeMode != ShadeMode::PerPixel && !s.texture && glm::all(s.colorMask) &&
        std::min(x1, t.fixed.maxX) - std::max(x0, t.fixed.minX) >= kSpanMinWidth) {
      return rasterizeSpans(t, s, x0, y0, x1, y1);
    }
    if (t.fixed.maxX - t.fixed.minX < kSpanMinWidth) return rasterizeNarrow(t, s, x0, y0, x1, y1);
    std::size_t count = 0;
    const Vertex& provoking = vertexPool[t.provoking()];
    const glm::vec4& flatPrimary = primaryOf(t, t.provoking());
    const glm::vec3& flatSecondary =
        t.backFacing() ? provoking.backSecondary : provoking.frontSecondary;
    const bool smooth = s.shadeMode != ShadeMode::Flat;
    // The planes are set up at the first covered row: many small triangles cover no pixel centre.
    bool ready = false;
    DepthPlane depth;
    detail::SmoothColors colors;
    glm::vec3 plane[3];  // texture coordinates interpolate with the perspective weights
    const float invW[3] = {rasterVertices[t.v[0]].invW, rasterVertices[t.v[1]].invW,
                           rasterVertices[t.v[2]].invW};
    const Vertex* v[3] = {&vertexPool[t.v[0]], &vertexPool[t.v[1]], &vertexPool[t.v[2]]};
    forEachCoveredRow(t.fixed, x0, y0, x1, y1, [&](int y, int first, int last) {
      if (!ready) {
        ready = true;
        depth = depthPlaneOf(t);
        if (smooth) colors = smoothColorsOf(t, s.colorSum);
        if (s.texture) planesOf(t, plane);
      }
      count += std::size_t(last - first + 1);
      const std::size_t row = std::size_t(y) * std::size_t(fb.width);
      for (int x = first; x <= last; ++x) {
        const std::size_t p = row + std::size_t(x);
        if (!depthTest(s, p, depthAt(depth, x, y))) continue;
        glm::vec4 primary = flatPrimary;
        glm::vec3 secondary = flatSecondary;
        if (smooth) {
          float c[detail::SmoothColors::kMaxChannels] = {};
          colors.at(x - colors.refX, y - colors.refY, c);
          primary = {c[0], c[1], c[2], c[3]};
          secondary = colors.channels > 4 ? glm::vec3(c[4], c[5], c[6]) : glm::vec3(0.0f);
        }
        glm::vec2 st(0.0f);
        if (s.texture) st = interp<3>(v, weightsAt(plane, invW, x, y).b, &Vertex::st);
        writeColor(s, p, primary, secondary, st);
      }
    });
    return count;
  }

  // A triangle under kSpanMinWidth pixels wide (most of a dense mesh's; never drawn by the span
  // kernel, in any tile) skips the depth and colour planes: their setup would cost more than its
  // few pixels. Its depth comes from the exact edge values at each pixel, its colours from the
  // perspective weights of edgePlanesOf (the same quantities in another order of operations).
#if defined(__SSE2__)
  // A triangle with small bounds (its coverage found by staging), flat or smooth without the
  // colour sum, untextured and unmasked (most of a dense mesh's): its covered pixels a row at a
  // time, one SSE lane per column, with the narrow path's operations in each lane (the same
  // bits: its edge values are exact integers in float, its depth, weights and colours are the
  // same IEEE operations in the same order).
  //
  // Compiled three times: for x86-64, for AVX2 and for AVX-512 (x86-64-v3, v4: the same
  // instructions in VEX or EVEX form, whose third operand and, with AVX-512, 32 registers spare
  // the copies and spills of this loop's many live values), and called as the SIMD targets that
  // Highway finds (or a test forces) allow. No fused multiply-add: -ffp-contract=off.
  [[gnu::target("arch=x86-64-v4")]] std::size_t rasterizeSmallV4(const Triangle& t,
                                                                 const PipelineState& s, int x0,
                                                                 int y0, int x1, int y1) {
    return rasterizeSmallBody<true>(t, s, x0, y0, x1, y1);
  }
  [[gnu::target("arch=x86-64-v3")]] std::size_t rasterizeSmallV3(const Triangle& t,
                                                                 const PipelineState& s, int x0,
                                                                 int y0, int x1, int y1) {
    return rasterizeSmallBody<true>(t, s, x0, y0, x1, y1);
  }
  std::size_t rasterizeSmall(const Triangle& t, const PipelineState& s, int x0, int y0, int x1,
                             int y1) {
    if (s.shadeMode != ShadeMode::Smooth) return rasterizeSmallBody<false>(t, s, x0, y0, x1, y1);
    switch (smallIsa) {
      case Isa::kV4:
        return rasterizeSmallV4(t, s, x0, y0, x1, y1);
      case Isa::kV3:
        return rasterizeSmallV3(t, s, x0, y0, x1, y1);
      default:
        return rasterizeSmallBody<true>(t, s, x0, y0, x1, y1);
    }
  }
  template <bool smooth>
  [[gnu::always_inline]] std::size_t rasterizeSmallBody(const Triangle& t, const PipelineState& s,
                                                        int x0, int y0, int x1, int y1) {
    std::uint32_t mask = clipMask(t.fixed, t.mask(), x0, y0, x1, y1);
    if (mask == 0) return 0;
    const RasterVertex* r[3] = {&rasterVertices[t.v[0]], &rasterVertices[t.v[1]],
                                &rasterVertices[t.v[2]]};
    const SmallEdges e = smallEdges(t.fixed);
    __m128 e0 = edgeRow<0>(e, e.at), e1 = edgeRow<1>(e, e.at), e2 = edgeRow<2>(e, e.at);
    const __m128 s0 = broadcastLane<0>(e.stepY), s1 = broadcastLane<1>(e.stepY),
                 s2 = broadcastLane<2>(e.stepY);
    const __m128 z0 = _mm_set1_ps(r[0]->window.z), z1 = _mm_set1_ps(r[1]->window.z),
                 z2 = _mm_set1_ps(r[2]->window.z);
    const __m128 invArea2 = _mm_set1_ps(1.0f / float(t.fixed.area2));
    // Smooth: the weights' planes and the colours relative to vertex 0, per channel.
    __m128 plane[3][3], invW[3], a0[4], d1[4], d2[4];
    std::uint32_t flatWord = 0;
    if (smooth) {
      glm::vec3 p[3];
      edgePlanesOf(t, p);
      for (int k = 0; k < 3; ++k) {
        for (int c = 0; c < 3; ++c) plane[k][c] = _mm_set1_ps(p[k][c]);
        invW[k] = _mm_set1_ps(r[k]->invW);
      }
      const glm::vec4 &c0 = primaryOf(t, t.v[0]), &c1 = primaryOf(t, t.v[1]),
                      &c2 = primaryOf(t, t.v[2]);
      for (int c = 0; c < 4; ++c) {
        a0[c] = _mm_set1_ps(c0[c]);
        d1[c] = _mm_set1_ps(c1[c] - c0[c]);
        d2[c] = _mm_set1_ps(c2[c] - c0[c]);
      }
    } else {
      flatWord = flatWordOf(t, s);
    }
    const __m128 xs = _mm_add_ps(
        _mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(t.fixed.minX), _mm_setr_epi32(0, 1, 2, 3))),
        _mm_set1_ps(0.5f));
    std::size_t count = 0;
    auto* color = reinterpret_cast<std::uint32_t*>(fb.color.data());
    for (int row = 0; mask != 0; ++row, mask >>= 4) {
      if ((mask & 0xf) != 0) {
        alignas(16) float depth[4];
        _mm_store_ps(depth,
                     _mm_mul_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(e0, z0), _mm_mul_ps(e1, z1)),
                                           _mm_mul_ps(e2, z2)),
                                invArea2));
        alignas(16) std::uint32_t words[4] = {flatWord, flatWord, flatWord, flatWord};
        const int y = t.fixed.minY + row;
        if (smooth) {
          const __m128 ys = _mm_set1_ps(float(y) + 0.5f);
          __m128 b[3];
          for (int k = 0; k < 3; ++k) {
            b[k] = _mm_mul_ps(
                _mm_add_ps(_mm_add_ps(_mm_mul_ps(plane[k][0], xs), _mm_mul_ps(plane[k][1], ys)),
                           plane[k][2]),
                invW[k]);
          }
          const __m128 sum =
              _mm_div_ps(_mm_set1_ps(1.0f), _mm_add_ps(_mm_add_ps(b[0], b[1]), b[2]));
          b[1] = _mm_mul_ps(b[1], sum);
          b[2] = _mm_mul_ps(b[2], sum);
          __m128i bytes[4];
          for (int c = 0; c < 4; ++c) {
            const __m128 v =
                _mm_add_ps(_mm_add_ps(a0[c], _mm_mul_ps(d1[c], b[1])), _mm_mul_ps(d2[c], b[2]));
            const __m128 clamped = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.0f));
            bytes[c] = _mm_cvtps_epi32(_mm_mul_ps(clamped, _mm_set1_ps(255.0f)));
          }
          _mm_store_si128(reinterpret_cast<__m128i*>(words),
                          _mm_or_si128(_mm_or_si128(bytes[0], _mm_slli_epi32(bytes[1], 8)),
                                       _mm_or_si128(_mm_slli_epi32(bytes[2], 16),
                                                    _mm_slli_epi32(bytes[3], 24))));
        }
        const std::size_t rowStart =
            std::size_t(y) * std::size_t(fb.width) + std::size_t(t.fixed.minX);
        for (std::uint32_t bits = mask & 0xf; bits != 0; bits &= bits - 1) {
          const int c = __builtin_ctz(bits);
          ++count;
          const std::size_t p = rowStart + std::size_t(c);
          if (depthTest(s, p, depth[c])) color[p] = words[c];
        }
      }
      e0 = _mm_add_ps(e0, s0);
      e1 = _mm_add_ps(e1, s1);
      e2 = _mm_add_ps(e2, s2);
    }
    return count;
  }
#endif

  std::size_t rasterizeNarrow(const Triangle& t, const PipelineState& s, int x0, int y0, int x1,
                              int y1) {
#if defined(__SSE2__)
    if (takesSmallPath(t, s)) return rasterizeSmall(t, s, x0, y0, x1, y1);
#endif
    std::size_t count = 0;
    const Vertex* v[3] = {&vertexPool[t.v[0]], &vertexPool[t.v[1]], &vertexPool[t.v[2]]};
    const RasterVertex* r[3] = {&rasterVertices[t.v[0]], &rasterVertices[t.v[1]],
                                &rasterVertices[t.v[2]]};
    const float z[3] = {r[0]->window.z, r[1]->window.z, r[2]->window.z};
    const float invW[3] = {r[0]->invW, r[1]->invW, r[2]->invW};
    // The primary colours of the side shown.
    const glm::vec4* primaries[3];
    for (int k = 0; k < 3; ++k) primaries[k] = &primaryOf(t, t.v[k]);
    const Vertex& provoking = vertexPool[t.provoking()];
    const glm::vec4& flatPrimary = primaryOf(t, t.provoking());
    const glm::vec3& flatSecondary =
        t.backFacing() ? provoking.backSecondary : provoking.frontSecondary;
    // Flat colours need no weights, unless a texture is sampled.
    const bool smooth = s.shadeMode == ShadeMode::Smooth;
    const bool weighted = smooth || s.texture;
    const bool plainColor = !s.texture && glm::all(s.colorMask);
    // Set up at the first covered pixel: in a dense mesh many triangles cover none of a tile's.
    bool ready = false;
    float invArea2 = 0.0f;
    glm::vec3 plane[3];
    bool zeroSecondary = false;
    glm::u8vec4 flatBytes(0);  // flat, untextured and unmasked: every pixel's bytes
    auto secondaryOf = [&](const Vertex& u) -> const glm::vec3& {
      return t.backFacing() ? u.backSecondary : u.frontSecondary;
    };
    auto pixel = [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
      if (!ready) {
        ready = true;
        invArea2 = 1.0f / float(t.fixed.area2);
        if (weighted) edgePlanesOf(t, plane);
        // A secondary colour zero at every vertex interpolates to zero: it is not
        // interpolated.
        zeroSecondary = smooth && (!s.colorSum || (secondaryOf(*v[0]) == glm::vec3(0.0f) &&
                                                   secondaryOf(*v[1]) == glm::vec3(0.0f) &&
                                                   secondaryOf(*v[2]) == glm::vec3(0.0f)));
        if (!smooth && plainColor) flatBytes = colorBytes(s, flatPrimary, flatSecondary);
      }
      ++count;
      const std::size_t p = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
      const float depth = (float(e0) * z[0] + float(e1) * z[1] + float(e2) * z[2]) * invArea2;
      if (!depthTest(s, p, depth)) return;
      const Weights w = weighted ? weightsAt(plane, invW, x, y) : Weights{};
      if (!smooth) {
        if (plainColor) {
          fb.color[p] = flatBytes;
        } else {
          shadeColor<3>(s, p, v, w.b, flatPrimary, flatSecondary, t.backFacing());
        }
        return;
      }
#if defined(__SSE2__)
      if (plainColor && zeroSecondary) {  // the common case: four channels at once
        fb.color[p] = interpBytes(primaries, w.b);
        return;
      }
#endif
      const glm::vec4 primary = t.backFacing() ? interp<3>(v, w.b, &Vertex::back)
                                               : interp<3>(r, w.b, &RasterVertex::front);
      const glm::vec3 secondary = zeroSecondary    ? glm::vec3(0.0f)
                                  : t.backFacing() ? interp<3>(v, w.b, &Vertex::backSecondary)
                                                   : interp<3>(v, w.b, &Vertex::frontSecondary);
      if (plainColor) {  // writeColor's common case, inline
        fb.color[p] = colorBytes(s, primary, secondary);
        return;
      }
      writeColor(s, p, primary, secondary,
                 s.texture ? interp<3>(v, w.b, &Vertex::st) : glm::vec2(0.0f));
    };
    // Staging found the coverage of a triangle with small bounds.
    if (t.hasMask()) {
      forEachMaskedPixel(t.fixed, t.mask(), x0, y0, x1, y1, pixel);
    } else {
      forEachCoveredPixelNarrow(t.fixed, x0, y0, x1, y1, pixel);
    }
    return count;
  }

  // Per-pixel lighting: fragments that pass the depth test collect in a batch (their depth
  // written at once: a triangle covers each pixel once) and are lit together by the SIMD kernel;
  // the SIMD span kernel finds and interpolates them where the triangle is a few pixels wide.
  std::size_t rasterizePerPixel(const Triangle& t, const PipelineState& s, int x0, int y0, int x1,
                                int y1) {
    static const LightingState kDefaultLighting;
    const LightingState& lighting = s.lighting ? *s.lighting : kDefaultLighting;
    constexpr std::size_t kCapacity = detail::FragmentSink::kCapacity;
    detail::FragmentSink sink;
    float out[8][kCapacity];  // primary RGBA, secondary RGBA
    auto shadeSink = [&] {
      const std::size_t n = sink.count;
      const VertexBatch vb{n,          sink.in[0], sink.in[1], sink.in[2], sink.in[3], sink.in[4],
                           sink.in[5], sink.in[6], sink.in[7], sink.in[8], sink.in[9]};
      ShadedBatch shaded;
      (t.backFacing() ? shaded.back : shaded.front) = {out[0], out[1], out[2], out[3]};
      (t.backFacing() ? shaded.backSecondary : shaded.frontSecondary) = {out[4], out[5], out[6],
                                                                         out[7]};
      shadeBatch(lighting, vb, shaded, s.variant);
      for (std::size_t i = 0; i < n; ++i) {
        writeColor(s, sink.pixel[i], {out[0][i], out[1][i], out[2][i], out[3][i]},
                   {out[4][i], out[5][i], out[6][i]}, {sink.st[0][i], sink.st[1][i]});
      }
      sink.count = 0;
    };
    sink.full = [](void* context) { (*static_cast<decltype(shadeSink)*>(context))(); };
    sink.context = &shadeSink;
    const Vertex* v[3] = {&vertexPool[t.v[0]], &vertexPool[t.v[1]], &vertexPool[t.v[2]]};
    std::size_t count = 0;
    if (simd && std::min(x1, t.fixed.maxX) - std::max(x0, t.fixed.minX) >= kSpanMinWidth) {
      detail::PerPixelJob j;
      spanCoverage(t, s, x0, y0, x1, y1, true, j.span);
      for (int k = 0; k < 3; ++k) {
        const Vertex& u = *v[k];
        const float a[12] = {u.pEye.x,  u.pEye.y,  u.pEye.z,  u.nEye.x,  u.nEye.y, u.nEye.z,
                             u.color.r, u.color.g, u.color.b, u.color.a, u.st.x,   u.st.y};
        std::copy(a, a + 12, j.attributes[k]);
      }
      j.textured = s.texture != nullptr;
      count = detail::rasterizePerPixelSpan(j, sink);
    } else {
      const DepthPlane depth = depthPlaneOf(t);
      const float invW[3] = {rasterVertices[t.v[0]].invW, rasterVertices[t.v[1]].invW,
                             rasterVertices[t.v[2]].invW};
      glm::vec3 plane[3];
      planesOf(t, plane);
      forEachCoveredRow(t.fixed, x0, y0, x1, y1, [&](int y, int first, int last) {
        count += std::size_t(last - first + 1);
        for (int x = first; x <= last; ++x) {
          const std::size_t p = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
          if (!depthTest(s, p, depthAt(depth, x, y))) continue;
          const Weights w = weightsAt(plane, invW, x, y);
          const glm::vec3 pEye = interp<3>(v, w.b, &Vertex::pEye);
          glm::vec3 n = interp<3>(v, w.b, &Vertex::nEye);
          const float len = glm::length(n);
          if (len > 0.0f) n /= len;
          const glm::vec4 color = interp<3>(v, w.b, &Vertex::color);
          const std::size_t i = sink.count++;
          sink.pixel[i] = std::uint32_t(p);
          const float values[10] = {pEye.x, pEye.y,  pEye.z,  n.x,     n.y,
                                    n.z,    color.r, color.g, color.b, color.a};
          for (int k = 0; k < 10; ++k) sink.in[k][i] = values[k];
          if (s.texture) {
            const glm::vec2 st = interp<3>(v, w.b, &Vertex::st);
            sink.st[0][i] = st.x;
            sink.st[1][i] = st.y;
          }
          if (sink.count == kCapacity) shadeSink();
        }
      });
    }
    if (sink.count > 0) shadeSink();
    return count;
  }

  std::size_t rasterizeLine(const Line& l, const PipelineState& s, int x0, int y0, int x1, int y1) {
    x0 = std::max(x0, l.minX);
    y0 = std::max(y0, l.minY);
    x1 = std::min(x1, l.maxX);
    y1 = std::min(y1, l.maxY);
    std::size_t count = 0;
    const float range = l.major[1] - l.major[0];
    for (int y = y0; y <= y1; ++y) {
      const int yDown = fb.height - 1 - y;
      for (int x = x0; x <= x1; ++x) {
        bool inside = true;
        for (int k = 0; k < 4 && inside; ++k) {
          inside = l.c[k] - l.dcdx[k] * (std::int64_t{x} << kSubpixelBits) +
                       l.dcdy[k] * (std::int64_t{yDown} << kSubpixelBits) >
                   0;
        }
        if (!inside) continue;
        ++count;
        // The fraction along the line from the major-axis coordinate of the pixel centre, as
        // llvmpipe's line coefficients (attributes vary along the major axis only).
        const float centre = l.xMajor ? float(x) + 0.5f : float(yDown) + 0.5f;
        const float f = (centre - l.major[0]) / range;
        const float z = l.z[0] + (l.z[1] - l.z[0]) * f;
        float b[2] = {(1.0f - f) * l.invW[0], f * l.invW[1]};
        const float sum = 1.0f / (b[0] + b[1]);
        b[0] *= sum, b[1] *= sum;
        // Flat shading: the segment's second vertex provokes (GL 2.1 table 2.12).
        const Vertex* v[2] = {&l.v[0], &l.v[1]};
        shadeFragment<2>(s, x, y, z, v, b, l.v[1].front, l.v[1].frontSecondary, false);
      }
    }
    return count;
  }

  // Relative to the first vertex, as llvmpipe's plane equations are (a0 + dadx·x + dady·y):
  // an attribute equal at every vertex comes out exactly, with no rounding of Σ b_k·a.
  template <int N, class T, class V>
  [[gnu::always_inline]] static T interp(const V* const* v, const float* b, T V::*member) {
    const T a0 = v[0]->*member;
    T r = a0;
    for (int k = 1; k < N; ++k) r = r + (v[k]->*member - a0) * b[k];
    return r;
  }

#if defined(__SSE2__)
  // interp<3> of an RGBA colour and its 8-bit conversion (toUnorm8) in one SSE vector: the same
  // IEEE operations per channel. (A NaN channel gives 0 as in toUnorm8: max(NaN, 0) is 0.)
  [[gnu::always_inline]] static glm::u8vec4 interpBytes(const glm::vec4* const* c, const float* b) {
    const __m128 a0 = _mm_loadu_ps(&c[0]->x);
    __m128 r =
        _mm_add_ps(a0, _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(&c[1]->x), a0), _mm_set1_ps(b[1])));
    r = _mm_add_ps(r, _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(&c[2]->x), a0), _mm_set1_ps(b[2])));
    const __m128 clamped = _mm_min_ps(_mm_max_ps(r, _mm_setzero_ps()), _mm_set1_ps(1.0f));
    const __m128i i = _mm_cvtps_epi32(_mm_mul_ps(clamped, _mm_set1_ps(255.0f)));
    const __m128i bytes = _mm_packus_epi16(_mm_packs_epi32(i, i), _mm_setzero_si128());
    const auto word = std::uint32_t(_mm_cvtsi128_si32(bytes));
    glm::u8vec4 rgba;
    std::memcpy(&rgba, &word, sizeof rgba);
    return rgba;
  }
#endif

  // The depth test at pixel p; writes the depth when it passes (and the mask allows).
  [[gnu::always_inline]] bool depthTest(const PipelineState& s, std::size_t p, float z) {
    if (!s.depthTest) return true;
    if (!depthPasses(s.depthFunc, z, fb.depth[p])) return false;
    if (s.depthMask) fb.depth[p] = z;
    return true;
  }

  // The colour sum and the conversion to 8 bits (GL 2.1 §3.9, §2.14.9).
  [[gnu::always_inline]] static glm::u8vec4 colorBytes(const PipelineState& s,
                                                       const glm::vec4& primary,
                                                       const glm::vec3& secondary) {
    const glm::vec4 c = s.colorSum ? primary + glm::vec4(secondary, 0.0f) : primary;
    return {toUnorm8(c.r), toUnorm8(c.g), toUnorm8(c.b), toUnorm8(c.a)};
  }

  // Texturing combines with the primary colour; the secondary colour is added after it
  // (GL 2.1 §3.9: colour sum), which keeps highlights white over a texture.
  void writeColor(const PipelineState& s, std::size_t p, glm::vec4 primary,
                  const glm::vec3& secondary, const glm::vec2& st) {
    if (s.texture) primary = applyTexEnv(s.texEnv, primary, sampleTexture(*s.texture, st));
    const glm::u8vec4 rgba = colorBytes(s, primary, secondary);
    if (glm::all(s.colorMask)) {
      fb.color[p] = rgba;
    } else {
      for (int k = 0; k < 4; ++k) {
        if (s.colorMask[k]) fb.color[p][k] = rgba[k];
      }
    }
  }

  template <int N>
  void shadeFragment(const PipelineState& s, int x, int y, float z, const Vertex* const* v,
                     const float* b, const glm::vec4& flatPrimary, const glm::vec3& flatSecondary,
                     bool backFacing) {
    const std::size_t p = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
    if (!depthTest(s, p, z)) return;
    shadeColor<N>(s, p, v, b, flatPrimary, flatSecondary, backFacing);
  }

  // A fragment's colours at pixel p (which passed the depth test), then the colour write.
  template <int N>
  void shadeColor(const PipelineState& s, std::size_t p, const Vertex* const* v, const float* b,
                  const glm::vec4& flatPrimary, const glm::vec3& flatSecondary, bool backFacing) {
    glm::vec4 primary(0.0f);
    glm::vec3 secondary(0.0f);
    switch (s.shadeMode) {
      case ShadeMode::Flat:
        primary = flatPrimary;
        secondary = flatSecondary;
        break;
      case ShadeMode::Smooth:
        primary = backFacing ? interp<N>(v, b, &Vertex::back) : interp<N>(v, b, &Vertex::front);
        secondary = backFacing ? interp<N>(v, b, &Vertex::backSecondary)
                               : interp<N>(v, b, &Vertex::frontSecondary);
        break;
      case ShadeMode::PerPixel: {
        static const LightingState kDefaultLighting;
        const glm::vec3 n = interp<N>(v, b, &Vertex::nEye);
        const float len = glm::length(n);
        const ShadeResult r =
            shade(s.lighting ? *s.lighting : kDefaultLighting, interp<N>(v, b, &Vertex::pEye),
                  len > 0.0f ? n / len : n, interp<N>(v, b, &Vertex::color), s.variant);
        const SideColors& side = backFacing ? r.back : r.front;
        primary = side.primary;
        secondary = glm::vec3(side.secondary);
        break;
      }
    }
    writeColor(s, p, primary, secondary,
               s.texture ? interp<N>(v, b, &Vertex::st) : glm::vec2(0.0f));
  }
};

Pipeline::Pipeline(Framebuffer& framebuffer, const PipelineOptions& options)
    : impl_(std::make_unique<Impl>(framebuffer, options)) {}

Pipeline::~Pipeline() {
  // Buffered primitives are discarded, but a clear is cheap and the framebuffer outlives us.
  impl_->resolvePendingClear();
}

void Pipeline::setState(const PipelineState& state) {
  impl_->setState(state);
}

const PipelineState& Pipeline::state() const {
  return impl_->states.back();
}

void Pipeline::triangle(const PipelineVertex& v0, const PipelineVertex& v1,
                        const PipelineVertex& v2, int provoking) {
  const Vertex tri[3] = {v0, v1, v2};
  constexpr std::uint32_t kIndices[3] = {0, 1, 2};
  impl_->drawTriangles(tri, 3, kIndices, 3, provoking);
}

void Pipeline::triangles(std::span<const PipelineVertex> vertices,
                         std::span<const std::uint32_t> indices, int provoking) {
  impl_->checkIndices(indices, vertices.size());
  impl_->drawTriangles(vertices.data(), vertices.size(), indices.data(), indices.size(), provoking);
}

std::span<PipelineVertex> Pipeline::vertexStorage(std::size_t n) {
  Impl& m = *impl_;
  m.storedBase = m.reserveVertices(n);
  m.storedCount = n;
  m.storedProjected = 0;
  return {m.vertexPool.data() + m.storedBase, n};
}

void Pipeline::drawStored(std::span<const std::uint32_t> indices, int provoking,
                          const DeferredLighting* lighting) {
  Impl& m = *impl_;
  const std::size_t n = m.storedCount;
  m.storedCount = 0;
  const bool projected = m.storedProjected.exchange(0) == n;
  try {
    m.drawPooled(m.storedBase, n, indices.data(), indices.size(), provoking, projected, lighting,
                 false);
  } catch (const std::invalid_argument&) {
    m.poolUsed = m.storedBase;  // the stored vertices are dropped with the draw
    throw;
  }
}

int Pipeline::threads() const {
  return impl_->threads;
}

void Pipeline::drawBatch(std::span<const BatchDraw> draws, FillVertices fill, void* context) {
  impl_->drawBatch(draws, fill, context);
}

void Pipeline::projectStored(std::size_t begin, std::size_t end) {
  Impl& m = *impl_;
  end = std::min(end, m.storedCount);
  if (begin >= end) return;
  m.projectRange(m.current(), m.storedBase + begin, end - begin);
  m.storedProjected += end - begin;
}

void Pipeline::parallelFor(std::size_t count, std::size_t grain,
                           void (*f)(void* context, std::size_t begin, std::size_t end),
                           void* context) {
  impl_->parallelFor(
      count, 1, [&](std::size_t begin, std::size_t end) { f(context, begin, end); },
      std::max<std::size_t>(grain, 1));
}

void Pipeline::line(const PipelineVertex& v0, const PipelineVertex& v1) {
  impl_->line(v0, v1);
}

void Pipeline::point(const PipelineVertex& v) {
  impl_->point(v);
}

void Pipeline::flush() {
  impl_->flush();
}

namespace {

// Calls clear(rect) for bands of rows of `rect` ∩ the framebuffer, on every thread.
template <class Clear>
void clearInBands(Pipeline& p, const Framebuffer& fb, const std::optional<PixelRect>& rect,
                  Clear&& clear) {
  const Span s = clampRect(fb, rect);
  if (s.x0 >= s.x1 || s.y0 >= s.y1) return;
  auto band = [&](std::size_t begin, std::size_t end) {
    clear(PixelRect{s.x0, s.y0 + int(begin), s.x1 - s.x0, int(end - begin)});
  };
  p.parallelFor(std::size_t(s.y1 - s.y0), 16, band);  // a band of rows per job
}

// Whether `rect` (none: everywhere) covers the whole framebuffer.
bool coversAll(const Framebuffer& fb, const std::optional<PixelRect>& rect) {
  const Span s = clampRect(fb, rect);
  return s.x0 == 0 && s.y0 == 0 && s.x1 == fb.width && s.y1 == fb.height;
}

}  // namespace

void Pipeline::clearColor(const glm::vec4& rgba, bool useStateMasks) {
  impl_->flushIfBuffered();
  const PipelineState& s = state();
  const glm::bvec4 mask = useStateMasks ? s.colorMask : glm::bvec4(true);
  Framebuffer& fb = impl_->fb;
  const std::optional<PixelRect> rect = useStateMasks ? s.scissor : std::nullopt;
  if (glm::all(mask) && coversAll(fb, rect)) {
    // As Framebuffer::clearColor converts it.
    impl_->pendingClear.color = true;
    impl_->pendingClear.rgba = {toUnorm8(rgba.r), toUnorm8(rgba.g), toUnorm8(rgba.b),
                                toUnorm8(rgba.a)};
    return;
  }
  impl_->resolvePendingClear();
  clearInBands(*this, fb, rect, [&](const PixelRect& band) { fb.clearColor(rgba, band, mask); });
}

void Pipeline::clearDepth(float value, bool useStateMasks) {
  impl_->flushIfBuffered();
  const PipelineState& s = state();
  const bool mask = useStateMasks ? s.depthMask : true;
  if (!mask) return;
  Framebuffer& fb = impl_->fb;
  const std::optional<PixelRect> rect = useStateMasks ? s.scissor : std::nullopt;
  if (coversAll(fb, rect)) {
    impl_->pendingClear.depth = true;
    impl_->pendingClear.z = std::clamp(value, 0.0f, 1.0f);  // as Framebuffer::clearDepth
    return;
  }
  impl_->resolvePendingClear();
  clearInBands(*this, fb, rect, [&](const PixelRect& band) { fb.clearDepth(value, band, true); });
}

const Framebuffer& Pipeline::framebuffer() {
  flush();
  return impl_->fb;
}

PipelineStats Pipeline::stats() const {
  PipelineStats s = impl_->stats;
  s.fragmentsShaded = impl_->fragments.load();
  return s;
}

}  // namespace lightlab::raster
