#include "lightlab/raster/vertex.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <span>

namespace lightlab::raster {

glm::vec3 VertexStage::toWindow(const PipelineState& s, const glm::vec4& clip) {
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  // glDepthRange clamps both to [0, 1] (GL 2.1 §2.11.1).
  const float n = std::clamp(s.depthNear, 0.0f, 1.0f), f = std::clamp(s.depthFar, 0.0f, 1.0f);
  return {(ndc.x * 0.5f + 0.5f) * float(s.viewport.width) + float(s.viewport.x),
          (ndc.y * 0.5f + 0.5f) * float(s.viewport.height) + float(s.viewport.y),
          n + (f - n) * (ndc.z * 0.5f + 0.5f)};
}

Projection VertexStage::project(const PipelineState& s, const glm::vec4& c, bool clipped) const {
  Projection p{};
  for (int k = 0; k < 4 && !clipped; ++k) {
    if (!std::isfinite(c[k])) {
      p.outcode = kUnusable;
      return p;
    }
  }
  // The planes of clipPolygon below, d(v) ≥ 0 inside.
  if (!clipped) {
    p.outcode = std::uint8_t((c.z + c.w < 0.0f ? kOutNear : 0) | (c.w - c.z < 0.0f ? kOutFar : 0) |
                             (kGuardBand * c.w - c.x < 0.0f ? kOutRight : 0) |
                             (kGuardBand * c.w + c.x < 0.0f ? kOutLeft : 0) |
                             (kGuardBand * c.w - c.y < 0.0f ? kOutTop : 0) |
                             (kGuardBand * c.w + c.y < 0.0f ? kOutBottom : 0));
    if (p.outcode != 0) return p;
  }
  p.window = toWindow(s, c);
  // Clipping keeps well-formed triangles inside the guard band; where float precision was lost
  // (coordinates near 1e30, w near 0) a vertex can still land far outside or be non-finite.
  const float limit =
      2.0f * kGuardBand * float(std::max(s.viewport.width, s.viewport.height)) + 16.0f;
  if (!(std::abs(p.window.x - float(s.viewport.x)) <= limit &&
        std::abs(p.window.y - float(s.viewport.y)) <= limit && std::isfinite(p.window.z))) {
    p.outcode = kUnusable;
    return p;
  }
  p.invW = 1.0f / c.w;
  // Within `limit` of the viewport's corner, itself within kMaxViewportOffset: in fixed point
  // (times 256) |window| fits 32 bits.
  static_assert((2 * std::int64_t(kGuardBand) * kMaxViewportSize + 16 + kMaxViewportOffset +
                 kMaxViewportSize) *
                    kSubpixelOne <
                std::numeric_limits<std::int32_t>::max());
  p.fixed.fx = std::int32_t(toFixed(p.window.x));
  p.fixed.fy = std::int32_t(toFixed(p.window.y));
  return p;
}

std::uint32_t VertexStage::addVertices(const PipelineState& s, const Vertex* v, std::size_t n,
                                       bool clipped) {
  const std::size_t base = frame.growPool(n);
  std::copy(v, v + n, frame.vertexPool.begin() + std::ptrdiff_t(base));
  projectVertices(s, base, n, clipped);
  return std::uint32_t(base);
}

void VertexStage::projectVertices(const PipelineState& s, std::size_t base, std::size_t n,
                                  bool clipped) {
  workers.parallelFor(n, kParallelVertices, [&](std::size_t begin, std::size_t end) {
    if (!clipped) {
      projectRange(s, base + begin, end - begin);
      return;
    }
    for (std::size_t i = begin; i < end; ++i) {
      store(base + i, project(s, frame.vertexPool[base + i].clip, clipped));
    }
  });
}

void VertexStage::store(std::size_t i, const Projection& p, bool litLater) {
  frame.projected[i] = {p.outcode != 0 ? kOutsideFx : p.fixed.fx, p.fixed.fy, p.window.x,
                        p.window.y};
  frame.outcodes[i] = std::uint8_t(p.outcode);
  if (litLater) {
    frame.rasterVertices[i].window = p.window;
    frame.rasterVertices[i].invW = p.invW;
  } else {
    frame.rasterVertices[i] = {p.window, p.invW, frame.vertexPool[i].front};
  }
}

void VertexStage::projectRange(const PipelineState& s, std::size_t first, std::size_t n,
                               bool litLater) {
  if (!simd) {
    for (std::size_t i = first; i < first + n; ++i) {
      store(i, project(s, frame.vertexPool[i].clip, false), litLater);
    }
    return;
  }
  const detail::ProjectParams params = projectParams(s);
  constexpr std::size_t kBlock = Pipeline::kClipBlock;  // a multiple of every target's lanes
  alignas(64) float in[4][kBlock];
  for (std::size_t done = 0; done < n; done += kBlock) {
    const std::size_t m = std::min(kBlock, n - done);
    for (std::size_t i = 0; i < m; ++i) {
      const glm::vec4& c = frame.vertexPool[first + done + i].clip;
      in[0][i] = c.x, in[1][i] = c.y, in[2][i] = c.z, in[3][i] = c.w;
    }
    projectBlock(params, first + done, m, in, litLater);
  }
}

detail::ProjectParams VertexStage::projectParams(const PipelineState& s) {
  const float nearDepth = std::clamp(s.depthNear, 0.0f, 1.0f);
  const float farDepth = std::clamp(s.depthFar, 0.0f, 1.0f);
  return {kGuardBand,
          float(s.viewport.width),
          float(s.viewport.height),
          float(s.viewport.x),
          float(s.viewport.y),
          nearDepth,
          farDepth - nearDepth,
          2.0f * kGuardBand * float(std::max(s.viewport.width, s.viewport.height)) + 16.0f,
          {kOutNear, kOutFar, kOutRight, kOutLeft, kOutTop, kOutBottom},
          kUnusable};
}

void VertexStage::projectBlock(const detail::ProjectParams& params, std::size_t first,
                               std::size_t m, float (&in)[4][Pipeline::kClipBlock], bool litLater) {
  constexpr std::size_t kBlock = Pipeline::kClipBlock;
  const std::size_t padded = (m + 15) / 16 * 16;
  for (std::size_t i = m; i < padded; ++i) in[0][i] = in[1][i] = in[2][i] = 0.0f, in[3][i] = 1.0f;
  if (litLater) {  // the records written by the kernel (the front colour comes later)
    static_assert(sizeof(RasterVertex) % sizeof(float) == 0 && offsetof(RasterVertex, invW) == 12);
    const detail::ProjectPlanes planes{in[0],   in[1],   in[2],   in[3],   nullptr, nullptr,
                                       nullptr, nullptr, nullptr, nullptr, nullptr};
    detail::projectRecords(params, planes, m,
                           {&frame.projected[first].fx, &frame.rasterVertices[first].window.x,
                            sizeof(RasterVertex) / sizeof(float), &frame.outcodes[first]});
    return;
  }
  alignas(64) float out[4][kBlock];
  alignas(64) std::int32_t fixed[2][kBlock], codes[kBlock];
  const detail::ProjectPlanes planes{in[0],  in[1],  in[2],    in[3],    out[0], out[1],
                                     out[2], out[3], fixed[0], fixed[1], codes};
  detail::projectPlanes(params, planes, padded);
  for (std::size_t i = 0; i < m; ++i) {
    store(first + i,
          {{out[0][i], out[1][i], out[2][i]},
           out[3][i],
           {fixed[0][i], fixed[1][i], 0.0f, 0.0f},
           std::uint32_t(codes[i])},
          litLater);
  }
}

std::size_t VertexStage::lightRange(const Pipeline::DeferredLighting& deferred,
                                    std::size_t poolBase, std::size_t n, std::size_t begin,
                                    std::size_t end) {
  const std::span<PipelineVertex> storage(frame.vertexPool.data() + poolBase, n);
  constexpr std::size_t kChunk = 256;
  std::size_t lit = 0;
  for (std::size_t first = begin; first < end; first += kChunk) {
    std::uint32_t marked[kChunk];
    const std::size_t last = std::min(end, first + kChunk);
    std::uint8_t* const marks = frame.lightMarks.data() + poolBase;
    std::uint8_t* const done = frame.lightDone.data() + poolBase;
    // The needed ones not lit yet: whole vectors of marks in SIMD lanes, the rest one at a time.
    const std::size_t whole = (last - first) / 16 * 16;
    std::size_t count = detail::takeMarked(marks, done, first, whole, kNeeded, marked);
    for (std::size_t v = first + whole; v < last; ++v) {
      if (marks[v] != kNeeded || done[v] != 0) continue;
      marked[count++] = std::uint32_t(v);
      done[v] = 1;
    }
    if (count == 0) continue;
    if (deferred.lightFront != nullptr) {
      static_assert(sizeof(RasterVertex) % sizeof(float) == 0);
      deferred.lightFront(deferred.context, storage, {marked, count},
                          &frame.rasterVertices[poolBase].front.x,
                          sizeof(RasterVertex) / sizeof(float));
    } else {
      deferred.light(deferred.context, storage, {marked, count});
      for (std::size_t i = 0; i < count; ++i) {
        frame.rasterVertices[poolBase + marked[i]].front = storage[marked[i]].front;
      }
    }
    lit += count;
  }
  return lit;
}

void VertexStage::lightMarked(const Pipeline::DeferredLighting& deferred, std::size_t poolBase,
                              std::size_t n, PipelineStats& stats) {
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> lit{0};
  workers.parallelFor(
      n, kParallelLighting,
      [&](std::size_t begin, std::size_t end) {
        // (One thread alone gets the whole range.)
        lit.fetch_add(lightRange(deferred, poolBase, n, begin, end), std::memory_order_relaxed);
      },
      256);
  stats.verticesLit += lit.load();
  stats.lightingSeconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace lightlab::raster
