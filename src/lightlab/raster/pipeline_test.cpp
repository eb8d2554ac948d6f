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

namespace lightlab::raster {
namespace {

// A vertex at NDC (x, y, z) with w = 1, lit colour `c` on both sides.
PipelineVertex at(float x, float y, float z, const glm::vec4& c) {
  PipelineVertex v;
  v.clip = {x, y, z, 1.0f};
  v.front = v.back = v.color = c;
  return v;
}

// The NDC square [x0, x1] × [y0, y1] at depth z as two counter-clockwise triangles.
void quad(Pipeline& p, float x0, float y0, float x1, float y1, float z, const glm::vec4& c) {
  p.triangle(at(x0, y0, z, c), at(x1, y0, z, c), at(x1, y1, z, c));
  p.triangle(at(x0, y0, z, c), at(x1, y1, z, c), at(x0, y1, z, c));
}

glm::u8vec4 pixel(const Framebuffer& fb, int x, int y) {
  return fb.color[std::size_t(y) * std::size_t(fb.width) + std::size_t(x)];
}

const glm::vec4 kRed(1, 0, 0, 1), kGreen(0, 1, 0, 1), kBlue(0, 0, 1, 1);

PipelineState stateFor(const Framebuffer& fb) {
  PipelineState s;
  s.viewport = {0, 0, fb.width, fb.height};
  return s;
}

TEST(Pipeline, FramebufferRejectsBadSizes) {
  EXPECT_THROW(Framebuffer(0, 4), std::invalid_argument);
  EXPECT_THROW(Framebuffer(4, 16385), std::invalid_argument);
  const Framebuffer fb(3, 2);
  EXPECT_EQ(fb.color.size(), 6u);
  EXPECT_EQ(fb.depth[5], 1.0f);
}

TEST(Pipeline, ViewportOffsetPlacesTheFullViewSquare) {
  Framebuffer fb(32, 32);
  Pipeline p(fb, {.threads = 2, .progress = {}});
  PipelineState s = stateFor(fb);
  s.viewport = {8, 4, 16, 12};
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0, kRed);
  const Framebuffer& out = p.framebuffer();
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const bool inside = x >= 8 && x < 24 && y >= 4 && y < 16;
      EXPECT_EQ(pixel(out, x, y).r, inside ? 255 : 0) << x << ", " << y;
    }
  }
}

TEST(Pipeline, ViewportLargerThanTheFramebufferIsCut) {
  Framebuffer fb(20, 10);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  s.viewport = {-20, -10, 60, 30};  // NDC [−1/3, 1/3]² covers the framebuffer exactly
  p.setState(s);
  quad(p, -1.0f / 3.0f, -1.0f / 3.0f, 1.0f / 3.0f, 1.0f / 3.0f, 0, kGreen);
  const Framebuffer& out = p.framebuffer();
  for (const glm::u8vec4& c : out.color) EXPECT_EQ(c.g, 255);
}

TEST(Pipeline, ClearHonoursTheRectangleAndTheMasks) {
  Framebuffer fb(8, 8);
  fb.clearColor(kRed);
  fb.clearColor(kGreen, PixelRect{2, 3, 4, 2});
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool inside = x >= 2 && x < 6 && y >= 3 && y < 5;
      EXPECT_EQ(pixel(fb, x, y),
                inside ? glm::u8vec4(0, 255, 0, 255) : glm::u8vec4(255, 0, 0, 255));
    }
  }
  fb.clearColor(kBlue, std::nullopt, glm::bvec4(false, false, true, false));
  EXPECT_EQ(pixel(fb, 0, 0), glm::u8vec4(255, 0, 255, 255));
  fb.clearColor(kBlue, PixelRect{-5, -5, 100, 0});  // empty: nothing
  EXPECT_EQ(pixel(fb, 0, 0), glm::u8vec4(255, 0, 255, 255));
  fb.clearDepth(0.25f, PixelRect{6, 6, 10, 10});
  EXPECT_EQ(fb.depth[7 * 8 + 7], 0.25f);
  EXPECT_EQ(fb.depth[0], 1.0f);
  fb.clearDepth(0.5f, std::nullopt, false);  // depth mask off
  EXPECT_EQ(fb.depth[0], 1.0f);
  fb.clearDepth(7.0f);  // clamped to [0, 1]
  EXPECT_EQ(fb.depth[0], 1.0f);
}

TEST(Pipeline, ClearThroughThePipelineUsesTheScissorAndFlushesFirst) {
  Framebuffer fb(8, 8);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0, kRed);  // buffered: must land before the clear
  s.scissor = PixelRect{0, 0, 4, 8};
  p.setState(s);
  p.clearColor(kGreen);
  const Framebuffer& out = p.framebuffer();
  EXPECT_EQ(pixel(out, 1, 1), glm::u8vec4(0, 255, 0, 255));
  EXPECT_EQ(pixel(out, 6, 1), glm::u8vec4(255, 0, 0, 255));
  p.clearColor(kBlue, false);  // everywhere
  EXPECT_EQ(pixel(p.framebuffer(), 6, 1), glm::u8vec4(0, 0, 255, 255));
}

// Clears of the whole framebuffer wait for the flush (each tile clears itself): what comes out is
// what clearing at once would give, over several tiles and threads, whatever follows the clear —
// draws, a later clear that replaces it, a scissored or masked clear, or the pipeline's end.
TEST(Pipeline, WholeFramebufferClearsEqualImmediateClears) {
  for (int threads : {1, 3}) {
    Framebuffer fb(150, 70);  // 3 × 2 tiles, the last ones partial
    const glm::u8vec4 junk(9, 8, 7, 6);
    std::fill(fb.color.begin(), fb.color.end(), junk);
    std::fill(fb.depth.begin(), fb.depth.end(), 0.125f);
    {
      Pipeline p(fb, {.threads = threads, .progress = {}});
      PipelineState s = stateFor(fb);
      s.depthTest = true;
      p.setState(s);
      p.clearColor(kRed, false);
      p.clearColor(kGreen);  // replaces it
      p.clearDepth(0.5f);
      quad(p, -1, -1, 0, 0, -0.5f, kBlue);  // nearer than 0.5: drawn
      quad(p, 0, 0, 1, 1, 0.5f, kRed);      // depth 0.75: hidden
      const Framebuffer& out = p.framebuffer();
      EXPECT_EQ(pixel(out, 10, 10), glm::u8vec4(0, 0, 255, 255)) << threads;
      EXPECT_EQ(pixel(out, 140, 60), glm::u8vec4(0, 255, 0, 255)) << threads;
      EXPECT_EQ(pixel(out, 140, 10), glm::u8vec4(0, 255, 0, 255)) << threads;
      EXPECT_EQ(out.depth[10 * 150 + 10], 0.25f);
      EXPECT_EQ(out.depth[60 * 150 + 140], 0.5f);
      EXPECT_EQ(std::count(out.color.begin(), out.color.end(), junk), 0);

      // A pending clear, then a scissored and a masked one before any draw.
      p.clearColor(kRed, false);
      p.clearDepth(2.0f, false);  // clamped to 1
      s.scissor = PixelRect{0, 0, 10, 10};
      p.setState(s);
      p.clearColor(kBlue);
      s.scissor.reset();
      s.colorMask = glm::bvec4(false, true, false, false);
      p.setState(s);
      p.clearColor(kGreen);
      const Framebuffer& again = p.framebuffer();
      EXPECT_EQ(pixel(again, 5, 5), glm::u8vec4(0, 255, 255, 255));
      EXPECT_EQ(pixel(again, 100, 50), glm::u8vec4(255, 255, 0, 255));
      EXPECT_EQ(std::count(again.depth.begin(), again.depth.end(), 1.0f), 150 * 70);

      p.clearColor(kBlue, false);  // then the pipeline ends without a flush
      p.clearDepth(0.0f, false);
    }
    EXPECT_EQ(std::count(fb.color.begin(), fb.color.end(), glm::u8vec4(0, 0, 255, 255)), 150 * 70);
    EXPECT_EQ(std::count(fb.depth.begin(), fb.depth.end(), 0.0f), 150 * 70);
  }
}

TEST(Pipeline, DepthMaskOffTestsButDoesNotWrite) {
  for (bool mask : {true, false}) {
    Framebuffer fb(8, 8);
    Pipeline p(fb);
    PipelineState s = stateFor(fb);
    s.depthTest = true;
    s.depthMask = mask;
    p.setState(s);
    quad(p, -1, -1, 1, 1, -0.5f, kRed);   // near
    quad(p, -1, -1, 1, 1, 0.5f, kGreen);  // far: hidden only if the near one wrote depth
    const Framebuffer& out = p.framebuffer();
    EXPECT_EQ(pixel(out, 3, 3), mask ? glm::u8vec4(255, 0, 0, 255) : glm::u8vec4(0, 255, 0, 255));
    EXPECT_EQ(out.depth[0], mask ? 0.25f : 1.0f);
  }
}

TEST(Pipeline, SubmissionOrderHoldsAcrossStateChanges) {
  Framebuffer fb(70, 70);  // several tiles
  Pipeline p(fb, {.threads = 3, .progress = {}});
  PipelineState s = stateFor(fb);
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0, kRed);
  s.shadeMode = ShadeMode::Flat;
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0, kGreen);
  s.scissor = PixelRect{60, 60, 10, 10};
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0, kBlue);
  s.scissor.reset();
  s.colorMask = glm::bvec4(true, false, false, false);
  p.setState(s);
  quad(p, -1, -1, 1, -0.5f, 0, kRed);  // adds red over the bottom quarter, keeping green
  const Framebuffer& out = p.framebuffer();
  EXPECT_EQ(pixel(out, 10, 40), glm::u8vec4(0, 255, 0, 255));
  EXPECT_EQ(pixel(out, 65, 62), glm::u8vec4(0, 0, 255, 255));
  EXPECT_EQ(pixel(out, 10, 5), glm::u8vec4(255, 255, 0, 255));
  EXPECT_EQ(pixel(out, 65, 5), glm::u8vec4(255, 255, 0, 255));
}

// A triangle names its state in 16 bits: past 65,536 distinct states in one flush the pipeline
// flushes first. 70,000 overlapping triangles under alternating states (flat and smooth, which
// draw these one-colour triangles alike) give the picture one state gives, in submission order.
TEST(Pipeline, MoreStatesThanATriangleCanNameFlushInOrder) {
  auto draw = [](bool alternate) {
    Framebuffer fb(40, 30);
    Pipeline p(fb, {.threads = 2, .progress = {}});
    PipelineState s = stateFor(fb);
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> at(-1.0f, 1.0f), c(0.0f, 1.0f);
    for (int i = 0; i < 70000; ++i) {
      s.shadeMode = alternate && i % 2 == 1 ? ShadeMode::Flat : ShadeMode::Smooth;
      p.setState(s);
      const glm::vec4 colour(c(rng), c(rng), c(rng), 1.0f);
      PipelineVertex v[3];
      const float x = at(rng), y = at(rng);
      for (PipelineVertex& u : v) {
        u.clip = {x + 0.3f * at(rng), y + 0.3f * at(rng), 0.0f, 1.0f};
        u.front = u.back = colour;
      }
      p.triangle(v[0], v[1], v[2]);
    }
    return p.framebuffer().color;
  };
  const auto one = draw(false), alternating = draw(true);
  ASSERT_EQ(one.size(), alternating.size());
  for (std::size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i], alternating[i]) << "pixel " << i;
}

TEST(Pipeline, ManyTinySubmissionsStayCheapAndExact) {
  // A GL program drawing quad by quad with glBegin/glEnd: one pixel-sized quad per pixel, each
  // under a state that differs from the one before, with a flush every 64 quads.
  Framebuffer fb(64, 64);
  Pipeline p(fb, {.threads = 4, .progress = {}});
  PipelineState s = stateFor(fb);
  const auto start = std::chrono::steady_clock::now();
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      s.texEnv = (x + y) % 2 == 0 ? TexEnvMode::Modulate : TexEnvMode::Replace;
      p.setState(s);
      const float x0 = float(x) / 32.0f - 1.0f, y0 = float(y) / 32.0f - 1.0f;
      const glm::vec4 c(float(x) / 63.0f, float(y) / 63.0f, 0.5f, 1.0f);
      quad(p, x0, y0, x0 + 1.0f / 32.0f, y0 + 1.0f / 32.0f, 0, c);
    }
    p.flush();
  }
  const Framebuffer& out = p.framebuffer();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      EXPECT_EQ(pixel(out, x, y), glm::u8vec4(std::lrint(float(x) / 63.0f * 255.0f),
                                              std::lrint(float(y) / 63.0f * 255.0f), 128, 255));
    }
  }
  EXPECT_EQ(p.stats().trianglesIn, 2u * 64u * 64u);
  EXPECT_EQ(p.stats().fragmentsShaded, 64u * 64u);
}

TEST(Pipeline, FlushIsIdempotent) {
  Framebuffer fb(16, 16);
  Pipeline p(fb);
  p.setState(stateFor(fb));
  p.triangle(at(-1, -1, 0, kRed), at(1, -1, 0, kGreen), at(0, 1, 0, kBlue));
  p.flush();
  const Framebuffer::ColorBuffer once = fb.color;
  const std::size_t fragments = p.stats().fragmentsShaded;
  p.flush();
  p.flush();
  EXPECT_EQ(fb.color, once);
  EXPECT_EQ(p.stats().fragmentsShaded, fragments);
  EXPECT_GT(fragments, 0u);
}

// A clear flushes only what was drawn: triangles that were all culled leave nothing to
// rasterize, so no flush runs and no progress is reported.
TEST(Pipeline, ClearAfterCulledTrianglesOnlyDoesNotFlush) {
  Framebuffer fb(128, 128);
  int reports = 0;
  Pipeline p(fb, {.threads = 2, .progress = [&](int, int) { ++reports; }});
  PipelineState s = stateFor(fb);
  s.cull = CullMode::Back;
  p.setState(s);
  for (int i = 0; i < 5000; ++i) {  // clockwise: back-facing, culled (and a parallel draw)
    p.triangle(at(-1, -1, 0, kRed), at(0, 1, 0, kRed), at(1, -1, 0, kRed));
  }
  std::vector<PipelineVertex> v = {at(-1, -1, 0, kRed), at(0, 1, 0, kRed), at(1, -1, 0, kRed)};
  std::vector<std::uint32_t> indices;
  for (int i = 0; i < 5000; ++i) indices.insert(indices.end(), {0, 1, 2});
  p.triangles(v, indices);
  p.clearColor(glm::vec4(0.0f), false);
  EXPECT_EQ(reports, 0);
  EXPECT_EQ(p.stats().trianglesDrawn, 0u);
  quad(p, -0.5f, -0.5f, 0.5f, 0.5f, 0.0f, kGreen);
  p.clearColor(glm::vec4(0.0f), false);
  EXPECT_EQ(reports, 4) << "one report per tile of the 2×2";
}

TEST(Pipeline, LinesAreNeverCulledAndFlatLinesTakeTheSecondVertex) {
  Framebuffer fb(16, 16);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  s.cull = CullMode::FrontAndBack;
  s.shadeMode = ShadeMode::Flat;
  p.setState(s);
  p.line(at(-1, 1.0f / 16.0f, 0, kRed), at(1, 1.0f / 16.0f, 0, kBlue));    // along row 8's centre
  p.triangle(at(-1, -1, 0, kRed), at(1, -1, 0, kRed), at(1, 1, 0, kRed));  // culled
  const Framebuffer& out = p.framebuffer();
  int covered = 0;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      if (pixel(out, x, y).a == 0) continue;
      ++covered;
      EXPECT_EQ(y, 8);
      EXPECT_EQ(pixel(out, x, y), glm::u8vec4(0, 0, 255, 255));
    }
  }
  EXPECT_EQ(covered, 16);
}

TEST(Pipeline, PointsOutsideTheViewVolumeAreClipped) {
  Framebuffer fb(16, 16);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  s.viewport = {4, 4, 8, 8};
  p.setState(s);
  p.point(at(1.1f, 0, 0, kRed));       // right of the viewport: clipped although on screen
  p.point(at(0, 0, 1.5f, kRed));       // beyond the far plane
  p.point(at(0.1f, 0.1f, 0, kGreen));  // window (8.4, 8.4): pixel (8, 8)
  const Framebuffer& out = p.framebuffer();
  int covered = 0;
  for (const glm::u8vec4& c : out.color) covered += c.a != 0;
  EXPECT_EQ(covered, 1);
  EXPECT_EQ(pixel(out, 8, 8), glm::u8vec4(0, 255, 0, 255));
}

TEST(Pipeline, HostileLinesAndPointsStayDefined) {
  Framebuffer fb(40, 30);
  Pipeline p(fb, {.threads = 2, .progress = {}});
  PipelineState s = stateFor(fb);
  s.viewport = {-32768, 32768, 16384, 16384};  // the extremes allowed
  std::mt19937 rng(3);
  const float specials[] = {0.0f,
                            -0.0f,
                            1e-30f,
                            -1e-30f,
                            1e30f,
                            -1e30f,
                            1.0f,
                            -1.0f,
                            0.5f,
                            std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN()};
  std::uniform_int_distribution<std::size_t> pick(0, std::size(specials) - 1);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  auto coordinate = [&] { return pick(rng) < 4 ? specials[pick(rng)] : u(rng); };
  for (int i = 0; i < 4000; ++i) {
    if (i == 2000) s.viewport = {0, 0, 40, 30};
    p.setState(s);
    PipelineVertex a = at(coordinate(), coordinate(), coordinate(), kRed);
    PipelineVertex b = at(coordinate(), coordinate(), coordinate(), kGreen);
    a.clip.w = coordinate();
    b.clip.w = coordinate();
    p.line(a, b);
    p.point(a);
  }
  p.flush();
  EXPECT_EQ(p.stats().linesIn, 4000u);
  EXPECT_EQ(p.stats().pointsIn, 4000u);
}

TEST(Pipeline, OutputIsIdenticalForAnyThreadCount) {
  auto draw = [](int threads) {
    Framebuffer fb(150, 130);
    Pipeline p(fb, {.threads = threads, .progress = {}});
    PipelineState s = stateFor(fb);
    s.depthTest = true;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f);
    auto vertex = [&] { return at(u(rng), u(rng), u(rng) * 0.8f, {c(rng), c(rng), c(rng), 1}); };
    for (int i = 0; i < 600; ++i) {
      if (i % 50 == 0) {
        s.depthFunc = i % 100 == 0 ? DepthFunc::Less : DepthFunc::GreaterEqual;
        s.shadeMode = i % 150 == 0 ? ShadeMode::Flat : ShadeMode::Smooth;
        p.setState(s);
      }
      if (i % 200 == 199) p.flush();
      switch (i % 3) {
        case 0:
          p.triangle(vertex(), vertex(), vertex(), i % 3);
          break;
        case 1:
          p.line(vertex(), vertex());
          break;
        default:
          p.point(vertex());
      }
    }
    p.flush();
    return fb;
  };
  const Framebuffer one = draw(1);
  for (int threads : {2, 3, 8}) {
    const Framebuffer n = draw(threads);
    EXPECT_EQ(n.color, one.color) << threads << " threads";
    EXPECT_EQ(n.depth, one.depth) << threads << " threads";
  }
}

// A draw large enough to be set up and binned on every thread, with triangles that need clipping
// among them: the same bits for any thread count.
TEST(Pipeline, LargeDrawsAreIdenticalForAnyThreadCount) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> jitter(-0.02f, 0.02f), c(0.0f, 1.0f), w(0.2f, 2.0f),
      z(-1.1f, 1.0f);
  // A jittered 100 × 90 grid over the view: neighbours make small triangles.
  std::vector<PipelineVertex> vertices(9000);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const float ww = w(rng);
    const float x = float(i % 100) / 49.5f - 1.0f + jitter(rng);
    const float y = float(i / 100) / 44.5f - 1.0f + jitter(rng);
    // About one vertex in twenty lies in front of the near plane (z < −w): clipping.
    vertices[i].clip = {x * ww, y * ww, z(rng) * ww, ww};
    vertices[i].front = {c(rng), c(rng), c(rng), 1.0f};
  }
  std::vector<std::uint32_t> indices;
  for (std::uint32_t row = 0; row + 1 < 90; ++row) {
    for (std::uint32_t col = 0; col + 1 < 100; ++col) {
      const std::uint32_t i = row * 100 + col;
      indices.insert(indices.end(), {i, i + 1, i + 101, i, i + 101, i + 100});
    }
  }
  auto draw = [&](int threads) {
    Framebuffer fb(181, 97);
    Pipeline p(fb, {.threads = threads, .progress = {}});
    PipelineState s = stateFor(fb);
    s.depthTest = true;
    p.setState(s);
    p.triangles(vertices, indices);
    EXPECT_GT(p.stats().trianglesDrawn, indices.size() / 6);
    return p.framebuffer().color;
  };
  const Framebuffer::ColorBuffer one = draw(1);
  EXPECT_EQ(draw(2), one);
  EXPECT_EQ(draw(3), one);
}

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

// The SIMD projection (pool vertices several at a time) gives what the one-vertex projection
// gives, hostile coordinates included: the same triangles survive and the same pixels result.
TEST(Pipeline, SimdProjectionEqualsTheScalarOne) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), c(0.0f, 1.0f);
  const float kHostile[] = {0.0f,
                            -0.0f,
                            1e30f,
                            -1e30f,
                            1e-30f,
                            5.0f,
                            -5.0f,
                            std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN()};
  std::uniform_int_distribution<int> hostile(0, int(std::size(kHostile)) - 1), kind(0, 9);
  std::vector<PipelineVertex> vertices;
  for (int i = 0; i < 3001; ++i) {  // not a multiple of any lane count
    glm::vec4 clip(u(rng), u(rng), u(rng), 1.0f + 0.5f * u(rng));
    switch (kind(rng)) {
      case 0:  // any one coordinate hostile
        clip[hostile(rng) % 4] = kHostile[hostile(rng)];
        break;
      case 1:  // through the near plane, or w ≤ 0
        clip.w = u(rng) * 0.3f;
        break;
      case 2:  // beyond the guard band
        clip.x *= 9.0f;
        break;
      default:
        break;
    }
    PipelineVertex v = at(0, 0, 0, {c(rng), c(rng), c(rng), 1});
    v.clip = clip;
    vertices.push_back(v);
  }
  std::vector<std::uint32_t> indices;
  std::uniform_int_distribution<std::uint32_t> pick(0, 3000);
  for (int i = 0; i < 3 * 6000; ++i) indices.push_back(pick(rng));
  for (const bool stored : {false, true}) {
    auto draw = [&](bool simd) {
      Framebuffer fb(120, 90);
      Pipeline p(fb, {.threads = 2, .progress = {}, .simd = simd});
      PipelineState s = stateFor(fb);
      s.viewport = {-7, 5, 130, 80};
      s.depthNear = 0.2f;
      s.depthFar = 0.9f;
      s.depthTest = true;
      s.depthFunc = DepthFunc::Always;  // every fragment's depth written: the last one stays
      p.setState(s);
      if (stored) {
        const std::span<PipelineVertex> room = p.vertexStorage(vertices.size());
        std::copy(vertices.begin(), vertices.end(), room.begin());
        p.projectStored(0, 1000);
        p.projectStored(1000, vertices.size());
        p.drawStored(indices);
      } else {
        p.triangles(vertices, indices);
      }
      const Framebuffer& out = p.framebuffer();
      return std::tuple{out.color, out.depth, p.stats().trianglesDrawn};
    };
    const auto scalar = draw(false), simd = draw(true);
    EXPECT_GT(std::get<2>(scalar), 100u);
    EXPECT_EQ(std::get<2>(simd), std::get<2>(scalar)) << "stored " << stored;
    EXPECT_EQ(std::get<0>(simd), std::get<0>(scalar)) << "stored " << stored;
    EXPECT_EQ(std::get<1>(simd), std::get<1>(scalar)) << "stored " << stored;  // every bit
  }
}

// A large stored draw checks its indices while staging them (on every thread): the first bad
// index is reported, nothing is drawn, and the pipeline draws the next draw as a fresh one.
TEST(Pipeline, StoredDrawWithABadIndexDrawsNothing) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), c(0.0f, 1.0f);
  std::vector<PipelineVertex> vertices;
  for (int i = 0; i < 2000; ++i) {
    vertices.push_back(at(u(rng), u(rng), u(rng) * 0.5f, {c(rng), c(rng), c(rng), 1}));
  }
  std::vector<std::uint32_t> good;
  std::uniform_int_distribution<std::uint32_t> pick(0, 1999);
  for (int i = 0; i < 3 * 9000; ++i) good.push_back(pick(rng));
  std::vector<std::uint32_t> bad = good;
  bad[3 * 7001 + 2] = 2000;  // the first bad index
  bad[3 * 8000 + 1] = 5000;
  auto store = [&](Pipeline& p) {
    const std::span<PipelineVertex> room = p.vertexStorage(vertices.size());
    std::copy(vertices.begin(), vertices.end(), room.begin());
  };
  for (const int threads : {1, 2}) {
    Framebuffer fb(64, 48), fresh(64, 48);
    Pipeline p(fb, {.threads = threads, .progress = {}}),
        q(fresh, {.threads = threads, .progress = {}});
    PipelineState s = stateFor(fb);
    s.depthTest = true;
    p.setState(s);
    q.setState(s);
    store(p);
    try {
      p.drawStored(bad);
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(), "index 21005 = 2000 is out of range: expected [0, 2000)");
    }
    EXPECT_EQ(p.stats().trianglesIn, 0u);
    EXPECT_EQ(p.framebuffer().color, Framebuffer(64, 48).color);
    store(p);
    p.drawStored(good);
    store(q);
    q.drawStored(good);
    EXPECT_EQ(p.framebuffer().color, q.framebuffer().color) << "threads " << threads;
    EXPECT_EQ(p.stats().trianglesIn, 9000u);
  }
}

// A batch of draws — many small meshes (whole draws per thread) around a large one (spread over
// the threads), states that differ in culling, facing, shading and two-sided colours, deferred
// lighting on most, some vertices beyond the near plane (clipped), more vertices than the pool
// holds at once (a flush between groups) — draws what the separate calls draw, for any thread
// count; and a bad index throws, the draws before its group staying drawn.
// Random meshes for the batch tests: mesh m has sizeOf(m) vertices scattered around a random
// centre, every nearEvery-th (from the 7th) beyond the near plane, random colours, normals (nEye)
// and, with `backs`, back colours; triangles between nearby vertices.
struct TestMesh {
  std::vector<PipelineVertex> vertices;
  std::vector<std::uint32_t> indices;
};
template <class SizeOf>
std::vector<TestMesh> randomMeshes(unsigned seed, int count, SizeOf sizeOf, std::size_t nearEvery,
                                   bool backs) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), c(0.0f, 1.0f), d(-0.08f, 0.08f);
  std::vector<TestMesh> meshes;
  for (int m = 0; m < count; ++m) {
    TestMesh mesh;
    const std::size_t n = sizeOf(m);
    const float x = u(rng), y = u(rng);
    for (std::size_t i = 0; i < n; ++i) {
      PipelineVertex v =
          at(x + d(rng) * 4.0f, y + d(rng) * 4.0f, u(rng) * 0.8f, {c(rng), c(rng), c(rng), 1});
      if (i % nearEvery == 7) v.clip.z = -1.6f;  // beyond the near plane
      if (backs) v.back = {c(rng), c(rng), c(rng), 1};
      v.nEye = {u(rng), u(rng), u(rng)};
      mesh.vertices.push_back(v);
    }
    std::uniform_int_distribution<std::uint32_t> near(0, 11);
    for (std::size_t i = 0; i + 12 < n; i += 2) {  // triangles between nearby vertices
      for (int k = 0; k < 3; ++k) mesh.indices.push_back(std::uint32_t(i) + near(rng));
    }
    meshes.push_back(std::move(mesh));
  }
  return meshes;
}

// FillVertices and FillClip over such meshes: the stored vertices are the mesh's.
struct MeshFill {
  const std::vector<TestMesh>* meshes;
  static void fill(void* context, std::size_t draw, std::size_t begin, std::size_t end,
                   std::span<PipelineVertex> storage) {
    const TestMesh& mesh = (*static_cast<const MeshFill*>(context)->meshes)[draw];
    std::copy(mesh.vertices.begin() + std::ptrdiff_t(begin),
              mesh.vertices.begin() + std::ptrdiff_t(end), storage.begin() + std::ptrdiff_t(begin));
  }
  static void clip(void* context, std::size_t draw, std::size_t begin, std::size_t end, float* x,
                   float* y, float* z, float* w) {
    EXPECT_LE(end - begin, Pipeline::kClipBlock);
    const TestMesh& mesh = (*static_cast<const MeshFill*>(context)->meshes)[draw];
    for (std::size_t i = begin; i < end; ++i) {
      const glm::vec4& p = mesh.vertices[i].clip;
      x[i - begin] = p.x, y[i - begin] = p.y, z[i - begin] = p.z, w[i - begin] = p.w;
    }
  }
};

TEST(Pipeline, BatchDrawsEqualSeparateDraws) {
  using Mesh = TestMesh;
  const std::vector<Mesh> meshes = randomMeshes(
      23, 90, [](int m) { return m == 40 ? 30000 : 2000 + 700 * std::size_t(m % 7); }, 500, true);
  // Deferred lighting: a colour from the eye-space normal.
  const Pipeline::DeferredLighting lighting{
      [](void*, std::span<PipelineVertex> storage, std::span<const std::uint32_t> vertices) {
        for (const std::uint32_t v : vertices) {
          const glm::vec3 n = storage[v].nEye * 0.5f + 0.5f;
          storage[v].front = {n, 1.0f};
          storage[v].back = {1.0f - n, 1.0f};
        }
      },
      nullptr};
  auto stateOf = [](const Framebuffer& fb, std::size_t m) {
    PipelineState s = stateFor(fb);
    s.depthTest = true;
    s.cull = m % 5 == 1 ? CullMode::Back : m % 5 == 2 ? CullMode::Front : CullMode::None;
    s.frontFace = m % 3 == 0 ? FrontFace::Clockwise : FrontFace::CounterClockwise;
    s.shadeMode = m % 4 == 3 ? ShadeMode::Flat : ShadeMode::Smooth;
    s.twoSide = m % 6 == 4;
    return s;
  };
  std::vector<Pipeline::BatchDraw> draws;
  const Framebuffer sized(160, 120);
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    draws.push_back({stateOf(sized, m),
                     meshes[m].vertices.size(),
                     meshes[m].indices,
                     int(m % 3),
                     m % 4 == 0 ? nullptr : &lighting,
                     false,
                     {},
                     {}});
  }
  using Fill = MeshFill;
  Fill fill{&meshes};
  auto separate = [&](int threads) {
    Framebuffer fb(160, 120);
    Pipeline p(fb, {.threads = threads, .progress = {}});
    for (const Pipeline::BatchDraw& draw : draws) {
      p.setState(draw.state);
      const std::span<PipelineVertex> room = p.vertexStorage(draw.vertexCount);
      Fill::fill(&fill, std::size_t(&draw - draws.data()), 0, draw.vertexCount, room);
      p.drawStored(draw.indices, draw.provoking, draw.lighting);
    }
    const PipelineStats stats = p.stats();
    return std::tuple{p.framebuffer().color, p.framebuffer().depth, stats.trianglesDrawn,
                      stats.verticesLit};
  };
  auto batched = [&](int threads) {
    Framebuffer fb(160, 120);
    Pipeline p(fb, {.threads = threads, .progress = {}});
    p.drawBatch(draws, &Fill::fill, &fill);
    const PipelineStats stats = p.stats();
    EXPECT_EQ(stats.trianglesIn, [&] {
      std::size_t n = 0;
      for (const Mesh& m : meshes) n += m.indices.size() / 3;
      return n;
    }());
    return std::tuple{p.framebuffer().color, p.framebuffer().depth, stats.trianglesDrawn,
                      stats.verticesLit};
  };
  const auto reference = separate(1);
  EXPECT_GT(std::get<2>(reference), 20000u);
  EXPECT_GT(std::get<3>(reference), 20000u);
  for (const int threads : {1, 2, 3}) {
    EXPECT_EQ(batched(threads), reference) << threads << " threads";
  }
  // Ranged draws draw the triangles of their ranges, in order, as the same draws of just those
  // triangles would, reading only the vertices they name (the others keep an earlier frame's).
  {
    std::vector<std::vector<IndexRange>> triangleRanges(draws.size()), vertexRanges(draws.size());
    std::vector<std::vector<std::uint32_t>> kept(draws.size());
    std::vector<Pipeline::BatchDraw> ranged = draws, compact = draws;
    for (std::size_t m = 0; m < draws.size(); ++m) {
      const std::size_t count = meshes[m].indices.size() / 3;
      std::vector<bool> used(meshes[m].vertices.size());
      for (std::size_t t = 0; t < count; t += 150) {  // 100 of every 150 triangles
        const auto end = std::uint32_t(std::min(count, t + 100));
        triangleRanges[m].push_back({std::uint32_t(t), end});
        for (std::size_t i = 3 * t; i < 3 * std::size_t(end); ++i) {
          kept[m].push_back(meshes[m].indices[i]);
          used[meshes[m].indices[i]] = true;
        }
      }
      for (std::uint32_t v = 0; v < used.size(); ++v) {
        if (!used[v]) continue;
        if (!vertexRanges[m].empty() && vertexRanges[m].back().end == v) {
          ++vertexRanges[m].back().end;
        } else {
          vertexRanges[m].push_back({v, v + 1});
        }
      }
      ranged[m].ranged = true;
      ranged[m].triangles = triangleRanges[m];
      ranged[m].vertices = vertexRanges[m];
      compact[m].indices = kept[m];
    }
    for (const int threads : {1, 2, 3}) {
      auto draw = [&](std::span<const Pipeline::BatchDraw> list) {
        Framebuffer fb(160, 120);
        Pipeline p(fb, {.threads = threads, .progress = {}});
        // Storage the ranged draws leave unfilled holds what an earlier frame wrote there.
        p.drawBatch(draws, &Fill::fill, &fill);
        p.clearColor(glm::vec4(0.0f), false);
        p.clearDepth(1.0f, false);
        const PipelineStats before = p.stats();
        p.drawBatch(list, &Fill::fill, &fill);
        return std::tuple{p.framebuffer().color, p.framebuffer().depth,
                          p.stats().trianglesDrawn - before.trianglesDrawn};
      };
      const auto expected = draw(compact);
      EXPECT_GT(std::get<2>(expected), 10000u);
      EXPECT_EQ(draw(ranged), expected) << threads << " threads";
    }
    // Ranges out of order or past the draw: an exception, and nothing drawn.
    ranged[3].triangles = {};
    const IndexRange past[] = {{0, 10}, {5, 20}};
    ranged[3].vertices = past;
    Framebuffer fb(160, 120);
    Pipeline p(fb, {.threads = 2, .progress = {}});
    EXPECT_THROW(p.drawBatch(ranged, &Fill::fill, &fill), std::invalid_argument);
    EXPECT_EQ(p.framebuffer().color, Framebuffer(160, 120).color);
    const IndexRange beyond[] = {{0, std::uint32_t(meshes[3].indices.size() / 3 + 1)}};
    ranged[3].vertices = {};
    ranged[3].triangles = beyond;
    EXPECT_THROW(p.drawBatch(ranged, &Fill::fill, &fill), std::invalid_argument);
    EXPECT_EQ(p.framebuffer().color, Framebuffer(160, 120).color);
  }
  // A bad index in a late small draw: the groups before it stay drawn.
  std::vector<std::uint32_t> bad = meshes[85].indices;
  bad[301] = std::uint32_t(meshes[85].vertices.size());
  draws[85].indices = bad;
  for (const int threads : {1, 2}) {
    Framebuffer fb(160, 120);
    Pipeline p(fb, {.threads = threads, .progress = {}});
    try {
      p.drawBatch(draws, &Fill::fill, &fill);
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                fmt::format("index 301 = {} is out of range: expected [0, {})",
                            meshes[85].vertices.size(), meshes[85].vertices.size()));
    }
    EXPECT_NE(p.framebuffer().color, Framebuffer(160, 120).color);  // earlier groups drawn
    draws[85].indices = meshes[85].indices;
    p.drawBatch(draws, &Fill::fill, &fill);  // and the pipeline draws on
    draws[85].indices = bad;
    EXPECT_GT(p.stats().trianglesDrawn, std::get<2>(reference));
  }
}

// BatchDraw::fillClip: draws given by their clip positions alone (lighting computing the colours
// from elsewhere) draw what the same draws filled whole draw — whole draws per thread, a large one
// spread over the threads, triangles through the near plane clipped, a flush between groups —
// for any thread count; whatever the pool records held before is never read. A fillClip draw
// without deferred lighting, or per-pixel, or textured, throws.
TEST(Pipeline, ClipOnlyDrawsEqualFilledDraws) {
  using Mesh = TestMesh;
  std::vector<Mesh> meshes = randomMeshes(
      5, 40, [](int m) { return m == 17 ? 40000 : 3000 + 900 * std::size_t(m % 5); }, 300, false);
  // Lighting from the mesh, not from the pipeline's storage: a colour from the normal.
  auto light = [](void* context, std::span<PipelineVertex> storage,
                  std::span<const std::uint32_t> vertices) {
    const Mesh& mesh = *static_cast<const Mesh*>(context);
    for (const std::uint32_t v : vertices) {
      const glm::vec3 n = mesh.vertices[v].nEye * 0.5f + 0.5f;
      storage[v].front = {n, 1.0f};
      storage[v].back = {1.0f - n, 1.0f};
    }
  };
  // The same with the front colours into `front` (DeferredLighting::lightFront).
  auto lightFront = [](void* context, std::span<PipelineVertex> storage,
                       std::span<const std::uint32_t> vertices, glm::vec4* front) {
    const Mesh& mesh = *static_cast<const Mesh*>(context);
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const glm::vec3 n = mesh.vertices[vertices[i]].nEye * 0.5f + 0.5f;
      front[i] = {n, 1.0f};
      storage[vertices[i]].back = {1.0f - n, 1.0f};
    }
  };
  std::vector<Pipeline::DeferredLighting> lighting, lightingFront;
  for (Mesh& m : meshes) {
    lighting.push_back({light, &m});
    lightingFront.push_back({light, &m, lightFront});
  }
  struct Fill : MeshFill {
    // What a clip-only draw must never read: garbage in every other member.
    static void garbage(void*, std::size_t, std::size_t begin, std::size_t end,
                        std::span<PipelineVertex> storage) {
      for (std::size_t i = begin; i < end; ++i) {
        PipelineVertex& v = storage[i];
        v.clip = {0.3f, -0.2f, 0.1f, 1.0f};
        v.front = v.back = v.color = {7.0f, -3.0f, 2.0f, 0.5f};
        v.pEye = v.nEye = glm::vec3(1e30f);
      }
    }
  } fill{{&meshes}};
  std::vector<Pipeline::BatchDraw> draws;
  const Framebuffer sized(160, 120);
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    PipelineState s = stateFor(sized);
    s.depthTest = true;
    s.cull = m % 3 == 1 ? CullMode::Back : CullMode::None;
    s.shadeMode = m % 4 == 3 ? ShadeMode::Flat : ShadeMode::Smooth;
    s.twoSide = m % 5 == 2;
    draws.push_back(
        {s, meshes[m].vertices.size(), meshes[m].indices, int(m % 3), &lighting[m], false, {}, {}});
  }
  std::vector<Pipeline::BatchDraw> clipOnly = draws;
  for (Pipeline::BatchDraw& draw : clipOnly) draw.fillClip = &Fill::clip;
  auto render = [&](int threads, std::span<const Pipeline::BatchDraw> list) {
    Framebuffer fb(160, 120);
    Pipeline p(fb, {.threads = threads, .progress = {}});
    p.drawBatch(draws, &Fill::garbage, &fill);  // the pool's records: garbage
    p.clearColor(glm::vec4(0.0f), false);
    p.clearDepth(1.0f, false);
    const PipelineStats before = p.stats();
    p.drawBatch(list, &Fill::fill, &fill);
    const PipelineStats after = p.stats();
    return std::tuple{p.framebuffer().color, p.framebuffer().depth,
                      after.trianglesDrawn - before.trianglesDrawn,
                      after.verticesLit - before.verticesLit};
  };
  const auto reference = render(1, draws);
  EXPECT_GT(std::get<2>(reference), 40000u);
  std::vector<Pipeline::BatchDraw> clipOnlyFront = clipOnly;
  for (std::size_t m = 0; m < clipOnlyFront.size(); ++m)
    clipOnlyFront[m].lighting = &lightingFront[m];
  for (const int threads : {1, 2, 3}) {
    EXPECT_EQ(render(threads, clipOnly), reference) << threads << " threads";
    EXPECT_EQ(render(threads, clipOnlyFront), reference) << threads << " threads, lightFront";
  }
  // The conditions.
  Framebuffer fb(160, 120);
  Pipeline p(fb, {.threads = 2, .progress = {}});
  std::vector<Pipeline::BatchDraw> bad(clipOnly.begin(), clipOnly.begin() + 3);
  bad[1].lighting = nullptr;
  EXPECT_THROW(p.drawBatch(bad, &Fill::fill, &fill), std::invalid_argument);
  bad[1] = clipOnly[1];
  bad[2].state.shadeMode = ShadeMode::PerPixel;
  EXPECT_THROW(p.drawBatch(bad, &Fill::fill, &fill), std::invalid_argument);
  EXPECT_EQ(p.framebuffer().color, Framebuffer(160, 120).color);  // nothing drawn
}

// Deferred lighting (drawStored with DeferredLighting) lights each vertex at most once, only
// vertices that triangles left after culling use (flat: provoking vertices, unless clipped),
// and gives the picture of the same draw with every vertex lit beforehand.
TEST(Pipeline, DeferredLightingLightsOnlyTheVerticesDrawnTrianglesUse) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f);
  constexpr std::size_t kVertices = 12000, kTriangles = 6000;  // above the parallel thresholds
  std::vector<PipelineVertex> lit;
  for (std::size_t i = 0; i < kVertices; ++i) {
    PipelineVertex v = at(u(rng), u(rng), u(rng) * 0.9f, {c(rng), c(rng), c(rng), 1});
    v.back = {c(rng), c(rng), c(rng), 1};
    v.frontSecondary = {c(rng) * 0.3f, 0, 0};
    lit.push_back(v);
  }
  std::vector<std::uint32_t> indices;
  std::uniform_int_distribution<std::uint32_t> pick(0, kVertices - 1);
  for (std::size_t i = 0; i < 3 * kTriangles; ++i) indices.push_back(pick(rng));

  // Triangles with a vertex beyond a depth plane are clipped, and culled after clipping.
  auto crossesDepth = [&](std::size_t t) {
    for (int k = 0; k < 3; ++k) {
      if (std::abs(lit[indices[3 * t + std::size_t(k)]].clip.z) > 1) return true;
    }
    return false;
  };
  // What any correct pipeline drops before lighting: triangles with every vertex beyond the
  // same depth plane, and back faces (w = 1: the NDC winding) that need no clipping.
  auto surelyDropped = [&](std::size_t t) {
    const glm::vec4 &a = lit[indices[3 * t]].clip, &b = lit[indices[3 * t + 1]].clip,
                    &d = lit[indices[3 * t + 2]].clip;
    if ((a.z > 1 && b.z > 1 && d.z > 1) || (a.z < -1 && b.z < -1 && d.z < -1)) return true;
    const float area = (b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y);
    return area <= 0.0f && !crossesDepth(t);
  };

  for (const ShadeMode mode : {ShadeMode::Smooth, ShadeMode::Flat}) {
    std::vector<bool> allowed(kVertices, false);
    for (std::size_t t = 0; t < kTriangles; ++t) {
      if (surelyDropped(t)) continue;
      for (int k = 0; k < 3; ++k) {
        if (mode == ShadeMode::Smooth || k == 2 || crossesDepth(t)) {
          allowed[indices[3 * t + std::size_t(k)]] = true;
        }
      }
    }
    for (const int threads : {1, 2}) {
      auto draw = [&](bool deferred, std::vector<std::atomic<int>>* times) {
        Framebuffer fb(131, 97);
        Pipeline p(fb, {.threads = threads, .progress = {}});
        PipelineState s = stateFor(fb);
        s.depthTest = true;
        s.cull = CullMode::Back;
        s.shadeMode = mode;
        s.colorSum = true;
        p.setState(s);
        const std::span<PipelineVertex> room = p.vertexStorage(kVertices);
        std::copy(lit.begin(), lit.end(), room.begin());
        struct Context {
          const std::vector<PipelineVertex>* lit;
          std::vector<std::atomic<int>>* times;
        } context{&lit, times};
        const Pipeline::DeferredLighting lighting{
            [](void* ctx, std::span<PipelineVertex> storage,
               std::span<const std::uint32_t> vertices) {
              const Context& k = *static_cast<const Context*>(ctx);
              for (const std::uint32_t v : vertices) {
                ++(*k.times)[v];
                PipelineVertex& out = storage[v];
                out.front = (*k.lit)[v].front;
                out.back = (*k.lit)[v].back;
                out.frontSecondary = (*k.lit)[v].frontSecondary;
                out.backSecondary = (*k.lit)[v].backSecondary;
              }
            },
            &context};
        if (deferred) {
          // Unlit: a colour that would show wherever an unlit vertex's colours were read.
          for (PipelineVertex& v : room) {
            v.front = v.back = {1, 0, 1, 1};
            v.frontSecondary = v.backSecondary = {1, 1, 1};
          }
        }
        p.drawStored(indices, 2, deferred ? &lighting : nullptr);
        EXPECT_EQ(p.stats().verticesLit,
                  deferred ? std::size_t(std::count_if(times->begin(), times->end(),
                                                       [](const auto& n) { return n > 0; }))
                           : 0u);
        return p.framebuffer().color;
      };
      std::vector<std::atomic<int>> times(kVertices);
      const Framebuffer::ColorBuffer deferredImage = draw(true, &times);
      EXPECT_EQ(deferredImage, draw(false, nullptr)) << "threads " << threads;
      int litCount = 0;
      for (std::size_t v = 0; v < kVertices; ++v) {
        EXPECT_LE(times[v].load(), 1) << "vertex " << v;
        if (times[v] > 0) {
          ++litCount;
          EXPECT_TRUE(allowed[v]) << "vertex " << v << " lit but no drawn triangle reads it (mode "
                                  << int(mode) << ", threads " << threads << ")";
        }
      }
      // Back faces are half of the random triangles: far from every vertex is lit.
      EXPECT_GT(litCount, 100);
      EXPECT_LT(std::size_t(litCount), kVertices * 9 / 10);
    }
  }
}

}  // namespace
}  // namespace lightlab::raster
