// The tile loop: at a flush, every busy tile (every tile, with a progress callback or a pending
// clear) is rasterized by one thread — each thread first takes the tiles whose triangles it
// mostly staged (the tile votes binning counted), then helps with the others'. A tile draws its
// bin's primitives in submission order, so the picture cannot depend on the threads. In: Frame's
// bins, records and pending clear; out: the framebuffer's pixels.
// Private to raster/ (not installed).
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "lightlab/raster/frame.h"
#include "lightlab/raster/triangles.h"
#include "lightlab/raster/workers.h"

namespace lightlab::raster {

class TileLoop {
 public:
  TileLoop(Frame& buffered, Workers& threads, bool useSimd,
           std::function<void(int, int)> onProgress, std::atomic<std::size_t>& fragmentCount)
      : frame(buffered),
        workers(threads),
        simd(useSimd),
        progress(std::move(onProgress)),
        fragments(fragmentCount) {}

  // Rasterizes the binned primitives and applies the pending clear, tile by tile (the bins and
  // the clear stay: the caller forgets them).
  void run();

 private:
  // Every primitive of the tile in submission order: the result cannot depend on threads.
  void rasterizeTile(int tile, TriangleRasterizer& tr);

  Frame& frame;
  Workers& workers;
  bool simd;
  std::function<void(int, int)> progress;
  std::atomic<std::size_t>& fragments;
  std::vector<int> jobs;
  std::vector<int> ownJobs;      // busy tiles, grouped by owner
  std::vector<int> ownJobStart;  // owner k's tiles: ownJobs[ownJobStart[k], ownJobStart[k + 1])
  // Per tile, the owner its votes last chose (kept from flush to flush and frame to frame): a
  // tile with no triangles in this flush (a pending clear alone) goes to it, so that the thread
  // that clears a tile is the one that later draws there.
  std::vector<std::uint8_t> lastOwner;
  // Per state index, the per-pixel states' ShadePlans (only grows: a plan keeps its memory).
  std::vector<ShadePlan> shadePlans;
};

}  // namespace lightlab::raster
