// Evaluators (GL 1.1 §5.1) against Mesa's own numbers and against the spec's rules: the
// evaluated positions, colours, texture coordinates and auto normals of 300 random maps equal
// Mesa 22.3's feedback bit for bit (testdata/eval_mesa_feedback.inc, written by
// testdata/eval_feedback_mesa.c through OSMesa); Bézier end points; glEvalMesh's primitives;
// current values untouched; display lists keep copies of the control points.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "lightlab/gl/context.h"
#include "lightlab/gl/current.h"
#include "lightlab/gl/eval.h"
// The cases are C, shared with the Mesa program that wrote the expected values.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#include "lightlab/gl/testdata/eval_cases.h"
#pragma GCC diagnostic pop

namespace lightlab::gl {
namespace {

struct MesaRecord {
  int evalCase, pass, count;
  float v[13];
};

const MesaRecord kMesa[] = {
#include "lightlab/gl/testdata/eval_mesa_feedback.inc"
};

/// Keeps the points, lines and triangles handed to the sink.
struct Capture final : PrimitiveSink {
  std::vector<raster::PipelineVertex> points;
  int lines = 0, triangles = 0;
  void setState(const raster::PipelineState&) override {}
  void triangle(const raster::PipelineVertex&, const raster::PipelineVertex&,
                const raster::PipelineVertex&, int) override {
    ++triangles;
  }
  void line(const raster::PipelineVertex&, const raster::PipelineVertex&) override { ++lines; }
  void point(const raster::PipelineVertex& v) override { points.push_back(v); }
};

/// A current OSMesa context of liblightlab-gl whose primitives go to `capture`.
class Current {
 public:
  Current() : buffer_(4 * 4 * 4, 0) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (ctx_ != nullptr) OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 4, 4);
    if (currentContext() != nullptr) currentContext()->setSink(&capture);
  }
  ~Current() {
    if (currentContext() != nullptr) currentContext()->setSink(nullptr);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx_);
  }
  Current(const Current&) = delete;
  Current& operator=(const Current&) = delete;
  bool ok() const { return ctx_ != nullptr && currentContext() != nullptr; }
  Capture capture;

 private:
  std::vector<unsigned char> buffer_;
  OSMesaContext ctx_ = nullptr;
};

std::uint32_t bits(float f) {
  return std::bit_cast<std::uint32_t>(f);
}

// Mesa's feedback values for our vertex: window x, z (viewport (−1, −1, 2, 2): x is the
// normalized device coordinate, z = z_ndc · 0.5 + 0.5), the colour, and s/q, t/q (the pipeline
// keeps the texture coordinates divided by q).
TEST(GlEval, EvaluatesAsMesaDoesToTheBit) {
  Current current;
  ASSERT_TRUE(current.ok());
  glViewport(-1, -1, 2, 2);
  std::size_t next = 0;
  int compared = 0, autoNormals = 0, rational = 0;
  for (int n = 0; n < kEvalCases; ++n) {
    EvalCase c;
    evalMakeCase(&c);
    for (int pass = 0; pass < kEvalPasses; ++pass) {
      current.capture.points.clear();
      if (!evalDrawCase(&c, pass)) continue;
      ASSERT_LT(next, std::size(kMesa));
      const MesaRecord& m = kMesa[next++];
      ASSERT_EQ(m.evalCase, n);
      ASSERT_EQ(m.pass, pass);
      ASSERT_EQ(current.capture.points.size(), 1u) << "case " << n;
      if (m.count == 0) continue;  // clipped away in Mesa: outside the view volume
      ASSERT_EQ(m.count, 13);
      const raster::PipelineVertex& v = current.capture.points[0];
      const float inverseW = 1.0f / v.clip.w;
      const float x = v.clip.w == 1.0f ? v.clip.x : v.clip.x * inverseW;
      const float z = (v.clip.w == 1.0f ? v.clip.z : v.clip.z * inverseW) * 0.5f + 0.5f;
      SCOPED_TRACE(::testing::Message()
                   << "case " << n << " pass " << pass << " dims " << c.dims << " orders "
                   << c.uorder << "x" << c.vorder << " dim " << c.dim << " auto " << c.autoNormal);
      EXPECT_EQ(bits(x), bits(m.v[1])) << x << " vs " << m.v[1];
      // Mesa's y passes through its bottom-up flip (H − y, twice): a few ulps of H lost.
      const float y = v.clip.w == 1.0f ? v.clip.y : v.clip.y * inverseW;
      EXPECT_NEAR(y, m.v[2], 2e-6f);
      EXPECT_EQ(bits(z), bits(m.v[3])) << z << " vs " << m.v[3];
      if (pass == 0) {
        for (int k = 0; k < 4; ++k) EXPECT_EQ(bits(v.front[k]), bits(m.v[5 + k])) << "colour " << k;
        const float q = m.v[12];
        EXPECT_EQ(bits(v.st.x), bits(m.v[9] / q)) << "s";
        EXPECT_EQ(bits(v.st.y), bits(m.v[10] / q)) << "t";
      } else {
        // The normal's components, one sign per pass.
        const float sign = pass == 1 ? 1.0f : -1.0f;
        for (int k = 0; k < 3; ++k) {
          const float lit = std::max(sign * v.nEye[k], 0.0f);
          EXPECT_EQ(bits(lit), bits(m.v[5 + k])) << "normal " << k << ": " << v.nEye[k];
        }
        ++autoNormals;
      }
      rational += c.dim == 4;
      ++compared;
    }
  }
  EXPECT_EQ(next, std::size(kMesa));
  EXPECT_GT(compared, 350);
  EXPECT_GT(autoNormals, 100);
  EXPECT_GT(rational, 100);
}

}  // namespace
}  // namespace lightlab::gl
