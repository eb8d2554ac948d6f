// Lines and points as llvmpipe draws them (Mesa 22.3): setup clips a segment to the view
// volume (a point is dropped outside it), maps it to llvmpipe's y-down window frame, cuts it into
// the pieces its stipple leaves on (the draw module's stipple stage, draw_pipe_stipple.c) and,
// for each, builds the parallelogram, round(width) pixels wide, whose ends the diamond-exit rule
// of GL 2.1 §3.4.1 decides (lp_setup_line.c), or for a smooth line the quad of the draw module's
// aaline stage with its coverage (draw_pipe_aaline.c, nir_lower_aaline_fs). Points are squares
// (lp_setup_point.c's legacy points), smooth ones the aapoint stage's discs. Rasterization walks
// a record's pixels in a tile. In: PipelineVertex values; out: Line and Point records (setup; the
// caller gives them their state index) and fragments. Private to raster/ (not installed).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "lightlab/raster/fragments.h"
#include "lightlab/raster/frame.h"

namespace lightlab::raster {

// The pieces of line v1–v2 under `s` in a framebuffer fbHeight rows high, appended to `out`:
// none when nothing of it can be drawn (outside the view volume, degenerate, invalid viewport,
// non-finite, stippled off), one unless stippled. stippleCounter: the pixels of stipple pattern
// already used by the strip (reset to 0 first unless continueStipple); advanced by the segment's
// length in whole pixels when stippled.
void setupLine(int fbHeight, const PipelineState& s, Vertex v1, Vertex v2, bool continueStipple,
               unsigned& stippleCounter, std::vector<Line>& out);

// The point at v (GL 2.1 §3.3), or nullopt when it cannot be drawn; a smooth point is a Line of
// kind SmoothPoint instead (setupSmoothPoint).
std::optional<Point> setupPoint(int fbHeight, const PipelineState& s, const Vertex& v);
std::optional<Line> setupSmoothPoint(int fbHeight, const PipelineState& s, const Vertex& v);

// Rasterizes the line's pixels within [x0, x1] × [y0, y1]; returns how many it covered.
std::size_t rasterizeLine(Fragments& fragments, const Line& l, const PipelineState& s, int x0,
                          int y0, int x1, int y1);
// The same for a point.
std::size_t rasterizePoint(Fragments& fragments, const Point& p, const PipelineState& s, int x0,
                           int y0, int x1, int y1);

}  // namespace lightlab::raster
