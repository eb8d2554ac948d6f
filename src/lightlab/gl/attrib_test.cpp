// The attribute stacks (context_attrib.cpp, attrib.h) against GL 2.1 §6.1.14 — where Mesa 22.3
// departs from it (tests/gl/programs/attrib_random.c records Mesa's answers) and what the
// differential program cannot see: the list of groups itself.
#include <GL/gl.h>

#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "lightlab/gl/attrib.h"
#include "lightlab/gl/context.h"
#include "lightlab/gl/context_lines.h"

namespace lightlab::gl {
namespace {

constexpr auto kNoError = static_cast<GLenum>(GL_NO_ERROR);

double value(Context& c, GLenum pname) {
  QueryValue q;
  EXPECT_TRUE(c.query(pname, q)) << std::hex << pname;
  return q.v[0];
}

TEST(GlAttrib, EveryListedCapabilityIsOneGlEnableSets) {
  std::vector<GLenum> caps;
#define FIELD(bit, name, member)
#define PROP(bit, name, get, set)
#define CAP(bit, cap) caps.push_back(cap);
#define CAPS(bit)
  LIGHTLAB_GL_ATTRIB_GROUPS(FIELD, PROP, CAP, CAPS)
#undef FIELD
#undef PROP
#undef CAP
#undef CAPS
  EXPECT_GE(caps.size(), 18u);
  const auto& table = Context::capabilityTable();
  for (GLenum cap : caps) {
    const auto it = std::find_if(table.begin(), table.end(),
                                 [&](const CapabilityEntry& e) { return e.cap == cap; });
    ASSERT_NE(it, table.end()) << std::hex << cap;
    EXPECT_NE(it->set, nullptr) << std::hex << cap;
  }
}

TEST(GlAttrib, StacksHoldSixteenThenOverflowAndUnderflow) {
  Context c;
  c.popAttrib();
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  c.popClientAttrib();
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  for (int i = 0; i < kMaxAttribStackDepth; ++i) c.pushAttrib(GL_ALL_ATTRIB_BITS);
  for (int i = 0; i < kMaxClientAttribStackDepth; ++i)
    c.pushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_EQ(c.getError(), kNoError);
  EXPECT_EQ(value(c, GL_ATTRIB_STACK_DEPTH), 16);
  EXPECT_EQ(value(c, GL_CLIENT_ATTRIB_STACK_DEPTH), 16);
  EXPECT_EQ(value(c, GL_MAX_ATTRIB_STACK_DEPTH), 16);
  EXPECT_EQ(value(c, GL_MAX_CLIENT_ATTRIB_STACK_DEPTH), 16);
  c.pushAttrib(GL_ALL_ATTRIB_BITS);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  c.pushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  EXPECT_EQ(value(c, GL_ATTRIB_STACK_DEPTH), 16);
  c.begin(GL_TRIANGLES);
  c.popAttrib();
  c.end();
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(value(c, GL_ATTRIB_STACK_DEPTH), 16);
}

// GL 2.1 table 6.11: GL_LIGHTi is in the enable group. Mesa 22.3's pop_enable_group forgets it.
TEST(GlAttrib, EnableBitRestoresTheLightsSwitches) {
  Context c;
  c.enable(GL_LIGHT1, true);
  c.pushAttrib(GL_ENABLE_BIT);
  c.enable(GL_LIGHT1, false);
  c.enable(GL_LIGHT0, true);
  c.popAttrib();
  EXPECT_TRUE(c.isEnabled(GL_LIGHT1));
  EXPECT_FALSE(c.isEnabled(GL_LIGHT0));
}

// GL restores everything a push saved; Mesa 22.3 restores only what it marked changed, and a
// pop of a later push drops the marks made while that push was on top.
TEST(GlAttrib, APopRestoresChangesMadeWhileALaterPushWasOnTop) {
  Context c;
  c.pushAttrib(GL_LINE_BIT);
  c.pushAttrib(GL_POINT_BIT);
  c.lineWidth(3.0f);
  c.pointSize(4.0f);
  c.popAttrib();
  EXPECT_EQ(value(c, GL_POINT_SIZE), 1.0);
  EXPECT_EQ(value(c, GL_LINE_WIDTH), 3.0);
  c.popAttrib();
  EXPECT_EQ(value(c, GL_LINE_WIDTH), 1.0);
  EXPECT_EQ(c.getError(), kNoError);
}

// Only the groups of the mask come back; the others keep their changes.
TEST(GlAttrib, APopRestoresItsGroupsOnly) {
  Context c;
  c.pushAttrib(GL_FOG_BIT | GL_HINT_BIT);
  c.enable(GL_FOG, true);
  c.enable(GL_DEPTH_TEST, true);
  const GLfloat density = 0.25f;
  FogAttrib::set(c, GL_FOG_DENSITY, &density);
  c.depthFunc(GL_GREATER);
  c.popAttrib();
  EXPECT_FALSE(c.isEnabled(GL_FOG));
  EXPECT_EQ(value(c, GL_FOG_DENSITY), 1.0);
  EXPECT_TRUE(c.isEnabled(GL_DEPTH_TEST));
  EXPECT_EQ(value(c, GL_DEPTH_FUNC), GL_GREATER);
}

// Mesa's pop_texture_group: the bindings come back, and the objects bound at the push get their
// parameters back; an object bound only after the push keeps its own.
TEST(GlAttrib, TextureBitRestoresBindingsAndTheBoundObjectsParameters) {
  Context c;
  GLuint names[2];
  c.genTextures(2, names);
  c.bindTexture(GL_TEXTURE_2D, names[0]);
  c.texParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, {GL_NEAREST, 0, 0, 0}, false);
  c.pushAttrib(GL_TEXTURE_BIT);
  c.texParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, {GL_LINEAR, 0, 0, 0}, false);
  c.bindTexture(GL_TEXTURE_2D, names[1]);
  c.texParameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, {GL_CLAMP_TO_EDGE, 0, 0, 0}, false);
  c.popAttrib();
  EXPECT_EQ(value(c, GL_TEXTURE_BINDING_2D), names[0]);
  EXPECT_EQ(c.getTexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER)->v[0], GL_NEAREST);
  c.bindTexture(GL_TEXTURE_2D, names[1]);
  EXPECT_EQ(c.getTexParameter(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S)->v[0], GL_CLAMP_TO_EDGE);
  EXPECT_EQ(c.getError(), kNoError);
}

TEST(GlAttrib, ClientBitsSavePixelStoreAndArrays) {
  Context c;
  const float data[8] = {};
  c.pushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  c.pixelStore(GL_UNPACK_ALIGNMENT, 1);
  c.vertexPointer(2, GL_FLOAT, 8, data);
  c.popClientAttrib();
  EXPECT_EQ(value(c, GL_UNPACK_ALIGNMENT), 4);
  EXPECT_EQ(value(c, GL_VERTEX_ARRAY_SIZE), 2);
  c.pushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  c.interleavedArrays(GL_T2F_C4F_N3F_V3F, 0, data);
  c.popClientAttrib();
  EXPECT_EQ(value(c, GL_VERTEX_ARRAY_STRIDE), 8);
  EXPECT_FALSE(c.isEnabled(GL_VERTEX_ARRAY));
  EXPECT_EQ(c.getError(), kNoError);
}

// Mesa's layout of the largest format: texture 4 floats at 0, colour 4 at 16, normal at 32,
// vertex 4 at 44, 60 bytes a vertex.
TEST(GlAttrib, InterleavedArraysUsesMesasLayout) {
  Context c;
  alignas(16) static const unsigned char data[256] = {};
  c.interleavedArrays(GL_T4F_C4F_N3F_V4F, 0, data);
  void* p = nullptr;
  EXPECT_EQ(value(c, GL_VERTEX_ARRAY_STRIDE), 60);
  EXPECT_EQ(value(c, GL_VERTEX_ARRAY_SIZE), 4);
  ASSERT_TRUE(c.pointer(GL_VERTEX_ARRAY_POINTER, p));
  EXPECT_EQ(static_cast<const unsigned char*>(p) - data, 44);
  ASSERT_TRUE(c.pointer(GL_NORMAL_ARRAY_POINTER, p));
  EXPECT_EQ(static_cast<const unsigned char*>(p) - data, 32);
  ASSERT_TRUE(c.pointer(GL_COLOR_ARRAY_POINTER, p));
  EXPECT_EQ(static_cast<const unsigned char*>(p) - data, 16);
  EXPECT_TRUE(c.isEnabled(GL_TEXTURE_COORD_ARRAY));
  c.interleavedArrays(GL_C4UB_V2F, 0, data);
  EXPECT_EQ(value(c, GL_VERTEX_ARRAY_STRIDE), 12);
  EXPECT_EQ(value(c, GL_COLOR_ARRAY_TYPE), GL_UNSIGNED_BYTE);
  EXPECT_FALSE(c.isEnabled(GL_TEXTURE_COORD_ARRAY));
  EXPECT_FALSE(c.isEnabled(GL_NORMAL_ARRAY));
  c.interleavedArrays(GL_V2F, -1, data);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_VALUE));
  c.interleavedArrays(GL_RGBA, 0, data);
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_ENUM));
}

std::vector<glm::u8vec4> drawQuad(Context& c) {
  c.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  c.begin(GL_QUADS);
  c.normal({0.0f, 0.0f, 3.0f});  // not of unit length: GL_NORMALIZE shows
  const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& p : corners) {
    c.texCoord({(p[0] + 1) / 2, (p[1] + 1) / 2, 0, 1});
    c.vertex({p[0], p[1], 0, 1});
  }
  c.end();
  const auto& color = c.framebuffer()->color;
  return {color.begin(), color.end()};
}

// What a pop restores reaches the pixels: the texture sampled again with the popped parameters,
// the normals transformed again under the popped GL_NORMALIZE.
TEST(GlAttrib, APopReachesTheNextDraw) {
  Context c;
  c.bindSurface(8, 8);
  GLuint name;
  c.genTextures(1, &name);
  c.bindTexture(GL_TEXTURE_2D, name);
  TexImage image;
  image.width = image.height = 2;
  image.texels = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
  c.texImage(image);
  c.texParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, {GL_NEAREST, 0, 0, 0}, false);
  c.texParameter(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, {GL_NEAREST, 0, 0, 0}, false);
  c.enable(GL_TEXTURE_2D, true);
  const auto nearest = drawQuad(c);
  c.pushAttrib(GL_TEXTURE_BIT);
  c.texParameter(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, {GL_LINEAR, 0, 0, 0}, false);
  EXPECT_NE(drawQuad(c), nearest);
  c.popAttrib();
  EXPECT_EQ(drawQuad(c), nearest);

  c.enable(GL_TEXTURE_2D, false);
  c.enable(GL_LIGHTING, true);
  c.enable(GL_LIGHT0, true);
  const GLfloat dim[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  c.material(GL_FRONT_AND_BACK, GL_DIFFUSE, dim);
  const auto unnormalized = drawQuad(c);
  c.pushAttrib(GL_TRANSFORM_BIT);
  c.enable(GL_NORMALIZE, true);
  EXPECT_NE(drawQuad(c), unnormalized);
  c.popAttrib();
  EXPECT_EQ(drawQuad(c), unnormalized);
  EXPECT_EQ(c.getError(), kNoError);
}

// GL 1.1 §5.4: glPushAttrib/glPopAttrib compile; the client stack's commands run at once.
TEST(GlAttrib, ServerPushesCompileClientPushesRunAtOnce) {
  Context c;
  c.newList(1, GL_COMPILE);
  c.dispatch([](Context& k) { k.pushAttrib(GL_FOG_BIT); });
  c.pushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  c.endList();
  EXPECT_EQ(value(c, GL_ATTRIB_STACK_DEPTH), 0);
  EXPECT_EQ(value(c, GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
  c.callList(1);
  EXPECT_EQ(value(c, GL_ATTRIB_STACK_DEPTH), 1);
  EXPECT_EQ(c.getError(), kNoError);
}

// The state added after the stacks (line stipple; polygon mode, offset and stipple; the index,
// edge-flag, buffer and hint state of the small entry points) is in its groups: set, pushed,
// changed, popped, read back; a push of another group leaves it changed.
TEST(GlAttrib, TheLaterGroupsFieldsComeBack) {
  Context c;
  auto set = [](Context& k, int v) {
    LineAttrib::setStipple(k, 3 + v, static_cast<GLushort>(0x0f0f + v));
    k.polygonMode(GL_FRONT, v ? GL_POINT : GL_LINE);
    k.polygonOffset(1.5f + float(v), 2.0f + float(v));
    k.polygonStipple(std::vector<float>(32 * 32, v ? 0.0f : 1.0f));
    k.small.index = 4.0f + float(v);
    k.small.edgeFlag = v ? GL_TRUE : GL_FALSE;
    k.small.clearIndex = 5 + v;
    k.small.indexMask = 0xf0u + unsigned(v);
    k.small.perspectiveHint = v ? GL_FASTEST : GL_NICEST;
    k.small.lineSmoothHint = v ? GL_NICEST : GL_FASTEST;
  };
  struct Probe {
    GLbitfield bit;
    GLenum pname;
  };
  const Probe probes[] = {{GL_LINE_BIT, GL_LINE_STIPPLE_PATTERN},
                          {GL_LINE_BIT, GL_LINE_STIPPLE_REPEAT},
                          {GL_POLYGON_BIT, GL_POLYGON_MODE},
                          {GL_POLYGON_BIT, GL_POLYGON_OFFSET_FACTOR},
                          {GL_POLYGON_BIT, GL_POLYGON_OFFSET_UNITS},
                          {GL_CURRENT_BIT, GL_CURRENT_INDEX},
                          {GL_CURRENT_BIT, GL_EDGE_FLAG},
                          {GL_COLOR_BUFFER_BIT, GL_INDEX_CLEAR_VALUE},
                          {GL_COLOR_BUFFER_BIT, GL_INDEX_WRITEMASK},
                          {GL_HINT_BIT, GL_PERSPECTIVE_CORRECTION_HINT},
                          {GL_HINT_BIT, GL_LINE_SMOOTH_HINT}};
  auto stipple = [](Context& k) {
    GLubyte bytes[128];
    k.getPolygonStipple(bytes);
    return int(bytes[0]);
  };
  for (const Probe& p : probes) {
    set(c, 0);
    const double before = value(c, p.pname);
    const int stippleBefore = stipple(c);
    c.pushAttrib(p.bit | GL_POLYGON_STIPPLE_BIT);
    set(c, 1);
    EXPECT_NE(value(c, p.pname), before) << std::hex << p.pname;
    EXPECT_NE(stipple(c), stippleBefore);
    c.popAttrib();
    EXPECT_EQ(value(c, p.pname), before) << std::hex << p.pname;
    EXPECT_EQ(stipple(c), stippleBefore);
    // Another group's push and pop leaves it as changed.
    const GLbitfield other = p.bit == GL_SCISSOR_BIT ? GL_FOG_BIT : GL_SCISSOR_BIT;
    c.pushAttrib(other);
    set(c, 1);
    c.popAttrib();
    EXPECT_NE(value(c, p.pname), before) << std::hex << p.pname;
  }
  EXPECT_EQ(c.getError(), kNoError);
}

}  // namespace
}  // namespace lightlab::gl
