// Submission (draw.cpp) and the flush order (pipeline.cpp): submission order across states, more
// states than a triangle can name, many tiny draws, idempotent flushes, a bad index in a stored
// draw.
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

}  // namespace
}  // namespace lightlab::raster
