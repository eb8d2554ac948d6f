#include "lightlab/raster/bins.h"

#include <algorithm>

namespace lightlab::raster {

void Binner::binRect(std::uint32_t entry, int minX, int minY, int maxX, int maxY) {
  binPending();
  frame.mergeAllBins();  // (after everything binned before it)
  const TileRect r = frame.tileRect(minX, minY, maxX, maxY);
  for (int ty = r.y0; ty <= r.y1; ++ty) {
    for (int tx = r.x0; tx <= r.x1; ++tx) {
      frame.bins[std::size_t(ty * frame.tilesX + tx)].push_back(entry);
      frame.listBusy(ty * frame.tilesX + tx);
    }
  }
}

void Binner::binTriangle(std::uint32_t index, const PartTarget& to, std::vector<int>& busy,
                         std::uint32_t owner) {
  const TileRect& r = frame.tileRects[index];
  const std::uint32_t entry = index | (kTriangle << kKindShift);
  for (int ty = r.y0; ty <= r.y1; ++ty) {
    for (int tx = r.x0; tx <= r.x1; ++tx) {
      const auto tile = std::size_t(ty * frame.tilesX + tx);
      std::vector<std::uint32_t>& bin = to.bins[tile];
      if (bin.empty()) busy.push_back(int(tile));
      bin.push_back(entry);
      if (owner < kOwners) ++to.votes[tile * kOwners + owner];
    }
  }
}

void Binner::binPart(const PartTarget& to, std::size_t chunkBegin, std::size_t chunkEnd,
                     std::vector<int>& busy) {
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
  auto flushRun = [&to, &busy, &run](std::size_t count, std::size_t tile, std::uint32_t owner) {
    if (count == 0) return;
    std::vector<std::uint32_t>& bin = to.bins[tile];
    if (bin.empty()) busy.push_back(int(tile));
    bin.insert(bin.end(), run, run + count);
    if (owner < kOwners) to.votes[tile * kOwners + owner] += std::uint32_t(count);
  };
  const TileRect* const rects = frame.tileRects.data();
  const int columns = frame.tilesX;
  for (std::size_t k = chunkBegin; k < chunkEnd; ++k) {
    const StagedChunk& c = frame.stagedChunks[k];
    if (c.rowMin > c.rowMax) continue;
    std::size_t next = c.clippedFirst;
    const std::uint32_t owner = c.owner, end = c.first + c.kept;
    if (owner != runOwner) {
      flushRun(runCount, runTile, runOwner);
      runCount = 0, runOwner = owner;
    }
    for (std::uint32_t i = c.first; i < end; ++i) {
      // The common case in a loop of its own, on locals: a triangle in one tile (a triangle
      // to clip has y0 > y1), appended to the run.
      for (; i < end; ++i) {
        const TileRect r = rects[i];
        if (r.x0 != r.x1 || r.y0 != r.y1) break;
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
        binTriangle(i, to, busy, c.owner);
      } else {
        const ClippedRange& cr = frame.clippedRanges[next++];
        for (std::uint32_t t = cr.begin; t < cr.end; ++t) {
          binTriangle(t, to, busy, kOwners);  // clipped on the submitting thread
        }
      }
    }
  }
  flushRun(runCount, runTile, runOwner);
}

void Binner::binPending() {
  if (frame.stagedChunks.empty()) return;
  frame.mergeAllBins();  // (an earlier binning's parts come before these triangles)
  std::size_t slots = 0;
  for (const StagedChunk& c : frame.stagedChunks) slots += c.kept;
  const std::size_t chunks = frame.stagedChunks.size();
  const auto parts = std::size_t(workers.threads() > 1 && slots >= kParallelTriangles
                                     ? std::min<std::size_t>(std::size_t(workers.threads()), chunks)
                                     : 1);
  const auto tiles = std::size_t(frame.tileCount());
  if (partBusy.size() < parts) partBusy.resize(parts);  // only grows (each keeps its memory)
  if (parts == 1) {
    partBusy[0].clear();
    binPart({frame.bins.data(), frame.tileVotes.data()}, 0, chunks, partBusy[0]);
  } else {
    // Part p: the chunks from partChunks[p], about a p-th of the slots, binned by thread p
    // (which mostly staged them: their rectangles are in its cache) into bin set p.
    if (frame.laterBins.size() < (parts - 1) * tiles) frame.laterBins.resize((parts - 1) * tiles);
    if (frame.tileVotes.size() < parts * tiles * kOwners) {
      frame.tileVotes.resize(parts * tiles * kOwners, 0);
    }
    partChunks.assign(parts + 1, chunks);
    partChunks[0] = 0;
    // Boundary p at the chunk edge nearest p parts of the slots (the first edge at or past it
    // split `vertex`'s groups of 8 draws, a chunk each, 5 to 3 a third of the time).
    std::size_t sum = 0, part = 1;
    for (std::size_t k = 0; k < chunks && part < parts; ++k) {
      const std::size_t next = sum + frame.stagedChunks[k].kept;
      for (; part < parts && next * parts >= slots * part; ++part) {
        // (sum · parts < slots · part here: the boundary lies in chunk k, nearer one of its ends.)
        partChunks[part] = slots * part - sum * parts < next * parts - slots * part ? k : k + 1;
      }
      sum = next;
    }
    frame.binSets = int(parts);
    workers.parallelFor(
        parts, 1,
        [&](std::size_t begin, std::size_t end) {
          for (std::size_t p = begin; p < end; ++p) {
            partBusy[p].clear();
            const PartTarget to{
                p == 0 ? frame.bins.data() : frame.laterBins.data() + (p - 1) * tiles,
                frame.tileVotes.data() + p * tiles * kOwners};
            binPart(to, partChunks[p], partChunks[p + 1], partBusy[p]);
          }
        },
        1);
  }
  for (std::size_t p = 0; p < parts; ++p) {
    for (int tile : partBusy[p]) frame.listBusy(tile);
  }
  frame.stagedChunks.clear();
  frame.clippedRanges.clear();
}

}  // namespace lightlab::raster
