// Batch draws (draw.cpp's drawBatch): batches against separate draws, clip-only fills against
// filled vertices.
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
                       std::span<const std::uint32_t> vertices, float* front, std::size_t stride) {
    const Mesh& mesh = *static_cast<const Mesh*>(context);
    for (const std::uint32_t v : vertices) {
      const glm::vec3 n = mesh.vertices[v].nEye * 0.5f + 0.5f;
      float* const to = front + v * stride;
      to[0] = n.x, to[1] = n.y, to[2] = n.z, to[3] = 1.0f;
      storage[v].back = {1.0f - n, 1.0f};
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

}  // namespace
}  // namespace lightlab::raster
