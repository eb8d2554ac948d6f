#include "lightlab/raster/tiles.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <mutex>

#include "lightlab/raster/lines.h"
#include "lightlab/raster/pixels.h"
#include "lightlab/raster/x86.h"

namespace lightlab::raster {
namespace {

void prefetchLines(const void* p, std::size_t bytes) {
  for (std::size_t o = 0; o < bytes; o += 64) __builtin_prefetch(static_cast<const char*>(p) + o);
}

// The tile's colour and depth rows are not in cache when its first primitives arrive: a
// pending clear writes them, else they are fetched.
void prepareRows(Framebuffer& fb, const PendingClear& clear, int tileX0, int tileY0, int tileX1,
                 int tileY1) {
  const auto width = std::size_t(tileX1 - tileX0 + 1);
  // Copies (the stores could alias the members as far as the compiler knows).
  const bool clearColor = clear.color, clearDepth = clear.depth;
  std::uint32_t word;
  std::memcpy(&word, &clear.rgba, 4);
  const float z = clear.z;
  auto* const colorWords = reinterpret_cast<std::uint32_t*>(fb.color.data());
  std::uint32_t depthWord;
  std::memcpy(&depthWord, &z, 4);
  for (int y = tileY0; y <= tileY1; ++y) {
    const std::size_t row = std::size_t(y) * std::size_t(fb.width) + std::size_t(tileX0);
    if (clearColor) {
      x86::fillWords(colorWords + row, width, word);
    } else {
      prefetchLines(&fb.color[row], width * 4);
    }
    if (clearDepth) {
      x86::fillWords(reinterpret_cast<std::uint32_t*>(fb.depth.data()) + row, width, depthWord);
    } else {
      prefetchLines(&fb.depth[row], width * 4);
    }
  }
}

// Whether a tile's primitives all take visible-only shading (TileOwners): triangles lit per pixel
// with shadow maps (whose lookups make a hidden fragment's lighting worth a pre-pass), every
// colour channel written (so the last fragment to pass a pixel's depth test leaves its colour
// there alone).
bool shadesVisibleOnly(const PipelineState& s) {
  return s.shadeMode == ShadeMode::PerPixel && s.shadows != nullptr && glm::all(s.colorMask) &&
         s.ops.none();
}

// The state's rectangle within the tile (empty: x0 > x1).
void stateRect(const PipelineState& s, int tileX0, int tileY0, int tileX1, int tileY1, int& x0,
               int& y0, int& x1, int& y1) {
  x0 = tileX0, y0 = tileY0, x1 = tileX1, y1 = tileY1;
  if (s.scissor) {
    const PixelRect& r = *s.scissor;
    x0 = std::max(x0, r.x);
    y0 = std::max(y0, r.y);
    x1 = int(std::min<std::int64_t>(x1, std::int64_t{r.x} + r.width - 1));
    y1 = int(std::min<std::int64_t>(y1, std::int64_t{r.y} + r.height - 1));
  }
}

}  // namespace

void TileLoop::run() {
  // With a progress callback every tile is a job, so that reports reach the total even for an
  // empty frame (raster::render's contract).
  if (frame.busyTiles.empty() && !progress && !frame.pendingClear.any()) return;
  jobs.clear();
  if (progress || frame.pendingClear.any()) {
    for (int i = 0; i < frame.tilesX * frame.tilesY; ++i) jobs.push_back(i);
  } else {
    jobs.assign(frame.busyTiles.begin(), frame.busyTiles.end());
  }
  std::atomic<int> done{0};
  std::mutex progressMutex;
  const int jobCount = int(jobs.size());
  const int totalTiles = frame.tilesX * frame.tilesY;
  // Each thread first rasterizes the tiles whose triangles it mostly staged, then helps with
  // the others' (the order of tiles does not change a pixel: each is one thread's alone).
  const int owners = std::min(workers.threads(), int(kOwners));
  ownJobStart.assign(std::size_t(owners) + 1, 0);
  ownJobs.resize(jobs.size());
  if (lastOwner.size() != std::size_t(totalTiles)) lastOwner.assign(std::size_t(totalTiles), 0);
  if (frame.binSets > 1) {
    for (int tile : jobs) frame.mergeVotes(tile);  // (and each tile its bins, when drawn)
  }
  auto ownerOf = [&](int tile) {
    const std::uint32_t* v = &frame.tileVotes[std::size_t(tile) * kOwners];
    int best = 0;
    for (int k = 1; k < owners; ++k) best = v[k] > v[best] ? k : best;
    // No votes (only the pending clear): the tile's last owner, not thread 0 (which then
    // cleared every tile of the frame in its first flush, a quarter of them for the other
    // thread to fetch back when it drew there: `vertex`).
    return v[best] == 0 && lastOwner[std::size_t(tile)] < owners ? int(lastOwner[std::size_t(tile)])
                                                                 : best;
  };
  for (int tile : jobs) {
    const std::uint32_t* v = &frame.tileVotes[std::size_t(tile) * kOwners];
    if (std::any_of(v, v + owners, [](std::uint32_t c) { return c != 0; })) {
      lastOwner[std::size_t(tile)] = std::uint8_t(ownerOf(tile));
    }
  }
  for (int tile : jobs) ++ownJobStart[std::size_t(ownerOf(tile)) + 1];
  for (int k = 0; k < owners; ++k) ownJobStart[std::size_t(k) + 1] += ownJobStart[std::size_t(k)];
  {
    std::size_t fill[kOwners + 1];
    std::copy(ownJobStart.begin(), ownJobStart.end(), fill);
    for (int tile : jobs) ownJobs[fill[ownerOf(tile)]++] = tile;
  }
  for (int tile : jobs) std::fill_n(&frame.tileVotes[std::size_t(tile) * kOwners], kOwners, 0u);
  // Each owner's tiles are a range taken from both ends: its own threads from the front, the
  // others, once theirs are done, from the back. Two cores drawing neighbouring tiles at once
  // (a shared cursor handed them out in turn: the same rows of memory, 256 bytes each, written
  // side by side) each took twice the time per tile: `overdraw`, whose 16 triangles one thread
  // stages, so that every tile has the same owner, ran no faster on 2 threads than on 1
  // (docs/performance.md, session 38). From the back, the thief's tiles lie at the far end.
  struct alignas(64) Ends {
    std::atomic<std::uint64_t> packed;  // front | back << 32: the range [front, back) is left
  };
  Ends ends[kOwners];
  for (int k = 0; k < owners; ++k) {
    ends[k].packed.store(std::uint64_t(std::uint32_t(ownJobStart[std::size_t(k)])) |
                             std::uint64_t(std::uint32_t(ownJobStart[std::size_t(k) + 1])) << 32,
                         std::memory_order_relaxed);
  }
  auto take = [&](int owner, bool front) {
    std::uint64_t e = ends[owner].packed.load(std::memory_order_relaxed);
    for (;;) {
      const auto first = std::uint32_t(e), last = std::uint32_t(e >> 32);
      if (first >= last) return -1;
      const std::uint64_t next = front ? e + 1 : e - (std::uint64_t{1} << 32);
      if (ends[owner].packed.compare_exchange_weak(e, next, std::memory_order_relaxed))
        return int(front ? first : last - 1);
    }
  };
  TriangleRasterizer tr(frame.fb, frame, simd);
  // The constants of per-pixel lighting, once per state instead of once per batch of fragments
  // (a tenth of `default`'s frame on one thread).
  if (shadePlans.size() < frame.states.size()) shadePlans.resize(frame.states.size());
  for (std::size_t k = 0; k < frame.states.size(); ++k) {
    const PipelineState& s = frame.states[k];
    if (s.lighting && s.shadeMode == ShadeMode::PerPixel) shadePlans[k].rebuild(*s.lighting);
  }
  tr.shadePlans = shadePlans.data();
  auto worker = [&](int thread) {
    for (int k = 0; k < owners; ++k) {
      const int owner = (thread + k) % owners;
      for (int j; (j = take(owner, k == 0)) >= 0;) {
        rasterizeTile(ownJobs[std::size_t(j)], tr);
        const int finished = ++done;
        if (progress) {
          const std::lock_guard<std::mutex> lock(progressMutex);
          progress(finished, totalTiles);
        }
      }
    }
  };
  if (std::min(workers.threads(), jobCount) <= 1) {
    worker(0);
  } else {
    workers.run(worker);
  }
}

void TileLoop::rasterizeTile(int tile, TriangleRasterizer& tr) {
  Framebuffer& fb = frame.fb;
  const Triangle* const triangles = frame.triangles.data();
  const Line* const lines = frame.lines.data();
  const Point* const points = frame.points.data();
  const PipelineState* const states = frame.states.data();
  const int tx = tile % frame.tilesX, ty = tile / frame.tilesX;
  const int tileX0 = tx * kTileSize, tileY0 = ty * kTileSize;
  const int tileX1 = std::min(tileX0 + kTileSize, fb.width) - 1;
  const int tileY1 = std::min(tileY0 + kTileSize, fb.height) - 1;
  std::size_t count = 0;
  if (frame.binSets > 1) frame.mergeBins(tile);
  const std::vector<std::uint32_t>& bin = frame.bins[std::size_t(tile)];
  prepareRows(fb, frame.pendingClear, tileX0, tileY0, tileX1, tileY1);
  // Visible-only shading (TileOwners): a depth pre-pass marks each pixel's last passing fragment,
  // then only those are lit — the same pixels, without lighting (and looking up the shadows of)
  // fragments a later one covers, and skipping the triangles left with none.
  TileOwners* owners = nullptr;
  thread_local TileOwners tileOwners;
  thread_local std::vector<char> owns;  // per entry: it keeps a pixel
  {
    bool visibleOnly = !bin.empty();
    std::uint32_t last = std::numeric_limits<std::uint32_t>::max();
    for (std::size_t b = 0; b < bin.size() && visibleOnly; ++b) {
      const std::uint32_t entry = bin[b];
      if (Kind(entry >> kKindShift) != kTriangle) {
        visibleOnly = false;
      } else if (const std::uint32_t si = triangles[entry & kIndexMask].state(); si != last) {
        last = si;
        visibleOnly = shadesVisibleOnly(states[si]);
      }
    }
    if (visibleOnly) {
      owners = &tileOwners;
      owners->x0 = tileX0, owners->y0 = tileY0;
      std::fill(std::begin(owners->id), std::end(owners->id), TileOwners::kNone);
      last = std::numeric_limits<std::uint32_t>::max();
      int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
      for (std::size_t b = 0; b < bin.size(); ++b) {
        if (b + 8 < bin.size()) tr.prefetchTriangle(bin[b + 8]);
        const Triangle& t = triangles[bin[b] & kIndexMask];
        if (t.state() != last) {
          last = t.state();
          stateRect(states[last], tileX0, tileY0, tileX1, tileY1, x0, y0, x1, y1);
        }
        if (x0 > x1 || y0 > y1) continue;
        count += tr.markOwners(t, states[last], x0, y0, x1, y1, *owners, std::uint32_t(b));
      }
      owns.assign(bin.size(), 0);
      char* const own = owns.data();
      const int columns = tileX1 - tileX0 + 1;
      for (int y = tileY0; y <= tileY1; ++y) {
        const std::uint32_t* const row = &owners->at(tileX0, y);
        std::uint32_t previous = TileOwners::kNone;
        for (int x = 0; x < columns; ++x) {
          const std::uint32_t id = row[x];
          if (id != previous && id != TileOwners::kNone) own[id] = 1;
          previous = id;
        }
      }
    }
  }
  TriangleRasterizer::SmallQueue small;
  TriangleRasterizer::PerPixelCarry carry;  // a run of per-pixel triangles' pending fragments
  // What the last entry's state decided (consecutive entries mostly share one): its rectangle
  // within the tile (empty: x0 > x1) and whether its small triangles go to the batches.
  std::uint32_t lastState = std::numeric_limits<std::uint32_t>::max();
  const PipelineState* state = nullptr;
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool batches = false, depthOnly = false;
  for (std::size_t b = 0; b < bin.size(); ++b) {
    // Small triangles are latency-bound: fetch the triangles a few entries ahead.
    if (b + 8 < bin.size()) tr.prefetchTriangle(bin[b + 8]);
    const std::uint32_t entry = bin[b];
    const std::uint32_t index = entry & kIndexMask;
    const Kind kind = Kind(entry >> kKindShift);
    const std::uint32_t stateIndex = kind == kTriangle ? triangles[index].state()
                                     : kind == kLine   ? lines[index].state
                                     : kind == kPoint  ? points[index].state
                                                       : frame.pixelRectangles[index].state;
    if (stateIndex != lastState) {
      lastState = stateIndex;
      state = &states[stateIndex];
      stateRect(*state, tileX0, tileY0, tileX1, tileY1, x0, y0, x1, y1);
      batches = simd && TriangleRasterizer::takesSmallPath(*state);
      depthOnly = TriangleRasterizer::depthOnly(*state);
    }
    if (x0 > x1 || y0 > y1) continue;
    const PipelineState& s = *state;
    if (owners != nullptr) {  // (every entry a per-pixel triangle; its pixels counted)
      if (owns[b]) {
        tr.rasterizePerPixel(triangles[index], s, x0, y0, x1, y1, owners, std::uint32_t(b));
      }
      continue;
    }
    const bool perPixel = kind == kTriangle && !depthOnly && s.shadeMode == ShadeMode::PerPixel;
    if (carry.sink.count != 0 && !perPixel) tr.flushCarry(carry);
    if (kind == kTriangle && batches && triangles[index].hasMask()) {
      b = (s.shadeMode == ShadeMode::Smooth
               ? tr.queueSmallRun<true>(small, bin, b, stateIndex, s, x0, y0, x1, y1, count)
               : tr.queueSmallRun<false>(small, bin, b, stateIndex, s, x0, y0, x1, y1, count)) -
          1;  // (the loop steps to the entry after the run)
      continue;
    }
    if (small.n != 0) count += tr.drawSmall(small);
    switch (kind) {
      case kTriangle:
        count += depthOnly ? tr.rasterizeDepth(triangles[index], s, x0, y0, x1, y1)
                 : perPixel
                     ? tr.rasterizePerPixel(triangles[index], s, x0, y0, x1, y1, nullptr, 0, &carry)
                     : tr.rasterizeTriangle(triangles[index], s, x0, y0, x1, y1);
        break;
      case kLine:
        count += rasterizeLine(tr, lines[index], s, x0, y0, x1, y1);
        break;
      case kPixels:
        count += rasterizePixels(tr, *frame.pixelRectangles[index].fragments, s, x0, y0, x1, y1);
        break;
      default:
        count += rasterizePoint(tr, points[index], s, x0, y0, x1, y1);
    }
  }
  if (small.n != 0) count += tr.drawSmall(small);
  tr.flushCarry(carry);
  fragments += count;
}

}  // namespace lightlab::raster
