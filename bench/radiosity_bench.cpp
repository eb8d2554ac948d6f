#include "radiosity_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <tbb/global_control.h>

#include "lightlab/global/radiosity.h"
#include "lightlab/image/png.h"
#include "lightlab/render/render.h"
#include "lightlab/scene/scene_json.h"

namespace lightlab::bench {

namespace {

using Clock = std::chrono::steady_clock;

// The Cornell box as docs/radiosity.md renders it: the spot light that stands in for the area
// light in the local model off (or it would count twice), converged to 0.1 % unshot (--quick: 1 %,
// and POV-Ray's picture at 128x128).
Scene cornellBox(const Options& o) {
  std::vector<std::string> overrides = {
      "lights[0].enabled=false",
      o.quick ? "radiosity.tolerance=0.01" : "radiosity.tolerance=0.001"};
  if (o.quick) overrides.insert(overrides.end(), {"width=128", "height=128"});
  return loadSceneFile(
      std::filesystem::path(LIGHTLAB_BENCH_EXAMPLES) / "scenes" / "cornell_box.json", overrides);
}

double meanDifference(const Image& a, const Image& b) {
  if (a.width() != b.width() || a.height() != b.height()) return -1.0;
  double sum = 0.0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      for (int c = 0; c < 3; ++c) sum += std::abs(double(a.at(x, y)[c]) - double(b.at(x, y)[c]));
    }
  }
  return sum / (3.0 * double(a.width()) * double(a.height()));
}

}  // namespace

RadiosityBenchResult runRadiosityBench(const Options& o, const std::string& povVersion) {
  RadiosityBenchResult r;
  const Scene scene = cornellBox(o);
  r.width = scene.width;
  r.height = scene.height;
  const RadiositySettings& settings = scene.radiosity;
  global::RadiositySolution solution;
  // POV-Ray's picture linear, as the rasterizer's below (its File_Gamma follows the scene's tone
  // map, sRGB in the Cornell box scene).
  Scene linearScene = scene;
  linearScene.toneMap = ToneMap{};
  for (int round = 0; round < o.rounds; ++round) {
    if (!povVersion.empty()) {
      r.pov.push_back(runPovray(linearScene, o.threads, {.radiosity = true}));
      const PovRun& p = r.pov.back();
      std::fprintf(stderr,
                   "  radiosity round %d/%d  POV-Ray  %d threads %8.3f s radiosity + %.3f s "
                   "trace (wall %.3f s)\n",
                   round + 1, o.rounds, o.threads, p.radiositySeconds, p.traceSeconds,
                   p.wallSeconds);
    }
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism,
                                std::size_t(o.threads));
    const Clock::time_point t0 = Clock::now();
    solution = global::solveRadiosity(scene, settings);
    r.solveSeconds.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    std::fprintf(stderr, "  radiosity round %d/%d  lightlab %d threads %8.3f s (%zu shots)\n",
                 round + 1, o.rounds, o.threads, r.solveSeconds.back(), solution.stats.shots);
  }
  r.patches = solution.stats.patches;
  r.elements = solution.stats.elements;
  r.vertices = solution.stats.vertices;
  r.shots = solution.stats.shots;
  r.rays = solution.stats.rays;
  r.unshotFraction = solution.stats.unshotFraction;

  Scene display = global::radiosityDisplayScene(scene, solution, settings);
  const Image picture = raster::render(display, {.threads = o.threads, .progress = {}});
  if (!r.pov.empty()) r.meanDifference = meanDifference(picture, r.pov.front().image);
  // The walkthrough: the view-independent solution drawn from the camera, 640x480.
  display.width = 640;
  display.height = 480;
  raster::Renderer renderer({.threads = o.threads, .progress = {}});
  for (int i = 0; i < o.warmup; ++i) renderer.render(display);
  for (int i = 0; i < std::max(o.frames, 5); ++i) {
    const Clock::time_point t0 = Clock::now();
    renderer.render(display);
    r.walkMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  if (!o.images.empty()) {
    std::filesystem::create_directories(o.images);
    const std::filesystem::path dir = o.images;
    writePng(picture, dir / "radiosity_lightlab.png");
    if (!r.pov.empty()) writePng(r.pov.front().image, dir / "radiosity_povray.png");
  }
  for (PovRun& p : r.pov) p.image = Image(1, 1);
  return r;
}

void printRadiosityTable(const RadiosityBenchResult& r, const std::string& povVersion, int n) {
  std::printf(
      "\nRadiosity: the Cornell box (examples/scenes/cornell_box.json, its area light), %dx%d, "
      "%d threads\n",
      r.width, r.height, n);
  std::printf(
      "  lightlab: progressive radiosity, %zu elements (%zu patches, %zu vertices) to %.2f %% "
      "unshot in %zu shots, %zu shadow rays\n",
      r.elements, r.patches, r.vertices, 100.0 * r.unshotFraction, r.shots, r.rays);
  const double ll = median(r.solveSeconds);
  std::printf("%-10s %12s %14s %14s %10s\n", "scene", "lightlab s", "POV-Ray rad s",
              "POV-Ray all s", "POV/ll");
  if (povVersion.empty()) {
    std::printf("%-10s %12.3f %14s %14s %10s   (POV-Ray is not installed)\n", "radiosity", ll, "-",
                "-", "-");
  } else {
    std::vector<double> rad, all;
    for (const PovRun& p : r.pov) {
      rad.push_back(p.radiositySeconds);
      all.push_back(p.radiositySeconds + p.traceSeconds);
    }
    std::printf("%-10s %12.3f %14.3f %14.3f %9.1fx\n", "radiosity", ll, median(rad), median(all),
                median(all) / ll);
    std::printf(
        "  %s: radiosity count 400, 3 bounces (codegen/pov.cpp); lightlab's "
        "solve is view-independent, POV-Ray's is for this one picture; mean difference "
        "of the pictures %.1f of 255\n",
        povVersion.c_str(), r.meanDifference);
  }
  const double walk = median(r.walkMs);
  std::printf("%-10s %12.3f ms/frame at 640x480: %.0f frames/s (goal 60: %.1fx)\n", "walkthrough",
              walk, 1000.0 / walk, 1000.0 / walk / 60.0);
  std::printf("radiosity: lightlab %.3f s for %zu elements (goal: >= 10000 in <= 1 s: %s)\n", ll,
              r.elements, r.elements >= 10000 && ll <= 1.0 ? "met" : "not met");
}

}  // namespace lightlab::bench
