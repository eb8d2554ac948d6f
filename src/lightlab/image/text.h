// Text labels on images (panel titles of `lightlab compare`, the material sheet, figures):
// anti-aliased glyphs from Debian's DejaVu Sans (fonts-dejavu-core) rasterized by stb_truetype
// and blended onto an Image.
#pragma once

#include <string_view>

#include <glm/gtc/type_precision.hpp>

#include "lightlab/image/image.h"

namespace lightlab {

/// Where the font is read from (once, on first use).
inline constexpr const char* kLabelFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Draws `text` (ASCII; other bytes draw as '?') with its top-left corner at pixel (x, y), glyphs
/// `pixelHeight` pixels tall (ascent + descent), blending `color` by glyph coverage. Parts
/// outside the image are clipped. Throws std::runtime_error naming the font path if it cannot
/// be read.
void drawText(Image& image, int x, int y, std::string_view text, float pixelHeight,
              glm::u8vec4 color);

/// The advance width of `text` in pixels at `pixelHeight`.
int textWidth(std::string_view text, float pixelHeight);

}  // namespace lightlab
