// Depth-only triangles (every colour channel masked: a shadow map's depth pass, a depth
// pre-pass): see TriangleRasterizer::rasterizeDepth (triangles.h).
#include <algorithm>

#include "lightlab/raster/triangles.h"

namespace lightlab::raster {

std::size_t TriangleRasterizer::rasterizeDepth(const Triangle& t, const PipelineState& s, int x0,
                                               int y0, int x1, int y1) {
  std::size_t count = 0;
  float* const depth = fb.depth.data();
  const auto width = std::size_t(fb.width);
  // The same depth as the colour paths give the triangle (a later GL_EQUAL pass must find it):
  // from the exact edge values where rasterizeTriangle takes the narrow path, else from the
  // depth plane (the span kernel's and the reference path's, held equal).
  if (t.hasMask() || t.fixed.maxX - t.fixed.minX < kSpanMinWidth) {
    const float z[3] = {rasterVertices[t.v[0]].window.z, rasterVertices[t.v[1]].window.z,
                        rasterVertices[t.v[2]].window.z};
    const float invArea2 = 1.0f / float(t.fixed.area2);
    auto pixel = [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
      ++count;
      const std::size_t p = std::size_t(y) * width + std::size_t(x);
      depthTest(s, p, (float(e0) * z[0] + float(e1) * z[1] + float(e2) * z[2]) * invArea2);
    };
    if (t.hasMask()) {
      forEachMaskedPixel(t.fixed, t.mask(), x0, y0, x1, y1, pixel);
    } else {
      forEachCoveredPixelNarrow(t.fixed, x0, y0, x1, y1, pixel);
    }
    return count;
  }
  const DepthPlane plane = depthPlaneOf(t);
  const bool lessWrite = s.depthTest && s.depthFunc == DepthFunc::Less && s.depthMask;
  forEachCoveredRow(t.fixed, x0, y0, x1, y1, [&](int y, int first, int last) {
    count += std::size_t(last - first + 1);
    const float row = depthRow(plane, y);
    float* const d = depth + std::size_t(y) * width;
    if (lessWrite) {
      // The usual state, as a select the compiler can vectorize (depthTest's result: a NaN
      // depth fails the test).
      for (int x = first; x <= last; ++x) {
        const float z = plane.dx * float(x - plane.refX) + row;
        d[x] = z < d[x] ? z : d[x];
      }
    } else {
      for (int x = first; x <= last; ++x) {
        depthTest(s, std::size_t(y) * width + std::size_t(x),
                  plane.dx * float(x - plane.refX) + row);
      }
    }
  });
  return count;
}

std::size_t TriangleRasterizer::markOwners(const Triangle& t, const PipelineState& s, int x0,
                                           int y0, int x1, int y1, TileOwners& owners,
                                           std::uint32_t ownerId) {
  if (simd) {  // (the span kernel's group loop, which rasterizePerPixel's SIMD path runs)
    detail::SpanJob j;
    spanCoverage(t, s, x0, y0, x1, y1, false, j);
    j.owner = owners.id;
    j.ownerX0 = owners.x0;
    j.ownerY0 = owners.y0;
    j.ownerStride = kTileSize;
    j.ownerId = ownerId;
    return detail::markOwnersSpan(j);
  }
  std::size_t count = 0;
  float* const depth = fb.depth.data();
  const auto width = std::size_t(fb.width);
  // rasterizePerPixel's depths: from the depth plane on every path.
  const DepthPlane plane = depthPlaneOf(t);
  const bool lessWrite = s.depthTest && s.depthFunc == DepthFunc::Less && s.depthMask;
  forEachCoveredRow(t.fixed, x0, y0, x1, y1, [&](int y, int first, int last) {
    count += std::size_t(last - first + 1);
    const float row = depthRow(plane, y);
    float* const d = depth + std::size_t(y) * width;
    std::uint32_t* const id = &owners.at(owners.x0, y);  // x at id[x − x0]
    const int ox = owners.x0;
    if (lessWrite) {
      for (int x = first; x <= last; ++x) {
        const float z = plane.dx * float(x - plane.refX) + row;
        const bool passes = z < d[x];  // (a NaN depth fails, as in depthTest)
        d[x] = passes ? z : d[x];
        id[x - ox] = passes ? ownerId : id[x - ox];
      }
    } else {
      for (int x = first; x <= last; ++x) {
        if (depthTest(s, std::size_t(y) * width + std::size_t(x), depthAt(plane, x, y))) {
          id[x - ox] = ownerId;
        }
      }
    }
  });
  return count;
}

}  // namespace lightlab::raster
