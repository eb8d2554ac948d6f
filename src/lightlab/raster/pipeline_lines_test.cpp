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
