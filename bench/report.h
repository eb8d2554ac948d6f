// lightlab-bench's measurements and their report: what each run, scene and ray-traced scene
// gave (filled by lightlab_bench.cpp), printed as the tables and written as JSON (report.cpp).
// Every time is in ms unless its name says seconds.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "flops.h"
#include "lightlab/image/image.h"
#include "pov_runner.h"

namespace lightlab::bench {

/// lightlab-bench's command line (main in lightlab_bench.cpp).
struct Options {
  std::vector<std::string> scenes;       ///< rasterized: benchScenes()
  std::vector<std::string> traceScenes;  ///< ray traced: traceScenes()
  bool radiosity = false;                ///< the radiosity rows (radiosity_bench.h)
  bool photon = false;                   ///< the "photon" row: photon mapping of the glass box
  int frames = 5;
  int warmup = 2;
  int rounds = 3;
  int threads = 2;
  int width = 0, height = 0;
  bool quick = false;
  bool scaling = true;
  bool pathtrace = false;  ///< the path tracer's row (rays/s on the Cornell box)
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

/// The median of v (not empty).
double median(std::vector<double> v);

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

/// numerator.rounds[i] / denominator.rounds[i], of the per-round medians.
Spread ratios(const Series& numerator, const Series& denominator);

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
  double seconds = 0.0;  ///< wall time of one frame (interactive: the median frame)
  /// CPU time of that frame, every thread of the process (not interactive: 0)
  double cpuSeconds = 0.0;
  std::uint64_t primaryRays = 0, shadowRays = 0, secondaryRays = 0;
  bool bvhKept = true;  ///< interactive: every timed frame kept the BVH
  Image image{1, 1};
};

struct TraceResult {
  std::string name, description;
  int width = 0, height = 0;
  std::size_t triangles = 0;
  /// lightlab timed the studio's way: a trace::Renderer kept, a light moved every frame.
  bool interactive = false;
  std::vector<PovRun> pov;         ///< one per round; empty without povray
  std::vector<TraceRun> lightlab;  ///< one per round; empty without a tracer
};

// What the JSON report holds besides the scenes.
struct RunInfo {
  double loadBefore = 0, loadAfter = 0;
  std::string glRenderer, glVersion, povVersion;
  PeakFlops peak;
  Bandwidth bandwidth;  ///< measured with the peak (its line under the stage table)
  /// measureRoundTripNs before the scenes and after them (0: one thread, not measured)
  double roundTripBefore = 0, roundTripAfter = 0;
  bool scaling = false;
};

/// The 1-minute load average (-1 where /proc/loadavg cannot be read): other work on the machine
/// makes every timing noisy.
double loadAverage();

/// The run's conditions: the CPU, the thread and frame counts, what the columns mean, and the
/// load average before (returned; a warning above 1.0).
double printPreamble(const Options& o);

/// The speed and agreement table at n threads (then shadows/default, when both ran).
void printSpeedTable(const std::vector<SceneResult>& results, int n);

/// The thread-scaling table: 1 thread against n.
void printScalingTable(const std::vector<SceneResult>& results, int n);

/// lightlab's stage times at n threads and the GFLOP/s they reach against peak.
void printStageTable(const std::vector<SceneResult>& results, int n, const RunInfo& info);

/// The ray-tracing table (lightlab's trace::render beside POV-Ray where povVersion is not empty).
void printTraceTable(const std::vector<TraceResult>& traced, const std::string& povVersion, int n);

/// The whole run as JSON, written atomically to o.json.
void writeJson(const Options& o, const RunInfo& info, const std::vector<SceneResult>& results,
               const std::vector<TraceResult>& traced);

}  // namespace lightlab::bench
