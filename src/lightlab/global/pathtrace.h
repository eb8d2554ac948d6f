// The path tracer: unbiased Monte Carlo of the rendering equation on the scene's objects (eye
// space, Embree), the reference that radiosity and photon mapping are measured against (issue 27).
// In: a Scene — its camera (the rasterizer's: rays through pixel centres), its objects' materials
// (Lambertian diffuse, OpenGL's specular term as a normalised Blinn-Phong lobe, the ray tracer's
// mirror and glass optics), its emitters (emissive materials, the OpenGL lights: sampling.h) and
// Scene::pathtrace. Out: an HdrImage in the shared units (π × radiance, docs/pathtrace.md), as one
// call or progressively (PathTracer::addSamples, the running mean).
//
// Paths: next-event estimation at every non-specular vertex (one shadow ray to each OpenGL light,
// one to a point of the area lights picked by power), BSDF sampling for the next direction,
// multiple importance sampling of the two for area lights (power heuristic), Russian roulette.
// Tiles over oneTBB, each traced in waves (a tile's paths for a few samples advance a vertex at a
// time, each step's rays one Embree stream); every sample's random numbers depend only on (seed,
// pixel, sample index), so a picture is the same for any thread count and for any split into
// progressive batches.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "lightlab/image/hdr.h"
#include "lightlab/scene/scene.h"

namespace lightlab::global {

using lightlab::PathTraceSettings;

/// Which estimator lights the non-specular vertices from the area lights (the OpenGL lights,
/// deltas, are always sampled): both by MIS (the default), or one alone (for tests: each alone is
/// unbiased too, with more variance).
enum class LightStrategy { Mis, LightOnly, BsdfOnly };

struct PathTraceOptions {
  int threads = 0;  ///< 0: all hardware threads
  LightStrategy strategy = LightStrategy::Mis;
};

struct PathTraceStats {
  std::uint64_t paths = 0;
  std::uint64_t cameraRays = 0, bounceRays = 0, shadowRays = 0;
  double buildSeconds = 0.0;  ///< the Embree scene and the emitters
  double traceSeconds = 0.0;  ///< tracing, over every addSamples call
  int samplesPerPixel = 0;
  std::uint64_t rays() const { return cameraRays + bounceRays + shadowRays; }
  double raysPerSecond() const { return traceSeconds > 0.0 ? double(rays()) / traceSeconds : 0.0; }
};

/// A progressive path tracer over one scene (copied: the scene may change or go away after).
class PathTracer {
 public:
  /// Validates `settings` (std::invalid_argument naming the setting and its range) and builds the
  /// scene's Embree scene (std::runtime_error when Embree fails). The scene must be valid
  /// (validateScene).
  PathTracer(const Scene& scene, const PathTraceSettings& settings,
             const PathTraceOptions& options = {});
  ~PathTracer();
  PathTracer(const PathTracer&) = delete;
  PathTracer& operator=(const PathTracer&) = delete;

  /// Traces `count` ≥ 0 more paths through every pixel and adds them to the running sums.
  void addSamples(int count);
  /// The running mean (the clear colour's RGB where the camera's ray sees nothing; black before
  /// any sample).
  HdrImage image() const;
  int samples() const;
  const PathTraceStats& stats() const;

  struct Impl;  ///< pathtrace.cpp's

 private:
  std::unique_ptr<Impl> impl_;
};

/// Scene::pathtrace's samples per pixel, in one call.
HdrImage pathTrace(const Scene& scene, const PathTraceSettings& settings,
                   const PathTraceOptions& options = {}, PathTraceStats* stats = nullptr);

/// Throws std::invalid_argument for settings out of range, naming the setting and its range.
void checkPathTraceSettings(const PathTraceSettings& settings);

}  // namespace lightlab::global
