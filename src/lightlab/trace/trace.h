// The Whitted ray tracer: draws a Scene by casting rays through pixel centres with the
// rasterizer's exact camera (Embree 3 finds the hits), and lights every hit with the one
// lighting core (shadeBatch, in lanes over a tile's hits) as each shading model does: Phong per
// hit, Gouraud and interpolated from the lit vertex colours, flat from the provoking vertex. With
// shadows, reflection and refraction off the picture is the rasterizer's (docs/global.md gives
// the measured agreement). In: a Scene. Out: an RGBA8 image (top row first), and ray counts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "lightlab/image/image.h"
#include "lightlab/scene/scene.h"

namespace lightlab::trace {

struct TraceOptions {
  int threads = 0;  ///< worker threads (oneTBB's arena); 0 = every hardware thread
};

/// What a frame cost: rays by kind, and wall-clock seconds.
struct TraceStats {
  std::uint64_t primaryRays = 0;    ///< camera rays (one per pixel and sample)
  std::uint64_t shadowRays = 0;     ///< light-visibility rays
  std::uint64_t secondaryRays = 0;  ///< reflection and refraction rays
  double buildSeconds = 0.0;        ///< the frame's preparation: vertex lighting, Embree's BVH
  /// The BVH of the previous render() was kept: the same meshes (and contents), object and
  /// camera transforms and shadow casters (e.g. only a light or a material changed).
  bool bvhReused = false;
  double traceSeconds = 0.0;  ///< tracing and shading (the tiles)
  /// Rays of every kind per second of traceSeconds (0 when nothing was traced).
  double raysPerSecond() const;
};

/// Renders `scene` into a scene.width × scene.height image (top row first), antialiased as
/// Scene::trace asks (every pass of Renderer::refine, without the first picture's). Throws
/// std::invalid_argument for what validateScene rejects, std::runtime_error when Embree fails
/// (its message). Deterministic: the same image for any thread count.
Image render(const Scene& scene, const TraceOptions& options = {}, TraceStats* stats = nullptr);

/// The same ray tracer kept between frames: its Embree device and buffers, and for the studio
/// a progressive picture — one sample per pixel first (render), refined while the view stays
/// still (refine: the scene's antialiasing, one pass a call). Not thread-safe.
class Renderer {
 public:
  explicit Renderer(const TraceOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Starts a picture of `scene`: one ray per pixel centre (no antialiasing yet), the picture
  /// the rasterizer draws when nothing global is on. `scene` must outlive, unchanged, the
  /// refine() calls that follow. The image is valid until the next call. Throws as render().
  const Image& render(const Scene& scene, TraceStats* stats = nullptr);

  /// One more pass of the scene's antialiasing (Scene::trace): under n×n stratified sampling
  /// one of the n² sample positions of every pixel (the picture is the mean of the positions
  /// done so far); under adaptive subdivision the whole subdivision at once. Returns false, and
  /// changes nothing, when the picture is final (converged()). `stats`: this pass's.
  bool refine(TraceStats* stats = nullptr);
  /// Every pass done (at once without antialiasing); true before any render().
  bool converged() const;
  /// The picture so far (a 1×1 placeholder before any render()).
  const Image& image() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  friend Image render(const Scene&, const TraceOptions&, TraceStats*);
};

}  // namespace lightlab::trace
