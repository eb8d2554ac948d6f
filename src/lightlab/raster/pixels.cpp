// Pixel rectangles through the shared fragment stage (pixels.h).
#include "lightlab/raster/pixels.h"

#include <algorithm>

namespace lightlab::raster {

std::size_t rasterizePixels(Fragments& fragments, const PixelFragments& r, const PipelineState& s,
                            int x0, int y0, int x1, int y1) {
  const int i0 = std::max(x0, r.x) - r.x, i1 = std::min(x1, r.x + r.width - 1) - r.x;
  const int j0 = std::max(y0, r.y) - r.y, j1 = std::min(y1, r.y + r.height - 1) - r.y;
  std::size_t count = 0;
  const Framebuffer& fb = fragments.fb;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const std::size_t at = std::size_t(j) * std::size_t(r.width) + std::size_t(i);
      if (!r.covered.empty() && r.covered[at] == 0) continue;
      ++count;
      const std::size_t p = std::size_t(r.y + j) * std::size_t(fb.width) + std::size_t(r.x + i);
      const float z = r.depths.empty() ? r.z : r.depths[at];
      if (!fragments.depthTest(s, p, z)) continue;
      // Pixel fragments have no secondary colour; they take the raster position's texture
      // coordinates and fog factor (sampled as magnified: no level of detail without a field).
      fragments.writeColor(s, p, z, r.colors.empty() ? r.color : r.colors[at], glm::vec3(0.0f),
                           r.st, r.fog);
    }
  }
  return count;
}

}  // namespace lightlab::raster
