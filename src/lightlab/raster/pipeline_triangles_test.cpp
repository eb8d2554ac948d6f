// Triangle setup and rasterization (triangle_setup.cpp, stage.cpp, triangles.cpp, span.cpp,
// small.cpp): each SIMD path against the one it must equal, narrow and small triangles, indexed
// draws, the provoking vertex through flips and clipping.
#include "lightlab/raster/pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "lightlab/lighting/simd.h"
#include "lightlab/raster/shadow_map.h"

#include "lightlab/raster/pipeline_test.h"

namespace lightlab::raster {
namespace {

using namespace pipeline_test;

// Random triangles in perspective (w from 0.5 to 3, some crossing the near plane) under every
// depth function, flat, smooth and per-pixel (lit, textured or not), two-sided colours,
// secondary colours with and without the colour sum, some colours NaN, infinite or huge: the SIMD
// span kernels and the one-pixel path give the same bits.
TEST(Pipeline, SimdSpansEqualTheOnePixelPath) {
  auto draw = [](bool simd) {
    Framebuffer fb(203, 151);
    Pipeline p(fb, {.threads = 2, .progress = {}, .simd = simd});
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.3f, 1.3f), c(-0.2f, 1.2f), w(0.5f, 3.0f);
    const float hostile[] = {std::numeric_limits<float>::quiet_NaN(),
                             std::numeric_limits<float>::infinity(),
                             -std::numeric_limits<float>::infinity(),
                             1e30f,
                             -1e30f,
                             3e9f,
                             -3e9f};
    int made = 0;
    auto vertex = [&] {
      PipelineVertex v;
      const float ww = w(rng);
      v.clip = {u(rng) * ww, u(rng) * ww, u(rng) * ww, ww};
      v.front = {c(rng), c(rng), c(rng), c(rng)};
      if (++made % 23 == 0) {
        // Hostile colours: the 8-bit conversions must agree on NaN, ±Inf and huge values too.
        v.front[made % 4] = hostile[(made / 23) % std::size(hostile)];
      }
      v.back = {c(rng), c(rng), c(rng), 1.0f};
      v.frontSecondary = {c(rng), c(rng), c(rng)};
      v.backSecondary = {c(rng), c(rng), c(rng)};
      v.pEye = {u(rng), u(rng), u(rng) - 4.0f};
      v.nEye = {u(rng), u(rng), u(rng)};  // unnormalized: renormalized per pixel
      v.color = v.front;
      v.st = {u(rng), u(rng)};
      return v;
    };
    auto lighting = std::make_shared<LightingState>();
    lighting->lights[0].setEnabled(true);
    lighting->lights[1].setEnabled(true);
    lighting->lights[1].setPosition({1, 2, 0, 1});
    lighting->lights[1].setDiffuse({0.5f, 0.4f, 0.9f, 1});
    lighting->model.twoSide = true;
    lighting->model.localViewer = true;
    lighting->colorMaterial.enabled = true;
    auto texture =
        std::make_shared<Texture>(checkerTexture(8, 2, {255, 255, 255, 255}, {40, 90, 200, 255}));
    PipelineState s = stateFor(fb);
    fb.clearDepth(0.5f);
    for (int i = 0; i < 1200; ++i) {
      if (i % 40 == 0) {
        s.depthTest = i % 400 != 0;
        s.depthFunc = DepthFunc((i / 40) % 8);
        s.depthMask = i % 120 != 40;
        s.shadeMode = i % 200 < 60    ? ShadeMode::Flat
                      : i % 200 < 120 ? ShadeMode::PerPixel
                                      : ShadeMode::Smooth;
        s.lighting = lighting;
        s.texture = i % 240 == 80 ? texture : nullptr;
        s.twoSide = i % 80 == 0 || i % 200 == 80;
        s.colorSum = i % 160 != 0;
        p.setState(s);
      }
      p.triangle(vertex(), vertex(), vertex(), i % 3);
    }
    p.flush();
    return fb;
  };
  const Framebuffer reference = draw(false);
  std::size_t drawn = 0;
  for (const glm::u8vec4& c : reference.color) drawn += c != glm::u8vec4(0);
  EXPECT_GT(drawn, reference.color.size() / 2);  // the test draws, and over most of the frame
  // On every SIMD target this build runs here (AVX-512, AVX2, scalar).
  const std::vector<std::int64_t> targets = simd::targets();
  ASSERT_FALSE(targets.empty());
  for (const std::int64_t t : targets) {
    const simd::ForceTarget force(t);
    const Framebuffer vectorized = draw(true);
    EXPECT_EQ(vectorized.color, reference.color) << simd::targetName(t);
    EXPECT_EQ(vectorized.depth, reference.depth) << simd::targetName(t);
  }
}

// Per-pixel lit triangles written a batch at a time (textureLanes, writePlainSpan) under every
// texture the lanes take — nearest and bilinear, both fixed-point wraps, MODULATE, REPLACE and
// DECAL, RGB and RGBA — one they do not (GL_CLAMP) and none, with the separate specular colour
// summed or not: the same bits as the one-pixel path, on every SIMD target.
TEST(Pipeline, PerPixelBatchesWriteWhatTheOnePixelPathWrites) {
  Texture texture;
  texture.width = 5;
  texture.height = 3;
  for (int i = 0; i < 15; ++i) {
    texture.texels.push_back({std::uint8_t(17 * i + 3), std::uint8_t(255 - 13 * i),
                              std::uint8_t(7 * i + 1), std::uint8_t(200 - 9 * i)});
  }
  struct Case {
    bool textured;
    TextureFilter filter;
    TextureWrap wrap;
    TexEnvMode mode;
    TextureFormat format;
  };
  std::vector<Case> cases = {{false, {}, {}, {}, {}}};
  for (const TextureFilter f : {TextureFilter::Nearest, TextureFilter::Linear}) {
    for (const TextureWrap w :
         {TextureWrap::Repeat, TextureWrap::ClampToEdge, TextureWrap::Clamp}) {
      for (const TexEnvMode m : {TexEnvMode::Modulate, TexEnvMode::Replace, TexEnvMode::Decal}) {
        for (const TextureFormat t : {TextureFormat::Rgb, TextureFormat::Rgba})
          cases.push_back({true, f, w, m, t});
      }
    }
  }
  auto draw = [&](bool simd, const Case& k, bool colorSum) {
    Framebuffer fb(97, 73);
    Pipeline p(fb, {.threads = 1, .progress = {}, .simd = simd});
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f), w(0.5f, 2.0f);
    auto lighting = std::make_shared<LightingState>();
    lighting->lights[0].setEnabled(true);
    lighting->lights[1].setEnabled(true);
    lighting->lights[1].setPosition({1, 2, 0, 1});
    lighting->model.colorControl = ColorControl::SeparateSpecularColor;
    lighting->front.setSpecular({0.9f, 0.8f, 0.7f, 1.0f});
    lighting->front.setShininess(8.0f);
    lighting->colorMaterial.enabled = true;
    auto t = std::make_shared<Texture>(texture);
    t->filter = k.filter;
    t->wrapS = t->wrapT = k.wrap;
    t->format = k.format;
    PipelineState s = stateFor(fb);
    s.shadeMode = ShadeMode::PerPixel;
    s.lighting = lighting;
    s.depthTest = true;
    s.colorSum = colorSum;
    if (k.textured) s.texture = t;
    s.texEnv = k.mode;
    p.setState(s);
    for (int i = 0; i < 40; ++i) {
      PipelineVertex v[3];
      for (PipelineVertex& x : v) {
        const float ww = w(rng);
        x.clip = {u(rng) * ww, u(rng) * ww, u(rng) * 0.9f * ww, ww};
        x.pEye = {u(rng), u(rng), u(rng) - 4.0f};
        x.nEye = {u(rng), u(rng), 1.0f};
        x.color = {c(rng), c(rng), c(rng), c(rng)};
        x.st = {3.0f * u(rng), 3.0f * u(rng)};
      }
      p.triangle(v[0], v[1], v[2]);
    }
    p.flush();
    return std::pair(p.framebuffer().color, p.framebuffer().depth);
  };
  // (The specular colour adds to the picture: the sum is exercised.)
  EXPECT_NE(draw(false, cases[0], true).first, draw(false, cases[0], false).first);
  for (const Case& k : cases) {
    for (const bool colorSum : {false, true}) {
      const auto reference = draw(false, k, colorSum);
      for (const std::int64_t target : simd::targets()) {
        const simd::ForceTarget force(target);
        const auto batched = draw(true, k, colorSum);
        const std::string what = fmt::format(
            "{} textured {} filter {} wrap {} mode {} format {} sum {}", simd::targetName(target),
            k.textured, int(k.filter), int(k.wrap), int(k.mode), int(k.format), colorSum);
        EXPECT_EQ(batched.first, reference.first) << what;
        EXPECT_EQ(batched.second, reference.second) << what;
      }
    }
  }
}

// A tile's run of per-pixel triangles shares its batches of fragments (TriangleRasterizer::
// PerPixelCarry): many tiny and some wide triangles, overlapping, of both facings under two-sided
// lighting, some translucent (blending makes the order of the writes show), in runs of several
// states, give the pixels and depths of the same triangles each drawn in a flush of its own
// (which no fragment outlives) — with and without SIMD, on 1 and 2 threads.
TEST(Pipeline, PerPixelRunsShareBatchesAndKeepTheOrderOfTheWrites) {
  auto draw = [](bool flushEach, bool simd, int threads) {
    Framebuffer fb(131, 97);
    Pipeline p(fb, {.threads = threads, .progress = {}, .simd = simd});
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), c(0.0f, 1.0f);
    auto lighting = std::make_shared<LightingState>();
    lighting->lights[0].setEnabled(true);
    lighting->lights[1].setEnabled(true);
    lighting->lights[1].setPosition({1, 2, 0, 1});
    lighting->lights[1].setDiffuse({0.5f, 0.4f, 0.9f, 1});
    lighting->model.twoSide = true;
    lighting->back.setDiffuse({0.1f, 0.9f, 0.3f, 1});
    lighting->front.setSpecular({0.6f, 0.6f, 0.6f, 1});
    lighting->front.setShininess(10.0f);
    PipelineState s = stateFor(fb);
    s.shadeMode = ShadeMode::PerPixel;
    s.lighting = lighting;
    s.depthTest = true;
    s.depthFunc = DepthFunc::LessEqual;
    s.twoSide = true;
    for (int i = 0; i < 3000; ++i) {
      if (i % 500 == 0) {
        s.ops.blend.enabled = i % 1000 == 500;
        s.ops.blend.src = BlendFactor::SrcAlpha;
        s.ops.blend.dst = BlendFactor::OneMinusSrcAlpha;
        p.setState(s);
      }
      // Mostly a few pixels across (the span kernel's and the one-pixel path's sizes), one in
      // 50 across much of the frame.
      const float size = i % 50 == 0 ? 0.8f : 0.03f + 0.05f * c(rng);
      const glm::vec2 at{u(rng), u(rng)};
      PipelineVertex v[3];
      for (PipelineVertex& x : v) {
        x.clip = {at.x + size * u(rng), at.y + size * u(rng), 0.8f * u(rng), 1.0f};
        x.pEye = {u(rng), u(rng), u(rng) - 4.0f};
        x.nEye = {u(rng), u(rng), 1.0f};
        x.color = {c(rng), c(rng), c(rng), 0.3f + 0.5f * c(rng)};
      }
      p.triangle(v[0], v[1], v[2]);
      if (flushEach) p.flush();
    }
    p.flush();
    return std::pair(p.framebuffer().color, p.framebuffer().depth);
  };
  for (const bool simd : {false, true}) {
    const auto reference = draw(true, simd, 1);
    std::size_t drawn = 0;
    for (const glm::u8vec4& px : reference.first) drawn += px != glm::u8vec4(0);
    EXPECT_GT(drawn, reference.first.size() / 2);  // (the triangles cover most of the frame)
    for (const int threads : {1, 2}) {
      const auto runs = draw(false, simd, threads);
      EXPECT_EQ(runs.first, reference.first) << "simd " << simd << " threads " << threads;
      EXPECT_EQ(runs.second, reference.second) << "simd " << simd << " threads " << threads;
    }
  }
}

// Per-pixel triangles with shadow maps take visible-only shading (a depth pre-pass marks each
// pixel's last passing fragment, TileOwners, and only those are lit): random overlapping
// triangles, many drawn twice in other colours at the same depths (ties), under every depth
// function, depth test and writes on and off, scissored or not, textured or not, give the pixels
// and depths of the same draws without it — with a shadow frame whose light has no map, so that
// its lighting is the unshadowed one bit for bit — with and without SIMD, on every SIMD target.
TEST(Pipeline, VisibleOnlyShadingLeavesThePixelsOfDrawOrder) {
  auto draw = [](bool shadowFrame, bool simd) {
    Framebuffer fb(203, 151);
    Pipeline p(fb, {.threads = 2, .progress = {}, .simd = simd});
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f), w(0.5f, 2.0f);
    auto vertex = [&] {
      PipelineVertex v;
      const float ww = w(rng);
      v.clip = {u(rng) * ww, u(rng) * ww, u(rng) * 0.9f * ww, ww};
      v.front = v.back = {c(rng), c(rng), c(rng), 1.0f};
      v.pEye = {u(rng), u(rng), u(rng) - 4.0f};
      v.nEye = {u(rng), u(rng), u(rng)};
      v.color = {c(rng), c(rng), c(rng), 1.0f};
      v.st = {c(rng), c(rng)};
      return v;
    };
    auto lighting = std::make_shared<LightingState>();
    lighting->lights[0].setEnabled(true);
    lighting->lights[1].setEnabled(true);
    lighting->lights[1].setPosition({1, 2, 0, 1});
    lighting->colorMaterial.enabled = true;
    auto shadows = std::make_shared<ShadowFrame>();
    shadows->lights.resize(2);  // (no maps: visibility 1)
    auto texture =
        std::make_shared<Texture>(checkerTexture(8, 2, {255, 255, 255, 255}, {40, 90, 200, 255}));
    PipelineState s = stateFor(fb);
    s.shadeMode = ShadeMode::PerPixel;
    s.lighting = lighting;
    if (shadowFrame) s.shadows = shadows;
    fb.clearDepth(0.7f);
    for (int i = 0; i < 1600; ++i) {
      if (i % 50 == 0) {
        s.depthTest = i % 500 != 0;
        s.depthFunc = DepthFunc((i / 50) % 8);
        if (i % 100 == 0) s.depthFunc = DepthFunc::Less;
        s.depthMask = i % 150 != 50;
        s.texture = i % 300 == 100 ? texture : nullptr;
        s.scissor =
            i % 350 == 150 ? std::optional<PixelRect>(PixelRect{30, 20, 90, 70}) : std::nullopt;
        p.setState(s);
      }
      PipelineVertex a = vertex(), b = vertex(), d = vertex();
      p.triangle(a, b, d);
      if (i % 3 == 0) {  // the same triangle again, in other colours: every depth ties
        for (PipelineVertex* v : {&a, &b, &d}) v->color = {c(rng), c(rng), c(rng), 1.0f};
        p.triangle(a, b, d);
      }
    }
    p.flush();
    return fb;
  };
  const Framebuffer reference = draw(false, false);
  std::size_t drawn = 0;
  for (const glm::u8vec4& px : reference.color) drawn += px != glm::u8vec4(0);
  EXPECT_GT(drawn, reference.color.size() / 2);
  const Framebuffer scalar = draw(true, false);
  EXPECT_EQ(scalar.color, reference.color);
  EXPECT_EQ(scalar.depth, reference.depth);
  for (const std::int64_t t : simd::targets()) {
    const simd::ForceTarget force(t);
    const Framebuffer unshadowed = draw(false, true), visibleOnly = draw(true, true);
    EXPECT_EQ(visibleOnly.color, unshadowed.color) << simd::targetName(t);
    EXPECT_EQ(visibleOnly.depth, unshadowed.depth) << simd::targetName(t);
  }
}

// Visible-only shading where depths tie: a square drawn twice at one depth in two colours keeps
// the first under GL_LESS and takes the second under GL_LEQUAL, as the draws without it do.
TEST(Pipeline, VisibleOnlyShadingKeepsTheDepthTestsTies) {
  auto draw = [](bool simd, DepthFunc f, bool shadowFrame) {
    Framebuffer fb(150, 100);
    Pipeline p(fb, {.threads = 1, .progress = {}, .simd = simd});
    PipelineState s = stateFor(fb);
    s.shadeMode = ShadeMode::PerPixel;
    auto lighting = std::make_shared<LightingState>();
    lighting->lights[0].setEnabled(true);
    lighting->colorMaterial.enabled = true;
    s.lighting = lighting;
    if (shadowFrame) s.shadows = std::make_shared<ShadowFrame>();
    s.depthTest = true;
    s.depthFunc = f;
    p.setState(s);
    fb.clearDepth(1.0f);
    auto square = [&](const glm::vec4& c) {
      PipelineVertex v[4] = {at(-0.8f, -0.8f, 0.2f, c), at(0.8f, -0.8f, 0.6f, c),
                             at(0.8f, 0.8f, 0.2f, c), at(-0.8f, 0.8f, -0.3f, c)};
      for (PipelineVertex& u : v) u.nEye = {0, 0, 1};
      p.triangle(v[0], v[1], v[2]);
      p.triangle(v[0], v[2], v[3]);
    };
    square(kRed);
    square(kGreen);
    p.flush();
    return fb;
  };
  for (const bool simd : {false, true}) {
    SCOPED_TRACE(fmt::format("simd {}", simd));
    const Framebuffer less = draw(simd, DepthFunc::Less, false);
    const Framebuffer lessEqual = draw(simd, DepthFunc::LessEqual, false);
    EXPECT_GT(pixel(less, 75, 50).r, 100);       // red: the first square's
    EXPECT_GT(pixel(lessEqual, 75, 50).g, 100);  // green: the second's
    EXPECT_EQ(draw(simd, DepthFunc::Less, true).color, less.color);
    EXPECT_EQ(draw(simd, DepthFunc::LessEqual, true).color, lessEqual.color);
  }
}

// Tiny triangles over shared vertices — specks, slivers, zero areas, a few large ones and a few
// crossing the near plane — under every cull mode, both front faces, one- and two-sided colours,
// smooth and flat with either provoking vertex: the SIMD staging of small triangles keeps exactly
// the triangles the one-triangle staging keeps, in order, with its vertex order, bounds,
// coverage and colour selection, on every SIMD target.
TEST(Pipeline, SimdStagingEqualsTheOneTriangleStaging) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> at(-1.1f, 1.1f), d(-0.06f, 0.06f), c(0.0f, 1.0f),
      w(0.5f, 2.0f);
  std::vector<PipelineVertex> vertices;
  for (int cluster = 0; cluster < 1000; ++cluster) {  // six vertices around each centre
    const float x = at(rng), y = at(rng);
    for (int k = 0; k < 6; ++k) {
      const float ww = w(rng);
      PipelineVertex v;
      v.clip = {(x + d(rng)) * ww, (y + d(rng)) * ww, at(rng) * 0.9f * ww, ww};
      if (k == 5 && cluster % 50 == 0) v.clip.z = -1.5f * ww;  // beyond the near plane
      v.front = {c(rng), c(rng), c(rng), 1.0f};
      v.back = {c(rng), c(rng), c(rng), 1.0f};
      vertices.push_back(v);
    }
  }
  std::vector<std::uint32_t> indices;
  std::uniform_int_distribution<std::uint32_t> corner(0, 5), cluster(0, 999);
  for (int i = 0; i < 12000; ++i) {
    const std::uint32_t base = 6 * cluster(rng);
    std::uint32_t tri[3] = {base + corner(rng), base + corner(rng), base + corner(rng)};
    if (i % 40 == 0) tri[2] = 6 * cluster(rng);  // a large triangle
    indices.insert(indices.end(), tri, tri + 3);
  }
  auto draw = [&](bool simd, const PipelineState& state, int provoking) {
    Framebuffer fb(64, 48);
    Pipeline p(fb, {.threads = 2, .progress = {}, .simd = simd});
    p.setState(state);
    const std::span<PipelineVertex> room = p.vertexStorage(vertices.size());
    std::copy(vertices.begin(), vertices.end(), room.begin());
    p.drawStored(indices, provoking);
    const Framebuffer& out = p.framebuffer();
    return std::tuple{out.color, out.depth, p.stats().trianglesDrawn};
  };
  const std::vector<std::int64_t> targets = simd::targets();
  ASSERT_FALSE(targets.empty());
  for (const CullMode cull :
       {CullMode::None, CullMode::Back, CullMode::Front, CullMode::FrontAndBack}) {
    for (const FrontFace face : {FrontFace::CounterClockwise, FrontFace::Clockwise}) {
      for (int variant = 0; variant < 4; ++variant) {
        Framebuffer sized(64, 48);
        PipelineState s = stateFor(sized);
        s.cull = cull;
        s.frontFace = face;
        s.twoSide = variant % 2 == 1;
        s.shadeMode = variant < 2 ? ShadeMode::Smooth : ShadeMode::Flat;
        s.depthTest = true;
        s.depthFunc = DepthFunc::Always;  // the last triangle on a pixel decides it: order counts
        const int provoking = variant == 3 ? 0 : 2;
        const auto reference = draw(false, s, provoking);
        if (cull != CullMode::FrontAndBack) {
          EXPECT_GT(std::get<2>(reference), 1500u);
        }
        for (const std::int64_t t : targets) {
          const simd::ForceTarget force(t);
          const auto vectorized = draw(true, s, provoking);
          const std::string what = fmt::format("{} cull {} face {} variant {}", simd::targetName(t),
                                               int(cull), int(face), variant);
          EXPECT_EQ(std::get<2>(vectorized), std::get<2>(reference)) << what;
          EXPECT_EQ(std::get<0>(vectorized), std::get<0>(reference)) << what;
          EXPECT_EQ(std::get<1>(vectorized), std::get<1>(reference)) << what;
        }
      }
    }
  }
}

// Tiny smooth and flat triangles (the narrow path) in perspective, front- and back-facing, colours
// beyond [0, 1] and NaN: the unmasked path (for small bounds, SSE lanes per row) gives the bytes
// of the masked one (writeColor, one pixel and channel at a time) in every channel it writes, and
// the same depth.
TEST(Pipeline, NarrowTrianglesWriteTheBytesOfTheMaskedPath) {
  // (Each SIMD target also picks the instructions of the small-triangle loop: x86-64, AVX2 or
  // AVX-512.)
  for (const std::int64_t target : simd::targets()) {
    const simd::ForceTarget force(target);
    for (const ShadeMode mode : {ShadeMode::Smooth, ShadeMode::Flat}) {
      auto draw = [mode](bool masked) {
        Framebuffer fb(97, 71);
        Pipeline p(fb, {.threads = 2, .progress = {}});
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> at(-1.0f, 1.0f), d(-0.06f, 0.06f), c(-0.3f, 1.3f),
            w(0.5f, 3.0f);
        PipelineState s = stateFor(fb);
        s.shadeMode = mode;
        s.twoSide = true;
        s.colorSum = false;  // as raster::render sets it without a separate specular colour
        s.depthTest = true;
        s.colorMask = glm::bvec4(true, true, true, !masked);
        p.setState(s);
        for (int i = 0; i < 20000; ++i) {
          const float x = at(rng), y = at(rng);
          PipelineVertex v[3];
          for (PipelineVertex& u : v) {
            const float ww = w(rng);
            u.clip = {(x + d(rng)) * ww, (y + d(rng)) * ww, at(rng) * 0.5f * ww, ww};
            u.front = {c(rng), c(rng), c(rng), c(rng)};
            u.back = {c(rng), c(rng), c(rng), c(rng)};
          }
          if (i % 97 == 0) v[1].front.g = std::numeric_limits<float>::quiet_NaN();
          p.triangle(v[0], v[1], v[2]);
        }
        return std::pair(p.framebuffer().color, p.framebuffer().depth);
      };
      const auto plain = draw(false), masked = draw(true);
      EXPECT_EQ(plain.second, masked.second);  // the same depth bits
      std::size_t drawn = 0;
      for (std::size_t i = 0; i < plain.first.size(); ++i) {
        ASSERT_EQ(glm::u8vec3(plain.first[i]), glm::u8vec3(masked.first[i]))
            << "pixel " << i << " " << simd::targetName(target);
        drawn += plain.first[i] != glm::u8vec4(0);
      }
      EXPECT_GT(drawn, plain.first.size() / 2);
    }
  }
}

// Small triangles are shaded a batch at a time (detail::shadeSmall) and tested and written in
// their order; without SIMD one at a time (the narrow path). Both write the same bytes and depths
// through state changes within a batch (depth function, depth mask, scissor, flat and smooth
// shading), larger triangles and colour-masked ones between them, hostile colours, on every target
// and for one or two threads.
TEST(Pipeline, SmallTriangleBatchesDrawWhatOneAtATimeDraws) {
  for (const std::int64_t target : simd::targets()) {
    const simd::ForceTarget force(target);
    for (const int threads : {1, 2}) {
      auto draw = [threads](bool simd) {
        Framebuffer fb(83, 61);
        Pipeline p(fb, {.threads = threads, .progress = {}, .simd = simd});
        std::mt19937 rng(11);
        // Now and then a NaN, infinite or huge colour channel: the conversions agree on those too.
        const float hostile[] = {std::numeric_limits<float>::quiet_NaN(),
                                 std::numeric_limits<float>::infinity(),
                                 -std::numeric_limits<float>::infinity(), 1e30f, -3e9f};
        int made = 0;
        std::uniform_real_distribution<float> at(-1.0f, 1.0f), small(-0.05f, 0.05f),
            large(-0.4f, 0.4f), c(-0.2f, 1.2f), w(0.5f, 2.0f);
        std::uniform_int_distribution<int> pick(0, 99);
        const DepthFunc funcs[] = {DepthFunc::Less, DepthFunc::LessEqual, DepthFunc::Greater,
                                   DepthFunc::Always, DepthFunc::NotEqual};
        PipelineState s = stateFor(fb);
        s.depthTest = true;
        s.colorSum = false;
        s.twoSide = true;
        for (int i = 0; i < 12000; ++i) {
          if (pick(rng) < 4) {  // a state change now and then
            s.depthFunc = funcs[pick(rng) % 5];
            s.depthMask = pick(rng) % 4 != 0;
            s.shadeMode = pick(rng) % 3 == 0 ? ShadeMode::Flat : ShadeMode::Smooth;
            s.colorMask = glm::bvec4(true, true, true, pick(rng) % 6 != 0);
            s.scissor = pick(rng) % 3 == 0 ? std::optional<PixelRect>(PixelRect{9, 7, 50, 41})
                                           : std::nullopt;
            p.setState(s);
          }
          const bool big = pick(rng) < 3;
          const float x = at(rng), y = at(rng);
          PipelineVertex v[3];
          for (PipelineVertex& u : v) {
            const float ww = w(rng);
            const float dx = big ? large(rng) : small(rng), dy = big ? large(rng) : small(rng);
            u.clip = {(x + dx) * ww, (y + dy) * ww, at(rng) * 0.9f * ww, ww};
            u.front = {c(rng), c(rng), c(rng), c(rng)};
            if (++made % 17 == 0) u.front[made % 4] = hostile[(made / 17) % std::size(hostile)];
            u.back = {c(rng), c(rng), c(rng), c(rng)};
          }
          p.triangle(v[0], v[1], v[2]);
        }
        p.flush();
        return std::pair(p.framebuffer().color, p.framebuffer().depth);
      };
      const auto batched = draw(true), single = draw(false);
      EXPECT_EQ(batched.second, single.second) << simd::targetName(target) << " " << threads;
      std::size_t drawn = 0;
      for (std::size_t i = 0; i < batched.first.size(); ++i) {
        ASSERT_EQ(batched.first[i], single.first[i])
            << "pixel " << i << " " << simd::targetName(target) << " " << threads;
        drawn += batched.first[i] != glm::u8vec4(0);
      }
      EXPECT_GT(drawn, batched.first.size() / 2);
    }
  }
}

// Indexed triangles, copied or written in place, draw what one triangle() call per triangle draws;
// bad index lists are refused and draw nothing.
// Over several staging chunks and threads, some triangles clipped by the depth planes (their
// pieces binned where the triangle was submitted).
TEST(Pipeline, IndexedTrianglesDrawAsSeparateOnes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f);
  std::vector<PipelineVertex> vertices;
  for (int i = 0; i < 400; ++i) {
    vertices.push_back(at(u(rng), u(rng), u(rng) * 1.05f, {c(rng), c(rng), c(rng), 1}));
  }
  std::vector<std::uint32_t> indices;
  std::uniform_int_distribution<std::uint32_t> pick(0, 399);
  for (int i = 0; i < 3 * 7000; ++i) indices.push_back(pick(rng));
  bool depthTest = true;  // off: the order of submission alone decides each pixel
  auto draw = [&](int how) {
    Framebuffer fb(97, 83);
    Pipeline p(fb, {.threads = 2, .progress = {}});
    PipelineState s = stateFor(fb);
    s.depthTest = depthTest;
    p.setState(s);
    if (how == 0) {
      for (std::size_t t = 0; t < indices.size(); t += 3) {
        p.triangle(vertices[indices[t]], vertices[indices[t + 1]], vertices[indices[t + 2]], 1);
      }
    } else if (how == 1) {
      p.triangles(vertices, indices, 1);
    } else {
      const std::span<PipelineVertex> room = p.vertexStorage(vertices.size());
      std::copy(vertices.begin(), vertices.end(), room.begin());
      p.drawStored(indices, 1);
    }
    EXPECT_EQ(p.stats().trianglesIn, indices.size() / 3);
    return p.framebuffer().color;
  };
  for (const bool test : {true, false}) {
    depthTest = test;
    const Framebuffer::ColorBuffer separate = draw(0);
    EXPECT_EQ(draw(1), separate) << "depth test " << test;
    EXPECT_EQ(draw(2), separate) << "depth test " << test;
  }

  Framebuffer fb(8, 8);
  Pipeline p(fb);
  p.setState(stateFor(fb));
  const std::uint32_t outOfRange2[3] = {0, 1, 400};
  EXPECT_THROW(p.triangles(vertices, outOfRange2), std::invalid_argument);
  const std::uint32_t notTriangles[2] = {0, 1};
  EXPECT_THROW(p.triangles(vertices, notTriangles), std::invalid_argument);
  (void)p.vertexStorage(3);
  const std::uint32_t outOfRange[3] = {0, 1, 3};
  EXPECT_THROW(p.drawStored(outOfRange), std::invalid_argument);
  EXPECT_EQ(p.stats().trianglesIn, 0u);
}

// Flat shading takes the provoking vertex's colour (GL 2.1 table 2.12) whichever corner that is,
// in either winding (setup reorders a clockwise triangle) and through clipping (the pieces of a
// clipped triangle keep the original vertex's colour, as GL's flat colour is the primitive's).
TEST(Pipeline, FlatShadingTakesTheProvokingVertexThroughFlipsAndClipping) {
  const glm::vec4 colors[3] = {kRed, kGreen, kBlue};
  for (const bool clockwise : {false, true}) {
    for (const bool clipped : {false, true}) {
      for (int provoking = 0; provoking < 3; ++provoking) {
        Framebuffer fb(32, 32);
        Pipeline p(fb, {.threads = 1, .progress = {}});
        PipelineState s = stateFor(fb);
        s.shadeMode = ShadeMode::Flat;
        p.setState(s);
        // A vertex behind the near plane (z < −w) makes the triangle need clipping.
        PipelineVertex v[3] = {at(-0.9f, -0.9f, 0.0f, colors[0]), at(0.9f, -0.9f, 0.0f, colors[1]),
                               at(0.0f, 0.9f, clipped ? -3.0f : 0.0f, colors[2])};
        if (clockwise) std::swap(v[1], v[2]);
        p.triangle(v[0], v[1], v[2], provoking);
        const Framebuffer& out = p.framebuffer();
        const glm::vec4& c =
            clockwise && provoking != 0 ? colors[3 - provoking] : colors[provoking];
        const glm::u8vec4 expected(glm::round(c * 255.0f));
        int covered = 0;
        for (int y = 0; y < 32; ++y) {
          for (int x = 0; x < 32; ++x) {
            const glm::u8vec4 got = pixel(out, x, y);
            if (got == glm::u8vec4(0)) continue;
            ++covered;
            ASSERT_EQ(got, expected) << "clockwise " << clockwise << " clipped " << clipped
                                     << " provoking " << provoking << " at " << x << ", " << y;
          }
        }
        EXPECT_GT(covered, 100) << "clockwise " << clockwise << " clipped " << clipped;
        EXPECT_EQ(p.stats().trianglesDrawn, clipped ? 2u : 1u) << "clipping splits it in two";
      }
    }
  }
}

}  // namespace
}  // namespace lightlab::raster

namespace lightlab::raster {
namespace {

// Every colour channel masked (a shadow map's depth pass, a depth pre-pass) takes the
// depth-only path: the depths of the colour draw, bit for bit (a later GL_EQUAL pass must find
// them), for small, narrow and wide triangles in perspective under every depth function, and no
// colour written.
TEST(Pipeline, DepthOnlyDrawsWriteTheDepthsOfColourDraws) {
  for (const bool useSimd : {true, false}) {
    auto draw = [useSimd](bool colour) {
      Framebuffer fb(157, 113);
      Pipeline p(fb, {.threads = 2, .progress = {}, .simd = useSimd});
      p.clearColor(glm::vec4(0.25f));
      std::mt19937 rng(5);
      std::uniform_real_distribution<float> at(-1.1f, 1.1f), small(-0.03f, 0.03f),
          large(-0.6f, 0.6f), c(0.0f, 1.0f), w(0.5f, 2.5f);
      std::uniform_int_distribution<int> pick(0, 99);
      const DepthFunc funcs[] = {DepthFunc::Less,   DepthFunc::LessEqual, DepthFunc::Greater,
                                 DepthFunc::Always, DepthFunc::NotEqual,  DepthFunc::Equal};
      PipelineState s = stateFor(fb);
      s.depthTest = true;
      s.colorMask = glm::bvec4(colour);
      for (int i = 0; i < 6000; ++i) {
        if (pick(rng) < 3) {
          s.depthFunc = funcs[pick(rng) % 6];
          s.depthMask = pick(rng) % 5 != 0;
          s.shadeMode = pick(rng) % 2 == 0 ? ShadeMode::Flat : ShadeMode::Smooth;
          p.setState(s);
        }
        const int kind = pick(rng);  // small, narrow (tall and thin) or large
        const float x = at(rng), y = at(rng);
        PipelineVertex v[3];
        for (PipelineVertex& u : v) {
          const float ww = w(rng);
          const float dx = kind < 60 ? small(rng) : kind < 80 ? small(rng) * 0.5f : large(rng);
          const float dy = kind < 60 ? small(rng) : kind < 80 ? large(rng) : large(rng);
          u.clip = {(x + dx) * ww, (y + dy) * ww, at(rng) * 0.9f * ww, ww};
          u.front = u.back = {c(rng), c(rng), c(rng), 1.0f};
        }
        p.triangle(v[0], v[1], v[2]);
      }
      p.flush();
      return std::pair(p.framebuffer().color, p.framebuffer().depth);
    };
    const auto coloured = draw(true), depthOnly = draw(false);
    EXPECT_EQ(coloured.second, depthOnly.second) << "simd " << useSimd;
    std::size_t written = 0;
    for (std::size_t i = 0; i < depthOnly.first.size(); ++i) {
      ASSERT_EQ(depthOnly.first[i], glm::u8vec4(64)) << "pixel " << i;
      written += depthOnly.second[i] != 1.0f;
    }
    EXPECT_GT(written, depthOnly.second.size() / 2);
  }
}

}  // namespace
}  // namespace lightlab::raster
