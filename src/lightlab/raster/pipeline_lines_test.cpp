// Lines and points (lines.cpp): never culled, the flat colour of a line, clipping to the view
// volume, hostile coordinates.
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

#include "lightlab/raster/pipeline_test.h"

namespace lightlab::raster {
namespace {

using namespace pipeline_test;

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

// The pixels of `out` with alpha, as (x, y) pairs in row order.
std::vector<std::pair<int, int>> coveredPixels(const Framebuffer& out) {
  std::vector<std::pair<int, int>> c;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      if (pixel(out, x, y).a != 0) c.emplace_back(x, y);
    }
  }
  return c;
}

TEST(Pipeline, WideLinesAreTheirRoundedWidthAcrossTheMinorAxis) {
  // A horizontal line along row 8's centre, 2.5 wide: round half away gives 3 rows (7–9).
  Framebuffer fb(16, 16);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  s.lineWidth = 2.5f;
  p.setState(s);
  p.line(at(-1, 1.0f / 16.0f, 0, kRed), at(1, 1.0f / 16.0f, 0, kRed));
  const auto c = coveredPixels(p.framebuffer());
  ASSERT_EQ(c.size(), 48u);
  EXPECT_EQ(c.front(), std::make_pair(0, 7));
  EXPECT_EQ(c.back(), std::make_pair(15, 9));
}

TEST(Pipeline, StippledLinesDrawThePatternsOnBitsAndStripsContinueIt) {
  // Pattern 0x00ff, factor 2: pixels 0–15 on, 16–31 off (GL 2.1 §3.4.2) along x.
  Framebuffer fb(64, 4);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  s.lineStippleFactor = 2;
  s.lineStipplePattern = 0x00ff;
  p.setState(s);
  const float y = 1.0f / 4.0f;                         // row 2's centre
  p.line(at(-1, y, 0, kRed), at(0, y, 0, kRed));       // x 0–32: on 0–15
  p.line(at(0, y, 0, kRed), at(1, y, 0, kRed), true);  // continues at 32: on 32–47
  const Framebuffer& out = p.framebuffer();
  for (int x = 0; x < 64; ++x) {
    EXPECT_EQ(pixel(out, x, 2).a != 0, x % 32 < 16) << x;
  }
  // Without continueStipple the second segment starts the pattern again (a GL_LINES segment).
  Framebuffer fb2(64, 4);
  Pipeline q(fb2);
  q.setState(s);
  q.line(at(-1, y, 0, kRed), at(-0.5f, y, 0, kRed));  // 0–16: on 0–15
  q.line(at(-0.5f, y, 0, kRed), at(1, y, 0, kRed));   // 16–64, restarted: on 16–31, 48–63
  const Framebuffer& out2 = q.framebuffer();
  for (int x = 0; x < 64; ++x) {
    EXPECT_EQ(pixel(out2, x, 2).a != 0, x < 32 || x >= 48) << x;
  }
}

TEST(Pipeline, WidePointsAreSquaresOfTheirSizeRoundedHalfDown) {
  for (const auto& [size, n] :
       {std::pair{4.0f, 4}, std::pair{2.5f, 2}, std::pair{3.4f, 3}, std::pair{0.3f, 1}}) {
    Framebuffer fb(16, 16);
    Pipeline p(fb);
    PipelineState s = stateFor(fb);
    s.pointSize = size;
    p.setState(s);
    p.point(at(0.1f, 0.1f, 0, kGreen));  // window (8.8, 8.8)
    EXPECT_EQ(coveredPixels(p.framebuffer()).size(), std::size_t(n * n)) << size;
  }
}

TEST(Pipeline, SmoothPointsAreDiscsThatKeepTheirAlphaAtTheEdge) {
  // Size 6 at a pixel centre: the disc of radius 3 (pixel centres with d ≤ 1 in radii, the
  // quad's right and top edges excluded); Mesa 22.3's coverage is 1 outside k = (1 − 1/r)².
  Framebuffer fb(16, 16);
  Pipeline p(fb);
  PipelineState s = stateFor(fb);
  s.pointSize = 6.0f;
  s.pointSmooth = true;
  p.setState(s);
  p.point(at(1.0f / 16.0f, 1.0f / 16.0f, 0, glm::vec4(1.0f, 1.0f, 1.0f, 0.25f)));  // (8.5, 8.5)
  const Framebuffer& out = p.framebuffer();
  EXPECT_EQ(pixel(out, 6, 8).a, 64);   // d = 4/9 ≥ k: coverage 1
  EXPECT_EQ(pixel(out, 8, 8).a, 115);  // the centre: 0.25 / (1 − k) = 0.45
  EXPECT_EQ(pixel(out, 11, 8).a, 0);   // on the quad's right edge: not covered
  EXPECT_EQ(pixel(out, 5, 5).a, 0);    // a corner of the quad, outside the disc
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

}  // namespace
}  // namespace lightlab::raster
