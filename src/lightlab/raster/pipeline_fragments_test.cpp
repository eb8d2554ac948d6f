// The per-fragment operations (fragments.h, fixed/fragment_ops.h): blending's 8-bit arithmetic,
// the SIMD span kernel's blending and logical operation against the one-pixel path, and the
// order of the alpha test, the stencil test and the depth test.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lightlab/lighting/simd.h"
#include "lightlab/raster/pipeline.h"
#include "lightlab/raster/pipeline_test.h"

namespace lightlab::raster {
namespace {

using namespace pipeline_test;

TEST(Fragments, MulNormIsTheRoundedProductOfLevelsButFor24Pairs) {
  // 255 is odd, so a·b/255 is never a tie: the nearest level is unambiguous. llvmpipe's
  // approximation (t + (t >> 8) + 0x80) >> 8 misses it by one level in 24 pairs.
  int below = 0;
  for (std::uint32_t a = 0; a < 256; ++a) {
    for (std::uint32_t b = 0; b < 256; ++b) {
      const auto nearest = std::uint32_t(std::lround(double(a * b) / 255.0));
      const std::uint32_t m = fragment::mulNorm(a, b);
      ASSERT_TRUE(m == nearest || m + 1 == nearest) << a << " " << b;
      below += m != nearest;
      if (a == 0 || a == 255) {
        ASSERT_EQ(m, a == 0 ? 0 : b);
      }
    }
  }
  EXPECT_EQ(below, 24);
  EXPECT_EQ(fragment::mulNorm(152, 229), 136u);  // 136.502
}

TEST(Fragments, HalfAlphaRedOverBlueBlendsAsLlvmpipe) {
  Framebuffer fb(8, 8);
  Pipeline p(fb, {.threads = 1, .progress = {}, .simd = true});
  PipelineState s = stateFor(fb);
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0, kBlue);
  s.ops.blend.enabled = true;
  s.ops.blend.src = BlendFactor::SrcAlpha;
  s.ops.blend.dst = BlendFactor::OneMinusSrcAlpha;
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0, {1, 0, 0, 0.5f});
  // Alpha 0.5 is level 128 (127.5 to even); 255·128/255 = 128 and 255·127/255 = 127 (colour),
  // 128·128/255 = 64.25 → 64 plus 255·127/255 = 127 (alpha).
  EXPECT_EQ(pixel(p.framebuffer(), 3, 3), glm::u8vec4(128, 0, 127, 191));
}

// Random wide and narrow triangles under random blending and logical operations (and partly
// masked colours, which the one-pixel path alone draws): the SIMD span kernel on every target
// gives the one-pixel path's pixels.
TEST(Fragments, SimdBlendingAndLogicOpEqualTheOnePixelPath) {
  auto draw = [](bool simd) {
    Framebuffer fb(157, 133);
    Pipeline p(fb, {.threads = 2, .progress = {}, .simd = simd});
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.3f, 1.3f), c(-0.1f, 1.1f), w(0.5f, 2.0f);
    std::uniform_int_distribution<int> pick(0, 1 << 20);
    PipelineState s = stateFor(fb);
    s.depthTest = true;
    for (int i = 0; i < 1500; ++i) {
      if (i % 20 == 0) {
        FragmentOps& o = s.ops;
        o = FragmentOps{};
        o.blend.enabled = pick(rng) % 5 != 0;
        o.blend.src = BlendFactor(pick(rng) % 15);
        o.blend.dst = BlendFactor(pick(rng) % 15);
        o.blend.equation = BlendEquation(pick(rng) % 5);
        for (auto& k : o.blend.color) k = std::uint8_t(pick(rng));
        o.logicOpEnabled = pick(rng) % 4 == 0;
        o.logicOp = LogicOp(pick(rng) % 16);
        s.shadeMode = pick(rng) % 3 == 0 ? ShadeMode::Flat : ShadeMode::Smooth;
        s.colorSum = pick(rng) % 4 == 0;
        s.depthFunc = pick(rng) % 2 ? DepthFunc::LessEqual : DepthFunc(pick(rng) % 8);
        s.colorMask = glm::bvec4(true, pick(rng) % 7 != 0, true, true);
        p.setState(s);
      }
      auto vertex = [&] {
        PipelineVertex v;
        const float ww = w(rng);
        v.clip = {u(rng) * ww, u(rng) * ww, u(rng) * 0.9f * ww, ww};
        v.front = v.back = {c(rng), c(rng), c(rng), c(rng)};
        v.frontSecondary = v.backSecondary = {c(rng) * 0.3f, c(rng) * 0.3f, c(rng) * 0.3f};
        return v;
      };
      p.triangle(vertex(), vertex(), vertex());
    }
    p.flush();
    return fb;
  };
  const Framebuffer reference = draw(false);
  for (const std::int64_t t : simd::targets()) {
    const simd::ForceTarget force(t);
    const Framebuffer vectorized = draw(true);
    EXPECT_EQ(vectorized.color, reference.color) << simd::targetName(t);
    EXPECT_EQ(vectorized.depth, reference.depth) << simd::targetName(t);
  }
}

TEST(Fragments, TheAlphaTestDiscardsBeforeTheDepthWrite) {
  for (const bool simd : {false, true}) {
    Framebuffer fb(16, 16);
    Pipeline p(fb, {.threads = 1, .progress = {}, .simd = simd});
    PipelineState s = stateFor(fb);
    s.depthTest = true;
    s.ops.alphaTest = true;
    s.ops.alphaFunc = DepthFunc::Greater;
    s.ops.alphaRef = 128;
    p.setState(s);
    quad(p, -1, -1, 0, 1, -0.5f, {0, 1, 0, 0.25f});  // left: fails, no depth written
    quad(p, 0, -1, 1, 1, -0.5f, {0, 1, 0, 0.75f});   // right: passes
    s.ops.alphaTest = false;
    p.setState(s);
    quad(p, -1, -1, 1, 1, 0.5f, kRed);  // farther: shows only where the alpha test discarded
    const Framebuffer& out = p.framebuffer();
    EXPECT_EQ(pixel(out, 3, 8), glm::u8vec4(255, 0, 0, 255)) << simd;
    EXPECT_EQ(pixel(out, 12, 8), glm::u8vec4(0, 255, 0, 191)) << simd;
  }
}

TEST(Fragments, StencilOperationsFollowTheStencilAndDepthTests) {
  Framebuffer fb(16, 16);
  fb.addStencil();
  Pipeline p(fb, {.threads = 1, .progress = {}, .simd = true});
  PipelineState s = stateFor(fb);
  s.depthTest = true;
  s.ops.stencilTest = true;
  s.ops.stencilFunc = DepthFunc::Always;
  s.ops.stencilRef = 5;
  s.ops.depthPass = StencilOp::Replace;
  p.setState(s);
  p.clearStencil(1, false);
  quad(p, -1, -1, 0, 1, 0.0f, kGreen);  // left half: stencil 5, depth 0.5
  // Then everywhere, farther: passes the stencil test where the value is 1 (right half), fails
  // the depth test on the left, where the value is not 1: stencil fail there (INVERT).
  s.ops.stencilFunc = DepthFunc::Equal;
  s.ops.stencilRef = 1;
  s.ops.stencilFail = StencilOp::Invert;
  s.ops.depthFail = StencilOp::Zero;
  s.ops.depthPass = StencilOp::Incr;
  s.ops.stencilWriteMask = 0x0f;
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0.5f, kBlue);
  const Framebuffer& out = p.framebuffer();
  EXPECT_EQ(out.stencil[8 * 16 + 3], (5 & 0xf0) | (~5 & 0x0f));  // stencil fail: invert, masked
  EXPECT_EQ(out.stencil[8 * 16 + 12], 2);                        // passed both: incremented
  EXPECT_EQ(pixel(out, 3, 8), glm::u8vec4(0, 255, 0, 255));
  EXPECT_EQ(pixel(out, 12, 8), glm::u8vec4(0, 0, 255, 255));
  // A nearer quad under the same stencil test, where the value is now 2: fails everywhere on
  // the right; on the left (10), too.
  s.depthTest = false;
  s.ops.stencilFunc = DepthFunc::Equal;
  s.ops.stencilRef = 2;
  s.ops.stencilFail = StencilOp::Keep;
  s.ops.depthPass = StencilOp::Zero;
  s.ops.stencilWriteMask = 0xff;
  p.setState(s);
  quad(p, -1, -1, 1, 1, -0.5f, kRed);
  const Framebuffer& again = p.framebuffer();
  EXPECT_EQ(pixel(again, 12, 8), glm::u8vec4(255, 0, 0, 255));
  EXPECT_EQ(again.stencil[8 * 16 + 12], 0);
  EXPECT_EQ(pixel(again, 3, 8), glm::u8vec4(0, 255, 0, 255));
}

// GL_POLYGON_STIPPLE: a triangle's pixel (x, y) is drawn only where bit 31 − (x mod 32) of row
// y mod 32 is set — wide triangles (no span kernel), small ones (the narrow path), with and
// without SIMD; lines are not stippled.
TEST(Fragments, PolygonStippleMasksTrianglesInWindowCoordinates) {
  auto stipple = std::make_shared<PolygonStipple>();
  for (std::uint32_t y = 0; y < 32; ++y) stipple->rows[y] = 0x9e3779b9u * (y + 1);
  for (bool simd : {false, true}) {
    Framebuffer fb(70, 40);
    Pipeline p(fb, {.threads = 2, .progress = {}, .simd = simd});
    PipelineState s = stateFor(fb);
    s.polygonStipple = stipple;
    p.setState(s);
    quad(p, -1, -1, 1, 1, 0, kRed);
    const Framebuffer& out = p.framebuffer();
    for (int y = 0; y < out.height; ++y) {
      for (int x = 0; x < out.width; ++x) {
        const bool on = stippleCovers(*stipple, x, y);
        ASSERT_EQ(pixel(out, x, y), on ? glm::u8vec4(255, 0, 0, 255) : glm::u8vec4(0))
            << x << " " << y << " simd " << simd;
      }
    }
  }
  // Small triangles, one pixel centre each, and a line over an unset bit.
  Framebuffer fb(64, 64);
  Pipeline p(fb, {.threads = 1, .progress = {}, .simd = true});
  PipelineState s = stateFor(fb);
  s.polygonStipple = stipple;
  p.setState(s);
  int drawn = 0, expected = 0;
  for (int y = 0; y < 64; y += 3) {
    for (int x = 0; x < 64; x += 3) {
      auto ndc = [](float w) { return w / 32.0f - 1.0f; };
      p.triangle(at(ndc(float(x) + 0.2f), ndc(float(y) + 0.2f), 0, kGreen),
                 at(ndc(float(x) + 0.9f), ndc(float(y) + 0.2f), 0, kGreen),
                 at(ndc(float(x) + 0.2f), ndc(float(y) + 0.9f), 0, kGreen));
      expected += stippleCovers(*stipple, x, y);
    }
  }
  for (int y = 0; y < 64; y += 3) {
    for (int x = 0; x < 64; x += 3) drawn += pixel(p.framebuffer(), x, y).g == 255;
  }
  EXPECT_EQ(drawn, expected);
  EXPECT_GT(expected, 0);
}

// Polygon offset in the setup: a flat triangle (no slope) moves by the units term alone; a
// sloped one by factor · max(|∂z/∂x|, |∂z/∂y|) more; depths are clamped to [0, 1].
TEST(Fragments, PolygonOffsetMovesTheDepthBySlopeAndUnits) {
  Framebuffer fb(32, 32);
  Pipeline p(fb, {.threads = 1, .progress = {}, .simd = true});
  PipelineState s = stateFor(fb);
  s.depthTest = true;
  s.depthFunc = DepthFunc::Always;
  s.polygonOffset = PolygonOffset{0.0f, 1.0f / 1024.0f};
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0, kRed);  // window z 0.5
  EXPECT_NEAR(p.framebuffer().depth[5 * 32 + 7], 0.5f + 1.0f / 1024.0f, 1e-7f);
  // z from −0.5 at x = −1 to 0.5 at x = 1 over 32 pixels: window ∂z/∂x = 1/64 (the vertices
  // stay inside [0, 1] once moved, so no clamp bends the plane).
  s.polygonOffset = PolygonOffset{2.0f, 0.0f};
  p.setState(s);
  p.triangle(at(-1, -1, -0.5f, kRed), at(1, -1, 0.5f, kRed), at(-1, 1, -0.5f, kRed));
  const float plain = 0.25f + 7.5f / 64.0f;  // window z at pixel centre x = 7.5
  EXPECT_NEAR(p.framebuffer().depth[2 * 32 + 7], plain + 2.0f / 64.0f, 1e-6f);
  s.polygonOffset = PolygonOffset{0.0f, 10.0f};
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0, kRed);
  EXPECT_EQ(p.framebuffer().depth[9 * 32 + 9], 1.0f);
}

}  // namespace
}  // namespace lightlab::raster
