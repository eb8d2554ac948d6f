#include "lightlab/raster/lines.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "lightlab/raster/clip.h"
#include "lightlab/raster/setup.h"

namespace lightlab::raster {
namespace {

// Mesa's viewport transform for lines and points into llvmpipe's y-down frame: the state
// tracker flips window-system framebuffers (a negative y scale, st_atom_viewport.c) and asks
// for the bottom-left fill convention (bottom_edge_rule) so that GL's rules still hold; draw
// then computes ndc · scale + translate.
glm::vec3 toMesaWindow(int fbHeight, const PipelineState& s, const glm::vec4& clip) {
  const float invW = 1.0f / clip.w;
  const float halfW = float(s.viewport.width) * 0.5f, halfH = float(s.viewport.height) * 0.5f;
  const float n = std::clamp(s.depthNear, 0.0f, 1.0f), f = std::clamp(s.depthFar, 0.0f, 1.0f);
  const float halfZ = (f - n) * 0.5f;
  // llvmpipe's draw stage runs JIT code that fuses each multiply-add (FMA); matching that
  // rounding decides lines whose ends lie on the half-pixel grid.
  const float tx = float(s.viewport.x) + halfW;
  const float ty = float(fbHeight) - (float(s.viewport.y) + halfH);
  const float x = std::fma(clip.x * invW, halfW, tx);
  const float y = std::fma(clip.y * invW, -halfH, ty);
  return {x, y, std::fma(clip.z * invW, halfZ, n + halfZ)};
}

// Whether a window position (llvmpipe's frame) lies within a few pixels of the viewport.
bool nearViewport(int fbHeight, const PipelineState& s, const glm::vec3& w) {
  const float x0 = float(s.viewport.x) - 16.0f, x1 = float(s.viewport.x + s.viewport.width) + 16.0f;
  const float y0 = float(fbHeight - s.viewport.y - s.viewport.height) - 16.0f;
  const float y1 = float(fbHeight - s.viewport.y) + 16.0f;
  return w.x >= x0 && w.x <= x1 && w.y >= y0 && w.y <= y1;
}

// Half a line's width (1 pixel) in llvmpipe's fixed point; the sign test and fraction of its
// line setup.
constexpr std::int64_t halfWidth = kSubpixelOne / 2;
bool sign(float v) {
  return v >= 0.0f;
}
float fracf(float v) {
  return v - std::floor(v);
}

// The corners of an x-major line's parallelogram (llvmpipe's try_setup_line), in llvmpipe's
// fixed point, from its ends p1, p2 (y-down frame) and their offsets from the pixel centres.
void xMajorCorners(glm::vec2 p1, glm::vec2 p2, float x1diff, float y1diff, float x2diff,
                   float y2diff, std::int64_t (&x)[4], std::int64_t (&y)[4]) {
  const float dx = p1.x - p2.x, dy = p1.y - p2.y;
  float xOffset = 0.0f, yOffset = 0.0f, xOffsetEnd = 0.0f, yOffsetEnd = 0.0f;
  bool drawStart = false, drawEnd = false;
  const float dydx = dy / dx;
  if (y2diff == -0.5f && dy < 0.0f) y2diff = 0.5f;
  // Diamond exit rule for the starting point.
  if (std::abs(x1diff) + std::abs(y1diff) < 0.5f) {
    drawStart = true;
  } else if (sign(x1diff) == sign(-dx)) {
    drawStart = false;
  } else if (sign(-y1diff) != sign(dy)) {
    drawStart = true;
  } else {
    const float yIntersect = fracf(p1.y) + x1diff * dydx;
    drawStart = yIntersect < 1.0f && yIntersect > 0.0f;
  }
  // ... and for the end point.
  if (std::abs(x2diff) + std::abs(y2diff) < 0.5f) {
    drawEnd = false;
  } else if (sign(x2diff) != sign(-dx)) {
    drawEnd = false;
  } else if (sign(-y2diff) == sign(dy)) {
    drawEnd = true;
  } else {
    const float yIntersect = fracf(p2.y) + x2diff * dydx;
    drawEnd = yIntersect < 1.0f && yIntersect > 0.0f;
  }
  if (dx < 0.0f) {
    std::swap(p1, p2);
    if ((x1diff <= 0.0f) != drawStart) {
      xOffsetEnd = -x1diff - 0.5f;
      yOffsetEnd = xOffsetEnd * dydx;
    }
    if ((x2diff >= 0.0f) != drawEnd) {
      xOffset = -x2diff - 0.5f;
      yOffset = xOffset * dydx;
    }
  } else {
    if ((x1diff > 0.0f) != drawStart) {
      xOffset = -x1diff + 0.5f;
      yOffset = xOffset * dydx;
    }
    if ((x2diff <= 0.0f) != drawEnd) {
      xOffsetEnd = -x2diff + 0.5f;
      yOffsetEnd = xOffsetEnd * dydx;
    }
  }
  x[0] = x[3] = toFixed(p1.x + xOffset - 0.5f);
  x[1] = x[2] = toFixed(p2.x + xOffsetEnd - 0.5f);
  const std::int64_t ya = toFixed(p1.y + yOffset - 0.5f);
  const std::int64_t yb = toFixed(p2.y + yOffsetEnd - 0.5f);
  y[0] = ya - halfWidth;
  y[1] = yb - halfWidth;
  y[2] = yb + halfWidth;
  y[3] = ya + halfWidth;
}

// The same for a y-major line.
void yMajorCorners(glm::vec2 p1, glm::vec2 p2, float x1diff, float y1diff, float x2diff,
                   float y2diff, std::int64_t (&x)[4], std::int64_t (&y)[4]) {
  const float dx = p1.x - p2.x, dy = p1.y - p2.y;
  float xOffset = 0.0f, yOffset = 0.0f, xOffsetEnd = 0.0f, yOffsetEnd = 0.0f;
  bool drawStart = false, drawEnd = false;
  const float dxdy = dx / dy;
  if (x2diff == -0.5f && dx < 0.0f) x2diff = 0.5f;
  if (std::abs(x1diff) + std::abs(y1diff) < 0.5f) {
    drawStart = true;
  } else if (sign(-y1diff) == sign(dy)) {
    drawStart = false;
  } else if (sign(x1diff) != sign(-dx)) {
    drawStart = true;
  } else {
    const float xIntersect = fracf(p1.x) + y1diff * dxdy;
    drawStart = xIntersect < 1.0f && xIntersect > 0.0f;
  }
  if (std::abs(x2diff) + std::abs(y2diff) < 0.5f) {
    drawEnd = false;
  } else if (sign(-y2diff) != sign(dy)) {
    drawEnd = false;
  } else if (sign(x2diff) == sign(-dx)) {
    drawEnd = true;
  } else {
    const float xIntersect = fracf(p2.x) + y2diff * dxdy;
    drawEnd = xIntersect < 1.0f && xIntersect >= 0.0f;
  }
  if (dy > 0.0f) {
    std::swap(p1, p2);
    if ((y1diff >= 0.0f) != drawStart) {
      yOffsetEnd = -y1diff + 0.5f;
      xOffsetEnd = yOffsetEnd * dxdy;
    }
    if ((y2diff <= 0.0f) != drawEnd) {
      yOffset = -y2diff + 0.5f;
      xOffset = yOffset * dxdy;
    }
  } else {
    if ((y1diff < 0.0f) != drawStart) {
      yOffset = -y1diff - 0.5f;
      xOffset = yOffset * dxdy;
    }
    if ((y2diff >= 0.0f) != drawEnd) {
      yOffsetEnd = -y2diff - 0.5f;
      xOffsetEnd = yOffsetEnd * dxdy;
    }
  }
  const std::int64_t xa = toFixed(p1.x + xOffset - 0.5f);
  const std::int64_t xb = toFixed(p2.x + xOffsetEnd - 0.5f);
  x[0] = xa - halfWidth;
  x[1] = xb - halfWidth;
  x[2] = xb + halfWidth;
  x[3] = xa + halfWidth;
  y[0] = y[3] = toFixed(p1.y + yOffset - 0.5f);
  y[1] = y[2] = toFixed(p2.y + yOffsetEnd - 0.5f);
}

}  // namespace

std::optional<Line> setupLine(int fbHeight, const PipelineState& s, Vertex v1, Vertex v2) {
  if (!validViewport(s.viewport)) return std::nullopt;
  for (const Vertex* v : {&v1, &v2}) {
    for (int k = 0; k < 4; ++k) {
      if (!std::isfinite(v->clip[k])) return std::nullopt;
    }
  }
  if (!clipSegment(v1, v2)) return std::nullopt;
  const glm::vec3 w1 = toMesaWindow(fbHeight, s, v1.clip), w2 = toMesaWindow(fbHeight, s, v2.clip);
  // A clipped segment lies in the viewport; one far outside (or not finite) means float
  // precision was lost (coordinates near 1e30, w near 0): dropped, so fixed point cannot
  // overflow.
  if (!nearViewport(fbHeight, s, w1) || !nearViewport(fbHeight, s, w2)) return std::nullopt;
  Line l;
  l.v[0] = v1;
  l.v[1] = v2;
  l.z[0] = w1.z;
  l.z[1] = w2.z;
  l.invW[0] = 1.0f / v1.clip.w;
  l.invW[1] = 1.0f / v2.clip.w;
  // llvmpipe's try_setup_line (Mesa 22.3) for width 1, non-rectangular lines, pixel centres
  // at ½, in its y-down frame with the bottom-left fill convention. After each end's
  // diamond-exit decision it asks whether the parallelogram already covers that end pixel
  // (an end on a pixel boundary counts as covered: Mesa 22.3's sign tests) and, where the two
  // disagree, moves the end half a pixel along the line. x1diff… keep naming the endpoints as
  // given, also after the swap that orders them along the major axis.
  glm::vec2 p1(w1), p2(w2);
  const float dx = p1.x - p2.x, dy = p1.y - p2.y;
  if (dx * dx + dy * dy == 0.0f) return std::nullopt;
  const float x1diff = p1.x - std::floor(p1.x) - 0.5f, y1diff = p1.y - std::floor(p1.y) - 0.5f;
  const float x2diff = p2.x - std::floor(p2.x) - 0.5f, y2diff = p2.y - std::floor(p2.y) - 0.5f;
  l.xMajor = std::abs(dx) >= std::abs(dy);
  std::int64_t x[4], y[4];
  l.xMajor = std::abs(dx) >= std::abs(dy);
  if (l.xMajor) {
    xMajorCorners(p1, p2, x1diff, y1diff, x2diff, y2diff, x, y);
  } else {
    yMajorCorners(p1, p2, x1diff, y1diff, x2diff, y2diff, x, y);
  }
  l.major[0] = l.xMajor ? w1.x : w1.y;
  l.major[1] = l.xMajor ? w2.x : w2.y;
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    l.dcdx[k] = y[k] - y[n];
    l.dcdy[k] = x[k] - x[n];
    l.c[k] = l.dcdx[k] * x[k] - l.dcdy[k] * y[k];
    // Bottom-left fill convention in the y-down frame: left and bottom edges own their pixels.
    if (l.dcdx[k] < 0 || (l.dcdx[k] == 0 && l.dcdy[k] < 0)) ++l.c[k];
  }
  const auto [mnx, mxx] = std::minmax({x[0], x[1], x[2], x[3]});
  const auto [mny, mxy] = std::minmax({y[0], y[1], y[2], y[3]});
  const int gx0 = int((mnx + kSubpixelOne - 1) >> kSubpixelBits);
  const int gx1 = int((mxx + kSubpixelOne - 1) >> kSubpixelBits) - 1;
  l.minX = gx0;
  l.maxX = gx1;
  // Rows in the y-down frame (with the bottom-edge-rule adjustment), then GL's.
  const int gy0 = int((mny + kSubpixelOne) >> kSubpixelBits);
  const int gy1 = int((mxy + kSubpixelOne) >> kSubpixelBits) - 1;
  l.minY = fbHeight - 1 - gy1;
  l.maxY = fbHeight - 1 - gy0;
  return l;
}

std::optional<Point> setupPoint(int fbHeight, const PipelineState& s, const Vertex& v) {
  if (!validViewport(s.viewport)) return std::nullopt;
  for (int k = 0; k < 4; ++k) {
    if (!std::isfinite(v.clip[k])) return std::nullopt;
  }
  for (int plane = 0; plane < 6; ++plane) {
    if (viewVolumeDistance(v.clip, plane) < 0.0f) return std::nullopt;
  }
  const glm::vec3 w = toMesaWindow(fbHeight, s, v.clip);
  if (!nearViewport(fbHeight, s, w)) return std::nullopt;
  // GL 2.1 §3.3.1 for size 1: the pixel (⌊x⌋, ⌊y⌋), as llvmpipe's legacy points compute it
  // from the snapped position.
  Point p;
  p.x = int(toFixed(w.x) >> kSubpixelBits);
  p.y = fbHeight - 1 - int((toFixed(w.y) - 1) >> kSubpixelBits);
  p.v = v;
  p.z = w.z;
  return p;
}

std::size_t rasterizeLine(Fragments& fragments, const Line& l, const PipelineState& s, int x0,
                          int y0, int x1, int y1) {
  x0 = std::max(x0, l.minX);
  y0 = std::max(y0, l.minY);
  x1 = std::min(x1, l.maxX);
  y1 = std::min(y1, l.maxY);
  std::size_t count = 0;
  const float range = l.major[1] - l.major[0];
  for (int y = y0; y <= y1; ++y) {
    const int yDown = fragments.fb.height - 1 - y;
    for (int x = x0; x <= x1; ++x) {
      bool inside = true;
      for (int k = 0; k < 4 && inside; ++k) {
        inside = l.c[k] - l.dcdx[k] * (std::int64_t{x} << kSubpixelBits) +
                     l.dcdy[k] * (std::int64_t{yDown} << kSubpixelBits) >
                 0;
      }
      if (!inside) continue;
      ++count;
      // The fraction along the line from the major-axis coordinate of the pixel centre, as
      // llvmpipe's line coefficients (attributes vary along the major axis only).
      const float centre = l.xMajor ? float(x) + 0.5f : float(yDown) + 0.5f;
      const float f = (centre - l.major[0]) / range;
      const float z = l.z[0] + (l.z[1] - l.z[0]) * f;
      float b[2] = {(1.0f - f) * l.invW[0], f * l.invW[1]};
      const float sum = 1.0f / (b[0] + b[1]);
      b[0] *= sum, b[1] *= sum;
      // Flat shading: the segment's second vertex provokes (GL 2.1 table 2.12).
      const Vertex* v[2] = {&l.v[0], &l.v[1]};
      fragments.shadeFragment<2>(s, x, y, z, v, b, l.v[1].front, l.v[1].frontSecondary, false);
    }
  }
  return count;
}

}  // namespace lightlab::raster
