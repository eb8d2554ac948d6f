// The glGet table (context_query.cpp) walked row by row: each reader writes its count of values,
// each row answers through every glGet* type with GL 2.1 §6.1.2's conversions and no error, and
// a pname without a row is GL_INVALID_ENUM.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "lightlab/gl/context.h"
#include "lightlab/gl/current.h"

namespace lightlab::gl {
namespace {

constexpr auto kNoError = static_cast<GLenum>(GL_NO_ERROR);

double enabled(Context& c, GLenum cap) {
  QueryValue q;
  EXPECT_TRUE(c.query(cap, q)) << std::hex << cap;
  EXPECT_EQ(q.count, 1) << std::hex << cap;
  return q.v[0];
}

TEST(GlQuery, TableRowsAreSortedAndReadTheirCount) {
  const std::vector<QueryEntry>& table = Context::queryTable();
  ASSERT_FALSE(table.empty());
  Context c;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const QueryEntry& row = table[i];
    if (i > 0) {
      EXPECT_LT(table[i - 1].pname, row.pname) << "sorted, unique";
    }
    ASSERT_GE(row.count, 1) << std::hex << row.pname;
    ASSERT_LE(row.count, 16) << std::hex << row.pname;
    // The reader writes exactly out[0, count): NaN marks what it leaves alone.
    double out[17];
    std::fill(std::begin(out), std::end(out), std::nan(""));
    row.read(c, row.pname, out);
    for (int k = 0; k < 17; ++k) {
      EXPECT_EQ(std::isnan(out[k]), k >= row.count) << std::hex << row.pname << " value " << k;
    }
  }
  // The capabilities glIsEnabled knows all have a row.
  for (GLenum cap : kInertCaps) {
    EXPECT_EQ(enabled(c, cap), cap == GL_DITHER || cap == GL_MULTISAMPLE ? 1 : 0)
        << std::hex << cap;
  }
  for (GLenum cap : {GL_LIGHT0, GL_LIGHT7, GL_LIGHTING, GL_VERTEX_ARRAY, GL_SCISSOR_TEST}) {
    EXPECT_EQ(enabled(c, cap), c.isEnabled(cap) ? 1 : 0) << std::hex << cap;
  }
  EXPECT_EQ(c.getError(), kNoError);
}

TEST(GlQuery, EveryGlGetTypeAnswersEveryTableRow) {
  std::vector<unsigned char> buffer(8 * 8 * 4, 0);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  ASSERT_NE(ctx, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 8, 8));
  // Values a query leaves alone keep these marks.
  constexpr GLboolean kMarkB = 0xA5;
  constexpr GLint kMarkI = 0x5EADBEEF;
  const GLfloat kMarkF = std::nanf("");
  const GLdouble kMarkD = std::nan("");
  Context& c = *currentContext();
  auto check = [&](GLenum pname, int count) {
    GLboolean b[17];
    GLint i[17];
    GLfloat f[17];
    GLdouble d[17];
    std::fill(std::begin(b), std::end(b), kMarkB);
    std::fill(std::begin(i), std::end(i), kMarkI);
    std::fill(std::begin(f), std::end(f), kMarkF);
    std::fill(std::begin(d), std::end(d), kMarkD);
    glGetBooleanv(pname, b);
    const GLenum eb = glGetError();
    glGetIntegerv(pname, i);
    const GLenum ei = glGetError();
    glGetFloatv(pname, f);
    const GLenum ef = glGetError();
    glGetDoublev(pname, d);
    const GLenum ed = glGetError();
    const GLenum want = count > 0 ? kNoError : static_cast<GLenum>(GL_INVALID_ENUM);
    EXPECT_EQ(eb, want) << std::hex << pname;
    EXPECT_EQ(ei, want) << std::hex << pname;
    EXPECT_EQ(ef, want) << std::hex << pname;
    EXPECT_EQ(ed, want) << std::hex << pname;
    QueryValue q;
    if (count > 0) {
      ASSERT_TRUE(c.query(pname, q));
      ASSERT_EQ(q.count, count);
    }
    for (int k = 0; k < 17; ++k) {
      const bool written = k < count;
      EXPECT_EQ(b[k] != kMarkB, written) << std::hex << pname << " boolean " << k;
      EXPECT_EQ(i[k] != kMarkI, written) << std::hex << pname << " integer " << k;
      EXPECT_EQ(!std::isnan(f[k]), written) << std::hex << pname << " float " << k;
      EXPECT_EQ(!std::isnan(d[k]), written) << std::hex << pname << " double " << k;
      if (!written) continue;
      // GL 2.1 §6.1.2: booleans are value ≠ 0; colours, normals, depth values (and, as Mesa
      // returns them, matrices) map to integers linearly, other floats round.
      const double v = q.v[k];
      EXPECT_EQ(b[k], v != 0.0 ? GL_TRUE : GL_FALSE) << std::hex << pname;
      EXPECT_EQ(f[k], static_cast<GLfloat>(v)) << std::hex << pname;
      EXPECT_EQ(d[k], v) << std::hex << pname;
      const GLint asInt = q.kind == QueryValue::Kind::Normalized
                              ? static_cast<GLint>(2147483647.0 * v)
                          : q.kind == QueryValue::Kind::Float ? static_cast<GLint>(std::lround(v))
                                                              : static_cast<GLint>(v);
      EXPECT_EQ(i[k], asInt) << std::hex << pname;
    }
  };
  // A state away from the defaults, so that conversions have fractions and signs to convert.
  glColor4f(0.25f, -0.5f, 0.75f, 1.0f);
  glNormal3f(0.0f, -0.6f, 0.8f);
  glTexCoord4f(1.5f, -2.5f, 0.0f, 1.0f);
  glDepthRange(0.25, 0.75);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glMatrixMode(GL_PROJECTION);
  glRotatef(30.0f, 1.0f, 2.0f, 3.0f);
  for (const QueryEntry& row : Context::queryTable()) check(row.pname, row.count);
  // Not a state variable, a pointer (glGetPointerv's), an enum outside GL.
  for (GLenum unknown : {GLenum{0}, GLenum{GL_NORMAL_ARRAY_POINTER}, GLenum{0xFFFF}}) {
    check(unknown, 0);
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
}

// One capability table answers glEnable, glIsEnabled and glGet: every row toggles through
// glEnable/glDisable (the client arrays too, as in Mesa's compatibility context) and reads the
// same through both queries; a cap without a row is GL_INVALID_ENUM for all three.
TEST(GlQuery, EveryCapabilityIsOneRowForEnableIsEnabledAndGet) {
  const std::vector<CapabilityEntry>& caps = Context::capabilityTable();
  // 11 switches (GL_FOG and GL_TEXTURE_1D among them), 4 + 2 client arrays (the index and
  // edge-flag arrays: context_small.cpp), the 4 fragment operations' (context_fragments.cpp),
  // texgen's 4, the line stipple and the two smoothing switches (context_lines.cpp), the polygon
  // offset and stipple switches (context_polygon.cpp), the lights, the inert ones, the
  // evaluators' 2 × 9 maps and GL_AUTO_NORMAL, and the user clip planes.
  ASSERT_EQ(caps.size(), 11u + 6u + 4u + 4u + 3u + 4u + static_cast<std::size_t>(kMaxLights) +
                             std::size(kInertCaps) + 2u * kEvalAttribs + 1u +
                             static_cast<std::size_t>(kMaxClipPlanes));
  Context c;
  for (std::size_t i = 0; i < caps.size(); ++i) {
    const GLenum cap = caps[i].cap;
    if (i > 0) {
      EXPECT_LT(caps[i - 1].cap, cap) << "sorted, unique";
    }
    const bool initial = c.isEnabled(cap);
    EXPECT_EQ(enabled(c, cap), initial ? 1 : 0) << std::hex << cap;
    ASSERT_NE(caps[i].set, nullptr) << std::hex << cap;
    c.enable(cap, !initial);
    EXPECT_EQ(c.isEnabled(cap), !initial) << std::hex << cap;
    EXPECT_EQ(enabled(c, cap), initial ? 0 : 1) << std::hex << cap;
    EXPECT_EQ(c.getError(), kNoError) << std::hex << cap;
  }
  for (GLenum unknown : {GLenum{0}, GLenum{GL_FOG_COLOR}, GLenum{GL_TEXTURE_3D}}) {
    c.enable(unknown, true);
    EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_ENUM)) << std::hex << unknown;
    EXPECT_FALSE(c.isEnabled(unknown));
    EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_ENUM)) << std::hex << unknown;
  }
  c.begin(GL_POINTS);
  c.enable(GL_LIGHTING, true);
  c.end();
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

// glPointSize and glLineWidth are reported as set (they used to read 1 whatever was set); what
// is drawn is clamped to the supported ranges, Mesa's [1, 255].
TEST(GlQuery, PointAndLineSizesAreTheStateAndTheRangesWhatIsDrawn) {
  Context c;
  QueryValue q;
  c.pointSize(4.5f);
  c.lineWidth(2.0f);
  ASSERT_TRUE(c.query(GL_POINT_SIZE, q));
  EXPECT_EQ(q.v[0], 4.5);
  ASSERT_TRUE(c.query(GL_LINE_WIDTH, q));
  EXPECT_EQ(q.v[0], 2.0);
  for (GLenum range : {GL_POINT_SIZE_RANGE, GL_ALIASED_POINT_SIZE_RANGE, GL_LINE_WIDTH_RANGE,
                       GL_ALIASED_LINE_WIDTH_RANGE}) {
    ASSERT_TRUE(c.query(range, q)) << std::hex << range;
    EXPECT_EQ(q.count, 2);
    EXPECT_EQ(q.v[0], 1.0);
    EXPECT_EQ(q.v[1], 255.0);  // llvmpipe's, aliased and smooth alike
  }
  for (GLenum granularity : {GL_POINT_SIZE_GRANULARITY, GL_LINE_WIDTH_GRANULARITY}) {
    ASSERT_TRUE(c.query(granularity, q)) << std::hex << granularity;
    EXPECT_FLOAT_EQ(static_cast<float>(q.v[0]), 0.1f);
  }
  c.pointSize(0.0f);  // GL_INVALID_VALUE: the size stays
  EXPECT_EQ(c.getError(), static_cast<GLenum>(GL_INVALID_VALUE));
  ASSERT_TRUE(c.query(GL_POINT_SIZE, q));
  EXPECT_EQ(q.v[0], 4.5);
  EXPECT_EQ(c.getError(), kNoError);
}

}  // namespace
}  // namespace lightlab::gl
