#include "lightlab/raster/bins.h"

#include <algorithm>

namespace lightlab::raster {

void Binner::binRect(std::uint32_t entry, int minX, int minY, int maxX, int maxY) {
  binPending();
  const TileRect r = frame.tileRect(minX, minY, maxX, maxY);
  for (int ty = r.y0; ty <= r.y1; ++ty) {
    for (int tx = r.x0; tx <= r.x1; ++tx) {
      std::vector<std::uint32_t>& bin = frame.bins[std::size_t(ty * frame.tilesX + tx)];
      if (bin.empty()) frame.busyTiles.push_back(ty * frame.tilesX + tx);
      bin.push_back(entry);
    }
  }
}

void Binner::binTriangle(std::uint32_t index, int rowBegin, int rowEnd, std::vector<int>& busy,
                         std::uint32_t owner) {
  const TileRect& r = frame.tileRects[index];
  const std::uint32_t entry = index | (kTriangle << kKindShift);
  const int y0 = std::max(int(r.y0), rowBegin), y1 = std::min(int(r.y1), rowEnd - 1);
  for (int ty = y0; ty <= y1; ++ty) {
    for (int tx = r.x0; tx <= r.x1; ++tx) {
      const auto tile = std::size_t(ty * frame.tilesX + tx);
      std::vector<std::uint32_t>& bin = frame.bins[tile];
      if (bin.empty()) busy.push_back(int(tile));
      bin.push_back(entry);
      if (owner < kOwners) ++frame.tileVotes[tile * kOwners + owner];
    }
  }
}

void Binner::binBand(int band, std::vector<int>& busy) {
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
  auto flushRun = [this, &busy, &run](std::size_t count, std::size_t tile, std::uint32_t owner) {
    if (count == 0) return;
    std::vector<std::uint32_t>& bin = frame.bins[tile];
    if (bin.empty()) busy.push_back(int(tile));
    bin.insert(bin.end(), run, run + count);
    if (owner < kOwners) frame.tileVotes[tile * kOwners + owner] += std::uint32_t(count);
  };
  const TileRect* const rects = frame.tileRects.data();
  const int columns = frame.tilesX;
  const auto bandHeight = unsigned(rowEnd - rowBegin);
  for (const StagedChunk& c : frame.stagedChunks) {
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
      if (!frame.toClip(i)) {
        binTriangle(i, rowBegin, rowEnd, busy, c.owner);
      } else {
        const ClippedRange& cr = frame.clippedRanges[next++];
        for (std::uint32_t t = cr.begin; t < cr.end; ++t) {
          binTriangle(t, rowBegin, rowEnd, busy, kOwners);  // clipped on the submitting thread
        }
      }
    }
  }
  flushRun(runCount, runTile, runOwner);
}

void Binner::splitRows(int bands) {
  // Band b has the rows [bandRows[b], bandRows[b + 1]).
  bandRows.assign(std::size_t(bands) + 1, frame.tilesY);
  bandRows[0] = 0;
  if (bands > 1) {
    rowWork.assign(std::size_t(frame.tilesY), 0);
    std::size_t total = 0;
    for (const StagedChunk& c : frame.stagedChunks) {
      for (int r = std::max(0, int(c.rowMin)); r <= std::min(frame.tilesY - 1, int(c.rowMax));
           ++r) {
        rowWork[std::size_t(r)] += c.kept;
        total += c.kept;
      }
    }
    std::size_t sum = 0;
    int band = 1;
    for (int r = 0; r < frame.tilesY && band < bands; ++r) {
      sum += rowWork[std::size_t(r)];
      while (band < bands && sum * std::size_t(bands) >= total * std::size_t(band)) {
        bandRows[std::size_t(band++)] = r + 1;
      }
    }
  }
}

void Binner::binPending() {
  if (frame.stagedChunks.empty()) return;
  std::size_t slots = 0;
  for (const StagedChunk& c : frame.stagedChunks) slots += c.kept;
  const int bands = workers.threads() > 1 && slots >= kParallelTriangles
                        ? std::min(workers.threads(), frame.tilesY)
                        : 1;
  if (bandBusy.size() < std::size_t(bands)) bandBusy.resize(std::size_t(bands));  // only grows
  splitRows(bands);
  if (bands == 1) {
    binBand(0, frame.busyTiles);
  } else {
    workers.parallelFor(
        std::size_t(bands), 1,
        [&](std::size_t begin, std::size_t end) {
          for (std::size_t b = begin; b < end; ++b) {
            bandBusy[b].clear();
            binBand(int(b), bandBusy[b]);
          }
        },
        1);
    for (int b = 0; b < bands; ++b) {
      frame.busyTiles.insert(frame.busyTiles.end(), bandBusy[std::size_t(b)].begin(),
                             bandBusy[std::size_t(b)].end());
    }
  }
  frame.stagedChunks.clear();
  frame.clippedRanges.clear();
}

}  // namespace lightlab::raster
