// Pixel rectangles (Pipeline::pixels: glDrawPixels, glBitmap, glCopyPixels): their fragments
// within one tile go through the fragment stage every rasterizer shares (fragments.h: depth test,
// colour write with its masks). In: a PixelFragments rectangle and the part of the tile its
// state leaves (the scissor box); out: fragments. Private to raster/ (not installed).
#pragma once

#include <cstddef>

#include "lightlab/raster/fragments.h"
#include "lightlab/raster/frame.h"

namespace lightlab::raster {

// Runs the fragments of `r` inside [x0, x1] × [y0, y1] through the fragment stage under `s`;
// returns how many there were.
std::size_t rasterizePixels(Fragments& fragments, const PixelFragments& r, const PipelineState& s,
                            int x0, int y0, int x1, int y1);

}  // namespace lightlab::raster
