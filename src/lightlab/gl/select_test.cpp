// Selection and feedback (select.h, context_select.cpp) by hand: the hit depth's conversion, the
// clipper on cases with closed-form answers, and the raster position's hooks (no command calls
// them yet), unfilled polygons' tokens and edge flags. tests/gl's select_feedback,
// select_unfilled and select_errors hold the rest against Mesa.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>
#include <glm/vec2.hpp>

#include "lightlab/gl/context.h"
#include "lightlab/gl/select.h"

namespace lightlab::gl {
namespace {

TEST(GlSelect, HitDepthsAreMesasFloatProductWithTheFarPlaneAtZero) {
  EXPECT_EQ(hitDepth(0.0f), 0u);
  EXPECT_EQ(hitDepth(0.5f), 0x80000000u);
  EXPECT_EQ(hitDepth(0.25f), 0x40000000u);
  // (float)0xffffffff is 2^32: z = 1 is 2^32, whose low 32 bits are 0 (Mesa 22.3 on x86-64).
  EXPECT_EQ(hitDepth(1.0f), 0u);
  // The largest float below 1: 2^32 − 256.
  EXPECT_EQ(hitDepth(0.99999994f), 0xffffff00u);
}

struct Collect final : FeedbackOutput {
  void point(const FeedbackVertex& v) override { points.push_back(v); }
  void line(const FeedbackVertex& v0, const FeedbackVertex& v1) override {
    lines.push_back({v0, v1});
  }
  void triangle(const FeedbackVertex& v0, const FeedbackVertex& v1, const FeedbackVertex& v2,
                bool back) override {
    triangles.push_back({v0, v1, v2});
    backs.push_back(back);
  }
  std::vector<FeedbackVertex> points;
  std::vector<std::vector<FeedbackVertex>> lines, triangles;
  std::vector<bool> backs;
};

// A 100 × 100 window whose viewport is all of it, depth range [0, 1].
FeedbackRaster window100() {
  FeedbackRaster r;
  r.viewport.scale[0] = 50.0f;
  r.viewport.translate[0] = 50.0f;
  r.viewport.scale[1] = -50.0f;
  r.viewport.translate[1] = 50.0f;
  r.viewport.height = 100.0f;
  return r;
}

FeedbackVertex at(float x, float y, float z, const FeedbackRaster& r, glm::vec4 color) {
  FeedbackVertex v;
  v.clip = {x, y, z, 1.0f};
  v.front = color;
  projectFeedbackVertex(v, r.viewport);
  return v;
}

TEST(GlSelect, ATriangleCutByOnePlaneIsAFanEndingAtItsFirstVertex) {
  const FeedbackRaster r = window100();
  // NDC (−0.5, −0.5), (2, −0.5), (−0.5, 0.5): the second vertex is right of x = 1.
  const FeedbackVertex a = at(-0.5f, -0.5f, 0.0f, r, {1, 0, 0, 1});
  const FeedbackVertex b = at(2.0f, -0.5f, 0.0f, r, {0, 1, 0, 1});
  const FeedbackVertex c = at(-0.5f, 0.5f, 0.0f, r, {0, 0, 1, 1});
  EXPECT_EQ(b.clipMask, 1u);  // right
  Collect out;
  clipTriangle(a, b, c, r, out);
  ASSERT_EQ(out.triangles.size(), 2u);
  // The polygon a, ab, bc, c: pieces (ab, bc, a) and (bc, c, a).
  const auto& t0 = out.triangles[0];
  EXPECT_FLOAT_EQ(t0[0].window.x, 100.0f);  // ab at x = 1: t = 0.6 from a
  EXPECT_FLOAT_EQ(t0[0].front.g, 0.6f);
  EXPECT_FLOAT_EQ(t0[2].window.x, 25.0f);                // a
  EXPECT_FLOAT_EQ(out.triangles[1][1].window.x, 25.0f);  // c
  EXPECT_FLOAT_EQ(out.triangles[1][1].front.b, 1.0f);
}

TEST(GlSelect, FlatShadingGivesClippedVerticesTheProvokingColours) {
  FeedbackRaster r = window100();
  r.flat = true;
  const FeedbackVertex a = at(-0.5f, -0.5f, 0.0f, r, {1, 0, 0, 1});
  const FeedbackVertex b = at(2.0f, -0.5f, 0.0f, r, {0, 1, 0, 1});
  const FeedbackVertex c = at(-0.5f, 0.5f, 0.0f, r, {0, 0, 1, 1});
  Collect out;
  clipTriangle(a, b, c, r, out);
  ASSERT_EQ(out.triangles.size(), 2u);
  for (const auto& t : out.triangles) {
    EXPECT_EQ(t[2].front, c.front);  // the polygon's first vertex, a, takes c's colours
  }
  EXPECT_EQ(out.triangles[0][0].front, c.front);
  EXPECT_EQ(out.triangles[0][1].front, c.front);
  // A line clipped at either end: the provoking (last) vertex's colours.
  const FeedbackVertex p = at(-2.0f, 0.0f, 0.0f, r, {1, 0, 0, 1});
  const FeedbackVertex q = at(0.0f, 0.0f, 0.0f, r, {0, 1, 0, 1});
  clipLine(p, q, r, out);
  ASSERT_EQ(out.lines.size(), 1u);
  EXPECT_FLOAT_EQ(out.lines[0][0].window.x, 0.0f);
  EXPECT_EQ(out.lines[0][0].front, q.front);
}

TEST(GlSelect, CullingDropsZeroAreaTrianglesOnlyWhenOn) {
  FeedbackRaster r = window100();
  const FeedbackVertex a = at(0.0f, 0.0f, 0.0f, r, glm::vec4(1));
  const FeedbackVertex b = at(0.2f, 0.2f, 0.0f, r, glm::vec4(1));
  const FeedbackVertex c = at(0.4f, 0.4f, 0.0f, r, glm::vec4(1));
  Collect out;
  clipTriangle(a, b, c, r, out);
  EXPECT_EQ(out.triangles.size(), 1u);  // no culling: a hit all the same
  r.cull = true;
  r.cullFace = GL_FRONT;  // would keep a back face, but this one has no face
  clipTriangle(a, b, c, r, out);
  EXPECT_EQ(out.triangles.size(), 1u);
  // Counter-clockwise (front) under GL_FRONT: culled; under GL_BACK kept, with twoSide front.
  const FeedbackVertex d = at(0.4f, 0.0f, 0.0f, r, glm::vec4(1));
  clipTriangle(a, d, c, r, out);
  EXPECT_EQ(out.triangles.size(), 1u);
  r.cullFace = GL_BACK;
  r.twoSide = true;
  clipTriangle(a, d, c, r, out);
  ASSERT_EQ(out.triangles.size(), 2u);
  EXPECT_FALSE(out.backs[1]);
  r.cull = false;
  clipTriangle(a, c, d, r, out);  // clockwise: back-facing, back colours
  ASSERT_EQ(out.triangles.size(), 3u);
  EXPECT_TRUE(out.backs[2]);
}

TEST(GlSelect, QuadsSplitAsMesasDrawModuleSplitsThem) {
  const std::vector<Primitive> p = assembleForFeedback(GL_QUADS, 8);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].index[0], 0u);
  EXPECT_EQ(p[0].index[1], 1u);
  EXPECT_EQ(p[0].index[2], 3u);
  EXPECT_EQ(p[1].index[0], 1u);
  EXPECT_EQ(p[1].index[1], 2u);
  EXPECT_EQ(p[1].index[2], 3u);
  EXPECT_EQ(p[3].index[2], 7u);
}

TEST(GlSelect, TheRasterPositionHooksWriteAHitAndAToken) {
  Context c;
  c.bindSurface(16, 16);
  GLuint hits[8] = {};
  c.selectBuffer(8, hits);
  c.selectRasterPosition(0.5f);  // GL_RENDER: nothing
  EXPECT_EQ(c.renderMode(GL_SELECT), 0);
  c.pushName(9);
  c.selectRasterPosition(0.25f);
  EXPECT_EQ(c.renderMode(GL_RENDER), 1);
  EXPECT_EQ(hits[0], 1u);
  EXPECT_EQ(hits[1], 0x40000000u);
  EXPECT_EQ(hits[2], 0x40000000u);
  EXPECT_EQ(hits[3], 9u);

  GLfloat values[16] = {};
  c.feedbackBuffer(16, GL_3D_COLOR, values);
  EXPECT_EQ(c.renderMode(GL_FEEDBACK), 0);
  c.feedbackRasterPosition(GL_BITMAP_TOKEN, {3.0f, 4.0f, 0.5f, 1.0f}, {0.1f, 0.2f, 0.3f, 0.4f},
                           {0, 0, 0, 1});
  EXPECT_EQ(c.renderMode(GL_RENDER), 8);
  const GLfloat want[8] = {GL_BITMAP_TOKEN, 3.0f, 4.0f, 0.5f, 0.1f, 0.2f, 0.3f, 0.4f};
  for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(values[i], want[i]) << i;
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Feedback of a glBegin/glEnd of 2D vertices with a per-vertex edge flag (the current one when
// flags is empty) on a 64 × 64 surface, GL_2D values.
std::vector<GLfloat> feedback2D(Context& c, GLenum mode, const std::vector<glm::vec2>& vertices,
                                const std::vector<bool>& flags = {}) {
  std::vector<GLfloat> values(256, -1.0f);
  c.feedbackBuffer(256, GL_2D, values.data());
  c.renderMode(GL_FEEDBACK);
  c.begin(mode);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!flags.empty()) c.small.edgeFlag = flags[i] ? GL_TRUE : GL_FALSE;
    c.vertex({vertices[i], 0.0f, 1.0f});
  }
  c.end();
  values.resize(static_cast<std::size_t>(std::max(c.renderMode(GL_RENDER), 0)));
  return values;
}

constexpr GLfloat kReset = GL_LINE_RESET_TOKEN, kLine = GL_LINE_TOKEN, kPoint = GL_POINT_TOKEN;

// The same values, within float rounding (a clipped vertex's window position).
testing::AssertionResult sameValues(const std::vector<GLfloat>& got,
                                    const std::vector<GLfloat>& want) {
  bool same = got.size() == want.size();
  for (std::size_t i = 0; same && i < got.size(); ++i) same = std::abs(got[i] - want[i]) < 1e-4f;
  if (same) return testing::AssertionSuccess();
  std::ostringstream text;
  text << "got";
  for (GLfloat x : got) text << ' ' << x;
  text << "\nwant";
  for (GLfloat x : want) text << ' ' << x;
  return testing::AssertionFailure() << text.str();
}

TEST(GlSelect, UnfilledPolygonsWriteTheirEdgesAsLinesAndPointsAsMesaDoes) {
  // Measured from Mesa 22.3 (OSMesa 64 × 64): a counter-clockwise triangle under GL_LINE is its
  // edges (v2, v0), (v0, v1), (v1, v2), the first a GL_LINE_RESET_TOKEN; under GL_POINT its
  // vertices; a back face under its own mode.
  Context c;
  c.bindSurface(64, 64);
  const std::vector<glm::vec2> ccw = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.0f, 0.5f}};
  c.polygonMode(GL_FRONT, GL_LINE);
  c.polygonMode(GL_BACK, GL_POINT);
  EXPECT_EQ(
      feedback2D(c, GL_TRIANGLES, ccw),
      (std::vector<GLfloat>{kReset, 32, 48, 16, 16, kLine, 16, 16, 48, 16, kLine, 48, 16, 32, 48}));
  const std::vector<glm::vec2> cw = {ccw[0], ccw[2], ccw[1]};
  EXPECT_TRUE(sameValues(feedback2D(c, GL_TRIANGLES, cw),
                         {kPoint, 16, 16, kPoint, 32, 48, kPoint, 48, 16}));
  // The view volume's cut (x = 1) draws no edge, a user plane's (x = 0.25) does (Mesa's
  // clipper, measured).
  EXPECT_TRUE(
      sameValues(feedback2D(c, GL_TRIANGLES, {{-0.5f, -0.5f}, {1.5f, -0.5f}, {0.0f, 0.5f}}),
                 {kReset, 16, 16, 64, 16, kLine, 64, 80.0f / 3.0f, 32, 48, kLine, 32, 48, 16, 16}));
  c.clipPlane(GL_CLIP_PLANE0, {-1.0f, 0.0f, 0.0f, 0.25f});
  c.enable(GL_CLIP_PLANE0, true);
  EXPECT_TRUE(sameValues(feedback2D(c, GL_TRIANGLES, ccw),
                         {kReset, 16, 16, 40, 16, kLine, 40, 16, 40, 32,
                          kLine,  40, 32, 32, 48, kLine, 32, 48, 16, 16}));
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(GlSelect, UnfilledPolygonsHonourEachVertexsEdgeFlag) {
  // GL 2.1 §3.5.4 and §2.6.2: an edge is drawn when the flag of the vertex it starts at is
  // set, in GL_POINT a vertex when its own is. (Mesa 22.3 loses every edge and vertex in
  // feedback and selection once glEdgeFlag is called inside glBegin/glEnd: docs/gl.md.)
  Context c;
  c.bindSurface(64, 64);
  const std::vector<glm::vec2> ccw = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.0f, 0.5f}};
  c.polygonMode(GL_FRONT_AND_BACK, GL_LINE);
  EXPECT_TRUE(sameValues(feedback2D(c, GL_TRIANGLES, ccw, {true, false, true}),
                         {kReset, 32, 48, 16, 16, kLine, 16, 16, 48, 16}));
  // A quad's diagonal is never drawn; its edges from v1 and v3 are flagged off here.
  const std::vector<glm::vec2> quad = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}};
  EXPECT_TRUE(sameValues(feedback2D(c, GL_QUADS, quad, {true, false, true, false}),
                         {kReset, 16, 16, 48, 16, kLine, 48, 48, 16, 48}));
  c.polygonMode(GL_FRONT_AND_BACK, GL_POINT);
  EXPECT_TRUE(sameValues(feedback2D(c, GL_TRIANGLES, ccw, {false, true, true}),
                         {kPoint, 48, 16, kPoint, 32, 48}));
  // All flags off: nothing, and no hit in selection either.
  EXPECT_TRUE(feedback2D(c, GL_TRIANGLES, ccw, {false, false, false}).empty());
  GLuint hits[8] = {};
  c.selectBuffer(8, hits);
  c.renderMode(GL_SELECT);
  c.pushName(7);
  c.small.edgeFlag = GL_FALSE;
  c.begin(GL_TRIANGLES);
  for (const glm::vec2& v : ccw) c.vertex({v, 0.0f, 1.0f});
  c.end();
  c.small.edgeFlag = GL_TRUE;
  c.begin(GL_TRIANGLES);
  for (const glm::vec2& v : ccw) c.vertex({v, 0.5f, 1.0f});
  c.end();
  EXPECT_EQ(c.renderMode(GL_RENDER), 1);
  EXPECT_EQ(hits[3], 7u);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
}  // namespace lightlab::gl
