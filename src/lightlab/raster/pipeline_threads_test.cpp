// Binning and the tile loop (bins.cpp, tiles.cpp): the same bytes for any thread count, for small
// and for large draws.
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

// Binning on every thread, each thread's part into a bin set of its own (bins.cpp): the sets
// join in submission order, also when lines and points (binned at once) come between two large
// draws in one flush. Blended, without the depth test: every change of order shows.
TEST(Pipeline, BinSetsKeepSubmissionOrder) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> u(-1.1f, 1.1f), size(0.01f, 0.08f), c(0.0f, 1.0f);
  auto mesh = [&](std::size_t count) {
    std::vector<PipelineVertex> v;
    for (std::size_t i = 0; i < count; ++i) {
      // Every 50th triangle spans many tiles; every 200th reaches in front of the near plane.
      const float x = u(rng), y = u(rng), r = i % 50 == 0 ? 0.9f : size(rng);
      const float z = i % 200 == 0 ? -1.6f : 0.0f;
      const glm::vec4 colour{c(rng), c(rng), c(rng), 0.5f};
      for (const glm::vec2 d : {glm::vec2{0, 0}, glm::vec2{r, 0}, glm::vec2{0, r}}) {
        PipelineVertex p;
        p.clip = {x + d.x, y + d.y, z + d.x, 1.0f};
        p.front = colour;
        v.push_back(p);
      }
    }
    return v;
  };
  const std::vector<PipelineVertex> first = mesh(9000), second = mesh(7000);
  std::vector<std::uint32_t> indices(first.size());
  for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = std::uint32_t(i);
  auto draw = [&](int threads) {
    Framebuffer fb(200, 150);  // 4 × 3 tiles
    Pipeline p(fb, {.threads = threads, .progress = {}});
    PipelineState s = stateFor(fb);
    s.ops.blend.enabled = true;
    s.ops.blend.src = BlendFactor::SrcAlpha;
    s.ops.blend.dst = BlendFactor::OneMinusSrcAlpha;
    s.lineWidth = 3.0f;
    s.pointSize = 5.0f;
    p.setState(s);
    p.triangles(first, indices);
    p.line(at(-1, -0.9f, 0, {1, 1, 1, 0.5f}), at(1, 0.8f, 0, {0, 0, 1, 0.5f}));
    p.point(at(0.1f, 0.2f, 0, {1, 0, 0, 0.5f}));
    p.triangles(second, std::span(indices).first(second.size()));
    p.triangles(first, indices);
    p.flush();
    EXPECT_GT(p.stats().trianglesDrawn, 20000u);  // of 25000
    return p.framebuffer().color;
  };
  const Framebuffer::ColorBuffer one = draw(1);
  for (int threads : {2, 3, 4}) EXPECT_EQ(draw(threads), one) << threads << " threads";
}

}  // namespace
}  // namespace lightlab::raster
