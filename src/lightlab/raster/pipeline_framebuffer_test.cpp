// The pipeline's framebuffer end (framebuffer.cpp, fragments.h, the tile loop's pending clears):
// sizes, the viewport's placement and cut, clears under the scissor and masks, the depth mask.
#include "lightlab/raster/pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "lightlab/lighting/simd.h"

#include "lightlab/raster/pipeline_test.h"

namespace lightlab::raster {
namespace {

using namespace pipeline_test;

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

}  // namespace
}  // namespace lightlab::raster

namespace lightlab::raster {
namespace {

using namespace pipeline_test;

// Pixel rectangles (glDrawPixels, glBitmap) share the fragment stage and the submission order
// with the primitives: depth test and mask, scissor, colour masks, coverage; outside the
// framebuffer nothing is written; bad arrays throw.
TEST(Pipeline, PixelRectanglesGoThroughTheFragmentStageInOrder) {
  Framebuffer fb(100, 70);  // two tiles across, two up: rectangles span tile borders
  Pipeline p(fb, {.threads = 2, .progress = {}});
  PipelineState s = stateFor(fb);
  s.depthTest = true;
  p.setState(s);
  quad(p, -1, -1, 1, 1, 0.0f, kRed);  // window z 0.5 everywhere
  auto r = std::make_shared<PixelFragments>();
  r->x = 50, r->y = 30, r->width = 40, r->height = 20;
  r->colors.assign(800, kGreen);
  r->depths.assign(800, 0.25f);
  for (int i = 0; i < 40; ++i) r->depths[std::size_t(10 * 40 + i)] = 0.75f;  // row 10: behind
  r->covered.assign(800, 1);
  r->covered[0] = 0;
  p.pixels(r);
  auto masked = std::make_shared<PixelFragments>();
  masked->x = -5, masked->y = 60, masked->width = 20, masked->height = 30;  // partly outside
  masked->color = kBlue;
  masked->z = 0.0f;
  s.colorMask = glm::bvec4(false, false, true, true);
  s.scissor = PixelRect{0, 0, 10, 65};
  p.setState(s);
  p.pixels(masked);
  const Framebuffer& out = p.framebuffer();
  EXPECT_EQ(pixel(out, 50, 30), glm::u8vec4(255, 0, 0, 255)) << "not covered";
  EXPECT_EQ(pixel(out, 51, 30), glm::u8vec4(0, 255, 0, 255));
  EXPECT_EQ(out.depth[30 * 100 + 51], 0.25f);
  EXPECT_EQ(pixel(out, 70, 40), glm::u8vec4(255, 0, 0, 255)) << "failed the depth test";
  EXPECT_EQ(pixel(out, 89, 49), glm::u8vec4(0, 255, 0, 255));
  EXPECT_EQ(pixel(out, 90, 49), glm::u8vec4(255, 0, 0, 255)) << "right of the rectangle";
  EXPECT_EQ(pixel(out, 0, 60), glm::u8vec4(255, 0, 255, 255)) << "red kept, blue written";
  EXPECT_EQ(pixel(out, 9, 64), glm::u8vec4(255, 0, 255, 255));
  EXPECT_EQ(pixel(out, 10, 64), glm::u8vec4(255, 0, 0, 255)) << "outside the scissor box";
  EXPECT_EQ(pixel(out, 5, 65), glm::u8vec4(255, 0, 0, 255)) << "outside the scissor box";
  auto bad = std::make_shared<PixelFragments>();
  bad->width = 2, bad->height = 2;
  bad->colors.resize(3);
  EXPECT_THROW(p.pixels(bad), std::invalid_argument);
}

}  // namespace
}  // namespace lightlab::raster
