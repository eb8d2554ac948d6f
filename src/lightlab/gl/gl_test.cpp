// gl_test: the GL front-end's state machine against OpenGL 2.1's tables and rules — initial
// state (tables 6.5–6.35), errors, matrix arithmetic against glm, primitive assembly, display
// lists, vertex arrays, lighting through the lighting core — and the C/OSMesa entry points end
// to end on small buffers.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/fixed/names.h"
#include "lightlab/geometry/shapes.h"
#include "lightlab/gl/assembly.h"
#include "lightlab/gl/context.h"
#include "lightlab/gl/glext_lightlab.h"
#include "lightlab/gl/glut_teapot.h"
#include "lightlab/image/diff.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/render/render.h"

extern "C" void glutSolidSphere(double radius, GLint slices, GLint stacks);
extern "C" void glutSolidCube(double size);

namespace lightlab::gl {
namespace {

// fixed/names.h writes GLenums as numbers (it includes no GL header): they are GL/gl.h's.
template <class E, std::size_t N>
constexpr bool sameGl(const std::array<EnumName<E>, N>& table, std::array<GLenum, N> expected) {
  for (std::size_t i = 0; i < N; ++i) {
    if (table[i].gl != expected[i]) return false;
  }
  return true;
}
static_assert(sameGl(kShadingNames, {GL_FLAT, GL_SMOOTH, GL_SMOOTH, GL_PHONG_LIGHTLAB}));
static_assert(sameGl(kCullNames, {0, GL_BACK, GL_FRONT, GL_FRONT_AND_BACK}));
static_assert(sameGl(kFrontFaceNames, {GL_CCW, GL_CW}));
static_assert(sameGl(kDepthFuncNames, {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER,
                                       GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS}));
static_assert(sameGl(kTextureFilterNames, {GL_NEAREST, GL_LINEAR}));
static_assert(sameGl(kTextureWrapNames, {GL_REPEAT, GL_CLAMP_TO_EDGE}));
static_assert(sameGl(kTexEnvNames, {GL_MODULATE, GL_REPLACE, GL_DECAL}));
static_assert(sameGl(kFaceNames, {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK}));
static_assert(sameGl(kColorMaterialModeNames,
                     {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE}));

}  // namespace
}  // namespace lightlab::gl

namespace lightlab::gl {
namespace {

/// Records what the context hands to its sink.
struct RecordingSink final : PrimitiveSink {
  struct Triangle {
    raster::PipelineVertex v[3];
    int provoking;
  };
  void setState(const raster::PipelineState& s) override { states.push_back(s); }
  void triangle(const raster::PipelineVertex& a, const raster::PipelineVertex& b,
                const raster::PipelineVertex& c, int provoking) override {
    triangles.push_back({{a, b, c}, provoking});
  }
  void line(const raster::PipelineVertex& a, const raster::PipelineVertex&) override {
    lines.push_back(a);
  }
  void point(const raster::PipelineVertex& v) override { points.push_back(v); }
  std::vector<raster::PipelineState> states;
  std::vector<Triangle> triangles;
  std::vector<raster::PipelineVertex> lines, points;
};

constexpr auto kNoError = static_cast<GLenum>(GL_NO_ERROR);

std::vector<double> values(Context& c, GLenum pname) {
  QueryValue q;
  EXPECT_TRUE(c.query(pname, q)) << std::hex << pname;
  return std::vector<double>(q.v, q.v + q.count);
}

double value(Context& c, GLenum pname) {
  const auto v = values(c, pname);
  return v.empty() ? -1.0 : v[0];
}

void expectMat(const glm::mat4& a, const glm::mat4& b, float tolerance) {
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(a[i][j], b[i][j], tolerance) << i << "," << j;
  }
}

TEST(GlState, InitialStateIsGl21Tables) {
  Context c;
  EXPECT_EQ(values(c, GL_CURRENT_COLOR), (std::vector<double>{1, 1, 1, 1}));
  EXPECT_EQ(values(c, GL_CURRENT_NORMAL), (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(values(c, GL_CURRENT_TEXTURE_COORDS), (std::vector<double>{0, 0, 0, 1}));
  EXPECT_EQ(value(c, GL_MATRIX_MODE), GL_MODELVIEW);
  EXPECT_EQ(value(c, GL_MODELVIEW_STACK_DEPTH), 1);
  EXPECT_EQ(value(c, GL_PROJECTION_STACK_DEPTH), 1);
  EXPECT_EQ(value(c, GL_TEXTURE_STACK_DEPTH), 1);
  for (GLenum m : {GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX}) {
    const auto v = values(c, m);
    ASSERT_EQ(v.size(), 16u);
    for (int k = 0; k < 16; ++k) EXPECT_EQ(v[static_cast<std::size_t>(k)], k % 5 == 0 ? 1 : 0);
  }
  EXPECT_EQ(values(c, GL_DEPTH_RANGE), (std::vector<double>{0, 1}));
  EXPECT_EQ(value(c, GL_SHADE_MODEL), GL_SMOOTH);
  EXPECT_EQ(value(c, GL_FRONT_FACE), GL_CCW);
  EXPECT_EQ(value(c, GL_CULL_FACE_MODE), GL_BACK);
  EXPECT_EQ(value(c, GL_DEPTH_FUNC), GL_LESS);
  EXPECT_EQ(value(c, GL_DEPTH_WRITEMASK), 1);
  EXPECT_EQ(values(c, GL_COLOR_WRITEMASK), (std::vector<double>{1, 1, 1, 1}));
  EXPECT_EQ(values(c, GL_COLOR_CLEAR_VALUE), (std::vector<double>{0, 0, 0, 0}));
  EXPECT_EQ(value(c, GL_DEPTH_CLEAR_VALUE), 1);
  EXPECT_EQ(value(c, GL_COLOR_MATERIAL_FACE), GL_FRONT_AND_BACK);
  EXPECT_EQ(value(c, GL_COLOR_MATERIAL_PARAMETER), GL_AMBIENT_AND_DIFFUSE);
  const auto ambient = values(c, GL_LIGHT_MODEL_AMBIENT);
  ASSERT_EQ(ambient.size(), 4u);
  EXPECT_FLOAT_EQ(static_cast<float>(ambient[0]), 0.2f);
  EXPECT_EQ(ambient[3], 1);
  EXPECT_EQ(value(c, GL_LIGHT_MODEL_LOCAL_VIEWER), 0);
  EXPECT_EQ(value(c, GL_LIGHT_MODEL_TWO_SIDE), 0);
  EXPECT_EQ(value(c, GL_LIGHT_MODEL_COLOR_CONTROL), GL_SINGLE_COLOR);
  EXPECT_EQ(value(c, GL_LIGHT_MODEL_VARIANT_LIGHTLAB), GL_OPENGL_LIGHTLAB);
  EXPECT_EQ(value(c, GL_MAX_LIGHTS), 8);
  EXPECT_EQ(value(c, GL_TEXTURE_BINDING_2D), 0);
  EXPECT_EQ(value(c, GL_PACK_ALIGNMENT), 4);
  EXPECT_EQ(value(c, GL_UNPACK_ALIGNMENT), 4);
  EXPECT_EQ(value(c, GL_LIST_INDEX), 0);
  for (GLenum cap : {GL_LIGHTING, GL_LIGHT0, GL_LIGHT7, GL_COLOR_MATERIAL, GL_NORMALIZE,
                     GL_RESCALE_NORMAL, GL_DEPTH_TEST, GL_CULL_FACE, GL_TEXTURE_2D, GL_VERTEX_ARRAY,
                     GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY}) {
    EXPECT_FALSE(c.isEnabled(cap)) << std::hex << cap;
  }
  EXPECT_TRUE(c.isEnabled(GL_DITHER));
  EXPECT_EQ(c.getError(), kNoError);

  // Lights (table 6.12): light 0 white, the others black; all at (0,0,1,0), pointing down −z.
  GLfloat p[4];
  ASSERT_TRUE(c.getLight(GL_LIGHT0, GL_DIFFUSE, p));
  EXPECT_EQ(glm::vec4(p[0], p[1], p[2], p[3]), glm::vec4(1.0f));
  ASSERT_TRUE(c.getLight(GL_LIGHT3, GL_SPECULAR, p));
  EXPECT_EQ(glm::vec4(p[0], p[1], p[2], p[3]), glm::vec4(0, 0, 0, 1));
  ASSERT_TRUE(c.getLight(GL_LIGHT3, GL_POSITION, p));
  EXPECT_EQ(glm::vec4(p[0], p[1], p[2], p[3]), glm::vec4(0, 0, 1, 0));
  ASSERT_TRUE(c.getLight(GL_LIGHT3, GL_SPOT_DIRECTION, p));
  EXPECT_EQ(glm::vec3(p[0], p[1], p[2]), glm::vec3(0, 0, -1));
  ASSERT_TRUE(c.getLight(GL_LIGHT3, GL_SPOT_CUTOFF, p));
  EXPECT_EQ(p[0], 180.0f);
  ASSERT_TRUE(c.getLight(GL_LIGHT3, GL_CONSTANT_ATTENUATION, p));
  EXPECT_EQ(p[0], 1.0f);
  // Materials (table 6.11).
  ASSERT_TRUE(c.getMaterial(GL_FRONT, GL_AMBIENT, p));
  EXPECT_EQ(glm::vec4(p[0], p[1], p[2], p[3]), glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
  ASSERT_TRUE(c.getMaterial(GL_BACK, GL_DIFFUSE, p));
  EXPECT_EQ(glm::vec4(p[0], p[1], p[2], p[3]), glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
  ASSERT_TRUE(c.getMaterial(GL_FRONT, GL_SHININESS, p));
  EXPECT_EQ(p[0], 0.0f);
  EXPECT_EQ(c.getError(), kNoError);
}

TEST(GlState, ViewportStartsAsTheFirstSurface) {
  Context c;
  EXPECT_EQ(values(c, GL_VIEWPORT), (std::vector<double>{0, 0, 0, 0}));
  c.bindSurface(32, 16);
  EXPECT_EQ(values(c, GL_VIEWPORT), (std::vector<double>{0, 0, 32, 16}));
  c.viewport(1, 2, 3, 4);
  c.bindSurface(64, 64);  // a later binding keeps the viewport
  EXPECT_EQ(values(c, GL_VIEWPORT), (std::vector<double>{1, 2, 3, 4}));
}

TEST(GlErrors, FirstErrorIsKeptUntilRead) {
  Context c;
  c.enable(0x7fff, true);
  c.matrixMode(GL_PROJECTION + 100);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(c.getError(), kNoError);
}

TEST(GlErrors, BeginEndRules) {
  Context c;
  c.end();
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  c.begin(GL_TRIANGLES);
  c.begin(GL_TRIANGLES);
  c.enable(GL_LIGHTING, true);  // also not allowed; the first error stays
  c.end();
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_FALSE(c.isEnabled(GL_LIGHTING));
  c.begin(GL_TRIANGLES + 100);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_ENUM));
  // Inside Begin/End: glGetError itself is an error and returns 0.
  c.begin(GL_POINTS);
  c.loadIdentity();
  EXPECT_EQ(c.getError(), kNoError);
  c.end();
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

TEST(GlErrors, RangesAreInvalidValue) {
  Context c;
  const GLfloat big = 129.0f, cutoff = 100.0f, negative = -1.0f, exponent = 128.0f;
  c.material(GL_FRONT, GL_SHININESS, &big);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_VALUE));
  c.light(GL_LIGHT0, GL_SPOT_CUTOFF, &cutoff);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_VALUE));
  c.light(GL_LIGHT0, GL_LINEAR_ATTENUATION, &negative);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_VALUE));
  c.light(GL_LIGHT0, GL_SPOT_EXPONENT, &exponent);
  EXPECT_EQ(c.getError(), kNoError);
  c.light(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, &exponent);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_ENUM));
  c.viewport(0, 0, -1, 4);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_VALUE));
  c.frustum(-1, 1, -1, 1, 0, 10);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_VALUE));
  c.ortho(1, 1, -1, 1, 0, 10);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_VALUE));
  c.clear(0x1);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_VALUE));
  c.genLists(-1);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_VALUE));
  GLfloat shininess = 0;
  c.getMaterial(GL_FRONT, GL_SHININESS, &shininess);
  EXPECT_EQ(shininess, 0.0f);  // the failed call changed nothing
}

TEST(GlErrors, StacksOverflowAndUnderflow) {
  Context c;
  for (int i = 1; i < kMaxModelviewDepth; ++i) c.pushMatrix();
  EXPECT_EQ(c.getError(), kNoError);
  EXPECT_EQ(value(c, GL_MODELVIEW_STACK_DEPTH), kMaxModelviewDepth);
  c.pushMatrix();
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  c.matrixMode(GL_PROJECTION);
  c.popMatrix();
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  c.matrixMode(GL_TEXTURE);
  for (int i = 1; i < kMaxTextureDepth; ++i) c.pushMatrix();
  c.pushMatrix();
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
}

TEST(GlMatrices, AgreeWithGlm) {
  Context c;
  c.translate(1, 2, 3);
  c.rotate(30, 1, 2, 3);
  c.scale(2, 3, 4);
  glm::mat4 want = glm::translate(glm::mat4(1), {1, 2, 3});
  want = glm::rotate(want, glm::radians(30.0f), glm::vec3(1, 2, 3));
  want = glm::scale(want, {2, 3, 4});
  expectMat(c.modelview(), want, 1e-6f);
  // Axis rotations are exact where sin and cos are (Mesa's special cases).
  c.loadIdentity();
  c.rotate(90, 0, 0, 1);
  EXPECT_EQ(c.modelview()[0][1], 1.0f);
  EXPECT_EQ(c.modelview()[1][0], -1.0f);
  c.rotate(0, 0, 0, 0);  // a zero axis leaves the matrix alone
  EXPECT_EQ(c.modelview()[0][1], 1.0f);

  c.matrixMode(GL_PROJECTION);
  c.frustum(-1, 2, -3, 4, 1, 10);
  expectMat(c.projection(), glm::frustum(-1.0f, 2.0f, -3.0f, 4.0f, 1.0f, 10.0f), 1e-6f);
  c.loadIdentity();
  c.ortho(-1, 2, -3, 4, -5, 6);
  expectMat(c.projection(), glm::ortho(-1.0f, 2.0f, -3.0f, 4.0f, -5.0f, 6.0f), 1e-6f);
  // glMultMatrix multiplies on the right; push/pop restore.
  const glm::mat4 m = glm::translate(glm::mat4(1), {5, 0, 0});
  c.pushMatrix();
  c.multMatrix(m);
  expectMat(c.projection(), glm::ortho(-1.0f, 2.0f, -3.0f, 4.0f, -5.0f, 6.0f) * m, 1e-6f);
  c.popMatrix();
  expectMat(c.projection(), glm::ortho(-1.0f, 2.0f, -3.0f, 4.0f, -5.0f, 6.0f), 1e-6f);
}

TEST(GlAssembly, PrimitiveCountsAndProvokingVertices) {
  auto count = [](GLenum mode, std::size_t n) { return assemble(mode, n).size(); };
  EXPECT_EQ(count(GL_POINTS, 3), 3u);
  EXPECT_EQ(count(GL_LINES, 5), 2u);
  EXPECT_EQ(count(GL_LINE_STRIP, 5), 4u);
  EXPECT_EQ(count(GL_LINE_LOOP, 5), 5u);
  EXPECT_EQ(count(GL_LINE_LOOP, 1), 0u);
  EXPECT_EQ(count(GL_TRIANGLES, 7), 2u);
  EXPECT_EQ(count(GL_TRIANGLE_STRIP, 5), 3u);
  EXPECT_EQ(count(GL_TRIANGLE_FAN, 5), 3u);
  EXPECT_EQ(count(GL_QUADS, 9), 4u);
  EXPECT_EQ(count(GL_QUAD_STRIP, 7), 4u);
  EXPECT_EQ(count(GL_POLYGON, 5), 3u);
  EXPECT_EQ(count(GL_POLYGON, 2), 0u);

  // GL 2.1 table 2.12: the flat colour of each primitive.
  auto flat = [](GLenum mode, std::size_t n) {
    std::vector<std::uint32_t> out;
    for (const Primitive& p : assemble(mode, n)) out.push_back(p.flatFrom);
    return out;
  };
  EXPECT_EQ(flat(GL_TRIANGLES, 6), (std::vector<std::uint32_t>{2, 5}));
  EXPECT_EQ(flat(GL_TRIANGLE_STRIP, 5), (std::vector<std::uint32_t>{2, 3, 4}));
  EXPECT_EQ(flat(GL_TRIANGLE_FAN, 5), (std::vector<std::uint32_t>{2, 3, 4}));
  EXPECT_EQ(flat(GL_QUADS, 8), (std::vector<std::uint32_t>{3, 3, 7, 7}));       // 4i + 4
  EXPECT_EQ(flat(GL_QUAD_STRIP, 6), (std::vector<std::uint32_t>{3, 3, 5, 5}));  // 2i + 4
  EXPECT_EQ(flat(GL_POLYGON, 5), (std::vector<std::uint32_t>{0, 0, 0}));
  EXPECT_EQ(flat(GL_LINE_LOOP, 3), (std::vector<std::uint32_t>{1, 2, 0}));
  // Strips keep their winding: odd triangles swap their first two vertices.
  const auto strip = assemble(GL_TRIANGLE_STRIP, 4);
  EXPECT_EQ(strip[1].index[0], 2u);
  EXPECT_EQ(strip[1].index[1], 1u);
  EXPECT_EQ(strip[1].index[2], 3u);
  // Quads split along v0–v2 as Mesa does.
  const auto quad = assemble(GL_QUADS, 4);
  EXPECT_EQ(std::vector<std::uint32_t>(quad[0].index, quad[0].index + 3),
            (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(std::vector<std::uint32_t>(quad[1].index, quad[1].index + 3),
            (std::vector<std::uint32_t>{0, 2, 3}));
  // glDrawElements' quads along v1–v3, as Mesa splits indexed quads (the Red Book's aapoly).
  const auto indexed = assemble(GL_QUADS, 4, true);
  ASSERT_EQ(indexed.size(), 2u);
  EXPECT_EQ(std::vector<std::uint32_t>(indexed[0].index, indexed[0].index + 3),
            (std::vector<std::uint32_t>{0, 1, 3}));
  EXPECT_EQ(std::vector<std::uint32_t>(indexed[1].index, indexed[1].index + 3),
            (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(indexed[0].flatFrom, 3u);
  EXPECT_EQ(indexed[1].flatFrom, 3u);
}

TEST(GlAssembly, FlatQuadShowsItsLastVertex) {
  Context c;
  RecordingSink sink;
  c.setSink(&sink);
  c.shadeModel(GL_FLAT);
  c.begin(GL_QUADS);
  const glm::vec4 colors[4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
  for (int i = 0; i < 4; ++i) {
    c.color(colors[i]);
    c.vertex({static_cast<float>(i & 1), static_cast<float>(i >> 1), 0, 1});
  }
  c.end();
  ASSERT_EQ(sink.triangles.size(), 2u);
  for (const auto& t : sink.triangles) EXPECT_EQ(t.v[t.provoking].front, colors[3]);
  EXPECT_EQ(sink.states.back().shadeMode, raster::ShadeMode::Flat);
}

TEST(GlLighting, VertexColoursAreTheLightingCore) {
  Context c;
  RecordingSink sink;
  c.setSink(&sink);
  const GLfloat pos[4] = {1, 2, 3, 1}, diffuse[4] = {0.5f, 0.25f, 1, 1}, shininess = 20;
  const GLfloat specular[4] = {1, 1, 1, 1};
  c.translate(0, 0, -5);
  c.light(GL_LIGHT1, GL_POSITION, pos);  // stored in eye space
  c.light(GL_LIGHT1, GL_DIFFUSE, diffuse);
  c.light(GL_LIGHT1, GL_SPECULAR, specular);
  c.material(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  c.material(GL_FRONT_AND_BACK, GL_SHININESS, &shininess);
  c.enable(GL_LIGHTING, true);
  c.enable(GL_LIGHT1, true);
  GLfloat eye[4];
  c.getLight(GL_LIGHT1, GL_POSITION, eye);
  EXPECT_EQ(glm::vec4(eye[0], eye[1], eye[2], eye[3]), glm::vec4(1, 2, -2, 1));
  c.normal({0, 0.6f, 0.8f});
  c.begin(GL_POINTS);
  c.vertex({0.5f, 0.25f, 0, 1});
  c.end();
  ASSERT_EQ(sink.points.size(), 1u);
  const ShadeResult want = shade(c.lighting(), {0.5f, 0.25f, -5}, {0, 0.6f, 0.8f});
  EXPECT_EQ(sink.points[0].front, want.front.primary);
  EXPECT_EQ(sink.points[0].pEye, glm::vec3(0.5f, 0.25f, -5));

  // Textbook variant through the extension.
  c.lightModel(GL_LIGHT_MODEL_VARIANT_LIGHTLAB, std::vector<GLfloat>{GL_TEXTBOOK_LIGHTLAB}.data());
  EXPECT_EQ(c.getError(), kNoError);
  c.begin(GL_POINTS);
  c.vertex({0.5f, 0.25f, 0, 1});
  c.end();
  const ShadeResult textbook = shade(c.lighting(), {0.5f, 0.25f, -5}, {0, 0.6f, 0.8f},
                                     kDefaultVertexColor, LightingVariant::Textbook);
  EXPECT_EQ(sink.points[1].front, textbook.front.primary);
  const GLfloat bad = 0x1234;
  c.lightModel(GL_LIGHT_MODEL_VARIANT_LIGHTLAB, &bad);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(GlLighting, ColorMaterialTracksTheCurrentColour) {
  Context c;
  c.colorMaterial(GL_FRONT, GL_DIFFUSE);
  c.enable(GL_COLOR_MATERIAL, true);
  c.color({0.1f, 0.2f, 0.3f, 0.4f});
  GLfloat d[4];
  c.getMaterial(GL_FRONT, GL_DIFFUSE, d);
  EXPECT_EQ(glm::vec4(d[0], d[1], d[2], d[3]), glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  c.getMaterial(GL_BACK, GL_DIFFUSE, d);
  EXPECT_EQ(d[0], 0.8f);  // the back is not tracked
  // glMaterial leaves a tracked parameter alone (Mesa); the others change.
  const GLfloat red[4] = {1, 0, 0, 1};
  c.material(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  c.getMaterial(GL_FRONT, GL_DIFFUSE, d);
  EXPECT_EQ(d[0], 0.1f);
  c.getMaterial(GL_FRONT, GL_AMBIENT, d);
  EXPECT_EQ(d[0], 1.0f);
}

TEST(GlLighting, PhongExtensionSelectsPerPixelShading) {
  Context c;
  RecordingSink sink;
  c.setSink(&sink);
  c.shadeModel(GL_PHONG_LIGHTLAB);
  EXPECT_EQ(c.getError(), kNoError);
  EXPECT_EQ(value(c, GL_SHADE_MODEL), GL_PHONG_LIGHTLAB);
  auto drawTriangle = [&] {
    c.begin(GL_TRIANGLES);
    c.vertex({0, 0, 0, 1});
    c.vertex({1, 0, 0, 1});
    c.vertex({0, 1, 0, 1});
    c.end();
  };
  drawTriangle();
  EXPECT_EQ(sink.states.back().shadeMode, raster::ShadeMode::Smooth);  // lighting off
  c.enable(GL_LIGHTING, true);
  drawTriangle();
  ASSERT_EQ(sink.states.back().shadeMode, raster::ShadeMode::PerPixel);
  ASSERT_NE(sink.states.back().lighting, nullptr);
  EXPECT_EQ(*sink.states.back().lighting, c.lighting());
  c.shadeModel(GL_PHONG_LIGHTLAB + 1);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(GlLighting, PerPixelDrawsShareOneSnapshotUntilALightingChange) {
  Context c;
  RecordingSink sink;
  c.setSink(&sink);
  c.shadeModel(GL_PHONG_LIGHTLAB);
  c.enable(GL_LIGHTING, true);
  auto drawTriangle = [&] {
    c.begin(GL_TRIANGLES);
    c.vertex({0, 0, 0, 1});
    c.vertex({1, 0, 0, 1});
    c.vertex({0, 1, 0, 1});
    c.end();
    return sink.states.back().lighting;
  };
  const auto first = drawTriangle();
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(drawTriangle(), first);
  c.depthFunc(GL_LEQUAL);  // not lighting state
  EXPECT_EQ(drawTriangle(), first);
  const GLfloat cutoff = 30.0f;
  c.light(GL_LIGHT0, GL_SPOT_CUTOFF, &cutoff);
  const auto second = drawTriangle();
  ASSERT_NE(second, first);
  EXPECT_EQ(second->lights[0].spotCutoff(), 30.0f);
  EXPECT_EQ(*second, c.lighting());
  EXPECT_EQ(first->lights[0].spotCutoff(), 180.0f) << "a draw's snapshot never changes";
  c.enable(GL_LIGHT1, true);
  EXPECT_TRUE(drawTriangle()->lights[1].enabled());
  EXPECT_EQ(c.getError(), kNoError);
}

TEST(GlLists, CompileReplayAndNames) {
  Context c;
  RecordingSink sink;
  c.setSink(&sink);
  const GLuint base = c.genLists(3);
  EXPECT_EQ(base, 1u);
  EXPECT_TRUE(c.isList(base + 2));
  EXPECT_FALSE(c.isList(base + 3));
  auto triangle = [](Context& k) {
    k.begin(GL_TRIANGLES);
    k.color({1, 0, 0, 1});
    k.vertex({0, 0, 0, 1});
    k.vertex({1, 0, 0, 1});
    k.vertex({0, 1, 0, 1});
    k.end();
  };
  c.newList(base, GL_COMPILE);
  c.dispatch([](Context& k) { k.translate(1, 0, 0); });
  c.dispatch(triangle);
  c.endList();
  EXPECT_TRUE(sink.triangles.empty());        // GL_COMPILE draws nothing
  EXPECT_EQ(c.modelview(), glm::mat4(1.0f));  // nor changes state
  EXPECT_EQ(c.currentColor(), glm::vec4(1.0f));
  c.newList(base + 1, GL_COMPILE_AND_EXECUTE);
  c.dispatch([base](Context& k) { k.callList(base); });  // nested, by name
  c.endList();
  ASSERT_EQ(sink.triangles.size(), 1u);
  c.loadIdentity();
  c.callList(base + 1);
  ASSERT_EQ(sink.triangles.size(), 2u);
  EXPECT_EQ(sink.triangles[0].v[0].clip, sink.triangles[1].v[0].clip);
  EXPECT_EQ(sink.triangles[1].v[0].clip, glm::vec4(1, 0, 0, 1));
  c.newList(base, GL_COMPILE);
  c.newList(base, GL_COMPILE);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  c.endList();
  c.endList();
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  c.deleteLists(base, 3);
  EXPECT_FALSE(c.isList(base));
  EXPECT_EQ(c.genLists(2), base);  // names are reused
}

TEST(GlArrays, ElementsReadEveryTypeAndRestoreCurrentValues) {
  Context c;
  RecordingSink sink;
  c.setSink(&sink);
  const GLshort positions[] = {0, 0, 4, 0, 0, 4};
  const GLubyte colors[] = {255, 0, 0, 0, 255, 0, 0, 0, 255};
  const GLfloat normals[] = {0, 0, 1, 0, 1, 0, 1, 0, 0};
  c.vertexPointer(2, GL_SHORT, 0, positions);
  c.colorPointer(3, GL_UNSIGNED_BYTE, 0, colors);
  c.normalPointer(GL_FLOAT, 3 * sizeof(GLfloat), normals);
  c.clientState(GL_VERTEX_ARRAY, true);
  c.clientState(GL_COLOR_ARRAY, true);
  c.clientState(GL_NORMAL_ARRAY, true);
  const ArrayVertex v1 = c.fetch(1);
  EXPECT_EQ(v1.position, glm::vec4(4, 0, 0, 1));
  EXPECT_EQ(v1.color, glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(v1.normal, glm::vec3(0, 1, 0));
  c.drawElements(GL_TRIANGLES, c.fetchRange(0, 3));
  const GLubyte indices[] = {2, 1, 0};
  c.drawElements(GL_TRIANGLES, c.fetchIndexed(3, GL_UNSIGNED_BYTE, indices));
  ASSERT_EQ(sink.triangles.size(), 2u);
  EXPECT_EQ(sink.triangles[0].v[2].front, glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(sink.triangles[1].v[0].front, glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(c.currentColor(), glm::vec4(1.0f));  // as Mesa leaves it
  EXPECT_EQ(c.currentNormal(), glm::vec3(0, 0, 1));
  c.vertexPointer(5, GL_FLOAT, 0, positions);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_VALUE));
  c.drawElements(GL_POLYGON + 1, {});
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

TEST(GlTeapot, FreeglutCounts) {
  const TeapotGeometry t = freeglutTeapot(1.0f);
  EXPECT_EQ(t.positions.size(), 32u * 64u);
  EXPECT_EQ(t.indices.size(), 32u * 49u * 2u * 3u);
  for (const glm::vec3& n : t.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

// The C entry points on an OSMesa context, end to end.
class GlOsmesa : public ::testing::Test {
 protected:
  void TearDown() override {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    if (ctx) OSMesaDestroyContext(ctx);
  }
  OSMesaContext ctx = nullptr;
  // The caller's buffers outlive the context (TearDown copies out into them).
  std::vector<unsigned char> buffer;
  std::vector<std::uint16_t> buffer565;
};

TEST_F(GlOsmesa, ClearsIntoTheCallersBufferBottomUp) {
  ctx = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_NE(ctx, nullptr);
  buffer.assign(4 * 2 * 4, 0);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 4, 2));
  EXPECT_EQ(OSMesaGetCurrentContext(), ctx);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 1, 4, 1);  // the top row
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(glGetError(), kNoError);
  EXPECT_EQ(buffer[0], 255);       // row 0 (bottom) first: red
  EXPECT_EQ(buffer[16 + 2], 255);  // then the top row: blue
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  glFinish();
  EXPECT_EQ(buffer[2], 255);  // top row first
  GLint w = 0, h = 0, format = 0;
  void* p = nullptr;
  ASSERT_TRUE(OSMesaGetColorBuffer(ctx, &w, &h, &format, &p));
  EXPECT_EQ(w, 4);
  EXPECT_EQ(h, 2);
  EXPECT_EQ(format, OSMESA_RGBA);
  EXPECT_EQ(p, buffer.data());
  EXPECT_EQ(OSMesaGetProcAddress("glBegin"), reinterpret_cast<OSMESAproc>(&glBegin));
  EXPECT_EQ(OSMesaGetProcAddress("gluLookAt"), reinterpret_cast<OSMESAproc>(&gluLookAt));
  EXPECT_EQ(OSMesaGetProcAddress("OSMesaNoSuchFunction"), nullptr);
}

TEST_F(GlOsmesa, Rgb565PacksRedHigh) {
  ctx = OSMesaCreateContextExt(OSMESA_RGB_565, 0, 0, 0, nullptr);
  ASSERT_NE(ctx, nullptr);
  buffer565.assign(4, 0);
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buffer565.data(), GL_UNSIGNED_BYTE, 2, 2));
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buffer565.data(), GL_UNSIGNED_SHORT_5_6_5, 2, 2));
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFlush();
  EXPECT_EQ(buffer565[0], 0xF800);
  GLint depthBits = -1;
  glGetIntegerv(GL_DEPTH_BITS, &depthBits);
  EXPECT_EQ(depthBits, 0);
}

TEST_F(GlOsmesa, DrawsALitGlutSphereAndReadsItBack) {
  ctx = OSMesaCreateContextExt(OSMESA_BGRA, 24, 0, 0, nullptr);
  ASSERT_NE(ctx, nullptr);
  buffer.assign(32 * 32 * 4, 0);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 32, 32));
  glMatrixMode(GL_PROJECTION);
  gluPerspective(40.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glutSolidSphere(1.0, 16, 8);
  glEndList();
  glCallList(list);
  unsigned char centre[4] = {};
  glReadPixels(16, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
  EXPECT_EQ(glGetError(), kNoError);
  // Facing the headlight: ambient 0.2·0.2 + diffuse 0.8, about 0.84 · 255.
  EXPECT_NEAR(centre[0], 214, 2);
  EXPECT_EQ(centre[0], centre[2]);
  glFinish();
  EXPECT_EQ(buffer[4 * (16 * 32 + 16) + 2], centre[0]);  // BGRA: red third
  unsigned char corner[4] = {};
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, corner);
  EXPECT_EQ(corner[0], 0);
}

}  // namespace
}  // namespace lightlab::gl

namespace lightlab::gl {
namespace {

// The extension draws what the CPU renderer's Phong shading draws for the same scene, and not
// what Gouraud draws: a coarse sphere lit per pixel through the C API, against raster::render.
TEST(GlPhongExtension, DrawsTheRenderersPerPixelLighting) {
  constexpr int kSize = 96;
  const Mesh sphere = uvSphere(1.0f, 10, 6);
  Scene scene;
  scene.width = scene.height = kSize;
  scene.clearColor = glm::vec4(0, 0, 0, 0);
  scene.camera.projection = Projection::Orthographic;
  scene.camera.orthoHalfHeight = 1.2f;
  scene.camera.nearPlane = -5.0f;
  scene.camera.farPlane = 5.0f;
  scene.lighting.lights[0].setEnabled(true);
  scene.lighting.lights[0].setPosition(glm::vec4(1, 1, 2, 0));
  Object o;
  o.mesh = std::make_shared<const Mesh>(sphere);
  o.front.setDiffuse(glm::vec4(0.7f, 0.5f, 0.3f, 1));
  o.front.setSpecular(glm::vec4(1, 1, 1, 1));
  o.front.setShininess(50.0f);
  o.back = o.front;
  scene.objects.push_back(o);

  auto drawWithGl = [&](GLenum shadeModel) {
    std::vector<unsigned char> buffer(std::size_t(kSize) * kSize * 4, 0);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize));
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.2, 1.2, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat position[] = {1, 1, 2, 0}, diffuse[] = {0.7f, 0.5f, 0.3f, 1},
                  specular[] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50.0f);
    glEnable(GL_NORMALIZE);
    glShadeModel(shadeModel);
    glBegin(GL_TRIANGLES);
    for (const std::uint32_t i : sphere.indices) {
      glNormal3fv(&sphere.normals[i].x);
      glVertex3fv(&sphere.positions[i].x);
    }
    glEnd();
    glFinish();
    EXPECT_EQ(glGetError(), kNoError);
    OSMesaDestroyContext(ctx);
    return Image::fromBottomUp(buffer.data(), kSize, kSize);
  };
  scene.shading = Shading::Phong;
  const Image phong = drawWithGl(GL_PHONG_LIGHTLAB);
  const ImageDiff same = compareImages(raster::render(scene), phong, 1);
  EXPECT_TRUE(same.withinTolerance()) << describe(same);
  EXPECT_GE(same.fractionExact, 0.999) << describe(same);
  scene.shading = Shading::Gouraud;
  const Image gouraud = drawWithGl(GL_SMOOTH);
  EXPECT_EQ(compareImages(raster::render(scene), gouraud, 1).pixelsOverTolerance, 0);
  // Per-pixel lighting is a different picture on a 10 × 6 sphere (the highlight).
  EXPECT_GT(compareImages(phong, gouraud, 8).pixelsOverTolerance, 20);
}

// Each change of lighting state made between two per-pixel draws (one batch, no flush between)
// shows in the second draw's pixels exactly as when made before both, and not in the first's.
TEST(GlPhongExtension, ALightingChangeBetweenDrawsReachesThePixels) {
  constexpr int kSize = 16;
  const GLfloat green[] = {0, 1, 0, 1}, blue[] = {0.2f, 0.3f, 0.9f, 1},
                grey[] = {0.5f, 0.5f, 0.5f, 1};
  const std::vector<std::pair<const char*, std::function<void()>>> changes = {
      {"light diffuse", [&] { glLightfv(GL_LIGHT0, GL_DIFFUSE, green); }},
      {"spot cutoff", [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 5.0f); }},
      {"material diffuse", [&] { glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, blue); }},
      {"light model ambient", [&] { glLightModelfv(GL_LIGHT_MODEL_AMBIENT, grey); }},
      {"light enabled", [] { glEnable(GL_LIGHT1); }},
      {"colour material", [] { glEnable(GL_COLOR_MATERIAL); }},
      {"colour", [] { glColor3f(0.9f, 0.1f, 0.4f); }},
  };
  // The setup for `change`, then the change made never, before both draws or between them.
  enum class When { Never, Before, Between };
  auto draw = [&](int change, When when) {
    std::vector<unsigned char> pixels(std::size_t(kSize) * kSize * 4, 0);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(ctx, pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize));
    glShadeModel(GL_PHONG_LIGHTLAB);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat position[] = {0, 0, 2, 1}, red[] = {1, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
    if (change == 5) glColor3f(1.0f, 1.0f, 0.0f);
    if (change == 6) glEnable(GL_COLOR_MATERIAL);
    const auto& make = changes[static_cast<std::size_t>(change)].second;
    if (when == When::Before) make();
    for (float x0 : {-1.0f, 0.0f}) {
      glBegin(GL_QUADS);
      glNormal3f(0, 0, 1);
      glVertex2f(x0, -1);
      glVertex2f(x0 + 1, -1);
      glVertex2f(x0 + 1, 1);
      glVertex2f(x0, 1);
      glEnd();
      if (when == When::Between && x0 < 0.0f) make();
    }
    glFinish();
    EXPECT_EQ(glGetError(), kNoError);
    OSMesaDestroyContext(ctx);
    return pixels;
  };
  auto half = [&](const std::vector<unsigned char>& pixels, bool right) {
    std::vector<unsigned char> out;
    for (int y = 0; y < kSize; ++y) {
      const auto row = pixels.begin() + std::ptrdiff_t(y) * kSize * 4 + (right ? kSize * 2 : 0);
      out.insert(out.end(), row, row + kSize * 2);
    }
    return out;
  };
  for (int k = 0; k < static_cast<int>(changes.size()); ++k) {
    const char* name = changes[static_cast<std::size_t>(k)].first;
    const std::vector<unsigned char> unchanged = draw(k, When::Never),
                                     before = draw(k, When::Before),
                                     between = draw(k, When::Between);
    EXPECT_NE(half(before, true), half(unchanged, true)) << name << ": the change shows";
    EXPECT_EQ(half(between, true), half(before, true)) << name;
    EXPECT_EQ(half(between, false), half(unchanged, false)) << name;
  }
}

}  // namespace
}  // namespace lightlab::gl

namespace lightlab::gl {
namespace {

// The pixel paths under hostile values (no Mesa to compare with: GL leaves these undefined):
// glBitmap's moves send the raster position to ±1e30 or NaN, zooms of 0, ±inf and NaN, a huge
// zoom, a display list replayed in a context without the depth buffer it was compiled for.
// Nothing crashes (the sanitizers watch), and what is drawn stays inside the framebuffer.
TEST(GlPixels, HostileRasterPositionsAndZoomsDrawNothingOutside) {
  Context c;
  c.bindSurface(8, 8);
  const std::vector<float> rgba(4 * 4 * 4, 1.0f), bits(4 * 4, 1.0f);
  c.rasterPos({0.0f, 0.0f, 0.0f, 1.0f});
  for (float move : {1e30f, -2e30f, std::numeric_limits<float>::quiet_NaN()}) {
    c.bitmap(0, 0, 0.0f, 0.0f, move, move, {});
    c.bitmap(4, 4, 0.0f, 0.0f, 0.0f, 0.0f, bits);
    c.drawPixels(4, 4, GL_RGBA, GL_FLOAT, rgba);
  }
  const float inf = std::numeric_limits<float>::infinity();
  for (float zoom : {0.0f, inf, -inf, std::numeric_limits<float>::quiet_NaN(), 1e30f}) {
    c.rasterPos({0.0f, 0.0f, 0.0f, 1.0f});
    c.pixelZoom(zoom, zoom);
    c.drawPixels(4, 4, GL_RGBA, GL_FLOAT, rgba);
    c.copyPixels(0, 0, 4, 4, GL_COLOR);
  }
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_NO_ERROR));
  // A zoom of 1e30 from (0, 0) covers the whole surface with the first source pixel.
  const raster::Framebuffer* fb = c.framebuffer();
  EXPECT_EQ(fb->color[63], glm::u8vec4(255));
  // Pixels unpacked where the arguments were invalid (no values) draw nothing.
  c.drawPixels(4, 4, GL_RGBA, GL_FLOAT, {});
  Context noDepth(0);
  noDepth.bindSurface(8, 8);
  noDepth.drawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, {0.5f});
  EXPECT_EQ(noDepth.getError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

}  // namespace
}  // namespace lightlab::gl

namespace lightlab::gl {
namespace {

// GL 2.1 §3.6.5, §3.7: pixel fragments take the raster position's eye distance as their fog
// coordinate. (Mesa 22.3 fogs them as at coordinate 0 whatever the distance: docs/gl.md.)
TEST(GlPixels, FragmentsAreFoggedByTheRasterDistance) {
  Context c;
  c.bindSurface(8, 8);
  c.matrixMode(GL_PROJECTION);
  c.ortho(0.0, 8.0, 0.0, 8.0, -20.0, 20.0);
  c.matrixMode(GL_MODELVIEW);
  c.enable(GL_FOG, true);
  const GLfloat linear = GL_LINEAR, start = 0.0f, end = 10.0f;
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  FogAttrib::set(c, GL_FOG_MODE, &linear);
  FogAttrib::set(c, GL_FOG_START, &start);
  FogAttrib::set(c, GL_FOG_END, &end);
  FogAttrib::set(c, GL_FOG_COLOR, black);
  // Eye (3, 4, 0): distance 5, factor (10 − 5)/10 = ½ of white over black.
  c.rasterPos({3.0f, 4.0f, 0.0f, 1.0f});
  c.drawPixels(1, 1, GL_RGBA, GL_FLOAT, {1.0f, 1.0f, 1.0f, 1.0f});
  const std::vector<float> bits(1, 1.0f);
  // Eye (0, 0, −8): distance 8, factor 0.2 of the current colour (white).
  c.rasterPos({0.0f, 0.0f, -8.0f, 1.0f});
  c.bitmap(1, 1, 0.0f, 0.0f, 0.0f, 0.0f, bits);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_NO_ERROR));
  const raster::Framebuffer* fb = c.framebuffer();
  EXPECT_EQ(fb->color[4 * 8 + 3], glm::u8vec4(128, 128, 128, 255));
  EXPECT_EQ(fb->color[0], glm::u8vec4(51, 51, 51, 255));
}

}  // namespace
}  // namespace lightlab::gl

namespace lightlab::gl {
namespace {

// GL 2.1 §3.6.5: GL_MAP_COLOR maps each of R, G, B and A through its table at
// round(c·(size − 1)), and colour indices go through I_TO_* after the shift and offset.
// (Mesa 22.3's glDrawPixels maps R and G only and ignores the shift: docs/gl.md.)
TEST(GlPixels, DrawPixelsMapsEveryComponentAndShiftsIndices) {
  Context c;
  c.bindSurface(4, 4);
  c.ortho(0.0, 4.0, 0.0, 4.0, -1.0, 1.0);
  const float r[2] = {0.0f, 1.0f}, g[3] = {0.2f, 0.4f, 0.6f}, b[1] = {0.8f}, a[4] = {0, 0, 0.5f, 1};
  c.pixelMap(GL_PIXEL_MAP_R_TO_R, 2, r);
  c.pixelMap(GL_PIXEL_MAP_G_TO_G, 3, g);
  c.pixelMap(GL_PIXEL_MAP_B_TO_B, 1, b);
  c.pixelMap(GL_PIXEL_MAP_A_TO_A, 4, a);
  c.pixelTransfer(GL_MAP_COLOR, 1.0f);
  c.rasterPos({0.25f, 0.25f, 0.0f, 1.0f});
  // (0.6, 0.6, 0.6, 0.6): R entry 1 of 0..1, G entry 1 of 0..2, B entry 0, A entry 2 of 0..3.
  c.drawPixels(1, 1, GL_RGBA, GL_FLOAT, {0.6f, 0.6f, 0.6f, 0.6f});
  const float ir[4] = {0.0f, 0.25f, 0.5f, 0.75f};
  for (GLenum m :
       {GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A}) {
    c.pixelMap(m, 4, ir);
  }
  c.pixelTransfer(GL_INDEX_SHIFT, 1.0f);
  c.pixelTransfer(GL_INDEX_OFFSET, 1.0f);
  c.rasterPos({1.25f, 0.25f, 0.0f, 1.0f});
  c.drawPixels(1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, {1.0f});  // (1 << 1) + 1 = 3: 0.75
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_NO_ERROR));
  const raster::Framebuffer* fb = c.framebuffer();
  EXPECT_EQ(fb->color[0], glm::u8vec4(255, 102, 204, 128));
  EXPECT_EQ(fb->color[1], glm::u8vec4(191, 191, 191, 191));
}

}  // namespace
}  // namespace lightlab::gl
