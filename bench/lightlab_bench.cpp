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
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "alloc_counter.h"
#include "bench_scenes.h"
#include "flops.h"
#include "lightlab/image/diff.h"
#include "lightlab/image/png.h"
#include "lightlab/render/render.h"
#include "lightlab/trace/trace.h"
#include "mesa_renderer.h"
#include "pov_runner.h"

namespace lightlab::bench {
namespace {

constexpr int kExitOk = 0, kExitFailure = 1, kExitBadUsage = 2;

using Clock = std::chrono::steady_clock;

enum class Engine { Lightlab, Mesa };

const char* engineName(Engine e) {
  return e == Engine::Lightlab ? "lightlab" : "llvmpipe";
}

struct Options {
  std::vector<std::string> scenes;       ///< rasterized: benchScenes()
  std::vector<std::string> traceScenes;  ///< ray traced: traceScenes()
  int frames = 5;
  int warmup = 2;
  int rounds = 3;
  int threads = 2;
  int width = 0, height = 0;
  bool quick = false;
  bool scaling = true;
  std::string json;
  std::string images;
};

// What a child sends back: these plain bytes, then (if ok) `frames` doubles each of the frame
// times and of lightlab's vertex, setup and raster stage times (zeros for llvmpipe), all in ms,
// then width·height RGBA bytes of its last frame.
struct RunResult {
  int ok = 0;
  int width = 0, height = 0;
  int frames = 0;
  std::uint64_t trianglesIn = 0, trianglesDrawn = 0, fragments = 0;
  std::uint64_t verticesIn = 0, verticesLit = 0;  // lightlab: transformed, and lit per vertex
  double allocsPerFrame = 0.0;  // lightlab: global operator new calls per timed frame
  char error[512] = {};
  char glRenderer[256] = {};
  char glVersion[256] = {};
};

// Per timed frame, in ms.
struct FrameTimes {
  std::vector<double> ms, vertex, setup, raster;  // stages: lightlab's RenderStats
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One child's run: one renderer, scene and thread count, one round.
struct Run {
  RunResult r;
  FrameTimes t;
  double peakRssMiB = 0.0;  // the child's ru_maxrss
  Image image{1, 1};
  double medianMs() const { return median(t.ms); }
};

// Every round of one renderer at one thread count.
struct Series {
  std::vector<Run> rounds;

  // The median over every timed frame of every round.
  double allFrames(std::vector<double> FrameTimes::*what) const {
    std::vector<double> v;
    for (const Run& r : rounds) v.insert(v.end(), (r.t.*what).begin(), (r.t.*what).end());
    return median(std::move(v));
  }
  double medianMs() const { return allFrames(&FrameTimes::ms); }
  // The lowest per-round median.
  double bestMs() const {
    double best = rounds.front().medianMs();
    for (const Run& r : rounds) best = std::min(best, r.medianMs());
    return best;
  }
  double minMs() const {
    double m = rounds.front().t.ms.front();
    for (const Run& r : rounds) m = std::min(m, *std::min_element(r.t.ms.begin(), r.t.ms.end()));
    return m;
  }
  double peakRssMiB() const {
    double m = 0.0;
    for (const Run& r : rounds) m = std::max(m, r.peakRssMiB);
    return m;
  }
  double allocsPerFrame() const {  // every round times the same number of frames
    double sum = 0.0;
    for (const Run& r : rounds) sum += r.r.allocsPerFrame;
    return sum / double(rounds.size());
  }
  const RunResult& first() const { return rounds.front().r; }
};

// A per-round ratio over the rounds: its median, lowest and highest.
struct Spread {
  std::vector<double> values;  // round by round
  double median = 0.0, min = 0.0, max = 0.0;
};

// numerator.rounds[i] / denominator.rounds[i], of the per-round medians.
Spread ratios(const Series& numerator, const Series& denominator) {
  Spread s;
  for (std::size_t i = 0; i < numerator.rounds.size(); ++i) {
    s.values.push_back(numerator.rounds[i].medianMs() / denominator.rounds[i].medianMs());
  }
  s.median = median(s.values);
  s.min = *std::min_element(s.values.begin(), s.values.end());
  s.max = *std::max_element(s.values.begin(), s.values.end());
  return s;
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

struct SceneResult {
  std::string name;
  std::string description;
  int width = 0, height = 0;
  std::size_t triangles = 0;
  // [threads]: every round
  std::map<int, Series> lightlab, mesa;
  // Whether each renderer's n-thread image was the same in every round.
  bool lightlabStable = true, mesaStable = true;
  double psnr = 0.0;
  double percentOver2 = 0.0;
  double vertexGflop = 0.0, fragmentGflop = 0.0;
};

// The ray-traced rows (issue 26 §4): the same scene by POV-Ray (its column, when povray is
// installed) and by lightlab's ray tracer (trace::render).
struct TraceRun {
  double seconds = 0.0;  ///< wall time of one frame
  std::uint64_t primaryRays = 0, shadowRays = 0, secondaryRays = 0;
  Image image{1, 1};
};
/// lightlab's ray tracer for the ray-traced rows: renders `scene` on `threads` threads, timed
/// by itself.
TraceRun traceWithLightlab(const Scene& scene, int threads) {
  trace::TraceOptions options;
  options.threads = threads;
  trace::TraceStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  TraceRun run;
  run.image = trace::render(scene, options, &stats);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.primaryRays = stats.primaryRays;
  run.shadowRays = stats.shadowRays;
  run.secondaryRays = stats.secondaryRays;
  return run;
}

const std::vector<BenchScene>& traceScenes() {
  static const std::vector<BenchScene> scenes = {
      {"raytrace",
       "the default scene, ray-traced shadows of its 3 lights, a 0.25 mirror floor, 2 bounces, "
       "1 sample per pixel",
       raytraceScene},
  };
  return scenes;
}

struct TraceResult {
  std::string name, description;
  int width = 0, height = 0;
  std::size_t triangles = 0;
  std::vector<PovRun> pov;         ///< one per round; empty without povray
  std::vector<TraceRun> lightlab;  ///< one per round; empty without a tracer
};

double medianOf(const std::vector<PovRun>& runs, double PovRun::*what) {
  std::vector<double> v;
  for (const PovRun& r : runs) v.push_back(r.*what);
  return median(std::move(v));
}

// Rounds of POV-Ray then lightlab on each ray-traced scene, at `threads` threads.
std::vector<TraceResult> runTraced(const Options& o, const std::string& povVersion) {
  std::vector<TraceResult> results;
  for (const std::string& name : o.traceScenes) {
    const BenchScene& b = *std::find_if(traceScenes().begin(), traceScenes().end(),
                                        [&](const BenchScene& s) { return s.name == name; });
    const Scene scene = makeScene(b, o);
    TraceResult tr{b.name, b.description, scene.width, scene.height, triangleCount(scene), {}, {}};
    for (int round = 0; round < o.rounds; ++round) {
      if (!povVersion.empty()) {
        tr.pov.push_back(runPovray(scene, o.threads));
        const PovRun& r = tr.pov.back();
        std::fprintf(stderr,
                     "  %-9s round %d/%d  POV-Ray  %d thread%s %9.3f s trace (parse %.3f s, wall "
                     "%.3f s)\n",
                     b.name.c_str(), round + 1, o.rounds, o.threads, o.threads == 1 ? " " : "s",
                     r.traceSeconds, r.parseSeconds, r.wallSeconds);
      }
      {
        tr.lightlab.push_back(traceWithLightlab(scene, o.threads));
        std::fprintf(stderr, "  %-9s round %d/%d  lightlab %d thread%s %9.3f s\n", b.name.c_str(),
                     round + 1, o.rounds, o.threads, o.threads == 1 ? " " : "s",
                     tr.lightlab.back().seconds);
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

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

// The 1-minute load average: other work on the machine makes every timing noisy.
double loadAverage() {
  double load = -1.0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
    std::fclose(f);
  }
  return load;
}

std::string fmtPsnr(double p) {
  return std::isinf(p) ? "inf" : fmt::format("{:.1f}", p);
}
std::string fmtRatio(double r) {
  return fmt::format("{:.2f}\u00d7", r);
}
// "2.90× (2.61–3.12)": the median over the rounds, then the lowest and highest (one round: no
// range).
std::string fmtSpread(const Spread& s) {
  if (s.values.size() < 2) return fmtRatio(s.median);
  return fmt::format("{} ({:.2f}\u2013{:.2f})", fmtRatio(s.median), s.min, s.max);
}

std::string pad(const std::string& s, std::size_t width, bool left = false) {
  // Width in code points (the × sign is 2 bytes).
  std::size_t n = 0;
  for (const char c : s) n += (static_cast<unsigned char>(c) & 0xc0) != 0x80;
  const std::string fill(n < width ? width - n : 0, ' ');
  return left ? s + fill : fill + s;
}

void printTable(const std::vector<std::string>& header,
                const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> w(header.size());
  auto width = [](const std::string& s) {
    std::size_t n = 0;
    for (const char c : s) n += (static_cast<unsigned char>(c) & 0xc0) != 0x80;
    return n;
  };
  for (std::size_t c = 0; c < header.size(); ++c) {
    w[c] = width(header[c]);
    for (const auto& r : rows) w[c] = std::max(w[c], width(r[c]));
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      out += (c == 0 ? "" : "  ") + pad(cells[c], w[c], c == 0);
    }
    std::printf("%s\n", out.c_str());
  };
  line(header);
  std::size_t total = 0;
  for (const std::size_t x : w) total += x + 2;
  std::printf("%s\n", std::string(total - 2, '-').c_str());
  for (const auto& r : rows) line(r);
  std::printf("\n");
}

// The run's conditions: the CPU, the thread and frame counts, what the columns mean, and the load
// average before (returned; a warning above 1.0).
double printPreamble(const Options& o) {
  const int n = o.threads;
  std::printf("lightlab-bench: lightlab CPU renderer vs Mesa llvmpipe (OSMesa)\n");
  std::printf(
      "CPU: %s, %u hardware threads; measured with %d thread%s (lightlab "
      "RenderOptions::threads, llvmpipe LP_NUM_THREADS)\n",
      cpuModel().c_str(), std::thread::hardware_concurrency(), n, n == 1 ? "" : "s");
  std::printf(
      "%d round%s per scene and thread count, each a lightlab then an llvmpipe run, every run "
      "in its own process: %d warm-up + %d timed frames\n",
      o.rounds, o.rounds == 1 ? "" : "s", o.warmup, o.frames);
  std::printf(
      "ms: median ms/frame over all timed frames of all rounds; best: the lowest per-round "
      "median; llvmpipe/lightlab: median (min-max) over the rounds of the per-round ratio\n");
  const double loadBefore = loadAverage();
  std::printf("load average before: %.2f\n", loadBefore);
  if (loadBefore > 1.0) {
    std::printf(
        "warning: load average %.2f > 1.0: other work shares the CPUs, timings will be noisy "
        "(compare the per-round ratios, or rerun with more --rounds)\n",
        loadBefore);
  }
  std::fflush(stdout);
  return loadBefore;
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

// The speed and agreement table at n threads.
void printSpeedTable(const std::vector<SceneResult>& results, int n) {
  const std::string tn = fmt::format("{}t", n);
  std::vector<std::vector<std::string>> rows;
  for (const SceneResult& s : results) {
    const Series& ll = s.lightlab.at(n);
    const Series& me = s.mesa.at(n);
    const double llMs = ll.medianMs();
    const double sec = llMs / 1e3;
    const std::uint64_t fragments = ll.first().fragments;
    rows.push_back({s.name, fmt::format("{}x{}", s.width, s.height), fmt::format("{}", s.triangles),
                    fmt::format("{}", fragments), fmt::format("{:.2f}", llMs),
                    fmt::format("{:.2f}", ll.bestMs()), fmt::format("{:.2f}", me.medianMs()),
                    fmt::format("{:.2f}", me.bestMs()), fmtSpread(ratios(me, ll)),
                    fmt::format("{:.1f}", double(s.triangles) / sec / 1e6),
                    fmt::format("{:.1f}", double(fragments) / sec / 1e6), fmtPsnr(s.psnr),
                    fmt::format("{:.3f}", s.percentOver2),
                    fmt::format("{:.0f} / {:.0f}", ll.peakRssMiB(), me.peakRssMiB()),
                    fmt::format("{:.1f}", ll.allocsPerFrame())});
  }
  std::printf("Speed and agreement (%s = %d threads)\n", tn.c_str(), n);
  printTable({"scene", "size", "triangles", "pixels shaded", "lightlab ms " + tn, "best",
              "llvmpipe ms " + tn, "best", "llvmpipe/lightlab", "Mtri/s", "Mpix/s", "PSNR dB",
              "% >2/255", "RSS MiB ll/mesa", "allocs/frame"},
             rows);
  // Shadow maps' cost: `shadows` against `default` at the same size (--width/--height).
  const auto find = [&](const char* name) {
    const auto it = std::find_if(results.begin(), results.end(),
                                 [&](const SceneResult& r) { return r.name == name; });
    return it == results.end() ? nullptr : &*it;
  };
  const SceneResult* shadowed = find("shadows");
  const SceneResult* plain = find("default");
  if (shadowed != nullptr && plain != nullptr && shadowed->width == plain->width &&
      shadowed->height == plain->height) {
    std::printf("shadows / default (shadow maps' cost, %dx%d, %s): %s\n", plain->width,
                plain->height, tn.c_str(),
                fmtSpread(ratios(shadowed->lightlab.at(n), plain->lightlab.at(n))).c_str());
  }
}

// The thread-scaling table: 1 thread against n.
void printScalingTable(const std::vector<SceneResult>& results, int n) {
  const std::string tn = fmt::format("{}t", n);
  std::vector<std::vector<std::string>> rows;
  for (const SceneResult& s : results) {
    const Series& l1 = s.lightlab.at(1);
    const Series& ln = s.lightlab.at(n);
    const Series& m1 = s.mesa.at(1);
    const Series& mn = s.mesa.at(n);
    rows.push_back({s.name, fmt::format("{:.2f}", l1.medianMs()),
                    fmt::format("{:.2f}", ln.medianMs()), fmtSpread(ratios(l1, ln)),
                    fmt::format("{:.2f}", m1.medianMs()), fmt::format("{:.2f}", mn.medianMs()),
                    fmtSpread(ratios(m1, mn))});
  }
  std::printf("Thread scaling (ms/frame; speed-up: median (min-max) over the rounds)\n");
  printTable({"scene", "lightlab 1t", "lightlab " + tn, "speed-up", "llvmpipe 1t", "llvmpipe " + tn,
              "speed-up"},
             rows);
}

// lightlab's stage times at n threads and the GFLOP/s they reach against peak.
void printStageTable(const std::vector<SceneResult>& results, int n, const PeakFlops& peak) {
  const std::string tn = fmt::format("{}t", n);
  std::vector<std::vector<std::string>> rows;
  const double peakG = peak.gflops();
  for (const SceneResult& s : results) {
    const Series& ll = s.lightlab.at(n);
    const double vertexMs = ll.allFrames(&FrameTimes::vertex);
    const double setupMs = ll.allFrames(&FrameTimes::setup);
    const double rasterMs = ll.allFrames(&FrameTimes::raster);
    const double vg = vertexMs > 0 ? s.vertexGflop / (vertexMs / 1e3) : 0.0;
    const double fg = rasterMs > 0 ? s.fragmentGflop / (rasterMs / 1e3) : 0.0;
    rows.push_back({s.name, fmt::format("{:.2f}", vertexMs), fmt::format("{:.2f}", setupMs),
                    fmt::format("{:.2f}", rasterMs), fmt::format("{:.3f}", s.vertexGflop),
                    fmt::format("{:.2f}", vg), fmt::format("{:.2f}", 100.0 * vg / peakG),
                    fmt::format("{:.3f}", s.fragmentGflop), fmt::format("{:.2f}", fg),
                    fmt::format("{:.2f}", 100.0 * fg / peakG)});
  }
  std::printf("lightlab stages (%s; medians of RenderStats over all rounds) against peak\n",
              tn.c_str());
  printTable({"scene", "vertex ms", "setup ms", "raster ms", "vertex GFLOP", "vertex GFLOP/s",
              "% peak", "fragment GFLOP", "fragment GFLOP/s", "% peak"},
             rows);
  std::printf(
      "peak: %d cores x %.1f GFLOP/s per core (FMA loop, %s, 12 independent chains, "
      "single precision) = %.1f GFLOP/s\n",
      peak.cores, peak.gflopsPerCore, peak.isa.c_str(), peakG);
  std::printf("%s\n", describeFlopModel().c_str());
}

// The ray-tracing table (lightlab's trace::render beside POV-Ray where povVersion is not empty).
void printTraceTable(const std::vector<TraceResult>& traced, const std::string& povVersion, int n) {
  const std::string tn = fmt::format("{}t", n);
  std::printf("\nRay tracing (%s = %d threads; one ray per pixel centre, no antialiasing)\n",
              tn.c_str(), n);
  std::printf("peer: %s\n",
              povVersion.empty()
                  ? "POV-Ray is not installed (Debian povray): its columns are skipped"
                  : (povVersion + ", +WT" + std::to_string(n) +
                     ", the scene from lightlab code --pov (docs/pov.md)")
                        .c_str());
  std::vector<std::string> header = {"scene", "size", "triangles"};
  if (!povVersion.empty()) {
    header.insert(header.end(),
                  {"POV-Ray trace s " + tn, "parse s", "bounding s", "wall s", "POV Mrays/s"});
  }
  header.insert(header.end(), {"lightlab s " + tn, "Mrays/s"});
  if (!povVersion.empty()) header.push_back("POV-Ray/lightlab");
  std::vector<std::vector<std::string>> rows;
  for (const TraceResult& t : traced) {
    std::vector<std::string> row = {t.name, fmt::format("{}x{}", t.width, t.height),
                                    fmt::format("{}", t.triangles)};
    const double povTrace = t.pov.empty() ? 0.0 : medianOf(t.pov, &PovRun::traceSeconds);
    if (!t.pov.empty()) {
      // POV-Ray's rays: camera, reflected and refracted ("Rays") plus shadow rays.
      const PovRun& r = t.pov.front();
      row.insert(row.end(),
                 {fmt::format("{:.3f}", povTrace),
                  fmt::format("{:.3f}", medianOf(t.pov, &PovRun::parseSeconds)),
                  fmt::format("{:.3f}", medianOf(t.pov, &PovRun::boundingSeconds)),
                  fmt::format("{:.3f}", medianOf(t.pov, &PovRun::wallSeconds)),
                  fmt::format("{:.2f}", double(r.rays + r.shadowRays) / povTrace / 1e6)});
    }
    if (!t.lightlab.empty()) {
      std::vector<double> v;
      for (const TraceRun& r : t.lightlab) v.push_back(r.seconds);
      const double sec = median(std::move(v));
      const TraceRun& r = t.lightlab.front();
      row.insert(row.end(),
                 {fmt::format("{:.3f}", sec),
                  fmt::format("{:.2f}",
                              double(r.primaryRays + r.shadowRays + r.secondaryRays) / sec / 1e6)});
      if (!t.pov.empty()) row.push_back(fmtRatio(povTrace / sec));
    }
    rows.push_back(std::move(row));
  }
  printTable(header, rows);
  for (const TraceResult& t : traced) {
    if (t.pov.empty()) continue;
    const PovRun& r = t.pov.front();
    std::printf(
        "%s: POV-Ray rays: %llu camera+secondary (%llu reflected, %llu refracted), %llu "
        "shadow\n",
        t.name.c_str(), static_cast<unsigned long long>(r.rays),
        static_cast<unsigned long long>(r.reflectedRays),
        static_cast<unsigned long long>(r.refractedRays),
        static_cast<unsigned long long>(r.shadowRays));
  }
}

// A spread of per-round ratios: median, min, max and every round.
nlohmann::json spreadJson(const Spread& sp) {
  return nlohmann::json{
      {"median", sp.median}, {"min", sp.min}, {"max", sp.max}, {"rounds", sp.values}};
}

// Per renderer and thread count: the statistics over all rounds, then every round.
nlohmann::json seriesJson(const Series& se, bool stages) {
  nlohmann::json js = {{"median_ms", se.medianMs()},
                       {"best_ms", se.bestMs()},
                       {"min_ms", se.minMs()},
                       {"peak_rss_mib", se.peakRssMiB()}};
  if (stages) {
    js["vertex_ms"] = se.allFrames(&FrameTimes::vertex);
    js["setup_ms"] = se.allFrames(&FrameTimes::setup);
    js["raster_ms"] = se.allFrames(&FrameTimes::raster);
    js["triangles_drawn"] = se.first().trianglesDrawn;
    js["vertices_in"] = se.first().verticesIn;
    js["vertices_lit"] = se.first().verticesLit;
    js["fragments"] = se.first().fragments;
    js["allocs_per_frame"] = se.allocsPerFrame();
  }
  js["rounds"] = nlohmann::json::array();
  for (const Run& r : se.rounds) {
    nlohmann::json jr = {{"median_ms", r.medianMs()},
                         {"min_ms", *std::min_element(r.t.ms.begin(), r.t.ms.end())},
                         {"frames_ms", r.t.ms},
                         {"peak_rss_mib", r.peakRssMiB}};
    if (stages) {
      jr["vertex_ms"] = median(r.t.vertex);
      jr["setup_ms"] = median(r.t.setup);
      jr["raster_ms"] = median(r.t.raster);
      jr["frames_vertex_ms"] = r.t.vertex;
      jr["frames_setup_ms"] = r.t.setup;
      jr["frames_raster_ms"] = r.t.raster;
      jr["allocs_per_frame"] = r.r.allocsPerFrame;
    }
    js["rounds"].push_back(jr);
  }
  return js;
}

// One scene's entry of the JSON report (scaling: the run had 1 thread beside n).
nlohmann::json sceneJson(const SceneResult& s, bool scaling, int n) {
  nlohmann::json js = {
      {"name", s.name},
      {"description", s.description},
      {"width", s.width},
      {"height", s.height},
      {"triangles", s.triangles},
      {"psnr_db", std::isinf(s.psnr) ? nlohmann::json(nullptr) : nlohmann::json(s.psnr)},
      {"percent_over_2", s.percentOver2},
      {"images_same_every_round", {{"lightlab", s.lightlabStable}, {"llvmpipe", s.mesaStable}}},
      {"vertex_gflop", s.vertexGflop},
      {"fragment_gflop", s.fragmentGflop}};
  for (const auto& [t, se] : s.lightlab) {
    const std::string key = std::to_string(t);
    js["lightlab"][key] = seriesJson(se, true);
    js["llvmpipe"][key] = seriesJson(s.mesa.at(t), false);
    js["llvmpipe_over_lightlab"][key] = spreadJson(ratios(s.mesa.at(t), se));
  }
  if (scaling) {
    js["speedup"] = {{"lightlab", spreadJson(ratios(s.lightlab.at(1), s.lightlab.at(n)))},
                     {"llvmpipe", spreadJson(ratios(s.mesa.at(1), s.mesa.at(n)))}};
  }
  return js;
}

// One ray-traced scene's entry of the JSON report.
nlohmann::json traceJson(const TraceResult& t, const std::string& povVersion) {
  nlohmann::json jt = {{"name", t.name},           {"description", t.description},
                       {"width", t.width},         {"height", t.height},
                       {"triangles", t.triangles}, {"povray_version", povVersion}};
  for (const PovRun& r : t.pov) {
    jt["povray"]["rounds"].push_back({{"trace_s", r.traceSeconds},
                                      {"parse_s", r.parseSeconds},
                                      {"bounding_s", r.boundingSeconds},
                                      {"wall_s", r.wallSeconds},
                                      {"rays", r.rays},
                                      {"shadow_rays", r.shadowRays},
                                      {"reflected_rays", r.reflectedRays},
                                      {"refracted_rays", r.refractedRays}});
  }
  for (const TraceRun& r : t.lightlab) {
    jt["lightlab"]["rounds"].push_back({{"seconds", r.seconds},
                                        {"primary_rays", r.primaryRays},
                                        {"shadow_rays", r.shadowRays},
                                        {"secondary_rays", r.secondaryRays}});
  }
  return jt;
}

// What the JSON report holds besides the scenes.
struct RunInfo {
  double loadBefore = 0, loadAfter = 0;
  std::string glRenderer, glVersion, povVersion;
  PeakFlops peak;
  bool scaling = false;
};

// The whole run as JSON, written atomically to o.json.
void writeJson(const Options& o, const RunInfo& info, const std::vector<SceneResult>& results,
               const std::vector<TraceResult>& traced) {
  const int n = o.threads;
  nlohmann::json j;
  j["cpu"] = cpuModel();
  j["hardware_threads"] = std::thread::hardware_concurrency();
  j["threads"] = n;
  j["rounds"] = o.rounds;
  j["frames"] = o.frames;
  j["warmup"] = o.warmup;
  j["load_average"] = {{"before", info.loadBefore}, {"after", info.loadAfter}};
  j["mesa"] = {{"renderer", info.glRenderer}, {"version", info.glVersion}};
  j["peak"] = {{"isa", info.peak.isa},
               {"cores", info.peak.cores},
               {"gflops_per_core", info.peak.gflopsPerCore},
               {"gflops", info.peak.gflops()}};
  j["flop_model"] = describeFlopModel();
  for (const SceneResult& s : results) j["scenes"].push_back(sceneJson(s, info.scaling, n));
  for (const TraceResult& t : traced) j["raytrace"].push_back(traceJson(t, info.povVersion));
  writeFileAtomically(o.json, j.dump(2) + "\n");
}

int run(const Options& o) {
  const int n = o.threads;
  RunInfo info;
  info.loadBefore = printPreamble(o);
  info.peak = measurePeakFlops(o.quick ? 0.05 : 0.3);
  std::vector<int> threadCounts = {n};
  if (o.scaling && n != 1) threadCounts.insert(threadCounts.begin(), 1);
  info.scaling = threadCounts.size() > 1;
  std::vector<SceneResult> results;
  for (const std::string& name : o.scenes) {
    const BenchScene& b = *std::find_if(benchScenes().begin(), benchScenes().end(),
                                        [&](const BenchScene& s) { return s.name == name; });
    results.push_back(measureScene(b, o, threadCounts, info.glRenderer, info.glVersion));
  }
  info.povVersion = o.traceScenes.empty() ? std::string() : povrayVersion();
  const std::vector<TraceResult> traced = runTraced(o, info.povVersion);

  info.loadAfter = loadAverage();
  std::printf("load average after: %.2f\n", info.loadAfter);
  if (!results.empty()) {
    std::printf("\nMesa: %s, %s\n", info.glRenderer.c_str(), info.glVersion.c_str());
  }
  std::printf("\n");
  if (!results.empty()) printSpeedTable(results, n);
  if (!results.empty() && info.scaling) printScalingTable(results, n);
  if (!results.empty()) printStageTable(results, n, info.peak);
  if (!traced.empty()) printTraceTable(traced, info.povVersion, n);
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
  for (const BenchScene& s : traceScenes()) names.push_back(s.name);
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
      const bool traced = std::any_of(traceScenes().begin(), traceScenes().end(),
                                      [&](const BenchScene& b) { return b.name == name; });
      (traced ? o.traceScenes : o.scenes).push_back(name);
    }
    if (o.scenes.empty() && o.traceScenes.empty()) {
      for (const BenchScene& b : benchScenes()) o.scenes.push_back(b.name);
      for (const BenchScene& b : traceScenes()) o.traceScenes.push_back(b.name);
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
