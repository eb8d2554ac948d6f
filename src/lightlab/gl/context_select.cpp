// Selection and feedback (GL 1.1 §5.2, §5.3; select.h): glRenderMode, glSelectBuffer, the name
// stack, glFeedbackBuffer and glPassThrough, and glEnd's primitives in those modes — the vertex
// stage's vertices (context_vertex.cpp: transformed and lit, the one lighting) clipped, culled
// and written as hits or feedback tokens the way Mesa 22.3 writes them (its draw module's
// clipper and culler in front of st_cb_feedback.c's selection and feedback stages).
#include "lightlab/gl/select.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "lightlab/gl/context.h"

namespace lightlab::gl {

namespace {

// The draw module's signed distance to view-volume plane p (draw_context.c's planes: x ≤ w,
// −w ≤ x, y ≤ w, −w ≤ y, −w ≤ z, z ≤ w), dot4(plane, clip) — in float exactly w − x etc.
float planeDistance(const glm::vec4& c, int p) {
  switch (p) {
    case 0:
      return -c.x + c.w;
    case 1:
      return c.x + c.w;
    case 2:
      return -c.y + c.w;
    case 3:
      return c.y + c.w;
    case 4:
      return c.z + c.w;
    default:
      return -c.z + c.w;
  }
}

// A user clip plane's distance (draw_pipe_clip.c's getclipdist, dot4 of the clip position and
// the plane in clip space).
float userDistance(const glm::vec4& c, const glm::vec4& plane) {
  return c.x * plane.x + c.y * plane.y + c.z * plane.z + c.w * plane.w;
}

// Plane p's distance: the view volume's 0 to 5, then user plane p − 6.
float distanceTo(const glm::vec4& c, int p, const FeedbackRaster& r) {
  return p < 6 ? planeDistance(c, p) : userDistance(c, r.userPlanes[std::size_t(p - 6)]);
}

unsigned clipMaskOf(const glm::vec4& c, const glm::vec4* userPlanes, unsigned userMask) {
  unsigned mask = 0;
  for (int p = 0; p < 6; ++p) {
    if (planeDistance(c, p) < 0.0f) mask |= 1u << p;
  }
  for (int i = 0; i < 8; ++i) {
    if ((userMask >> i) & 1u && userDistance(c, userPlanes[i]) < 0.0f) mask |= 1u << (6 + i);
  }
  return mask;
}

// draw_pipe_clip.c's LINTERP: out + t·(in − out), component by component.
glm::vec4 lerpFromOutside(float t, const glm::vec4& out, const glm::vec4& in) {
  return out + t * (in - out);
}

// draw_pipe_clip.c's interp(): a new vertex between `out` (outside the plane) and `in`, its
// window position computed in C (no fused multiply-add), as the clipper computes it. Flat
// shading: the provoking vertex's colours.
FeedbackVertex interpolate(float t, const FeedbackVertex& out, const FeedbackVertex& in,
                           const FeedbackVertex& provoking, const FeedbackRaster& r) {
  const FeedbackViewport& vp = r.viewport;
  FeedbackVertex v;
  v.clip = lerpFromOutside(t, out.clip, in.clip);
  const float oow = 1.0f / v.clip.w;
  for (int i = 0; i < 3; ++i) v.window[i] = v.clip[i] * oow * vp.scale[i] + vp.translate[i];
  v.window.w = oow;
  v.front = r.flat ? provoking.front : lerpFromOutside(t, out.front, in.front);
  v.back = r.flat ? provoking.back : lerpFromOutside(t, out.back, in.back);
  v.texcoord = lerpFromOutside(t, out.texcoord, in.texcoord);
  v.clipMask = 0;
  v.edgeFlag = in.edgeFlag;
  return v;
}

// draw_pipe_clip.c's DIFFERENT_SIGNS (a zero counts as either sign, two zeros as neither).
bool differentSigns(float x, float y) {
  return x * y <= 0.0f && x - y != 0.0f;
}

// The culling and two-sided colour stages (draw_pipe_cull.c, draw_pipe_twoside.c) on one
// triangle in the draw module's window coordinates (y down): det < 0 is counter-clockwise as GL
// sees the window (y up). Then, under an unfilled mode, the flatshade and unfilled stages
// (draw_pipe_flatshade.c, draw_pipe_unfilled.c): the provoking vertex's colours on all three
// (flat), the face's colours, and the edges (v2, v0), (v0, v1), (v1, v2) flagged in `edges`
// whose first vertex's edge flag is set, or those vertices, to the output.
void cullAndEmit(const FeedbackVertex& v0, const FeedbackVertex& v1, const FeedbackVertex& v2,
                 const FeedbackRaster& r, FeedbackOutput& out, unsigned edges = 0b111,
                 bool resetsStipple = false) {
  const float ex = v0.window.x - v2.window.x, ey = v0.window.y - v2.window.y;
  const float fx = v1.window.x - v2.window.x, fy = v1.window.y - v2.window.y;
  const float det = ex * fy - ey * fx;
  const bool front = (det < 0.0f) == r.frontCcw;
  const bool unfilled = r.fillFront != GL_FILL || r.fillBack != GL_FILL;
  // The cull stage runs whenever culling or an unfilled mode needs the facing: it drops a
  // triangle without area (or with a NaN or infinite one) outright.
  if (r.cull || unfilled) {
    if (det == 0.0f || !std::isfinite(det)) return;
  }
  if (r.cull) {
    if (r.cullFace == GL_FRONT_AND_BACK) return;
    if ((r.cullFace == GL_FRONT) == front) return;
  }
  const bool back = r.twoSide && det != 0.0f && !front;
  const GLenum mode = front ? r.fillFront : r.fillBack;
  if (mode == GL_FILL) {
    out.triangle(v0, v1, v2, back);
    return;
  }
  FeedbackVertex u[3] = {v0, v1, v2};
  for (FeedbackVertex& w : u) {
    if (r.flat) {
      w.front = v2.front;
      w.back = v2.back;
    }
    if (back) w.front = w.back;  // the lines and points show the front colours
  }
  if (mode == GL_LINE) {
    if (resetsStipple) out.resetStipple();
    for (int i : {2, 0, 1}) {
      if ((edges >> i) & 1u && u[i].edgeFlag) out.line(u[i], u[(i + 1) % 3]);
    }
    return;
  }
  for (int i = 0; i < 3; ++i) {
    if ((edges >> i) & 1u && u[i].edgeFlag) out.point(u[i]);
  }
}

}  // namespace

bool isFeedbackType(GLenum type) {
  return type == GL_2D || type == GL_3D || type == GL_3D_COLOR || type == GL_3D_COLOR_TEXTURE ||
         type == GL_4D_COLOR_TEXTURE;
}

std::vector<Primitive> assembleForFeedback(GLenum mode, std::size_t vertexCount) {
  // Mesa's draw module decomposes them (draw_decompose_tmp.h, the last vertex provoking): quads
  // (v0, v1, v3), (v1, v2, v3); quad strips (v2, v0, v3) before (v0, v1, v3) — assemble's
  // order for a batch Mesa clips.
  return assemble(mode, vertexCount, false, true);
}

void projectFeedbackVertex(FeedbackVertex& v, const FeedbackViewport& vp,
                           const glm::vec4* userPlanes, unsigned userMask) {
  // draw_llvm.c's generate_viewport: x·(1/w), then a multiply-add, which the JIT fuses.
  const float oow = 1.0f / v.clip.w;
  for (int i = 0; i < 3; ++i) v.window[i] = std::fma(v.clip[i] * oow, vp.scale[i], vp.translate[i]);
  v.window.w = oow;
  v.clipMask = clipMaskOf(v.clip, userPlanes, userPlanes ? userMask : 0u);
}

void clipPoint(const FeedbackVertex& v, FeedbackOutput& out) {
  // Points are not clipped: one outside the view volume is dropped.
  if (v.clipMask == 0) out.point(v);
}

void clipLine(const FeedbackVertex& v0, const FeedbackVertex& v1, const FeedbackRaster& r,
              FeedbackOutput& out) {
  unsigned mask = v0.clipMask | v1.clipMask;
  if (mask == 0) {
    out.line(v0, v1);
    return;
  }
  if ((v0.clipMask & v1.clipMask) != 0) return;
  // draw_pipe_clip.c's do_clip_line: the parameters cut off at each end, over the planes either
  // end is outside of, then one interpolation per clipped end.
  float t0 = 0.0f, t1 = 0.0f;
  while (mask != 0) {
    const int p = std::countr_zero(mask);
    mask &= mask - 1;
    const float dp0 = distanceTo(v0.clip, p, r), dp1 = distanceTo(v1.clip, p, r);
    if (!std::isfinite(dp0) || !std::isfinite(dp1)) return;
    if (dp1 < 0.0f) t1 = std::max(t1, dp1 / (dp1 - dp0));
    if (dp0 < 0.0f) t0 = std::max(t0, dp0 / (dp0 - dp1));
    if (t0 + t1 >= 1.0f) return;
  }
  FeedbackVertex a = v0, b = v1;
  if (v0.clipMask != 0) a = interpolate(t0, v0, v1, v1, r);
  if (v1.clipMask != 0) b = interpolate(t1, v1, v0, v1, r);
  out.line(a, b);
}

void clipTriangle(const FeedbackVertex& v0, const FeedbackVertex& v1, const FeedbackVertex& v2,
                  const FeedbackRaster& r, FeedbackOutput& out, unsigned edges,
                  bool resetsStipple) {
  unsigned mask = v0.clipMask | v1.clipMask | v2.clipMask;
  if (mask == 0) {
    cullAndEmit(v0, v1, v2, r, out, edges, resetsStipple);
    return;
  }
  if ((v0.clipMask & v1.clipMask & v2.clipMask) != 0) return;
  // draw_pipe_clip.c's do_clip_tri: Sutherland–Hodgman plane by plane in the order of the mask's
  // bits, each pass starting at the polygon's first vertex. Beside each vertex, whether the
  // polygon's edge from it is a boundary edge (the primitive's flags, then the clipper's).
  constexpr int kMax = 3 + 6 + 8 + 1;
  std::array<FeedbackVertex, (6 + 8) * 2 + 2> made;
  std::size_t madeCount = 0;
  std::array<const FeedbackVertex*, kMax + 1> a{&v0, &v1, &v2}, b{};
  std::array<bool, kMax + 1> aEdges{(edges & 1u) != 0, (edges & 2u) != 0, (edges & 4u) != 0},
      bEdges{};
  const FeedbackVertex** in = a.data();
  const FeedbackVertex** outList = b.data();
  bool* inEdges = aEdges.data();
  bool* outEdges = bEdges.data();
  int n = 3;
  while (mask != 0 && n >= 3) {
    const int p = std::countr_zero(mask);
    mask &= mask - 1;
    const bool userPlane = p >= 6;
    const FeedbackVertex* prev = in[0];
    bool prevEdge = inEdges[0];
    float dpPrev = distanceTo(prev->clip, p, r);
    int count = 0;
    in[n] = in[0];
    inEdges[n] = inEdges[0];
    for (int i = 1; i <= n; ++i) {
      const FeedbackVertex* v = in[i];
      const float dp = distanceTo(v->clip, p, r);
      if (!(dpPrev < 0.0f)) {
        if (count >= kMax) return;
        outEdges[count] = prevEdge;
        outList[count++] = prev;
      }
      if (!std::isfinite(dp)) return;
      if (differentSigns(dp, dpPrev)) {
        if (count >= kMax || madeCount >= made.size()) return;
        FeedbackVertex& m = made[madeCount++];
        if (dp < 0.0f) {
          // Going out, interpolated from the vertex outside toward the one inside. The edge
          // from it runs along the plane: drawn for a user plane, not for the view volume's.
          m = interpolate(dp / (dp - dpPrev), *v, *prev, v2, r);
          m.edgeFlag = userPlane;
          outEdges[count] = userPlane || prevEdge;
        } else {
          // Coming back in: the rest of the edge that was cut, as its first vertex had it.
          m = interpolate(dpPrev / (dpPrev - dp), *prev, *v, v2, r);
          m.edgeFlag = prev->edgeFlag;
          outEdges[count] = prevEdge;
        }
        outList[count++] = &m;
      }
      prev = v;
      prevEdge = inEdges[i];
      dpPrev = dp;
    }
    std::swap(in, outList);
    std::swap(inEdges, outEdges);
    n = count;
  }
  if (n < 3) return;
  FeedbackVertex first;
  if (r.flat && in[0] != &v2) {
    // The polygon's first vertex, which each piece ends with, takes the provoking vertex's
    // colours (draw_pipe_clip.c's dup_vert and copy_flat).
    first = *in[0];
    first.front = v2.front;
    first.back = v2.back;
    in[0] = &first;
  }
  // emit_poly, the last vertex provoking: piece i is (in[i−1], in[i], in[0]); its edge 2
  // (in[0], in[1]) is the polygon's first edge on the first piece only, edge 0 (in[i−1], in[i])
  // the polygon's edge i − 1, edge 1 (in[i], in[0]) the closing edge on the last piece only.
  for (int i = 2; i < n; ++i) {
    unsigned pieceEdges = 0;
    if (i == 2 && inEdges[0]) pieceEdges |= 0b100;
    if (inEdges[i - 1]) pieceEdges |= 0b001;
    if (i == n - 1 && inEdges[i]) pieceEdges |= 0b010;
    // The first piece restarts the stipple, whatever the triangle did (emit_poly's flags).
    cullAndEmit(*in[i - 1], *in[i], *in[0], r, out, pieceEdges, i == 2);
  }
}

GLuint hitDepth(float z) {
  // feedback.c's write_hit_record: (GLuint)((GLfloat)zscale * z), zscale = 0xffffffff, whose
  // float is 2^32. x86-64 converts float to unsigned through a 64-bit integer and keeps the low
  // 32 bits (so 1.0 gives 0); written out here so the result does not depend on the machine.
  const float scaled = 4294967295.0f * z;
  if (!(scaled > -9.2e18f && scaled < 9.2e18f)) return 0;
  return static_cast<GLuint>(static_cast<std::int64_t>(scaled));
}

namespace {

// Selection's stage (st_cb_feedback.c's select_*): every vertex of a piece widens the hit's z.
struct SelectOutput final : FeedbackOutput {
  explicit SelectOutput(SelectAttrib& s) : select(s) {}
  void hit(const FeedbackVertex& v) {
    const float z = v.window.z;
    select.hitFlag = true;
    if (z < select.hitMinZ) select.hitMinZ = z;
    if (z > select.hitMaxZ) select.hitMaxZ = z;
  }
  void point(const FeedbackVertex& v) override { hit(v); }
  void line(const FeedbackVertex& v0, const FeedbackVertex& v1) override {
    hit(v0);
    hit(v1);
  }
  void triangle(const FeedbackVertex& v0, const FeedbackVertex& v1, const FeedbackVertex& v2,
                bool) override {
    hit(v0);
    hit(v1);
    hit(v2);
  }
  SelectAttrib& select;
};

// Feedback's stage (st_cb_feedback.c's feedback_*, feedback.c's _mesa_feedback_vertex).
struct FeedbackTokens final : FeedbackOutput {
  explicit FeedbackTokens(SelectAttrib& s) : select(s) {}
  void token(float value) {
    if (select.feedbackCount < static_cast<std::size_t>(select.feedbackSize)) {
      select.feedbackBuffer[select.feedbackCount] = value;
    }
    ++select.feedbackCount;
  }
  void values(float x, float y, float z, float w, const glm::vec4& color,
              const glm::vec4& texcoord) {
    const GLenum type = select.feedbackType;
    token(x);
    token(y);
    if (type != GL_2D) token(z);
    if (type == GL_4D_COLOR_TEXTURE) token(w);
    if (type == GL_3D_COLOR || type == GL_3D_COLOR_TEXTURE || type == GL_4D_COLOR_TEXTURE) {
      for (int i = 0; i < 4; ++i) token(color[i]);
    }
    if (type == GL_3D_COLOR_TEXTURE || type == GL_4D_COLOR_TEXTURE) {
      for (int i = 0; i < 4; ++i) token(texcoord[i]);
    }
  }
  void vertex(const FeedbackVertex& v, bool back) {
    // y back to GL's rows, counted from the bottom; w = 1/(1/w), as st_cb_feedback.c has it.
    values(v.window.x, height - v.window.y, v.window.z, 1.0f / v.window.w, back ? v.back : v.front,
           v.texcoord);
  }
  void point(const FeedbackVertex& v) override {
    token(static_cast<float>(GL_POINT_TOKEN));
    vertex(v, false);
  }
  void line(const FeedbackVertex& v0, const FeedbackVertex& v1) override {
    // Mesa 22.3's stage writes GL_LINE_RESET_TOKEN only for the first line after a stipple
    // reset, which only its unfilled stage makes (a polygon's first piece under GL_LINE, even
    // when it draws no edge): the segments of lines, strips and loops are GL_LINE_TOKENs, which
    // the Red Book's feedback.c prints.
    token(static_cast<float>(select.lineReset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
    select.lineReset = false;
    vertex(v0, false);
    vertex(v1, false);
  }
  void resetStipple() override { select.lineReset = true; }
  void triangle(const FeedbackVertex& v0, const FeedbackVertex& v1, const FeedbackVertex& v2,
                bool back) override {
    token(static_cast<float>(GL_POLYGON_TOKEN));
    token(3.0f);
    vertex(v0, back);
    vertex(v1, back);
    vertex(v2, back);
  }
  SelectAttrib& select;
  float height = 0.0f;
};

}  // namespace

FeedbackRaster Context::feedbackRaster() {
  FeedbackRaster r;
  const raster::PixelRect& box = viewport_.box;
  // Mesa's _mesa_get_viewport_xform, with st_atom_viewport.c's flip for a window drawn upside
  // down: y scaled by −h/2 and moved to height − (h/2 + y).
  const float halfWidth = 0.5f * static_cast<float>(box.width);
  const float halfHeight = 0.5f * static_cast<float>(box.height);
  const float height = framebuffer_ ? static_cast<float>(framebuffer_->height)
                                    : static_cast<float>(box.y + box.height);
  r.viewport.scale[0] = halfWidth;
  r.viewport.translate[0] = halfWidth + static_cast<float>(box.x);
  r.viewport.scale[1] = -halfHeight;
  r.viewport.translate[1] = height - (halfHeight + static_cast<float>(box.y));
  r.viewport.scale[2] = static_cast<float>(0.5 * (viewport_.depthFar - viewport_.depthNear));
  r.viewport.translate[2] = static_cast<float>(0.5 * (viewport_.depthNear + viewport_.depthFar));
  r.viewport.height = height;
  r.flat = lighting_.shadeModel == GL_FLAT;
  r.cull = raster_.cullFace;
  r.cullFace = raster_.cullFaceMode;
  r.frontCcw = raster_.frontFace == GL_CCW;
  r.twoSide = lighting_.enabled && lighting_.state.get().model.twoSide;
  r.fillFront = polygon_.frontMode;
  r.fillBack = polygon_.backMode;
  raster::PipelineState planes;
  toClipSpace(clipPlanes_, projection(), planes);
  r.userMask = planes.clipPlaneMask;
  for (std::size_t i = 0; i < r.userPlanes.size(); ++i) r.userPlanes[i] = planes.clipPlanes[i];
  return r;
}

glm::vec4 Context::feedbackTexcoord() {
  // Mesa's fixed-function vertex program applies the texture matrix only where the unit has a
  // complete texture enabled (ctx->Texture._TexMatEnabled); feedback reports (s, t, r, q).
  if (texturing_.enabled2D && sampledTexture()) return textureMatrix() * current_.texcoord;
  return current_.texcoord;
}

void Context::selectPrimitives() {
  const FeedbackRaster r = feedbackRaster();
  std::vector<FeedbackVertex> vertices(batch_.size());
  const bool feedback = select_.mode == GL_FEEDBACK;
  for (std::size_t i = 0; i < batch_.size(); ++i) {
    FeedbackVertex& v = vertices[i];
    v.clip = batch_[i].clip;
    v.front = batch_[i].front;
    v.back = batch_[i].back;
    if (feedback && i < select_.texcoords.size()) v.texcoord = select_.texcoords[i];
    v.edgeFlag = i >= edgeFlags_.batch.size() || edgeFlags_.batch[i];
    projectFeedbackVertex(v, r.viewport, r.userPlanes.data(), r.userMask);
  }
  select_.texcoords.clear();
  SelectOutput selectOut(select_);
  FeedbackTokens feedbackOut(select_);
  feedbackOut.height = r.viewport.height;
  FeedbackOutput& out = feedback ? static_cast<FeedbackOutput&>(feedbackOut) : selectOut;
  const std::vector<Primitive> primitives = assembleForFeedback(beginMode_, vertices.size());
  for (std::size_t k = 0; k < primitives.size(); ++k) {
    const Primitive& p = primitives[k];
    const FeedbackVertex& v0 = vertices[p.index[0]];
    if (p.count == 1) {
      clipPoint(v0, out);
    } else if (p.count == 2) {
      clipLine(v0, vertices[p.index[1]], r, out);
    } else {
      // draw_decompose_tmp.h's DRAW_PIPE_RESET_STIPPLE: every separate triangle, strip and fan
      // triangle; a quad's or a quad strip's first triangle of each pair; a polygon's first.
      const bool pairs = beginMode_ == GL_QUADS || beginMode_ == GL_QUAD_STRIP;
      const bool resets = beginMode_ == GL_POLYGON ? k == 0 : !pairs || k % 2 == 0;
      clipTriangle(v0, vertices[p.index[1]], vertices[p.index[2]], r, out, p.edges, resets);
    }
  }
}

void Context::writeHitRecord() {
  auto write = [&](GLuint value) {
    if (select_.selectCount < static_cast<std::size_t>(select_.selectSize)) {
      select_.selectBuffer[select_.selectCount] = value;
    }
    ++select_.selectCount;
  };
  write(static_cast<GLuint>(select_.nameDepth));
  write(hitDepth(select_.hitMinZ));
  write(hitDepth(select_.hitMaxZ));
  for (int i = 0; i < select_.nameDepth; ++i) write(select_.names[static_cast<std::size_t>(i)]);
  ++select_.hits;
  select_.hitFlag = false;
  select_.hitMinZ = 1.0f;
  select_.hitMaxZ = 0.0f;
}

GLint Context::renderMode(GLenum mode) {
  if (refuses(mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK)) return 0;
  // GL 2.1 §5.2: GL_SELECT before a select buffer (Mesa: one of size 0), likewise feedback, is
  // GL_INVALID_OPERATION — and, the spec's rule for errors, changes nothing (Mesa 22.3 enters
  // the mode all the same: docs/gl.md).
  if (reject((mode == GL_SELECT && select_.selectSize == 0) ||
                 (mode == GL_FEEDBACK && select_.feedbackSize == 0),
             GL_INVALID_OPERATION)) {
    return 0;
  }
  GLint result = 0;
  if (select_.mode == GL_SELECT) {
    if (select_.hitFlag) writeHitRecord();
    result = select_.selectCount > static_cast<std::size_t>(select_.selectSize) ? -1 : select_.hits;
    select_.selectCount = 0;
    select_.hits = 0;
    select_.nameDepth = 0;
  } else if (select_.mode == GL_FEEDBACK) {
    result = select_.feedbackCount > static_cast<std::size_t>(select_.feedbackSize)
                 ? -1
                 : static_cast<GLint>(select_.feedbackCount);
    select_.feedbackCount = 0;
  }
  select_.mode = mode;
  return result;
}

void Context::selectBuffer(GLsizei size, GLuint* buffer) {
  if (refuses(size < 0, GL_INVALID_VALUE)) return;
  if (reject(select_.mode == GL_SELECT, GL_INVALID_OPERATION)) return;
  select_.selectBuffer = buffer;
  select_.selectSize = buffer ? size : 0;
  select_.selectCount = 0;
  select_.hitFlag = false;
  select_.hitMinZ = 1.0f;
  select_.hitMaxZ = 0.0f;
}

void Context::feedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  // Mesa's order: the mode, the size, the pointer, the type.
  if (refuses(select_.mode == GL_FEEDBACK, GL_INVALID_OPERATION)) return;
  if (reject(size < 0 || (buffer == nullptr && size > 0), GL_INVALID_VALUE)) return;
  if (reject(!isFeedbackType(type), GL_INVALID_ENUM)) return;
  select_.feedbackType = type;
  select_.feedbackSize = size;
  select_.feedbackBuffer = buffer;
  select_.feedbackCount = 0;
}

void Context::initNames() {
  if (refuses()) return;
  // Ignored outside GL_SELECT (GL 2.1 §5.2), where the stack is empty anyway.
  if (select_.mode != GL_SELECT) return;
  if (select_.hitFlag) writeHitRecord();
  select_.nameDepth = 0;
  select_.hitMinZ = 1.0f;
  select_.hitMaxZ = 0.0f;
}

void Context::loadName(GLuint name) {
  if (refuses() || select_.mode != GL_SELECT) return;
  if (reject(select_.nameDepth == 0, GL_INVALID_OPERATION)) return;
  if (select_.hitFlag) writeHitRecord();
  select_.names[static_cast<std::size_t>(select_.nameDepth - 1)] = name;
}

void Context::pushName(GLuint name) {
  if (refuses() || select_.mode != GL_SELECT) return;
  // Mesa writes the pending hit before it checks the depth.
  if (select_.hitFlag) writeHitRecord();
  if (reject(select_.nameDepth >= kMaxNameStackDepth, GL_STACK_OVERFLOW)) return;
  select_.names[static_cast<std::size_t>(select_.nameDepth++)] = name;
}

void Context::popName() {
  if (refuses() || select_.mode != GL_SELECT) return;
  if (select_.hitFlag) writeHitRecord();
  if (reject(select_.nameDepth == 0, GL_STACK_UNDERFLOW)) return;
  --select_.nameDepth;
}

void Context::selectRasterPosition(float windowZ) {
  if (select_.mode != GL_SELECT) return;
  FeedbackVertex v;
  v.window.z = windowZ;
  SelectOutput(select_).point(v);
}

void Context::feedbackRasterPosition(GLenum token, const glm::vec4& window, const glm::vec4& color,
                                     const glm::vec4& texcoord) {
  if (select_.mode != GL_FEEDBACK) return;
  FeedbackTokens out(select_);
  out.token(static_cast<float>(token));
  out.values(window.x, window.y, window.z, window.w, color, texcoord);
}

void Context::passThrough(GLfloat token) {
  if (refuses() || select_.mode != GL_FEEDBACK) return;
  FeedbackTokens out(select_);
  out.token(static_cast<float>(GL_PASS_THROUGH_TOKEN));
  out.token(token);
}

}  // namespace lightlab::gl
