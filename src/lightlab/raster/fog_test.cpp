// Fog (fog.h): the factor's closed forms, its exp2 against the C library's, the SIMD factors
// equal to the scalar ones on every target, and fog on every rasterization path (wide and small
// triangles, flat, smooth, per-pixel, textured, lines, points) where the factor is known.
#include "lightlab/raster/fog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "lightlab/lighting/simd.h"
#include "lightlab/raster/pipeline.h"
#include "lightlab/raster/pipeline_test.h"

namespace lightlab::raster {
namespace {

using namespace pipeline_test;

Fog linearFog(float start, float end, const glm::vec4& color = glm::vec4(0.0f)) {
  Fog f;
  f.mode = FogMode::Linear;
  f.start = start;
  f.end = end;
  f.color = color;
  return f;
}

Fog expFog(FogMode mode, float density) {
  Fog f;
  f.mode = mode;
  f.density = density;
  return f;
}

TEST(Fog, TheFactorsFollowTheSpecsEquations) {
  // GL 2.1 eq. 3.25–3.27, clamped to [0, 1].
  const Fog linear = linearFog(1.0f, 5.0f);
  EXPECT_EQ(fogFactor(linear, 1.0f), 1.0f);
  EXPECT_EQ(fogFactor(linear, 3.0f), 0.5f);
  EXPECT_EQ(fogFactor(linear, 4.0f), 0.25f);
  EXPECT_EQ(fogFactor(linear, 5.0f), 0.0f);
  EXPECT_EQ(fogFactor(linear, 0.0f), 1.0f);  // nearer than start: clamped
  EXPECT_EQ(fogFactor(linear, 9.0f), 0.0f);  // beyond end
  for (const float z : {0.0f, 0.5f, 2.0f, 7.5f, 40.0f}) {
    EXPECT_NEAR(fogFactor(expFog(FogMode::Exp, 0.35f), z), std::exp(-0.35f * z), 1e-6f) << z;
    EXPECT_NEAR(fogFactor(expFog(FogMode::Exp2, 0.35f), z), std::exp(-(0.35f * z) * (0.35f * z)),
                1e-6f)
        << z;
  }
  EXPECT_EQ(fogFactor(expFog(FogMode::Exp, 0.0f), 100.0f), 1.0f);  // density 0: no fog
  // start = end (GL leaves it undefined): Mesa's f = z − end, clamped.
  EXPECT_EQ(fogFactor(linearFog(2.0f, 2.0f), 1.0f), 0.0f);
  EXPECT_EQ(fogFactor(linearFog(2.0f, 2.0f), 2.5f), 0.5f);
  EXPECT_EQ(fogFactor(linearFog(2.0f, 2.0f), 4.0f), 1.0f);
  // start > end: the factor rises with distance.
  EXPECT_EQ(fogFactor(linearFog(5.0f, 1.0f), 2.0f), 0.25f);
}

TEST(Fog, Exp2IsWithinAMillionthOfTheLibrarys) {
  for (int i = 0; i <= 126000; ++i) {
    const float x = -float(i) / 1000.0f;
    const float want = std::exp2(x);
    EXPECT_NEAR(fogExp2(x), want, 1e-6f * want) << x;
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_EQ(fogExp2(0.0f), 1.0f);
  EXPECT_EQ(fogExp2(-1.0f), 0.5f);
  EXPECT_EQ(fogExp2(std::numeric_limits<float>::quiet_NaN()), fogExp2(-126.0f));
  EXPECT_GE(fogExp2(-1000.0f), 0.0f);
  EXPECT_LT(fogExp2(-1000.0f), 1e-37f);
}

TEST(Fog, TheSimdFactorsEqualTheScalarOnesOnEveryTarget) {
  std::mt19937 rng(28);
  std::uniform_real_distribution<float> z(-60.0f, 60.0f);
  constexpr std::size_t kN = 203;  // not a multiple of any vector
  std::vector<float> zEye(kN + 64), got(kN + 64);
  for (float& v : zEye) v = z(rng);
  zEye[0] = 0.0f;
  zEye[1] = -0.0f;
  const Fog fogs[] = {linearFog(1.0f, 5.0f),       linearFog(-3.0f, 20.0f),
                      linearFog(4.0f, 4.0f),       expFog(FogMode::Exp, 0.35f),
                      expFog(FogMode::Exp, 3.0f),  expFog(FogMode::Exp2, 0.05f),
                      expFog(FogMode::Exp2, 1.5f), expFog(FogMode::Exp, 0.0f)};
  const std::vector<std::int64_t> targets = simd::targets();
  ASSERT_FALSE(targets.empty());
  for (const std::int64_t t : targets) {
    const simd::ForceTarget force(t);
    for (const Fog& fog : fogs) {
      const FogConstants c(fog);
      fogFactors(c, zEye.data(), kN, got.data());
      for (std::size_t i = 0; i < kN; ++i) {
        ASSERT_EQ(got[i], fogFactor(c, std::fabs(zEye[i])))
            << simd::targetName(t) << " mode " << int(fog.mode) << " z " << zEye[i];
      }
    }
  }
}

// A vertex at NDC (x, y, 0) whose eye-space z is zEye.
PipelineVertex eyeAt(float x, float y, float zEye, const glm::vec4& c) {
  PipelineVertex v = at(x, y, 0.0f, c);
  v.pEye = {x, y, zEye};
  v.nEye = {0.0f, 0.0f, 1.0f};
  return v;
}

// Every path at z_eye = −4 under linear fog from 1 to 5: f = 1/4, so colour (0.8, 0.4, 0, 1)
// over fog colour (0, 0.4, 1, 0.5) gives (0.2, 0.4, 0.75, 1): bytes (51, 102, 191, 255).
TEST(Fog, EveryPathBlendsTheColourTowardTheFogColour) {
  const glm::vec4 colour(0.8f, 0.4f, 0.0f, 1.0f);
  const glm::u8vec4 want(51, 102, 191, 255);
  enum class Path { Wide, Small, Flat, Textured, Line, Point };
  for (const bool simd : {true, false}) {
    for (const Path path :
         {Path::Wide, Path::Small, Path::Flat, Path::Textured, Path::Line, Path::Point}) {
      Framebuffer fb(64, 64);
      PipelineOptions options;
      options.simd = simd;
      Pipeline p(fb, options);
      PipelineState s = stateFor(fb);
      s.fog = linearFog(1.0f, 5.0f, {0.0f, 0.4f, 1.0f, 0.5f});
      if (path == Path::Flat) s.shadeMode = ShadeMode::Flat;
      if (path == Path::Textured) {
        auto white = std::make_shared<Texture>();
        white->width = white->height = 1;
        white->texels = {glm::u8vec4(255)};
        s.texture = white;  // modulate by white: the colour itself
      }
      p.setState(s);
      const float z = -4.0f;
      int x = 32, y = 32;  // a pixel the primitive covers
      switch (path) {
        case Path::Small:  // a 2-pixel triangle: the narrow path's mask
          p.triangle(eyeAt(0.0f, 0.0f, z, colour), eyeAt(0.07f, 0.0f, z, colour),
                     eyeAt(0.0f, 0.07f, z, colour));
          break;
        case Path::Line:
          p.line(eyeAt(-1.0f, 1.0f / 64.0f, z, colour), eyeAt(1.0f, 1.0f / 64.0f, z, colour));
          break;
        case Path::Point:
          p.point(eyeAt(1.0f / 64.0f, 1.0f / 64.0f, z, colour));
          break;
        default:
          p.triangle(eyeAt(-1, -1, z, colour), eyeAt(1, -1, z, colour), eyeAt(1, 1, z, colour));
          x = 48, y = 16;
          break;
      }
      const Framebuffer& out = p.framebuffer();
      EXPECT_EQ(pixel(out, x, y), want) << "path " << int(path) << " simd " << simd;
    }
  }
}

// GL 2.1 §3.9–3.10: the colour sum is clamped, then fogged. Primary (0.8, 0.4, 0) plus
// secondary (0.6, 0, 0) is red 1.4, clamped to 1; f = 1/4 over fog colour (0, 0.4, 1) gives red
// 0.25 (64), not the 0.35 (89) of fogging the unclamped sum (Mesa 22.3's order: docs/gl.md).
TEST(Fog, TheColourSumIsClampedBeforeFog) {
  Framebuffer fb(16, 16);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  s.fog = linearFog(1.0f, 5.0f, {0.0f, 0.4f, 1.0f, 0.5f});
  p.setState(s);
  PipelineVertex v[3] = {eyeAt(-1, -1, -4.0f, {0.8f, 0.4f, 0.0f, 1.0f}),
                         eyeAt(1, -1, -4.0f, {0.8f, 0.4f, 0.0f, 1.0f}),
                         eyeAt(1, 1, -4.0f, {0.8f, 0.4f, 0.0f, 1.0f})};
  for (PipelineVertex& u : v) u.frontSecondary = {0.6f, 0.0f, 0.0f};
  p.triangle(v[0], v[1], v[2]);
  EXPECT_EQ(pixel(p.framebuffer(), 12, 4), glm::u8vec4(64, 102, 191, 255));
}

// Per-pixel lighting: beyond the fog's end every fragment takes the fog colour, and nearer than
// its start it is the unfogged colour, in the SIMD batches and one fragment at a time.
TEST(Fog, PerPixelFragmentsAreFoggedToo) {
  auto lighting = std::make_shared<LightingState>();
  lighting->lights[0].setEnabled(true);
  const glm::vec4 fogColour(0.0f, 0.4f, 1.0f, 0.5f);
  auto draw = [&](float zEye, std::optional<Fog> fog, bool simd) {
    Framebuffer fb(64, 64);
    PipelineOptions options;
    options.simd = simd;
    Pipeline p(fb, options);
    PipelineState s = stateFor(fb);
    s.shadeMode = ShadeMode::PerPixel;
    s.lighting = lighting;
    s.fog = fog;
    p.setState(s);
    const glm::vec4 c(0.8f, 0.4f, 0.2f, 1.0f);
    p.triangle(eyeAt(-1, -1, zEye, c), eyeAt(1, -1, zEye, c), eyeAt(1, 1, zEye, c));
    p.triangle(eyeAt(-1, -1, zEye, c), eyeAt(1, 1, zEye, c), eyeAt(-1, 1, zEye, c));
    return p.framebuffer().color;
  };
  for (const bool simd : {true, false}) {
    const auto fogged = draw(-9.0f, linearFog(1.0f, 5.0f, fogColour), simd);
    for (const glm::u8vec4& c : fogged) ASSERT_EQ(c, glm::u8vec4(0, 102, 255, 255)) << simd;
    const auto clear = draw(-0.5f, linearFog(1.0f, 5.0f, fogColour), simd);
    EXPECT_EQ(clear, draw(-0.5f, std::nullopt, simd)) << simd;
  }
}

// Random fogged triangles of every shading, large and small, textured or not, lines and points,
// drawn with SIMD on every target and one pixel at a time: the same bits.
TEST(Fog, SimdAndOnePixelPathsAgreeBitForBit) {
  auto draw = [](bool simd) {
    Framebuffer fb(160, 120);
    PipelineOptions options;
    options.simd = simd;
    options.threads = 2;
    Pipeline p(fb, options);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f), d(0.0f, 0.6f);
    auto vertex = [&] {
      PipelineVertex v;
      const float w = 0.5f + c(rng);
      v.clip = {u(rng) * w, u(rng) * w, u(rng) * 0.9f * w, w};
      v.front = v.back = v.color = {c(rng), c(rng), c(rng), 1.0f};
      v.frontSecondary = {c(rng), c(rng), c(rng)};
      v.pEye = {u(rng), u(rng), -1.0f - 6.0f * c(rng)};
      v.nEye = {u(rng), u(rng), 1.0f};
      v.st = {u(rng), u(rng)};
      return v;
    };
    auto lighting = std::make_shared<LightingState>();
    lighting->lights[0].setEnabled(true);
    auto texture =
        std::make_shared<Texture>(checkerTexture(8, 2, {255, 255, 255, 255}, {40, 90, 200, 255}));
    PipelineState s = stateFor(fb);
    s.depthTest = true;
    for (int i = 0; i < 600; ++i) {
      if (i % 50 == 0) {
        Fog fog;
        fog.mode = FogMode(i / 50 % 3);
        fog.density = d(rng);
        fog.start = 6.0f * c(rng);
        fog.end = 1.0f + 6.0f * c(rng);
        fog.color = {c(rng), c(rng), c(rng), c(rng)};
        s.fog = fog;
        s.shadeMode = ShadeMode(i / 150 % 3);
        s.lighting = lighting;
        s.texture = i % 100 == 50 ? texture : nullptr;
        s.colorSum = i % 150 == 0;  // without it smooth small triangles batch (i = 200)
        p.setState(s);
      }
      p.triangle(vertex(), vertex(), vertex(), i % 3);
      // And small ones (the small-triangle batches, the narrow path), some facing away.
      PipelineVertex a = vertex(), b = vertex(), third = vertex();
      a.clip.z = -0.99f * a.clip.w;  // in front of the large ones
      b.clip = a.clip + glm::vec4(0.04f * u(rng), 0.04f * u(rng), 0.0f, 0.0f);
      third.clip = a.clip + glm::vec4(0.04f * u(rng), 0.04f * u(rng), 0.0f, 0.0f);
      p.triangle(a, b, third, i % 3);
      if (i % 7 == 0) p.line(vertex(), vertex());
      if (i % 5 == 0) p.point(vertex());
    }
    return Framebuffer(p.framebuffer());
  };
  const Framebuffer reference = draw(false);
  for (const std::int64_t t : simd::targets()) {
    const simd::ForceTarget force(t);
    EXPECT_EQ(draw(true).color, reference.color) << simd::targetName(t);
  }
}

}  // namespace
}  // namespace lightlab::raster
