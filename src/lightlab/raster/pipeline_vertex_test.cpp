// The vertex stage (vertex.cpp, project.cpp): the SIMD projection against the scalar one; deferred
// lighting of only the vertices that drawn triangles use.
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
#include "lightlab/raster/project.h"

namespace lightlab::raster {
namespace {

using namespace pipeline_test;

// Deferred lighting's pick of the marked vertices not lit yet (project.cpp, takeMarked), on every
// target, against one byte at a time: the same indices in order, the same bytes of `done`, and
// nothing outside the range touched.
TEST(Pipeline, TakeMarkedPicksTheNeededVerticesOnce) {
  std::mt19937 rng(29);
  std::uniform_int_distribution<int> mark(0, 3), runs(0, 9);
  for (const std::int64_t target : simd::targets()) {
    const simd::ForceTarget force(target);
    for (const std::size_t n :
         {std::size_t{16}, std::size_t{64}, std::size_t{208}, std::size_t{256}}) {
      for (const std::size_t first : {std::size_t{0}, std::size_t{3}, std::size_t{16}}) {
        // Runs of the same mark, as a mesh's visible and hidden vertices come; 2 stands for any
        // other value than kNeeded (1).
        std::vector<std::uint8_t> marks(first + n + 32), done(marks.size());
        for (std::size_t v = 0; v < marks.size();) {
          const auto m = std::uint8_t(mark(rng) == 0 ? 2 : mark(rng) % 2);
          for (int k = runs(rng); k >= 0 && v < marks.size(); --k) {
            marks[v] = m, done[v] = std::uint8_t(mark(rng) == 0), ++v;
          }
        }
        std::vector<std::uint8_t> expectDone = done;
        std::vector<std::uint32_t> expect;
        for (std::size_t v = first; v < first + n; ++v) {
          if (marks[v] != 1 || done[v] != 0) continue;
          expect.push_back(std::uint32_t(v));
          expectDone[v] = 1;
        }
        std::vector<std::uint32_t> out(n + 16, 0xdeadbeefu);
        const std::size_t count =
            detail::takeMarked(marks.data(), done.data(), first, n, 1, out.data());
        const auto what = fmt::format("{}, first {}, n {}", simd::targetName(target), first, n);
        ASSERT_EQ(count, expect.size()) << what;
        EXPECT_TRUE(std::equal(expect.begin(), expect.end(), out.begin())) << what;
        EXPECT_EQ(done, expectDone) << what;
        EXPECT_EQ(out[n], 0xdeadbeefu) << what;  // (room for n; nothing past it)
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
