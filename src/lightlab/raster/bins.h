// Binning: the staged triangles (and the pieces of the clipped ones), lines and points go into
// the bins of the 64×64 tiles they touch, in submission order, so that each tile's primitives
// can be drawn by one thread in that order. Triangles wait for the flush and are binned then in
// runs of chunks, one per thread, each into a bin set of its own. In: Frame's staged
// chunks, clipped ranges and tile rectangles; out: Frame's bins, busy tiles and tile votes.
// Private to raster/ (not installed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lightlab/raster/frame.h"
#include "lightlab/raster/workers.h"

namespace lightlab::raster {

class Binner {
 public:
  Binner(Frame& buffered, Workers& threads) : frame(buffered), workers(threads) {}

  // Bins a line or point (after the triangles staged before it).
  void binRect(std::uint32_t entry, int minX, int minY, int maxX, int maxY);

  // Bins the staged chunks' triangles, and the pieces of those that were clipped, in submission
  // order; then forgets the chunks. With threads, the chunks are cut into one run per thread,
  // of about equal triangles, and thread p bins run p into bin set p (Frame::laterBins; the
  // tile loop appends the sets to each tile's bin in order). Staging gave each thread mostly
  // the chunks of its own run, so each reads the rectangles it wrote. (Bands of tile rows, each
  // thread reading every chunk that reached its band, read the other core's rectangles, and
  // the next flush's staging then waited to take back their lines: docs/performance.md,
  // session 43.)
  void binPending();

 private:
  // Where a part's triangles go: its bins and votes (per tile).
  struct PartTarget {
    std::vector<std::uint32_t>* bins;
    std::uint32_t* votes;
  };
  // Bins triangle `index` into its tiles. `owner`: the thread that staged it (a vote for its
  // tiles' rasterizing thread).
  void binTriangle(std::uint32_t index, const PartTarget& to, std::vector<int>& busy,
                   std::uint32_t owner);
  // Bins the staged chunks [chunkBegin, chunkEnd) into `to`, appending the tiles whose bin there
  // it makes non-empty to `busy`.
  void binPart(const PartTarget& to, std::size_t chunkBegin, std::size_t chunkEnd,
               std::vector<int>& busy);

  Frame& frame;
  Workers& workers;
  std::vector<std::vector<int>> partBusy;  // binPending's first-used tiles per part
  std::vector<std::size_t> partChunks;     // binPending's part bounds (chunk indices)
};

}  // namespace lightlab::raster
