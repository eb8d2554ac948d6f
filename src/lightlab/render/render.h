// The CPU renderer: draws a Scene the way OpenGL's fixed-function pipeline does — vertex stage
// (transform + per-vertex lighting through the lighting core), clipping, fixed-point setup,
// binning into 64×64 tiles owned by worker threads, depth test, and the four shading models
// (flat, interpolated, Gouraud, and per-pixel Phong, which OpenGL lacks). Out comes an RGBA8
// image, bit-identical for any thread count.
#pragma once

#include <cstddef>
#include <functional>

#include <memory>

#include "lightlab/image/image.h"
#include "lightlab/raster/pipeline.h"
#include "lightlab/scene/scene.h"

namespace lightlab::raster {

struct RenderOptions {
  int threads = 0;  ///< worker threads; 0 = every hardware thread
  /// Called after each finished tile with (tiles done, tiles in all), from worker threads,
  /// never concurrently. Empty: no reports.
  std::function<void(int done, int total)> progress;
  /// false: rasterize one pixel at a time (PipelineOptions::simd; the same image).
  bool simd = true;
  /// Skip, before the vertex stage, runs of a mesh's triangles that all face away (under the
  /// scene's culling) or all lie outside one clip plane, with a margin that makes the image the
  /// same bits as without (clusters.h). false: every triangle goes through.
  bool cullClusters = true;
};

struct RenderStats {
  std::size_t trianglesIn = 0;      ///< submitted
  std::size_t trianglesDrawn = 0;   ///< after culling, clipping, zero-area and no-pixel rejection
  std::size_t fragmentsShaded = 0;  ///< pixels that passed coverage (before the depth test)
  /// Vertices of the draws (mesh vertices; triangle corners under interpolated shading: those
  /// cluster culling leaves out are not transformed), and of them those lit per vertex: only the
  /// ones that triangles left after culling and the view-volume test use (flat shading: their
  /// provoking vertices). Zero lit under Phong shading.
  std::size_t verticesIn = 0;
  std::size_t verticesLit = 0;
  /// Of trianglesIn, those skipped before the vertex stage by RenderOptions::cullClusters.
  std::size_t trianglesSkipped = 0;
  /// Wall-clock seconds of the frame's stages: the vertex stage (transform, and lighting of the
  /// vertices that need it), submission (culling, clipping, setup and binning), and
  /// rasterization with fragment shading (the pipeline's flushes).
  double vertexSeconds = 0.0;
  double setupSeconds = 0.0;
  double rasterSeconds = 0.0;
  /// Shadow maps (Scene::shadows in "map" mode): wall-clock seconds fitting and drawing the maps
  /// that changed (the depth passes), and how many views (cascades, faces) were drawn.
  double shadowSeconds = 0.0;
  std::size_t shadowViewsDrawn = 0;
};

/// Renders `scene` into a scene.width × scene.height image (top row first). Throws
/// std::invalid_argument for a bad size (each in [1, 16384]) or a mesh whose indices or
/// attribute arrays are inconsistent (naming the object and the problem). Triangles with
/// non-finite coordinates are skipped; a zero-length normal lights as a zero normal.
Image render(const Scene& scene, const RenderOptions& options = {}, RenderStats* stats = nullptr);

/// The same renderer, kept between frames: its framebuffer, worker threads and scratch buffers
/// persist, so that rendering a scene again (same size, same meshes) allocates no memory.
/// Not thread-safe.
class Renderer {
 public:
  explicit Renderer(const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders `scene` as render() does, into the renderer's framebuffer (reallocated when the
  /// scene's size changes), and returns it; valid until the next call. Throws as render().
  const Framebuffer& render(const Scene& scene, RenderStats* stats = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightlab::raster
