// One pass of the ray tracer over the picture's tiles: the code Highway compiles once for each
// SIMD target (trace.cpp includes itself through hwy/foreach_target.h) and traceTiles picks on
// the CPU it runs on (AVX-512, AVX2, or the baseline x86-64 every CPU runs), every target giving
// the same bits. In: the frame and which pass; out: the picture's pixels and the rays cast.
// Private to trace/.
#pragma once

#include <cstdint>
#include <vector>

#include <oneapi/tbb/task_arena.h>
#include <glm/vec4.hpp>

#include "lightlab/image/image.h"
#include "lightlab/trace/frame.h"

namespace lightlab::trace::detail {

/// Renderer's passes: one ray through each pixel centre; one position of each pixel's n×n grid;
/// Whitted's adaptive subdivision.
enum class Pass { Centres, Grid, Adaptive };

/// What one pass reads and writes.
struct TileJob {
  const Frame* frame = nullptr;
  tbb::task_arena* arena = nullptr;  ///< the threads the tiles run on
  Image* image = nullptr;            ///< frame->scene's width × height: every pixel written
  /// Grid: per pixel (window rows, bottom first) the sum of the clamped colours of the passes
  /// before, and this pass's added.
  std::vector<glm::vec4>* sum = nullptr;
  int gridPasses = 0;  ///< Grid: the passes in `sum` before this one
  Pass pass = Pass::Centres;
  int gridIndex = 0;  ///< Grid: the position, 0 … n² − 1 (n = Globals::samples)
};

/// The rays one pass cast, by kind.
struct RayCounts {
  std::uint64_t primary = 0, shadow = 0, secondary = 0;
};

/// Traces every tile of `job`'s pass on its arena's threads, with the best of the SIMD targets
/// compiled that this CPU runs (or the one simd::ForceTarget forces).
RayCounts traceTiles(const TileJob& job);

}  // namespace lightlab::trace::detail
