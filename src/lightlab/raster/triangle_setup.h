// Triangle setup: a triangle of pool vertices is kept or dropped (outcodes: outside one clip
// plane, unusable; facing and culling, GL 2.1 §2.14.1), clipped when it crosses a clip plane, and
// set up in fixed point (edges, bounds, and the coverage of a triangle with small bounds) into a
// Triangle record. In: Frame's projected, outcodes and rasterVertices records; out: Triangles
// (and, for a clipped one, its pieces appended to Frame::triangles with their tiles).
// Private to raster/ (not installed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lightlab/raster/frame.h"
#include "lightlab/raster/setup.h"
#include "lightlab/raster/vertex.h"

namespace lightlab::raster {

enum Staged : std::uint8_t { kDropped, kReady, kNeedsClipping };

class TriangleSetup {
 public:
  TriangleSetup(Frame& buffered, VertexStage& vertexStage) : frame(buffered), vertex(vertexStage) {}

  // Facing and culling from the window-space signed area of a polygon of pool vertices (GL 2.1
  // §2.14.1); false when culled. `useBack`: back-facing under two-sided colour selection.
  bool faceAndCull(const PipelineState& s, const std::uint32_t* idx, std::size_t n,
                   bool& useBack) const {
    float area = 0.0f;
    if (n == 3) {  // the same sum, unrolled, from the line staging reads anyway
      const Projected &a = frame.projected[idx[0]], &b = frame.projected[idx[1]],
                      &c = frame.projected[idx[2]];
      area += a.wx * b.wy - b.wx * a.wy;
      area += b.wx * c.wy - c.wx * b.wy;
      area += c.wx * a.wy - a.wx * c.wy;
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3& a = frame.rasterVertices[idx[i]].window;
        const glm::vec3& b = frame.rasterVertices[idx[(i + 1) % n]].window;
        area += a.x * b.y - b.x * a.y;
      }
    }
    const bool ccw = area > 0.0f;
    const bool backFacing = s.frontFace == FrontFace::CounterClockwise ? !ccw : ccw;
    if (s.cull == CullMode::FrontAndBack || (s.cull == CullMode::Back && backFacing) ||
        (s.cull == CullMode::Front && !backFacing)) {
      return false;
    }
    useBack = backFacing && s.twoSide;
    return true;
  }

  // The fixed-point setup of pool triangle idx; false for zero area or no pixel to cover.
  // `provoking`: which of idx flat shading takes the colours of. (The per-triangle and per-pixel
  // helpers are always inlined: the hot loops that call them outgrow GCC's inlining budget.)
  [[gnu::always_inline]] bool setup(const std::uint32_t (&idx)[3], int provoking, bool useBack,
                                    std::uint32_t state, Triangle& t) const {
    std::int64_t fx[3], fy[3];
    for (int k = 0; k < 3; ++k) {
      fx[k] = frame.projected[idx[k]].fx;
      fy[k] = frame.projected[idx[k]].fy;
    }
    bool flipped = false;
    if (!setupTriangle(fx, fy, t.fixed, flipped)) return false;
    // No pixel centre within the bounds (a sliver or a speck between centres): nothing to draw.
    if (t.fixed.minX > t.fixed.maxX || t.fixed.minY > t.fixed.maxY) return false;
    // Most triangles of a dense mesh have small bounds: their coverage is found here, once (and
    // one that covers no pixel centre is not kept).
    const bool small = hasSmallBounds(t.fixed);
    const std::uint32_t mask = small ? coverageMask(t.fixed) : 0;
    if (small && mask == 0) return false;
    t.v[0] = idx[0];
    t.v[1] = flipped ? idx[2] : idx[1];
    t.v[2] = flipped ? idx[1] : idx[2];
    t.set(state, flipped && provoking != 0 ? 3 - provoking : provoking, useBack, mask, small);
    return true;
  }

  // A triangle whose vertices are all inside the clip planes is set up straight away (any
  // thread); one that needs clipping waits for the submitting thread.
  [[gnu::always_inline]] Staged stage(const PipelineState& s, const std::uint32_t (&idx)[3],
                                      int provoking, std::uint32_t state, Triangle& t) const {
    const std::uint32_t o0 = frame.outcodes[idx[0]], o1 = frame.outcodes[idx[1]],
                        o2 = frame.outcodes[idx[2]];
    if (((o0 | o1 | o2) & kUnusable) != 0) return kDropped;
    if ((o0 & o1 & o2) != 0) return kDropped;  // all outside one plane: nothing is left
    if ((o0 | o1 | o2) != 0) return kNeedsClipping;
    bool useBack = false;
    if (!faceAndCull(s, idx, 3, useBack)) return kDropped;
    // Set up on the stack: the buffer is written only for a triangle that stays (many small ones
    // cover no pixel centre).
    Triangle local;
    if (!setup(idx, provoking, useBack, state, local)) return kDropped;
    t = local;
    return kReady;
  }

  // Clips pool triangle idx against the near and far planes and the guard band, then sets up
  // the pieces of the polygon left after the buffered triangles (the caller bins them), and
  // returns how many it kept. `provoking`: the pool index of the vertex whose colours flat
  // shading takes; they become every polygon vertex's. On the submitting thread only.
  std::size_t clipAndSetup(const PipelineState& s, const std::uint32_t (&idx)[3],
                           std::uint32_t provoking, std::uint32_t state);

 private:
  Frame& frame;
  VertexStage& vertex;
  std::vector<Vertex> poly, scratch;
  std::vector<std::uint32_t> polygon;
};

}  // namespace lightlab::raster
