// lightlab-bench: lightlab's CPU renderer against Mesa llvmpipe (OSMesa) on the same scenes
// (bench_scenes.h), side by side. Every (renderer, scene, threads) measurement runs in a forked
// child — llvmpipe reads LP_NUM_THREADS once per process, and wait4 then gives each run's own
// peak RSS — which sends its frame times, counts and final image back through a temporary file.
// A scene is measured in rounds: each round runs, per thread count, a lightlab child and then an
// llvmpipe child, so on a noisy machine both renderers see the same stretch of noise, and the
// llvmpipe/lightlab ratio is taken per round. Out come three tables (speed and agreement, thread
// scaling, lightlab's stages against the machine's peak FLOP/s), optionally JSON and the images.
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "alloc_counter.h"
#include "bench_scenes.h"
#include "flops.h"
#include "lightlab/global/pathtrace.h"
#include "lightlab/global/photon.h"
#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"
#include "lightlab/render/render.h"
#include "lightlab/scene/scene_json.h"
#include "lightlab/trace/trace.h"
#include "mesa_renderer.h"
#include "photon_bench.h"
#include "pov_runner.h"
#include "radiosity_bench.h"
#include "report.h"

namespace lightlab::bench {
namespace {

constexpr int kExitOk = 0, kExitFailure = 1, kExitBadUsage = 2;

using Clock = std::chrono::steady_clock;

enum class Engine { Lightlab, Mesa };

const char* engineName(Engine e) {
  return e == Engine::Lightlab ? "lightlab" : "llvmpipe";
}

void copyString(char* out, std::size_t size, const std::string& s) {
  std::snprintf(out, size, "%s", s.c_str());
}

Scene makeScene(const BenchScene& b, const Options& o) {
  return b.make(SceneOptions{o.width, o.height, o.quick});
}

// The child's measurement: warm-up frames, then `frames` timed frames.
RunResult measure(const BenchScene& b, Engine engine, int threads, const Options& o,
                  FrameTimes& times, Image& image) {
  RunResult r;
  const Scene scene = makeScene(b, o);
  // llvmpipe's draw module mallocs and frees vertex buffers on every draw. With glibc's default
  // trim threshold the freed top of the heap often goes back to the kernel (brk) and the next
  // draw faults it in again; on a virtual machine each trim also costs a TLB shootdown on every
  // CPU. Whether that happens depends on the allocation history, so llvmpipe's frame on `vertex`
  // flipped between ~115 and ~300 ms from run to run. Keeping the heap from here on (after the
  // scene is built) puts it in its fast mode every time. lightlab allocates nothing per frame;
  // both children get the same setting.
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  r.width = scene.width;
  r.height = scene.height;
  std::vector<double>& ms = times.ms;
  std::vector<double>& vertex = times.vertex;
  std::vector<double>& setup = times.setup;
  std::vector<double>& raster = times.raster;
  auto timed = [&](auto&& frame) {
    for (int i = 0; i < o.warmup; ++i) frame();
    for (int i = 0; i < o.frames; ++i) {
      const Clock::time_point t0 = Clock::now();
      frame();
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
  };
  if (engine == Engine::Lightlab) {
    raster::Renderer renderer(raster::RenderOptions{.threads = threads, .progress = {}});
    raster::RenderStats stats;
    const raster::Framebuffer* fb = nullptr;
    std::uint64_t allocs = 0;
    int frame = 0;
    timed([&] {
      const bool counted = frame++ >= o.warmup;
      const std::uint64_t before = testing::allocationCount();
      fb = &renderer.render(scene, &stats);
      if (counted) {
        allocs += testing::allocationCount() - before;
        vertex.push_back(stats.vertexSeconds * 1e3);
        setup.push_back(stats.setupSeconds * 1e3);
        raster.push_back(stats.rasterSeconds * 1e3);
      }
    });
    r.trianglesIn = stats.trianglesIn;
    r.trianglesDrawn = stats.trianglesDrawn;
    r.fragments = stats.fragmentsShaded;
    r.verticesIn = stats.verticesIn;
    r.verticesLit = stats.verticesLit;
    r.allocsPerFrame = double(allocs) / double(o.frames);
    image = fb->toImage();
  } else {
    MesaRenderer mesa(scene);
    timed([&] { mesa.renderFrame(); });
    copyString(r.glRenderer, sizeof r.glRenderer, mesa.rendererString());
    copyString(r.glVersion, sizeof r.glVersion, mesa.versionString());
    r.trianglesIn = triangleCount(scene);
    image = mesa.image();
    vertex.assign(ms.size(), 0.0);
    setup.assign(ms.size(), 0.0);
    raster.assign(ms.size(), 0.0);
  }
  r.frames = int(ms.size());
  r.ok = 1;
  return r;
}

[[noreturn]] void childMain(const BenchScene& b, Engine engine, int threads, const Options& o,
                            const std::string& path) {
  // Before the first OSMesa call: llvmpipe creates its rasterizer threads from it once.
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  RunResult r;
  FrameTimes times;
  Image image(1, 1);
  try {
    r = measure(b, engine, threads, o, times, image);
  } catch (const std::exception& e) {
    r = RunResult{};
    copyString(r.error, sizeof r.error, e.what());
  }
  int rc = 1;
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    const std::size_t bytes = std::size_t(image.width()) * std::size_t(image.height()) * 4;
    bool good = std::fwrite(&r, sizeof r, 1, f) == 1;
    if (r.ok) {
      for (const std::vector<double>* v : {&times.ms, &times.vertex, &times.setup, &times.raster}) {
        good = good && std::fwrite(v->data(), sizeof(double), v->size(), f) == v->size();
      }
      good = good && std::fwrite(image.data(), 1, bytes, f) == bytes;
    }
    good = std::fclose(f) == 0 && good;
    rc = good && r.ok ? 0 : 1;
  }
  std::_Exit(rc);  // no atexit handlers or static destructors of the parent's copy
}

Run runInChild(const BenchScene& b, Engine engine, int threads, const Options& o) {
  char path[] = "/tmp/lightlab-bench-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  close(fd);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) childMain(b, engine, threads, o, path);
  int status = 0;
  rusage ru{};
  if (wait4(pid, &status, 0, &ru) != pid) throw std::runtime_error("wait4 failed");
  Run run;
  run.peakRssMiB = double(ru.ru_maxrss) / 1024.0;  // KiB on Linux
  std::ifstream in(path, std::ios::binary);
  const bool read = bool(in.read(reinterpret_cast<char*>(&run.r), sizeof run.r));
  if (read && run.r.ok) {
    bool good = run.r.frames > 0;
    for (std::vector<double>* v : {&run.t.ms, &run.t.vertex, &run.t.setup, &run.t.raster}) {
      v->resize(std::size_t(std::max(run.r.frames, 0)));
      good = good && in.read(reinterpret_cast<char*>(v->data()),
                             std::streamsize(v->size() * sizeof(double)));
    }
    std::vector<unsigned char> bytes(std::size_t(run.r.width) * std::size_t(run.r.height) * 4);
    if (!good || !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()))) {
      run.r.ok = 0;
      copyString(run.r.error, sizeof run.r.error, "short result file");
    } else {
      // The child wrote the Image (top row first); fromBottomUp would flip it, so copy texels.
      run.image = Image(run.r.width, run.r.height);
      std::memcpy(run.image.data(), bytes.data(), bytes.size());
    }
  }
  in.close();
  std::filesystem::remove(path);
  if (!read || !run.r.ok) {
    const std::string why =
        read ? run.r.error
             : (WIFSIGNALED(status) ? fmt::format("killed by signal {}", WTERMSIG(status))
                                    : fmt::format("exit status {}", WEXITSTATUS(status)));
    throw std::runtime_error(
        fmt::format("{} on {} ({} threads): {}", engineName(engine), b.name, threads, why));
  }
  return run;
}

// The CPU time this process got so far (getrusage: all its threads, not its children such as
// POV-Ray), which the shared machine's load disturbs far less than wall time.
double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// lightlab's ray tracer for the ray-traced rows: renders `scene` on `threads` threads, timed
/// by itself (wall and CPU time).
TraceRun traceWithLightlab(const Scene& scene, int threads) {
  trace::TraceOptions options;
  options.threads = threads;
  trace::TraceStats stats;
  const double cpu0 = processCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  TraceRun run;
  run.image = trace::render(scene, options, &stats);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.cpuSeconds = processCpuSeconds() - cpu0;
  run.primaryRays = stats.primaryRays;
  run.shadowRays = stats.shadowRays;
  run.secondaryRays = stats.secondaryRays;
  return run;
}

// The studio's way (apps/studio/demos/global.cpp): one trace::Renderer kept from frame to frame,
// the point light dragged a little every frame (so the BVH is kept and the rest redone), each
// frame one ray per pixel. Warm-up frames, then `frames` timed ones: their median wall time.
TraceRun traceInteractive(const Scene& scene, int threads, int warmup, int frames) {
  trace::Renderer renderer({.threads = threads});
  Scene s = scene;
  std::vector<double> seconds;
  TraceRun run;
  const glm::vec4 at = s.lighting.lights[1].position();
  for (int i = 0; i < warmup + frames; ++i) {
    s.lighting.lights[1].setPosition(at + glm::vec4(0.01f * float(i), 0.0f, 0.0f, 0.0f));
    trace::TraceStats stats;
    const auto t0 = std::chrono::steady_clock::now();
    const Image& image = renderer.render(s, &stats);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (i < warmup) continue;
    seconds.push_back(sec);
    run.primaryRays = stats.primaryRays;
    run.shadowRays = stats.shadowRays;
    run.secondaryRays = stats.secondaryRays;
    run.bvhKept = run.bvhKept && stats.bvhReused;
    if (i == warmup) run.image = image;
  }
  std::sort(seconds.begin(), seconds.end());
  run.seconds = seconds[seconds.size() / 2];
  return run;
}

// The ray-traced scenes; `interactive` ones are timed the studio's way (traceInteractive).
struct TraceScene {
  BenchScene scene;
  bool interactive = false;
};

const std::vector<TraceScene>& traceScenes() {
  static const std::vector<TraceScene> scenes = {
      {{"raytrace",
        "the default scene, ray-traced shadows of its 3 lights, a 0.25 mirror floor, 2 bounces, "
        "1 sample per pixel",
        raytraceScene},
       false},
      {{"raytrace640",
        "the studio's target: the default scene at 640x480, ray-traced shadows of its 3 lights, "
        "a 0.25 mirror floor, 1 bounce, 1 sample per pixel; lightlab: trace::Renderer kept from "
        "frame to frame, a light dragged, per frame",
        raytraceStudioScene},
       true},
  };
  return scenes;
}

// Rounds of POV-Ray then lightlab on each ray-traced scene, at `threads` threads.
std::vector<TraceResult> runTraced(const Options& o, const std::string& povVersion) {
  std::vector<TraceResult> results;
  for (const std::string& name : o.traceScenes) {
    const TraceScene& ts = *std::find_if(traceScenes().begin(), traceScenes().end(),
                                         [&](const TraceScene& s) { return s.scene.name == name; });
    const BenchScene& b = ts.scene;
    const Scene scene = makeScene(b, o);
    TraceResult tr{
        b.name, b.description, scene.width, scene.height, triangleCount(scene), ts.interactive, {},
        {}};
    for (int round = 0; round < o.rounds; ++round) {
      if (!povVersion.empty()) {
        tr.pov.push_back(runPovray(scene, o.threads));
        const PovRun& r = tr.pov.back();
        std::fprintf(stderr,
                     "  %-9s round %d/%d  POV-Ray  %d thread%s %9.3f s trace (cpu %.3f s; parse "
                     "%.3f s, wall %.3f s)\n",
                     b.name.c_str(), round + 1, o.rounds, o.threads, o.threads == 1 ? " " : "s",
                     r.traceSeconds, r.traceCpuSeconds, r.parseSeconds, r.wallSeconds);
      }
      {
        tr.lightlab.push_back(ts.interactive
                                  ? traceInteractive(scene, o.threads, o.warmup, o.frames)
                                  : traceWithLightlab(scene, o.threads));
        const TraceRun& r = tr.lightlab.back();
        std::fprintf(stderr, "  %-9s round %d/%d  lightlab %d thread%s %9.3f s", b.name.c_str(),
                     round + 1, o.rounds, o.threads, o.threads == 1 ? " " : "s", r.seconds);
        if (r.cpuSeconds > 0.0) std::fprintf(stderr, " (cpu %.3f s)", r.cpuSeconds);
        std::fprintf(stderr, "\n");
      }
    }
    if (!o.images.empty()) {
      std::filesystem::create_directories(o.images);
      const std::filesystem::path dir = o.images;
      if (!tr.pov.empty()) writePng(tr.pov.front().image, dir / (b.name + "_povray.png"));
      if (!tr.lightlab.empty())
        writePng(tr.lightlab.front().image, dir / (b.name + "_lightlab.png"));
    }
    for (PovRun& r : tr.pov) r.image = Image(1, 1);
    for (TraceRun& r : tr.lightlab) r.image = Image(1, 1);
    results.push_back(std::move(tr));
  }
  return results;
}

// The path tracer's row: the Cornell box (examples/scenes/cornell_box.json, its area light
// alone) at 256×256 (--width/--height; --quick 64×64), 16 paths a pixel (--quick 4), o.rounds
// rounds on o.threads threads: each round's rays per second of tracing (the Embree scene's build
// apart), and their median.
void runPathTrace(const Options& o) {
  const int width = o.width > 0 ? o.width : (o.quick ? 64 : 256);
  const int height = o.height > 0 ? o.height : (o.quick ? 64 : 256);
  const Scene scene = loadSceneFile(LIGHTLAB_EXAMPLES_DIR "/scenes/cornell_box.json",
                                    {"lights[0].enabled=false", fmt::format("width={}", width),
                                     fmt::format("height={}", height)});
  PathTraceSettings settings = scene.pathtrace;
  settings.samples = o.quick ? 4 : 16;
  // The machine is shared: beside the wall-clock rate, the rate per second of CPU time the
  // process got (getrusage, all its threads), which load disturbs far less.
  std::vector<double> rates, cpuRates;
  global::PathTraceStats stats;
  for (int round = 0; round < o.rounds; ++round) {
    global::PathTracer tracer(scene, settings, {.threads = o.threads});
    const double cpu0 = processCpuSeconds();
    tracer.addSamples(settings.samples);
    const double cpu = processCpuSeconds() - cpu0;
    stats = tracer.stats();
    rates.push_back(stats.raysPerSecond());
    cpuRates.push_back(cpu > 0.0 ? double(stats.rays()) / cpu : 0.0);
    std::fprintf(stderr, "  pathtrace round %d/%d  lightlab %d thread%s %9.3f s, %.1f M rays/s\n",
                 round + 1, o.rounds, o.threads, o.threads == 1 ? " " : "s", stats.traceSeconds,
                 rates.back() * 1e-6);
  }
  std::sort(rates.begin(), rates.end());
  std::sort(cpuRates.begin(), cpuRates.end());
  std::printf("\nPath tracing (the Cornell box, %d paths/pixel, %d threads; goal >= 20 M rays/s)\n",
              settings.samples, o.threads);
  std::printf("%-11s %9s %12s %12s %14s %16s %9s\n", "scene", "size", "rays", "trace s", "M rays/s",
              "M rays/CPU-s", "load");
  std::printf("%-11s %9s %12llu %12.3f %14.1f %16.1f %9.2f\n", "pathtrace",
              fmt::format("{}x{}", width, height).c_str(),
              static_cast<unsigned long long>(stats.rays()), stats.traceSeconds,
              rates[rates.size() / 2] * 1e-6, cpuRates[cpuRates.size() / 2] * 1e-6, loadAverage());
  std::printf("(M rays/CPU-s x %d threads: the rate on %d idle cores, if the threads scale)\n",
              o.threads, o.threads);
}

// Scene b timed in child processes: o.rounds rounds, each every thread count of threadCounts
// with lightlab then llvmpipe; the images of o.threads threads compared (and written to o.images).
// glRenderer and glVersion: llvmpipe's, from its first run.
SceneResult measureScene(const BenchScene& b, const Options& o,
                         const std::vector<int>& threadCounts, std::string& glRenderer,
                         std::string& glVersion) {
  const int n = o.threads;
  SceneResult sr;
  sr.name = b.name;
  sr.description = b.description;
  {
    const Scene scene = makeScene(b, o);  // the parent's copy for counts; freed before forking
    sr.width = scene.width;
    sr.height = scene.height;
    sr.triangles = triangleCount(scene);
  }
  Image llImage(1, 1), meImage(1, 1);  // the n-thread images of the first round
  // Rounds outermost: a round is every thread count's pair, so the thread-scaling ratios are
  // taken per round as well.
  for (int round = 0; round < o.rounds; ++round) {
    for (const int t : threadCounts) {
      for (const Engine e : {Engine::Lightlab, Engine::Mesa}) {
        Run r = runInChild(b, e, t, o);
        std::fprintf(stderr,
                     "  %-9s round %d/%d  %-8s %d thread%s %9.2f ms/frame, peak RSS %6.1f MiB\n",
                     b.name.c_str(), round + 1, o.rounds, engineName(e), t, t == 1 ? " " : "s",
                     r.medianMs(), r.peakRssMiB);
        if (e == Engine::Mesa && glRenderer.empty()) {
          glRenderer = r.r.glRenderer;
          glVersion = r.r.glVersion;
        }
        if (t == n) {
          Image& kept = e == Engine::Lightlab ? llImage : meImage;
          bool& stable = e == Engine::Lightlab ? sr.lightlabStable : sr.mesaStable;
          if (round == 0) {
            kept = std::move(r.image);
          } else if (!(r.image == kept)) {
            stable = false;
          }
        }
        r.image = Image(1, 1);
        (e == Engine::Lightlab ? sr.lightlab : sr.mesa)[t].rounds.push_back(std::move(r));
      }
    }
  }
  for (const auto& [engine, stable] :
       {std::pair{Engine::Lightlab, sr.lightlabStable}, std::pair{Engine::Mesa, sr.mesaStable}}) {
    if (!stable) {
      std::fprintf(stderr, "  %s: %s's %d-thread image differs between rounds\n", b.name.c_str(),
                   engineName(engine), n);
    }
  }
  const ImageDiff d = compareImages(llImage, meImage, 2);
  sr.psnr = d.psnr;
  sr.percentOver2 = 100.0 * double(d.pixelsOverTolerance) / double(d.comparedPixels);
  const Scene scene = makeScene(b, o);
  sr.vertexGflop = vertexStageFlops(scene, sr.lightlab.at(n).first().verticesIn,
                                    sr.lightlab.at(n).first().verticesLit) /
                   1e9;
  sr.fragmentGflop = fragmentStageFlops(scene, sr.lightlab.at(n).first().fragments) / 1e9;
  if (!o.images.empty()) {
    std::filesystem::create_directories(o.images);
    const std::filesystem::path dir = o.images;
    writePng(llImage, dir / (b.name + "_lightlab.png"));
    writePng(meImage, dir / (b.name + "_llvmpipe.png"));
    writePng(diffImage(llImage, meImage), dir / (b.name + "_diff.png"));
  }
  return sr;
}

// Photon mapping of the Cornell box with the glass sphere (examples/scenes/cornell_box_glass.json,
// its emissive quad the light, the spot light that stands in for it off), issue 27's goal: 640x480
// in at most 5 s on 2 threads. The whole render — photon tracing, the kd-trees and the
// precomputed irradiance, the eye pass — in this process, the median of the rounds.
void runPhoton(const Options& o) {
  Scene scene = loadSceneFile(LIGHTLAB_EXAMPLES_DIR "/scenes/cornell_box_glass.json",
                              {"lights[0].enabled=false"});
  scene.width = o.width > 0 ? o.width : o.quick ? 160 : 640;
  scene.height = o.height > 0 ? o.height : o.quick ? 120 : 480;
  if (o.quick) {
    scene.photon.globalPhotons = 5000;
    scene.photon.causticPhotons = 5000;
    scene.photon.gatherRays = 4;
  }
  std::vector<double> seconds;
  global::PhotonStats stats;
  for (int round = 0; round < o.rounds; ++round) {
    const auto start = std::chrono::steady_clock::now();
    (void)global::renderPhotonMap(scene, o.threads, &stats);
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::fprintf(stderr, "  photon    round %d/%d  lightlab %d thread%s %9.3f s\n", round + 1,
                 o.rounds, o.threads, o.threads == 1 ? " " : "s", seconds.back());
  }
  std::sort(seconds.begin(), seconds.end());
  std::printf(
      "\nPhoton mapping (the Cornell box with the glass sphere; goal at 640x480: <= 5 s on "
      "2 threads)\n");
  std::printf(
      "photon %5dx%-4d %d threads %8.3f s (median of %d; photons %.3f s, kd-trees %.3f s, "
      "eye pass %.3f s; %zu + %zu photons stored, %.1f M rays)\n",
      scene.width, scene.height, o.threads, seconds[seconds.size() / 2], o.rounds,
      stats.traceMilliseconds / 1e3, stats.buildMilliseconds / 1e3, stats.renderMilliseconds / 1e3,
      stats.storedGlobal, stats.storedCaustic, double(stats.rays) / 1e6);
}

int run(const Options& o) {
  const int n = o.threads;
  RunInfo info;
  info.loadBefore = printPreamble(o);
  info.peak = measurePeakFlops(o.quick ? 0.05 : 0.3);
  measurePeakTogether(info.peak, n, o.quick ? 1 : 3);
  info.bandwidth = measureBandwidth(n, o.quick ? 1 : 5);
  if (n > 1) info.roundTripBefore = measureRoundTripNs(o.quick ? 1 : 5);
  std::vector<int> threadCounts = {n};
  if (o.scaling && n != 1) threadCounts.insert(threadCounts.begin(), 1);
  info.scaling = threadCounts.size() > 1;
  std::vector<SceneResult> results;
  for (const std::string& name : o.scenes) {
    const BenchScene& b = *std::find_if(benchScenes().begin(), benchScenes().end(),
                                        [&](const BenchScene& s) { return s.name == name; });
    results.push_back(measureScene(b, o, threadCounts, info.glRenderer, info.glVersion));
  }
  info.povVersion =
      o.traceScenes.empty() && !o.radiosity && !o.photon ? std::string() : povrayVersion();
  const std::vector<TraceResult> traced = runTraced(o, info.povVersion);
  std::optional<RadiosityBenchResult> radiosity;
  if (o.radiosity) radiosity = runRadiosityBench(o, info.povVersion);
  if (o.pathtrace) runPathTrace(o);

  info.loadAfter = loadAverage();
  std::printf("load average after: %.2f\n", info.loadAfter);
  if (n > 1) info.roundTripAfter = measureRoundTripNs(o.quick ? 1 : 5);
  if (!results.empty()) {
    std::printf("\nMesa: %s, %s\n", info.glRenderer.c_str(), info.glVersion.c_str());
  }
  std::printf("\n");
  if (!results.empty()) printSpeedTable(results, n);
  if (!results.empty() && info.scaling) printScalingTable(results, n);
  if (!results.empty()) printStageTable(results, n, info);
  if (!traced.empty()) printTraceTable(traced, info.povVersion, n);
  if (radiosity) printRadiosityTable(*radiosity, info.povVersion, n);
  if (o.photon) runPhoton(o);
  if (o.photon) runPhotonPovComparison(o, info.povVersion);
  if (!o.json.empty()) writeJson(o, info, results, traced);
  return kExitOk;
}

}  // namespace
}  // namespace lightlab::bench

int main(int argc, char** argv) {
  using namespace lightlab::bench;
  CLI::App app{"lightlab-bench: lightlab's CPU renderer against Mesa llvmpipe, side by side"};
  Options o;
  std::string sceneList;
  std::vector<std::string> names;
  for (const BenchScene& s : benchScenes()) names.push_back(s.name);
  for (const TraceScene& s : traceScenes()) names.push_back(s.scene.name);
  names.emplace_back("radiosity");  // the Cornell box by radiosity beside POV-Ray's, walked through
  names.push_back("photon");
  names.push_back("pathtrace");
  app.add_option("--scenes", sceneList,
                 fmt::format("comma-separated scenes (default all: {})", fmt::join(names, ",")));
  app.add_option("--frames", o.frames, "timed frames per run (default 5; --quick: 2)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--rounds", o.rounds,
                 "rounds per scene and thread count, each a lightlab then an llvmpipe run "
                 "(default 3; --quick: 1)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--warmup", o.warmup, "warm-up frames per run (default 2; --quick: 1)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--threads", o.threads, "threads for both renderers (default 2)")
      ->check(CLI::Range(1, 256));
  app.add_option("--width", o.width, "image width for every scene")->check(CLI::Range(1, 16384));
  app.add_option("--height", o.height, "image height for every scene")->check(CLI::Range(1, 16384));
  app.add_flag("--quick", o.quick,
               "320x180, coarse meshes, 1 round of 1 warm-up + 2 frames (smoke test)");
  app.add_flag("!--no-scaling", o.scaling, "skip the 1-thread runs of the thread-scaling table");
  app.add_option("--json", o.json, "write the results as JSON to FILE (atomically)");
  app.add_option("--images", o.images, "write each scene's two images and their difference here");
  try {
    app.parse(argc, argv);
    if ((app.count("--width") == 0) != (app.count("--height") == 0)) {
      throw CLI::ValidationError("--width/--height", "give both or neither");
    }
    if (o.quick) {
      if (app.count("--frames") == 0) o.frames = 2;
      if (app.count("--warmup") == 0) o.warmup = 1;
      if (app.count("--rounds") == 0) o.rounds = 1;
    }
    std::stringstream ss(sceneList);
    for (std::string name; std::getline(ss, name, ',');) {
      if (name.empty()) continue;
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        throw CLI::ValidationError("--scenes", fmt::format("unknown scene '{}' (expected: {})",
                                                           name, fmt::join(names, ",")));
      }
      if (name == "radiosity") {
        o.radiosity = true;
        continue;
      }
      if (name == "photon") {
        o.photon = true;
        continue;
      }
      if (name == "pathtrace") {
        o.pathtrace = true;
        continue;
      }
      const bool traced = std::any_of(traceScenes().begin(), traceScenes().end(),
                                      [&](const TraceScene& b) { return b.scene.name == name; });
      (traced ? o.traceScenes : o.scenes).push_back(name);
    }
    if (o.scenes.empty() && o.traceScenes.empty() && !o.radiosity && !o.photon && !o.pathtrace) {
      for (const BenchScene& b : benchScenes()) o.scenes.push_back(b.name);
      for (const TraceScene& b : traceScenes()) o.traceScenes.push_back(b.scene.name);
      o.radiosity = true;
      o.photon = true;
      o.pathtrace = true;
    }
  } catch (const CLI::ParseError& e) {
    if (app.exit(e) == 0) return kExitOk;  // --help
    return kExitBadUsage;
  }
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "lightlab-bench: %s\n", e.what());
    return kExitFailure;
  }
}
