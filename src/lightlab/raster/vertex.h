// The vertex stage's part in the pipeline: the projection of pool vertices (clip → window
// coordinates, outcodes against the clip planes, the fixed-point position staging reads and the
// record rasterization reads), by the SIMD kernel (project.h) or one vertex at a time with the
// same bits, and deferred lighting: the lighting of the vertices that staging marked as used by
// a triangle left after culling. In: Frame::vertexPool; out: Frame's projected, outcodes and
// rasterVertices records.
// Private to raster/ (not installed).
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/raster/frame.h"
#include "lightlab/raster/project.h"
#include "lightlab/raster/workers.h"

namespace lightlab::raster {

class VertexStage {
 public:
  VertexStage(Frame& buffered, Workers& threads, bool useSimd)
      : frame(buffered), workers(threads), simd(useSimd) {}

  // Window coordinates (y up) as raster::render always computed them.
  static glm::vec3 toWindow(const PipelineState& s, const glm::vec4& clip);

  // `clipped`: a vertex of a clipped polygon, inside the planes up to rounding (no outcode).
  Projection project(const PipelineState& s, const glm::vec4& c, bool clipped) const;

  // Appends vertices to the pool with their window positions; returns the first one's index.
  std::uint32_t addVertices(const PipelineState& s, const Vertex* v, std::size_t n,
                            bool clipped = false);

  void projectVertices(const PipelineState& s, std::size_t base, std::size_t n, bool clipped);

  // Pool vertex i's projection, and its colour for the rasterizer — unless `litLater`: deferred
  // lighting stores the colour of each vertex a triangle left after culling uses, and no other
  // vertex's is read.
  void store(std::size_t i, const Projection& p, bool litLater = false);

  // project() of the pool vertices [first, first + n) (not clipped ones), by the SIMD kernel
  // unless SIMD is off: the same results.
  void projectRange(const PipelineState& s, std::size_t first, std::size_t n,
                    bool litLater = false);

  static detail::ProjectParams projectParams(const PipelineState& s);

  // The SIMD projection of pool vertices [first, first + m) (m ≤ kClipBlock) from their clip
  // positions' planes `in` (room for kClipBlock each; padded here).
  void projectBlock(const detail::ProjectParams& params, std::size_t first, std::size_t m,
                    float (&in)[4][Pipeline::kClipBlock], bool litLater);

  // Lights the vertices marked kNeeded among [poolBase + begin, poolBase + end) of a draw's
  // stored vertices [poolBase, poolBase + n), in batches; returns how many it lit.
  std::size_t lightRange(const Pipeline::DeferredLighting& deferred, std::size_t poolBase,
                         std::size_t n, std::size_t begin, std::size_t end);

  // Lights the stored vertices [poolBase, poolBase + n) marked kNeeded, on every thread: each
  // chunk of vertices collects its own marked ones (the scan is part of the parallel step) and
  // lights them, so that a thread mostly reads the vertices it transformed.
  void lightMarked(const Pipeline::DeferredLighting& deferred, std::size_t poolBase, std::size_t n,
                   PipelineStats& stats);

 private:
  Frame& frame;
  Workers& workers;
  bool simd;
};

}  // namespace lightlab::raster
