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

// The sign test and fraction of llvmpipe's line setup.
bool sign(float v) {
  return v >= 0.0f;
}
float fracf(float v) {
  return v - std::floor(v);
}

// The corners of an x-major line's parallelogram (llvmpipe's try_setup_line), in llvmpipe's
// fixed point, from its ends p1, p2 (y-down frame) and their offsets from the pixel centres.
// halfWidth: half the line's width in fixed point (lp_setup_line.c's fixed_width / 2).
void xMajorCorners(glm::vec2 p1, glm::vec2 p2, float x1diff, float y1diff, float x2diff,
                   float y2diff, std::int64_t halfWidth, std::int64_t (&x)[4],
                   std::int64_t (&y)[4]) {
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
                   float y2diff, std::int64_t halfWidth, std::int64_t (&x)[4],
                   std::int64_t (&y)[4]) {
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

// The edges (with the bottom-left fill convention of llvmpipe's y-down frame: left and bottom
// edges own their pixels) and GL pixel bounds of the quad x[k], y[k] (fixed point): inside is
// where every edge function is positive, as lp_setup_line.c and lp_setup_tri.c orient their
// planes. With `orient`, a quad of the other orientation (a smooth one's corners) is reversed
// first; a line's parallelogram is taken as built (an end moved past the other leaves it
// inverted, covering nothing, as in llvmpipe).
void setEdges(Line& l, int fbHeight, std::int64_t (&x)[4], std::int64_t (&y)[4],
              bool orient = false) {
  if (orient) {
    // Twice the signed area, in the orientation the edge functions below call positive.
    std::int64_t area = 0;
    for (int k = 0; k < 4; ++k) {
      const int n = (k + 1) % 4;
      area += (y[k] - y[n]) * (x[k] + x[n]);
    }
    if (area < 0) {
      std::swap(x[1], x[3]);
      std::swap(y[1], y[3]);
    }
  }
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    l.dcdx[k] = y[k] - y[n];
    l.dcdy[k] = x[k] - x[n];
    l.c[k] = l.dcdx[k] * x[k] - l.dcdy[k] * y[k];
    if (l.dcdx[k] < 0 || (l.dcdx[k] == 0 && l.dcdy[k] < 0)) ++l.c[k];
  }
  const auto [mnx, mxx] = std::minmax({x[0], x[1], x[2], x[3]});
  const auto [mny, mxy] = std::minmax({y[0], y[1], y[2], y[3]});
  l.minX = int((mnx + kSubpixelOne - 1) >> kSubpixelBits);
  l.maxX = int((mxx + kSubpixelOne - 1) >> kSubpixelBits) - 1;
  // Rows in the y-down frame (with the bottom-edge-rule adjustment), then GL's.
  const int gy0 = int((mny + kSubpixelOne) >> kSubpixelBits);
  const int gy1 = int((mxy + kSubpixelOne) >> kSubpixelBits) - 1;
  l.minY = fbHeight - 1 - gy1;
  l.maxY = fbHeight - 1 - gy0;
}

// a + t·(b − a) for every attribute, as the draw module's screen_interp does (linearly in
// window space; the rasterizer then interpolates the piece perspective-correctly).
template <class T>
T lerp(const T& a, const T& b, float t) {
  return a + t * (b - a);
}
Vertex lerpVertex(const Vertex& a, const Vertex& b, float t) {
  Vertex v;
  v.clip = lerp(a.clip, b.clip, t);
  v.front = lerp(a.front, b.front, t);
  v.frontSecondary = lerp(a.frontSecondary, b.frontSecondary, t);
  v.back = lerp(a.back, b.back, t);
  v.backSecondary = lerp(a.backSecondary, b.backSecondary, t);
  v.pEye = lerp(a.pEye, b.pEye, t);
  v.nEye = lerp(a.nEye, b.nEye, t);
  v.color = lerp(a.color, b.color, t);
  v.st = lerp(a.st, b.st, t);
  return v;
}

// One end of a segment in window space (llvmpipe's y-down frame), with its 1/w.
struct End {
  Vertex v;
  glm::vec3 w;
  float invW;
};

End lerpEnd(const End& a, const End& b, float t) {
  return {lerpVertex(a.v, b.v, t), lerp(a.w, b.w, t), lerp(a.invW, b.invW, t)};
}

void setEnds(Line& l, const End& a, const End& b) {
  l.v[0] = a.v;
  l.v[1] = b.v;
  l.z[0] = a.w.z;
  l.z[1] = b.w.z;
  l.invW[0] = a.invW;
  l.invW[1] = b.invW;
}

// llvmpipe's try_setup_line (Mesa 22.3) for non-rectangular lines, pixel centres at ½, in its
// y-down frame with the bottom-left fill convention. After each end's diamond-exit decision it
// asks whether the parallelogram already covers that end pixel (an end on a pixel boundary
// counts as covered: Mesa 22.3's sign tests) and, where the two disagree, moves the end half a
// pixel along the line; the parallelogram is round(width) pixels across the minor axis.
// x1diff… keep naming the endpoints as given, also after the swap that orders them along the
// major axis.
std::optional<Line> aliasedLine(int fbHeight, const PipelineState& s, const End& a, const End& b) {
  glm::vec2 p1(a.w), p2(b.w);
  const float dx = p1.x - p2.x, dy = p1.y - p2.y;
  if (dx * dx + dy * dy == 0.0f) return std::nullopt;
  Line l;
  l.kind = Line::Kind::Aliased;
  setEnds(l, a, b);
  const float x1diff = p1.x - std::floor(p1.x) - 0.5f, y1diff = p1.y - std::floor(p1.y) - 0.5f;
  const float x2diff = p2.x - std::floor(p2.x) - 0.5f, y2diff = p2.y - std::floor(p2.y) - 0.5f;
  // "linewidth should be interpreted as integer": max(1, width) rounded half away from zero
  // (util_iround on x86-64: (int)(w + 0.5f)) pixels, in fixed point.
  const std::int64_t fixedWidth = std::int64_t(std::max(1.0f, s.lineWidth) + 0.5f) * kSubpixelOne;
  std::int64_t x[4], y[4];
  l.xMajor = std::abs(dx) >= std::abs(dy);
  if (l.xMajor) {
    xMajorCorners(p1, p2, x1diff, y1diff, x2diff, y2diff, fixedWidth / 2, x, y);
  } else {
    yMajorCorners(p1, p2, x1diff, y1diff, x2diff, y2diff, fixedWidth / 2, x, y);
  }
  l.major[0] = l.xMajor ? a.w.x : a.w.y;
  l.major[1] = l.xMajor ? b.w.x : b.w.y;
  setEdges(l, fbHeight, x, y);
  return l;
}

// The draw module's aaline stage (draw_pipe_aaline.c, Mesa 22.3): the quad about the segment,
// half_width = 1 for a width ≤ 1 and width/2 + ½ above, half a pixel longer at each end, drawn
// as two triangles whose generic attribute gives each fragment (distance across, half width,
// distance along from the middle, half length); nir_lower_aaline_fs multiplies alpha by
// sat(hw − |across|) · min(sat(hl − |along|), 2·hl − 1). The attributes of the segment's ends
// sit on the quad's ends (the stage does not re-interpolate them).
std::optional<Line> smoothLine(int fbHeight, const PipelineState& s, const End& a, const End& b) {
  const float dx = b.w.x - a.w.x, dy = b.w.y - a.w.y;
  const float length = std::sqrt(dx * dx + dy * dy);
  if (!(length > 0.0f) || !std::isfinite(length)) return std::nullopt;
  const float ca = dx / length, sa = dy / length;
  const float hw = s.lineWidth <= 1.0f ? 1.0f : 0.5f * s.lineWidth + 0.5f;
  const float hl = 0.5f * length + 0.5f;
  const float tl = 0.5f;
  const glm::vec2 corner[4] = {
      {a.w.x + (-tl * ca - hw * sa), a.w.y + (-tl * sa + hw * ca)},
      {b.w.x + (tl * ca - hw * sa), b.w.y + (tl * sa + hw * ca)},
      {b.w.x + (tl * ca - -hw * sa), b.w.y + (tl * sa + -hw * ca)},
      {a.w.x + (-tl * ca - -hw * sa), a.w.y + (-tl * sa + -hw * ca)},
  };
  Line l;
  l.kind = Line::Kind::Smooth;
  setEnds(l, a, b);
  l.xMajor = true;
  l.major[0] = l.major[1] = 0.0f;
  l.centre = {0.5f * (a.w.x + b.w.x), 0.5f * (a.w.y + b.w.y)};
  l.along = {ca, sa};
  l.halfWidth = hw;
  l.halfLength = hl;
  l.length = 2.0f * hl - 1.0f;
  std::int64_t x[4], y[4];
  for (int k = 0; k < 4; ++k) {
    x[k] = toFixed(corner[k].x - 0.5f);
    y[k] = toFixed(corner[k].y - 0.5f);
  }
  setEdges(l, fbHeight, x, y, true);
  return l;
}

// GL 2.1 §3.4.2 as the draw module's stipple stage cuts a segment (draw_pipe_stipple.c): pixel
// i of ceil(length) (length: the larger of |dx| and |dy|; Euclidean for smooth lines) is on
// where bit ((counter + i) / factor) mod 16 of the pattern is; each run of on pixels [i0, i1)
// becomes the piece from t = i0/length to i1/length, the counter then advances by ceil(length)
// (an integer: a strip's next segment starts on a whole pixel of the pattern).
template <class Emit>
void stipple(const PipelineState& s, const End& a, const End& b, unsigned& counter, Emit&& emit) {
  const float dx = b.w.x - a.w.x, dy = b.w.y - a.w.y;
  const float length =
      s.lineSmooth ? std::sqrt(dx * dx + dy * dy) : std::max(std::abs(dx), std::abs(dy));
  const int n = std::isfinite(length) ? int(std::ceil(length)) : 0;
  const int factor = s.lineStippleFactor;
  auto on = [&](unsigned c) {
    return ((s.lineStipplePattern >> ((c / unsigned(factor)) & 0xf)) & 1) != 0;
  };
  bool state = false;
  float start = 0.0f;
  for (int i = 0; i < n; ++i) {
    const bool result = on(counter + unsigned(i));
    if (result == state) continue;
    if (state) {
      emit(start / length, float(i) / length);
    } else {
      start = float(i);
    }
    state = result;
  }
  if (state && start < length) emit(start / length, 1.0f);
  counter += unsigned(n);
}

// The aaline attribute's coverage at (u, g) (rasterizeLine), perspective-correct over the
// stage's two triangles (v2, v1, v0) and (v3, v1, v2) — llvmpipe interpolates the generic
// attribute with 1/w, which the quad's corners take from the segment's ends: with (u, g) of
// the corners v0 (0, 1), v1 (0, −1), v2 (1, 1), v3 (1, −1), the attribute's x is −hw·g and its
// z the distance from the middle only where both ends have the same w.
float smoothLineCoverage(const Line& l, float u, float g) {
  const float qa = l.invW[0], qb = l.invW[1];
  const float hw = l.halfWidth, hl = l.halfLength;
  float x = 0.0f, z = 0.0f;
  if (g >= 2.0f * u - 1.0f) {
    // (v2, v1, v0): barycentrics λ0 = (1 + g − 2u)/2, λ1 = (1 − g)/2, λ2 = u.
    const float l0 = 0.5f * (1.0f + g - 2.0f * u), l1 = 0.5f * (1.0f - g), l2 = u;
    const float d = qa * (l0 + l1) + qb * l2;
    x = hw * (qa * (l1 - l0) - qb * l2) / d;
    z = hl * (qb * l2 - qa * (l0 + l1)) / d;
  } else {
    // (v3, v1, v2): λ1 = 1 − u, λ2 = (1 + g)/2, λ3 = (2u − 1 − g)/2.
    const float l1 = 1.0f - u, l2 = 0.5f * (1.0f + g), l3 = 0.5f * (2.0f * u - 1.0f - g);
    const float d = qa * l1 + qb * (l2 + l3);
    x = hw * (qa * l1 - qb * l2 + qb * l3) / d;
    z = hl * (qb * (l2 + l3) - qa * l1) / d;
  }
  const float w = std::clamp(hw - std::abs(x), 0.0f, 1.0f);
  const float h = std::clamp(hl - std::abs(z), 0.0f, 1.0f);
  return w * std::min(h, l.length);
}

}  // namespace

void setupLine(int fbHeight, const PipelineState& s, Vertex v1, Vertex v2, bool continueStipple,
               unsigned& stippleCounter, std::vector<Line>& out) {
  if (!continueStipple) stippleCounter = 0;
  if (!validViewport(s.viewport)) return;
  for (const Vertex* v : {&v1, &v2}) {
    for (int k = 0; k < 4; ++k) {
      if (!std::isfinite(v->clip[k])) return;
    }
  }
  // Mesa's clipper gives a vertex it makes the provoking vertex's colours under flat shading,
  // and its flat-shading stage runs before the stipple stage: every piece shows the segment's
  // second vertex's colours.
  if (s.shadeMode == ShadeMode::Flat) {
    v1.front = v2.front;
    v1.back = v2.back;
    v1.frontSecondary = v2.frontSecondary;
    v1.backSecondary = v2.backSecondary;
  }
  if (!clipSegment(v1, v2)) return;
  const End a{v1, toMesaWindow(fbHeight, s, v1.clip), 1.0f / v1.clip.w};
  const End b{v2, toMesaWindow(fbHeight, s, v2.clip), 1.0f / v2.clip.w};
  // A clipped segment lies in the viewport; one far outside (or not finite) means float
  // precision was lost (coordinates near 1e30, w near 0): dropped, so fixed point cannot
  // overflow.
  if (!nearViewport(fbHeight, s, a.w) || !nearViewport(fbHeight, s, b.w)) return;
  auto piece = [&](const End& p, const End& q) {
    std::optional<Line> l =
        s.lineSmooth ? smoothLine(fbHeight, s, p, q) : aliasedLine(fbHeight, s, p, q);
    if (l) out.push_back(*l);
  };
  if (s.lineStippleFactor == 0) {
    piece(a, b);
    return;
  }
  stipple(s, a, b, stippleCounter, [&](float t0, float t1) {
    piece(t0 > 0.0f ? lerpEnd(a, b, t0) : a, t1 < 1.0f ? lerpEnd(a, b, t1) : b);
  });
}

namespace {

// Whether a point can be drawn: finite, inside the view volume, near the viewport (its window
// position, llvmpipe's frame, into w).
bool pointVisible(int fbHeight, const PipelineState& s, const Vertex& v, glm::vec3& w) {
  if (!validViewport(s.viewport)) return false;
  for (int k = 0; k < 4; ++k) {
    if (!std::isfinite(v.clip[k])) return false;
  }
  for (int plane = 0; plane < 6; ++plane) {
    if (viewVolumeDistance(v.clip, plane) < 0.0f) return false;
  }
  w = toMesaWindow(fbHeight, s, v.clip);
  return nearViewport(fbHeight, s, w);
}

}  // namespace

std::optional<Point> setupPoint(int fbHeight, const PipelineState& s, const Vertex& v) {
  glm::vec3 w;
  if (!pointVisible(fbHeight, s, v, w)) return std::nullopt;
  // llvmpipe's legacy points (lp_setup_point.c, GL 2.1 §3.3.1): the size rounded to a whole
  // number of pixels (.5 down, at least 1), the square's corner from the snapped position.
  const std::int64_t x0 = toFixed(w.x), y0 = toFixed(w.y) - 1;
  const float size = std::min(s.pointSize, 255.0f);
  const std::int64_t fixedWidth =
      std::max(kSubpixelOne, (toFixed(size) + kSubpixelOne / 2 - 1) & ~(kSubpixelOne - 1));
  const int n = int(fixedWidth >> kSubpixelBits);
  int bx0 = 0, by0 = 0;
  if (n == 1) {
    bx0 = int(x0 >> kSubpixelBits);
    by0 = int(y0 >> kSubpixelBits);
  } else if (n & 1) {
    bx0 = int(x0 >> kSubpixelBits) - (n - 1) / 2;
    by0 = int(y0 >> kSubpixelBits) - (n - 1) / 2;
  } else {
    bx0 = int((x0 + kSubpixelOne / 2) >> kSubpixelBits) - n / 2;
    by0 = int((y0 + kSubpixelOne / 2) >> kSubpixelBits) - n / 2;
  }
  Point p;
  p.minX = bx0;
  p.maxX = bx0 + n - 1;
  p.minY = fbHeight - 1 - (by0 + n - 1);
  p.maxY = fbHeight - 1 - by0;
  p.v = v;
  p.z = w.z;
  return p;
}

std::optional<Line> setupSmoothPoint(int fbHeight, const PipelineState& s, const Vertex& v) {
  glm::vec3 w;
  if (!pointVisible(fbHeight, s, v, w)) return std::nullopt;
  // The draw module's aapoint stage (draw_pipe_aapoint.c): the square of radius 1 for a size
  // up to 2, size/2 above, drawn as two triangles.
  const float size = std::min(s.pointSize, 255.0f);
  const float r = size <= 2.0f ? 1.0f : 0.5f * size;
  Line l;
  l.kind = Line::Kind::SmoothPoint;
  const End e{v, w, 1.0f / v.clip.w};
  setEnds(l, e, e);
  l.xMajor = true;
  l.major[0] = l.major[1] = 0.0f;
  // The generic attribute (s, t) runs from −1 to 1 across the quad; llvmpipe's setup gives it
  // the plane a0 + dadx·X (s) and a0 + dady·Y (t) at pixel (X, Y), in float from the corners as
  // lp_state_setup.c computes it (both triangles give the same planes), so that a pixel centre
  // on the circle's edge (d = 1 exactly in reals) falls as Mesa's does.
  const float x0 = w.x - r, x1 = w.x + r, y0 = w.y - r, y2 = w.y + r;
  const float dx01 = x0 - x1, dy20 = y2 - y0;
  const float ooa = 1.0f / (dx01 * dy20);
  const float dsdx = (-2.0f * dy20) * ooa, dtdy = (dx01 * 2.0f) * ooa;
  l.centre = {-1.0f - dsdx * (x0 - 0.5f), -1.0f - dtdy * (y0 - 0.5f)};
  l.along = {dsdx, dtdy};
  l.halfWidth = r;
  l.halfLength = l.length = 0.0f;
  std::int64_t x[4], y[4];
  const float cx[4] = {w.x - r, w.x + r, w.x + r, w.x - r};
  const float cy[4] = {w.y - r, w.y - r, w.y + r, w.y + r};
  for (int k = 0; k < 4; ++k) {
    x[k] = toFixed(cx[k] - 0.5f);
    y[k] = toFixed(cy[k] - 0.5f);
  }
  setEdges(l, fbHeight, x, y, true);
  return l;
}

std::size_t rasterizeLine(Fragments& fragments, const Line& l, const PipelineState& s, int x0,
                          int y0, int x1, int y1) {
  x0 = std::max(x0, l.minX);
  y0 = std::max(y0, l.minY);
  x1 = std::min(x1, l.maxX);
  y1 = std::min(y1, l.maxY);
  std::size_t count = 0;
  const float range = l.major[1] - l.major[0];
  // nir_lower_aapoint_fs's k (the radius inside which coverage is not 1) and 1/(1 − k).
  float k = 0.0f, invOneMinusK = 1.0f;
  if (l.kind == Line::Kind::SmoothPoint) {
    const float invR = 1.0f / l.halfWidth;
    k = 1.0f - 2.0f * invR + invR * invR;
    invOneMinusK = 1.0f / (1.0f - k);
  }
  for (int y = y0; y <= y1; ++y) {
    const int yDown = fragments.fb.height - 1 - y;
    for (int x = x0; x <= x1; ++x) {
      bool inside = true;
      for (int e = 0; e < 4 && inside; ++e) {
        inside = l.c[e] - l.dcdx[e] * (std::int64_t{x} << kSubpixelBits) +
                     l.dcdy[e] * (std::int64_t{yDown} << kSubpixelBits) >
                 0;
      }
      if (!inside) continue;
      float f = 0.0f, coverage = 1.0f;
      const glm::vec2 d = glm::vec2(float(x) + 0.5f, float(yDown) + 0.5f) - l.centre;
      switch (l.kind) {
        case Line::Kind::Aliased: {
          // The fraction along the line from the major-axis coordinate of the pixel centre, as
          // llvmpipe's line coefficients (attributes vary along the major axis only).
          const float centre = l.xMajor ? float(x) + 0.5f : float(yDown) + 0.5f;
          f = (centre - l.major[0]) / range;
          break;
        }
        case Line::Kind::Smooth: {
          // (u, g): the pixel centre along the quad (0 at its start, 1 at its end) and across
          // it (±1 at its sides, +1 on the side of v0 and v2).
          const float along = d.x * l.along.x + d.y * l.along.y;
          const float across = d.y * l.along.x - d.x * l.along.y;
          const float u = (along + l.halfLength) / (2.0f * l.halfLength);
          const float g = across / l.halfWidth;
          f = u;
          coverage = smoothLineCoverage(l, u, g);
          break;
        }
        case Line::Kind::SmoothPoint: {
          const glm::vec2 st(l.centre.x + l.along.x * float(x),
                             l.centre.y + l.along.y * float(yDown));
          const float dist = st.x * st.x + st.y * st.y;
          if (1.0f < dist) continue;  // killed
          // Mesa 22.3's NIR lowering selects (1 − d)/(1 − k) where d ≤ k and 1 outside: no
          // coverage falls off towards the edge (it raises alpha inside k instead, which the
          // colour buffer's clamp hides for opaque colours).
          coverage = k >= dist ? (1.0f - dist) * invOneMinusK : 1.0f;
          break;
        }
      }
      ++count;
      const float z = l.z[0] + (l.z[1] - l.z[0]) * f;
      float b[2] = {(1.0f - f) * l.invW[0], f * l.invW[1]};
      const float sum = 1.0f / (b[0] + b[1]);
      b[0] *= sum, b[1] *= sum;
      // Flat shading: the segment's second vertex provokes (GL 2.1 table 2.12).
      const Vertex* v[2] = {&l.v[0], &l.v[1]};
      fragments.shadeFragment<2>(s, x, y, z, v, b, l.v[1].front, l.v[1].frontSecondary, false,
                                 coverage);
    }
  }
  return count;
}

std::size_t rasterizePoint(Fragments& fragments, const Point& p, const PipelineState& s, int x0,
                           int y0, int x1, int y1) {
  x0 = std::max(x0, p.minX);
  y0 = std::max(y0, p.minY);
  x1 = std::min(x1, p.maxX);
  y1 = std::min(y1, p.maxY);
  std::size_t count = 0;
  const float w[1] = {1.0f};
  const Vertex* v[1] = {&p.v};
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      ++count;
      fragments.shadeFragment<1>(s, x, y, p.z, v, w, p.v.front, p.v.frontSecondary, false);
    }
  }
  return count;
}

}  // namespace lightlab::raster
