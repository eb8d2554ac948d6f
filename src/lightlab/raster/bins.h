// Binning: the staged triangles (and the pieces of the clipped ones), lines and points go into
// the bins of the 64×64 tiles they touch, in submission order, so that each tile's primitives
// can be drawn by one thread in that order. Triangles wait for the flush and are binned then in
// bands of tile rows, one per thread, each band the only writer of its bins. In: Frame's staged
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

  // Bins triangle `index` into its tiles in rows [rowBegin, rowEnd) only.
  // `owner`: the thread that staged it (a vote for its tiles' rasterizing thread).
  void binTriangle(std::uint32_t index, int rowBegin, int rowEnd, std::vector<int>& busy,
                   std::uint32_t owner);

  // Bins the staged chunks' triangles, and the pieces of those that were clipped, in submission
  // order; then forgets the chunks. Bands of whole tile rows go to every thread (one per
  // thread), each band the only writer of its bins and reading only the chunks whose rows reach
  // it. The bands split the rows by the triangles that reach them, not evenly: the draws of one
  // flush often fill a strip of the screen only.
  void binPending();

 private:
  // Bins the staged triangles whose tiles lie in band `band` (rows [bandRows[band],
  // bandRows[band + 1])), appending the tiles it makes busy to `busy`.
  void binBand(int band, std::vector<int>& busy);
  // Sets bandRows to `bands` bands of tile rows that the staged chunks' triangles reach about
  // equally often.
  void splitRows(int bands);

  Frame& frame;
  Workers& workers;
  std::vector<std::vector<int>> bandBusy;  // binPending's first-used tiles per band
  std::vector<int> bandRows;               // binPending's band bounds (tile rows)
  std::vector<std::size_t> rowWork;        // binPending's triangles per tile row
};

}  // namespace lightlab::raster
