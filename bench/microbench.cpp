// lightlab-microbench: Google Benchmark microbenchmarks of the renderer's stages, each reporting
// items per second — vertex lighting (shadeBatch, per light type), triangle submission
// (Pipeline::triangle: clipping, setup, binning), rasterization with fragment shading
// (Pipeline::flush of a prepared batch), cluster culling (cullClusters), whole frames
// (Renderer::render, quick scenes) and the ray tracer's bench frame in CPU time (trace::render).
// Run with e.g. --benchmark_min_time=0.01 for a quick pass.
#include <benchmark/benchmark.h>
#include <algorithm>

#include <cmath>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "bench_scenes.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/lighting/simd.h"
#include "lightlab/raster/pipeline.h"
#include "lightlab/render/render.h"
#include "lightlab/trace/trace.h"

namespace lightlab::bench {
namespace {

constexpr std::size_t kVertices = 4096;

enum LightSet { kDirectional, kPoint, kSpot, kMixed8, kMixed8LocalViewer };

// benchLights cycles point, spot, directional: pick one of each kind, or the first eight.
LightingState lightingFor(LightSet set) {
  const std::vector<Light> all = benchLights(8, -5.0f);
  LightingState s(0);
  switch (set) {
    case kPoint:
      s.lights = {all[0]};
      break;
    case kSpot:
      s.lights = {all[1]};
      break;
    case kDirectional:
      s.lights = {all[2]};
      break;
    case kMixed8:
    case kMixed8LocalViewer:
      s.lights = all;
      break;
  }
  s.model.localViewer = set == kMixed8LocalViewer;
  s.front.setDiffuse(glm::vec4(0.7f, 0.5f, 0.3f, 1.0f));
  s.front.setSpecular(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  s.front.setShininess(40.0f);
  return s;
}

void BM_ShadeBatch(benchmark::State& state) {
  const LightingState lighting = lightingFor(LightSet(state.range(0)));
  // Points on a unit sphere 5 units in front of the eye, normals outward.
  std::vector<float> in(kVertices * 6), out(kVertices * 8);
  for (std::size_t i = 0; i < kVertices; ++i) {
    const float u = float(i) * 0.618034f, v = float(i) / float(kVertices) * 3.1f;
    const float nx = std::cos(u) * std::sin(v), ny = std::sin(u) * std::sin(v), nz = std::cos(v);
    const float values[6] = {nx, ny, nz - 5.0f, nx, ny, nz};
    for (int k = 0; k < 6; ++k) in[std::size_t(k) * kVertices + i] = values[k];
  }
  VertexBatch batch;
  batch.count = kVertices;
  batch.px = &in[0 * kVertices];
  batch.py = &in[1 * kVertices];
  batch.pz = &in[2 * kVertices];
  batch.nx = &in[3 * kVertices];
  batch.ny = &in[4 * kVertices];
  batch.nz = &in[5 * kVertices];
  ShadedBatch shaded;
  shaded.front = {&out[0 * kVertices], &out[1 * kVertices], &out[2 * kVertices],
                  &out[3 * kVertices]};
  shaded.back = {&out[4 * kVertices], &out[5 * kVertices], &out[6 * kVertices],
                 &out[7 * kVertices]};
  for (auto _ : state) {
    shadeBatch(lighting, batch, shaded);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(kVertices));
}
BENCHMARK(BM_ShadeBatch)
    ->ArgName("lights")
    ->Arg(kDirectional)
    ->Arg(kPoint)
    ->Arg(kSpot)
    ->Arg(kMixed8)
    ->Arg(kMixed8LocalViewer);

constexpr int kWidth = 1920, kHeight = 1080;

// A vertex at window position (x, y) pixels of the kWidth × kHeight viewport, depth 0.5, with
// eye-space data for per-pixel lighting and lit colours for Gouraud.
raster::PipelineVertex vertexAt(float x, float y) {
  raster::PipelineVertex v;
  const float ndcX = 2.0f * x / float(kWidth) - 1.0f, ndcY = 2.0f * y / float(kHeight) - 1.0f;
  v.clip = glm::vec4(ndcX, ndcY, 0.0f, 1.0f);
  v.pEye = glm::vec3(ndcX * 3.0f, ndcY * 1.7f, -5.0f);
  v.nEye = glm::normalize(glm::vec3(ndcX * 0.5f, ndcY * 0.5f, 1.0f));
  v.front = v.back = glm::vec4(0.5f + 0.5f * ndcX, 0.5f + 0.5f * ndcY, 0.4f, 1.0f);
  return v;
}

// A grid of cellsX × cellsY quads (two triangles each) over the viewport.
std::vector<raster::PipelineVertex> gridTriangles(int cellsX, int cellsY) {
  std::vector<raster::PipelineVertex> tris;
  const float w = float(kWidth) / float(cellsX), h = float(kHeight) / float(cellsY);
  for (int j = 0; j < cellsY; ++j) {
    for (int i = 0; i < cellsX; ++i) {
      const float x0 = float(i) * w, y0 = float(j) * h, x1 = x0 + w, y1 = y0 + h;
      for (const auto& [x, y] : {std::pair{x0, y0}, std::pair{x1, y0}, std::pair{x1, y1},
                                 std::pair{x0, y0}, std::pair{x1, y1}, std::pair{x0, y1}}) {
        tris.push_back(vertexAt(x, y));
      }
    }
  }
  return tris;
}

raster::PipelineState stateFor(raster::ShadeMode mode) {
  raster::PipelineState s;
  s.viewport = {0, 0, kWidth, kHeight};
  s.depthTest = false;  // repeated batches draw the same pixels: keep every fragment
  s.shadeMode = mode;
  if (mode == raster::ShadeMode::PerPixel) {
    s.lighting = std::make_shared<const LightingState>(lightingFor(kMixed8LocalViewer));
  }
  return s;
}

void submit(raster::Pipeline& p, const std::vector<raster::PipelineVertex>& tris) {
  for (std::size_t t = 0; t + 2 < tris.size(); t += 3)
    p.triangle(tris[t], tris[t + 1], tris[t + 2]);
}

// Submission alone: clipping, fixed-point setup and binning of 64,800 small triangles
// (~32 pixels each); the flush that empties the bins is excluded.
void BM_Submit(benchmark::State& state) {
  raster::Framebuffer fb(kWidth, kHeight);
  raster::Pipeline pipeline(fb, {.threads = 1, .progress = {}});
  pipeline.setState(stateFor(raster::ShadeMode::Smooth));
  const std::vector<raster::PipelineVertex> tris = gridTriangles(240, 135);
  submit(pipeline, tris);  // grow the bins once
  pipeline.flush();
  for (auto _ : state) {
    submit(pipeline, tris);
    state.PauseTiming();
    pipeline.flush();
    state.ResumeTiming();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(tris.size() / 3));
}
BENCHMARK(BM_Submit)->Unit(benchmark::kMillisecond);

enum FlushKind { kSmallGouraud, kLargeGouraud, kLargePerPixel8 };

// Rasterization and fragment shading of a prepared batch: small Gouraud triangles (64,800 of
// ~32 pixels), or large ones (2 covering the screen) Gouraud (drawn 4 times) or per-pixel with 8
// lights (once). Items are fragments; range(1) is the thread count.
void BM_Flush(benchmark::State& state) {
  const auto kind = FlushKind(state.range(0));
  raster::Framebuffer fb(kWidth, kHeight);
  raster::Pipeline pipeline(fb, {.threads = int(state.range(1)), .progress = {}});
  pipeline.setState(
      stateFor(kind == kLargePerPixel8 ? raster::ShadeMode::PerPixel : raster::ShadeMode::Smooth));
  std::vector<raster::PipelineVertex> tris =
      gridTriangles(kind == kSmallGouraud ? 240 : 1, kind == kSmallGouraud ? 135 : 1);
  if (kind == kLargeGouraud) {
    const std::vector<raster::PipelineVertex> one = tris;
    for (int k = 1; k < 4; ++k) tris.insert(tris.end(), one.begin(), one.end());
  }
  submit(pipeline, tris);
  pipeline.flush();  // start the workers
  const std::size_t before = pipeline.stats().fragmentsShaded;
  for (auto _ : state) {
    state.PauseTiming();
    submit(pipeline, tris);
    state.ResumeTiming();
    pipeline.flush();
  }
  state.SetItemsProcessed(std::int64_t(pipeline.stats().fragmentsShaded - before));
}
BENCHMARK(BM_Flush)
    ->ArgNames({"kind", "threads"})
    ->ArgsProduct({{kSmallGouraud, kLargeGouraud, kLargePerPixel8}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Cluster culling of the vertex scene's 100 spheres (1920×1080, 128×64 each, back faces culled)
// on one thread, its clusters built once; items are triangles decided (skipped or kept).
void BM_ClusterCull(benchmark::State& state) {
  const Scene scene = benchScenes()[0].make(SceneOptions{});
  const Mesh& mesh = *scene.objects[0].mesh;  // every sphere shares it
  const raster::MeshClusters clusters = raster::buildClusters(mesh.positions, mesh.indices, 16);
  raster::ClusterCullParams q;
  q.clipFromView = scene.camera.clipFromView(float(scene.width) / float(scene.height));
  q.viewportWidth = float(scene.width);
  q.viewportHeight = float(scene.height);
  q.guardBand = raster::kClipGuardBand;
  q.cullBack = true;
  std::vector<raster::IndexRange> triangles, vertices;
  std::vector<std::uint8_t> scratch;
  std::size_t skipped = 0;
  for (auto _ : state) {
    skipped = 0;
    for (const Object& o : scene.objects) {
      q.viewFromObject = scene.camera.viewFromWorld * o.worldFromObject;
      const raster::ClusterCullStats s =
          raster::cullClusters(clusters, q, triangles, vertices, scratch);
      skipped += s.backFacing + s.outside;
    }
    benchmark::DoNotOptimize(skipped);
  }
  const std::size_t decided = scene.objects.size() * (mesh.indices.size() / 3);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(decided));
  state.counters["skipped"] = double(skipped) / double(decided);
}
BENCHMARK(BM_ClusterCull)->Unit(benchmark::kMillisecond);

// Renders `scene` once on `threads` threads (the warm-up: buffers grown, shadow maps drawn), then
// once per iteration, labelled with the bench scene's name; returns the last frame's stats.
raster::RenderStats renderFrames(benchmark::State& state, const BenchScene& b, const Scene& scene,
                                 int threads) {
  raster::Renderer renderer(raster::RenderOptions{.threads = threads, .progress = {}});
  raster::RenderStats stats;
  renderer.render(scene, &stats);
  double vertex = 0.0, setup = 0.0, raster = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(&renderer.render(scene, &stats));
    vertex += stats.vertexSeconds, setup += stats.setupSeconds, raster += stats.rasterSeconds;
  }
  // The stages' wall-clock milliseconds a frame (RenderStats), as lightlab-bench's stage table.
  const double frames = double(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["vertex_ms"] = 1e3 * vertex / frames;
  state.counters["setup_ms"] = 1e3 * setup / frames;
  state.counters["raster_ms"] = 1e3 * raster / frames;
  state.SetLabel(b.name);
  return stats;
}

// Whole frames of the bench scenes at --quick size (320×180, coarse meshes); items are
// triangles. range(0) indexes benchScenes().
void BM_Frame(benchmark::State& state) {
  const BenchScene& b = benchScenes()[std::size_t(state.range(0))];
  const raster::RenderStats stats = renderFrames(state, b, b.make(SceneOptions{0, 0, true}), 2);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(stats.trianglesIn));
  state.counters["pixels/s"] = benchmark::Counter(
      double(stats.fragmentsShaded) * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Frame)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->UseRealTime();

// The shadow maps' cost: `default` against `shadows` (benchScenes()[7] and [8]) at 1920×1080 on
// one thread, in CPU time (robust to other work sharing the machine); the maps are drawn in the
// warm-up frame and kept, so each timed frame pays for the lookups.
void BM_ShadowsCost(benchmark::State& state) {
  const BenchScene& b = benchScenes()[std::size_t(state.range(0))];
  renderFrames(state, b, b.make(SceneOptions{1920, 1080, false}), 1);
}
BENCHMARK(BM_ShadowsCost)->DenseRange(7, 8)->Unit(benchmark::kMillisecond);

// lightlab-bench's `default` frame at its own size (512×384: the textured floor, the teapot, the
// spheres, lit per pixel) on one thread, in CPU time: the number to judge its per-fragment work
// by on a machine whose vCPUs share a core (docs/performance.md, session 38).
void BM_DefaultFrame(benchmark::State& state) {
  const BenchScene& b = benchScenes()[7];
  renderFrames(state, b, b.make(SceneOptions{0, 0, false}), 1);
}
BENCHMARK(BM_DefaultFrame)->Unit(benchmark::kMillisecond);

// lightlab-bench's frames at their own size (the rasterizer's scenes, benchScenes()[0..7]) on
// range(1) threads, in wall time: one process to profile (`perf record`) a scene at 1 or 2
// threads without llvmpipe's runs beside it. Items are triangles.
void BM_BenchFrame(benchmark::State& state) {
  const BenchScene& b = benchScenes()[std::size_t(state.range(0))];
  const raster::RenderStats stats =
      renderFrames(state, b, b.make(SceneOptions{0, 0, false}), int(state.range(1)));
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(stats.trianglesIn));
}
BENCHMARK(BM_BenchFrame)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 7, 1), {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// lightlab-bench's `raytrace` frame (1920×1080, ray-traced shadows of 3 lights, a 0.25 mirror
// floor, 2 bounces, one ray per pixel) as the bench times it: trace::render on 2 threads, each
// frame's picture kept (new memory every frame), in CPU time of all the process's threads (robust
// to other work sharing the machine). range(0): 0 the SIMD target chosen, i > 0 the i-th of
// simd::targets() forced. Interleave the arguments on a loaded machine:
// --benchmark_filter=TraceFrame --benchmark_repetitions=5 --benchmark_enable_random_interleaving.
void BM_TraceFrame(benchmark::State& state) {
  const std::vector<std::int64_t> targets = simd::targets();
  const std::size_t which = std::size_t(state.range(0));
  if (which > targets.size()) {
    state.SkipWithError("no such SIMD target on this CPU");
    return;
  }
  std::unique_ptr<simd::ForceTarget> force;
  if (which > 0) force = std::make_unique<simd::ForceTarget>(targets[which - 1]);
  const Scene scene = raytraceScene(SceneOptions{});
  std::vector<Image> kept;
  kept.push_back(trace::render(scene, {.threads = 2}));  // warm-up: Embree's device, the pool
  double build = 0.0, traced = 0.0;
  for (auto _ : state) {
    trace::TraceStats stats;
    kept.push_back(trace::render(scene, {.threads = 2}, &stats));
    build += stats.buildSeconds, traced += stats.traceSeconds;
  }
  state.counters["build_ms"] = benchmark::Counter(1e3 * build / double(state.iterations()));
  state.counters["trace_ms"] = benchmark::Counter(1e3 * traced / double(state.iterations()));
  state.SetLabel(which == 0 ? "chosen " + simd::targetName(simd::chosenTarget())
                            : simd::targetName(targets[which - 1]));
}
BENCHMARK(BM_TraceFrame)
    ->DenseRange(0, 3)
    ->Iterations(6)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lightlab::bench

BENCHMARK_MAIN();
