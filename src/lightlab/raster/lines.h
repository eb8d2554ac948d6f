// Lines and points of width and size 1 as llvmpipe draws them (Mesa 22.3): setup clips a
// segment to the view volume (a point is dropped outside it), maps it to llvmpipe's y-down
// window frame and, for a line, builds the parallelogram whose ends the diamond-exit rule of
// GL 2.1 §3.4.1 decides; rasterization walks its pixels in a tile. In: PipelineVertex values;
// out: Line and Point records (setup; the caller gives them their state index) and fragments.
// Private to raster/ (not installed).
#pragma once

#include <cstddef>
#include <optional>

#include "lightlab/raster/fragments.h"
#include "lightlab/raster/frame.h"

namespace lightlab::raster {

// The line v1–v2 under `s` in a framebuffer fbHeight rows high, or nullopt when nothing of it
// can be drawn (outside the view volume, degenerate, invalid viewport, non-finite).
std::optional<Line> setupLine(int fbHeight, const PipelineState& s, Vertex v1, Vertex v2);

// The point at v (GL 2.1 §3.3.1, size 1), or nullopt when it cannot be drawn.
std::optional<Point> setupPoint(int fbHeight, const PipelineState& s, const Vertex& v);

// Rasterizes the line's pixels within [x0, x1] × [y0, y1]; returns how many it covered.
std::size_t rasterizeLine(Fragments& fragments, const Line& l, const PipelineState& s, int x0,
                          int y0, int x1, int y1);

}  // namespace lightlab::raster
