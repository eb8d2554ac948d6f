// Polygon mode, offset and stipple (GL 2.1 §3.5.4–§3.5.7) and the unfilled stage: a triangle
// of a batch drawn under glPolygonMode as Mesa 22's draw module draws it (draw_pipe_cull.c,
// draw_pipe_offset.c, draw_pipe_unfilled.c) — its facing from the float window-space area, zero
// area dropped, culled, then filled or as its flagged edges through the same line primitive
// GL_LINES draws with, or its flagged vertices through the point primitive.
#include <cmath>

#include "lightlab/gl/context.h"

namespace lightlab::gl {

namespace {

bool isPolygonFace(GLenum face) {
  return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
}

bool isPolygonMode(GLenum mode) {
  return mode == GL_POINT || mode == GL_LINE || mode == GL_FILL;
}

}  // namespace

void Context::polygonMode(GLenum face, GLenum mode) {
  if (refuses(!isPolygonFace(face) || !isPolygonMode(mode))) return;
  if (face != GL_BACK) polygon_.frontMode = mode;
  if (face != GL_FRONT) polygon_.backMode = mode;
}

void Context::polygonOffset(float factor, float units) {
  if (refuses()) return;
  polygon_.offsetFactor = factor;
  polygon_.offsetUnits = units;
}

void Context::polygonStipple(const std::vector<float>& bits) {
  if (refuses()) return;
  auto p = std::make_shared<raster::PolygonStipple>();
  for (std::size_t row = 0; row < 32; ++row) {
    std::uint32_t word = 0;
    for (std::size_t x = 0; x < 32; ++x) {
      const std::size_t i = row * 32 + x;
      if (i < bits.size() && bits[i] != 0.0f) word |= 0x80000000u >> x;
    }
    p->rows[row] = word;
  }
  polygon_.stipple = std::move(p);
}

void Context::getPolygonStipple(GLubyte* pattern) {
  if (refuses()) return;
  // Mesa's _mesa_pack_bitmap: 32 rows of 32 bits under the pack modes, the bits outside the
  // pattern's left as they are.
  const PixelStoreModes& m = pixels_.pack;
  const ImageLayout layout = imageLayout(m, 32, 1, 0);
  for (std::size_t row = 0; row < 32; ++row) {
    GLubyte* out = pattern + layout.first + row * layout.rowBytes;
    // Every byte the row's bits touch is cleared first (measured: Mesa writes whole bytes,
    // zeros beside the pattern's bits under a GL_PACK_SKIP_PIXELS of other than a multiple of 8).
    for (std::size_t k = 0; k <= (std::size_t(layout.bitOffset) + 31) / 8; ++k) out[k] = 0;
    for (std::size_t x = 0; x < 32; ++x) {
      const std::size_t bit = std::size_t(layout.bitOffset) + x;
      const int shift = m.lsbFirst ? int(bit % 8) : 7 - int(bit % 8);
      const auto mask = GLubyte(1u << shift);
      if ((polygon_.stipple->rows[row] >> (31 - x)) & 1u) {
        out[bit / 8] = GLubyte(out[bit / 8] | mask);
      } else {
        out[bit / 8] = GLubyte(out[bit / 8] & ~mask);
      }
    }
  }
}

void Context::drawUnfilled(PrimitiveSink& out, const raster::PipelineState& state,
                           const raster::PipelineVertex* const (&v)[3], unsigned edges,
                           const bool (&edgeFlag)[3]) {
  const glm::vec4 &a = v[0]->clip, &b = v[1]->clip, &c = v[2]->clip;
  // The facing: draw_pipe_cull.c's det = (v0 − v2) × (v1 − v2) of the window positions, in float,
  // in gallium's window coordinates (OSMesa's buffer is drawn y-down: st_atom_viewport's
  // y = −y_ndc·h/2 + (H − (h/2 + y0))), negative counter-clockwise as GL sees it. A triangle
  // crossing w = 0 is clipped first there; its visible part faces as det[x y w] of its clip
  // positions. (The sign of a sliver's area depends on that arithmetic.)
  bool ccw = false;
  if (a.w > 0.0f && b.w > 0.0f && c.w > 0.0f) {
    const float sx = float(state.viewport.width) * 0.5f, sy = float(state.viewport.height) * 0.5f;
    const float tx = sx + float(state.viewport.x);
    const float ty =
        float(framebuffer_ ? framebuffer_->height : 0) - (sy + float(state.viewport.y));
    auto window = [&](const glm::vec4& p) {
      const float invW = 1.0f / p.w;
      return glm::vec2(p.x * invW * sx + tx, p.y * invW * -sy + ty);
    };
    const glm::vec2 p0 = window(a), p1 = window(b), p2 = window(c);
    const float ex = p0.x - p2.x, ey = p0.y - p2.y, fx = p1.x - p2.x, fy = p1.y - p2.y;
    const float det = ex * fy - ey * fx;
    if (det == 0.0f || !std::isfinite(det)) return;  // draw's cull stage drops zero area
    ccw = det < 0.0f;
  } else {
    const glm::dvec4 p(a), q(b), r(c);
    const double det = p.x * (q.y * r.w - q.w * r.y) - p.y * (q.x * r.w - q.w * r.x) +
                       p.w * (q.x * r.y - q.y * r.x);
    if (det == 0.0 || !std::isfinite(det)) return;
    ccw = det > 0.0;
  }
  const bool front = (raster_.frontFace == GL_CCW) == ccw;
  if (raster_.cullFace &&
      (raster_.cullFaceMode == GL_FRONT_AND_BACK || (raster_.cullFaceMode == GL_FRONT) == front)) {
    return;
  }
  const GLenum mode = front ? polygon_.frontMode : polygon_.backMode;
  const bool offset = mode == GL_FILL   ? polygon_.offsetFill
                      : mode == GL_LINE ? polygon_.offsetLine
                                        : polygon_.offsetPoint;
  const bool offsets = offset && (polygon_.offsetFactor != 0.0f || polygon_.offsetUnits != 0.0f);
  if (mode == GL_FILL && !offsets) {
    out.triangle(*v[0], *v[1], *v[2], 2);
    return;
  }
  raster::PipelineVertex u[3] = {*v[0], *v[1], *v[2]};
  if (offsets) {
    // draw_pipe_offset.c: per vertex, clamped to [0, 1].
    const raster::PolygonOffset o{
        polygon_.offsetFactor,
        float(double(polygon_.offsetUnits) * raster::polygonOffsetUnitScale(depthBits_))};
    const float dz = raster::polygonOffsetDepth(state, o, a, b, c, true);
    for (raster::PipelineVertex& w : u) raster::offsetClipDepth(state, w.clip, dz);
  }
  if (mode == GL_FILL) {
    out.triangle(u[0], u[1], u[2], 2);
    return;
  }
  if (state.shadeMode == raster::ShadeMode::Flat) {
    // draw's flatshade stage, before the unfilled one: the provoking (last) vertex's colours.
    for (int k = 0; k < 2; ++k) {
      u[k].front = u[2].front;
      u[k].back = u[2].back;
      u[k].frontSecondary = u[2].frontSecondary;
      u[k].backSecondary = u[2].backSecondary;
    }
  }
  if (state.twoSide && !front) {
    // The twoside stage: a back-facing triangle's edges and vertices show the back colours (the
    // line and point primitives draw the front ones).
    for (raster::PipelineVertex& w : u) {
      w.front = w.back;
      w.frontSecondary = w.backSecondary;
    }
  }
  if (mode == GL_LINE) {
    // draw_pipe_unfilled.c's order: edge 2 (v2, v0), then edge 0 (v0, v1), then edge 1 (v1, v2).
    for (int i : {2, 0, 1}) {
      if ((edges >> i) & 1u && edgeFlag[i]) out.line(u[i], u[(i + 1) % 3]);
    }
    return;
  }
  for (int i = 0; i < 3; ++i) {
    if ((edges >> i) & 1u && edgeFlag[i]) out.point(u[i]);
  }
}

}  // namespace lightlab::gl
