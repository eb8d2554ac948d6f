// The pipeline's facade (pipeline.h): it owns the Frame and the stages and is the one place that
// calls more than one of them — submission (draw.h: vertex stage, triangle setup, clipping),
// lines and points (lines.h), then at each flush binning (bins.h), the tile loop (tiles.h) and
// forgetting what was drawn. Which file does what is listed in frame.h.
#include "lightlab/raster/pipeline.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <thread>

#include "lightlab/raster/bins.h"
#include "lightlab/raster/clip.h"
#include "lightlab/raster/draw.h"
#include "lightlab/raster/fragments.h"
#include "lightlab/raster/frame.h"
#include "lightlab/raster/lines.h"
#include "lightlab/raster/pixels.h"
#include "lightlab/raster/tiles.h"
#include "lightlab/raster/triangle_setup.h"
#include "lightlab/raster/vertex.h"
#include "lightlab/raster/workers.h"

namespace lightlab::raster {

struct Pipeline::Impl final : Flusher {
  Impl(Framebuffer& framebuffer, const PipelineOptions& options, std::shared_ptr<Workers> shared)
      : frame(framebuffer),
        workerPool(shared ? std::move(shared)
                          : std::make_shared<Workers>(
                                options.threads > 0
                                    ? options.threads
                                    : int(std::max(1u, std::thread::hardware_concurrency())))),
        workers(*workerPool),
        vertex(frame, workers, options.simd),
        triangleSetup(frame, vertex),
        draws(frame, workers, vertex, triangleSetup, *this, stats, options.simd),
        binner(frame, workers),
        tiles(frame, workers, options.simd, options.progress, fragments) {}

  Frame frame;
  // The worker threads, this pipeline's own or another's (PipelineOptions::workersOf).
  std::shared_ptr<Workers> workerPool;
  Workers& workers;
  PipelineStats stats;
  std::atomic<std::size_t> fragments{0};
  VertexStage vertex;
  TriangleSetup triangleSetup;
  DrawStage draws;
  Binner binner;
  TileLoop tiles;
  std::size_t storedBase = 0, storedCount = 0;  // vertexStorage's room in the pool
  std::atomic<std::size_t> storedProjected{0};  // of it, vertices projectStored projected

  // Rasterizes everything buffered, then forgets it; `keepVertices` keeps the vertex pool (a
  // draw in progress still refers to it).
  void flush(bool keepVertices) override {
    const auto start = std::chrono::steady_clock::now();
    binner.binPending();
    stats.binningSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    tiles.run();
    frame.pendingClear = {};
    forget(keepVertices);
    stats.rasterSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  // Before a clear: only what was drawn needs rasterizing first (an empty flush would still
  // report progress).
  void flushIfBuffered() {
    if (!frame.busyTiles.empty() || !frame.stagedChunks.empty()) flush(false);
  }

  // Applies a pending clear now, everywhere (when a clear of part of the framebuffer follows it,
  // or at destruction).
  void resolvePendingClear() {
    Framebuffer& fb = frame.fb;
    if (frame.pendingClear.color) {
      std::fill(fb.color.begin(), fb.color.end(), frame.pendingClear.rgba);
    }
    if (frame.pendingClear.depth) std::fill(fb.depth.begin(), fb.depth.end(), frame.pendingClear.z);
    frame.pendingClear = {};
  }

  // Forgets the rasterized primitives (and, unless keepVertices, the pool) and every state but
  // the current one.
  void forget(bool keepVertices) {
    frame.mergeAllBins();  // (every busy tile was drawn, its later bins merged: only in case)
    for (int tile : frame.busyTiles) {
      frame.bins[std::size_t(tile)].clear();
      frame.listed[std::size_t(tile)] = 0;
    }
    frame.busyTiles.clear();
    frame.triangleCount = 0;
    frame.lines.clear();
    frame.points.clear();
    frame.pixelRectangles.clear();
    if (!keepVertices) {
      frame.poolUsed = 0;
      storedCount = 0;
    }
    if (frame.states.size() > 1 || frame.stateUsed) {
      PipelineState keep = std::move(frame.states.back());
      frame.states.clear();
      frame.states.push_back(std::move(keep));
    }
    frame.stateUsed = false;
  }

  // Pipeline::triangle's working storage for the user clip planes.
  std::vector<Vertex> userClipPolygon, userClipScratch;

  // The stipple counter of the strip being drawn (setupLine), and its pieces' scratch.
  unsigned stippleCounter = 0;
  std::vector<Line> linePieces;

  void line(const Vertex& v1, const Vertex& v2, bool continueStipple) {
    ++stats.linesIn;
    linePieces.clear();
    setupLine(frame.fb.height, frame.current(), v1, v2, continueStipple, stippleCounter,
              linePieces);
    if (linePieces.empty()) return;
    const std::uint32_t state = frame.currentIndex();
    for (Line& l : linePieces) {
      l.state = state;
      binLine(l);
    }
  }

  void binLine(const Line& l) {
    const auto index = std::uint32_t(frame.lines.size());
    frame.lines.push_back(l);
    binner.binRect(index | (kLine << kKindShift), l.minX, l.minY, l.maxX, l.maxY);
  }

  void point(const Vertex& v) {
    ++stats.pointsIn;
    const PipelineState& s = frame.current();
    if (s.pointSmooth) {
      std::optional<Line> l = setupSmoothPoint(frame.fb.height, s, v);
      if (!l) return;
      l->state = frame.currentIndex();
      binLine(*l);
      return;
    }
    std::optional<Point> p = setupPoint(frame.fb.height, s, v);
    if (!p) return;
    p->state = frame.currentIndex();
    const auto index = std::uint32_t(frame.points.size());
    frame.points.push_back(*p);
    binner.binRect(index | (kPoint << kKindShift), p->minX, p->minY, p->maxX, p->maxY);
  }
};

Pipeline::Pipeline(Framebuffer& framebuffer, const PipelineOptions& options)
    : impl_(std::make_unique<Impl>(
          framebuffer, options,
          options.workersOf != nullptr ? options.workersOf->impl_->workerPool : nullptr)) {}

Pipeline::~Pipeline() {
  // Buffered primitives are discarded, but a clear is cheap and the framebuffer outlives us.
  impl_->resolvePendingClear();
}

void Pipeline::setState(const PipelineState& state) {
  impl_->draws.setState(state);
}

const PipelineState& Pipeline::state() const {
  return impl_->frame.states.back();
}

namespace {

// The colours flat shading shows, of `from`, on `to`: clipping then interpolates equal values, so
// that every piece of a clipped primitive shows its provoking vertex's colours.
void copyFlatColours(const Vertex& from, Vertex& to) {
  to.front = from.front;
  to.back = from.back;
  to.frontSecondary = from.frontSecondary;
  to.backSecondary = from.backSecondary;
}

}  // namespace

void Pipeline::triangle(const PipelineVertex& v0, const PipelineVertex& v1,
                        const PipelineVertex& v2, int provoking) {
  const PipelineState& s = impl_->frame.current();
  if (s.polygonOffset) [[unlikely]] {
    // The offset of the whole triangle, before any clipping (its pieces share its plane), on
    // copies of its vertices (the caller's may be another triangle's too).
    const float dz = polygonOffsetDepth(s, *s.polygonOffset, v0.clip, v1.clip, v2.clip);
    Vertex u[3] = {v0, v1, v2};
    for (Vertex& v : u) offsetClipDepth(s, v.clip, dz);
    submitTriangle(u[0], u[1], u[2], provoking);
    return;
  }
  submitTriangle(v0, v1, v2, provoking);
}

void Pipeline::submitTriangle(const PipelineVertex& v0, const PipelineVertex& v1,
                              const PipelineVertex& v2, int provoking) {
  const PipelineState& s = impl_->frame.current();
  if (s.clipPlaneMask != 0) [[unlikely]] {
    // The user clip planes first, then the pieces — a fan, each drawn as a triangle — as any.
    std::vector<Vertex>& poly = impl_->userClipPolygon;
    poly.assign({v0, v1, v2});
    if (s.shadeMode == ShadeMode::Flat) {
      const Vertex pv = poly[std::size_t(std::clamp(provoking, 0, 2))];
      for (Vertex& v : poly) copyFlatColours(pv, v);
    }
    clipToUserPlanes(poly, impl_->userClipScratch, s.clipPlaneMask, s.clipPlanes.data());
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
      const Vertex piece[3] = {poly[0], poly[i], poly[i + 1]};
      constexpr std::uint32_t kIndices[3] = {0, 1, 2};
      impl_->draws.drawTriangles(piece, 3, kIndices, 3, 2);
      --impl_->stats.trianglesIn;  // the submitted triangle counts once, below
    }
    ++impl_->stats.trianglesIn;
    return;
  }
  const Vertex tri[3] = {v0, v1, v2};
  constexpr std::uint32_t kIndices[3] = {0, 1, 2};
  impl_->draws.drawTriangles(tri, 3, kIndices, 3, provoking);
}

void Pipeline::triangles(std::span<const PipelineVertex> vertices,
                         std::span<const std::uint32_t> indices, int provoking) {
  impl_->draws.checkIndices(indices, vertices.size());
  if (impl_->frame.current().clipPlaneMask != 0 || impl_->frame.current().polygonOffset)
      [[unlikely]] {
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
      triangle(vertices[indices[t]], vertices[indices[t + 1]], vertices[indices[t + 2]], provoking);
    }
    return;
  }
  impl_->draws.drawTriangles(vertices.data(), vertices.size(), indices.data(), indices.size(),
                             provoking);
}

std::span<PipelineVertex> Pipeline::vertexStorage(std::size_t n) {
  Impl& m = *impl_;
  m.storedBase = m.draws.reserveVertices(n);
  m.storedCount = n;
  m.storedProjected = 0;
  return {m.frame.vertexPool.data() + m.storedBase, n};
}

void Pipeline::drawStored(std::span<const std::uint32_t> indices, int provoking,
                          const DeferredLighting* lighting) {
  Impl& m = *impl_;
  const std::size_t n = m.storedCount;
  m.storedCount = 0;
  const bool projected = m.storedProjected.exchange(0) == n;
  try {
    m.draws.drawPooled(m.storedBase, n, indices.data(), indices.size(), provoking, projected,
                       lighting, false);
  } catch (const std::invalid_argument&) {
    m.frame.poolUsed = m.storedBase;  // the stored vertices are dropped with the draw
    throw;
  }
}

int Pipeline::threads() const {
  return impl_->workers.threads();
}

void Pipeline::drawBatch(std::span<const BatchDraw> draws, FillVertices fill, void* context) {
  impl_->draws.drawBatch(draws, fill, context);
}

void Pipeline::projectStored(std::size_t begin, std::size_t end) {
  Impl& m = *impl_;
  end = std::min(end, m.storedCount);
  if (begin >= end) return;
  m.vertex.projectRange(m.frame.current(), m.storedBase + begin, end - begin);
  m.storedProjected += end - begin;
}

void Pipeline::parallelFor(std::size_t count, std::size_t grain,
                           void (*f)(void* context, std::size_t begin, std::size_t end),
                           void* context) {
  impl_->workers.parallelFor(
      count, 1, [&](std::size_t begin, std::size_t end) { f(context, begin, end); },
      std::max<std::size_t>(grain, 1));
}

void Pipeline::line(const PipelineVertex& v0, const PipelineVertex& v1, bool continueStipple) {
  const PipelineState& s = impl_->frame.current();
  if (s.clipPlaneMask != 0) [[unlikely]] {
    Vertex a = v0, b = v1;
    if (s.shadeMode == ShadeMode::Flat) copyFlatColours(b, a);  // the second vertex provokes
    if (!clipSegmentToUserPlanes(a, b, s.clipPlaneMask, s.clipPlanes.data())) {
      ++impl_->stats.linesIn;
      if (!continueStipple) impl_->stippleCounter = 0;
      return;
    }
    impl_->line(a, b, continueStipple);
    return;
  }
  impl_->line(v0, v1, continueStipple);
}

void Pipeline::point(const PipelineVertex& v) {
  const PipelineState& s = impl_->frame.current();
  if (s.clipPlaneMask != 0 && !insideUserPlanes(v.clip, s.clipPlaneMask, s.clipPlanes.data()))
      [[unlikely]] {
    ++impl_->stats.pointsIn;
    return;
  }
  impl_->point(v);
}

void Pipeline::pixels(std::shared_ptr<const PixelFragments> fragments) {
  if (!fragments) return;
  const PixelFragments& f = *fragments;
  const auto n = std::size_t(std::max(f.width, 0)) * std::size_t(std::max(f.height, 0));
  if (f.width < 0 || f.height < 0 || (!f.colors.empty() && f.colors.size() != n) ||
      (!f.depths.empty() && f.depths.size() != n) || (!f.covered.empty() && f.covered.size() != n))
    throw std::invalid_argument("Pipeline::pixels: arrays of width·height entries expected");
  if (n == 0) return;
  Impl& m = *impl_;
  const auto index = std::uint32_t(m.frame.pixelRectangles.size());
  const std::int64_t x1 = std::int64_t{f.x} + f.width - 1, y1 = std::int64_t{f.y} + f.height - 1;
  if (x1 < 0 || y1 < 0 || f.x >= m.frame.fb.width || f.y >= m.frame.fb.height) return;
  m.frame.pixelRectangles.push_back({std::move(fragments), m.frame.currentIndex()});
  m.binner.binRect(index | (kPixels << kKindShift), f.x, f.y,
                   int(std::min<std::int64_t>(x1, m.frame.fb.width - 1)),
                   int(std::min<std::int64_t>(y1, m.frame.fb.height - 1)));
}

void Pipeline::flush() {
  impl_->flush(false);
}

namespace {

// Calls clear(rect) for bands of rows of `rect` ∩ the framebuffer, on every thread.
template <class Clear>
void clearInBands(Pipeline& p, const Framebuffer& fb, const std::optional<PixelRect>& rect,
                  Clear&& clear) {
  const ClampedRect s = clampRect(fb, rect);
  if (s.x0 >= s.x1 || s.y0 >= s.y1) return;
  auto band = [&](std::size_t begin, std::size_t end) {
    clear(PixelRect{s.x0, s.y0 + int(begin), s.x1 - s.x0, int(end - begin)});
  };
  p.parallelFor(std::size_t(s.y1 - s.y0), 16, band);  // a band of rows per job
}

// Whether `rect` (none: everywhere) covers the whole framebuffer.
bool coversAll(const Framebuffer& fb, const std::optional<PixelRect>& rect) {
  const ClampedRect s = clampRect(fb, rect);
  return s.x0 == 0 && s.y0 == 0 && s.x1 == fb.width && s.y1 == fb.height;
}

}  // namespace

void Pipeline::clearColor(const glm::vec4& rgba, bool useStateMasks) {
  impl_->flushIfBuffered();
  const PipelineState& s = state();
  const glm::bvec4 mask = useStateMasks ? s.colorMask : glm::bvec4(true);
  Framebuffer& fb = impl_->frame.fb;
  const std::optional<PixelRect> rect = useStateMasks ? s.scissor : std::nullopt;
  if (glm::all(mask) && coversAll(fb, rect)) {
    // As Framebuffer::clearColor converts it.
    impl_->frame.pendingClear.color = true;
    impl_->frame.pendingClear.rgba = {toUnorm8(rgba.r), toUnorm8(rgba.g), toUnorm8(rgba.b),
                                      toUnorm8(rgba.a)};
    return;
  }
  impl_->resolvePendingClear();
  clearInBands(*this, fb, rect, [&](const PixelRect& band) { fb.clearColor(rgba, band, mask); });
}

void Pipeline::clearDepth(float value, bool useStateMasks) {
  impl_->flushIfBuffered();
  const PipelineState& s = state();
  const bool mask = useStateMasks ? s.depthMask : true;
  if (!mask) return;
  Framebuffer& fb = impl_->frame.fb;
  const std::optional<PixelRect> rect = useStateMasks ? s.scissor : std::nullopt;
  if (coversAll(fb, rect)) {
    impl_->frame.pendingClear.depth = true;
    impl_->frame.pendingClear.z = std::clamp(value, 0.0f, 1.0f);  // as Framebuffer::clearDepth
    return;
  }
  impl_->resolvePendingClear();
  clearInBands(*this, fb, rect, [&](const PixelRect& band) { fb.clearDepth(value, band, true); });
}

void Pipeline::clearStencil(std::uint8_t value, bool useStateMasks) {
  impl_->flushIfBuffered();
  const PipelineState& s = state();
  Framebuffer& fb = impl_->frame.fb;
  const std::optional<PixelRect> rect = useStateMasks ? s.scissor : std::nullopt;
  const std::uint8_t mask = useStateMasks ? s.ops.stencilWriteMask : std::uint8_t{0xff};
  fb.clearStencil(value, rect, mask);
}

const Framebuffer& Pipeline::framebuffer() {
  flush();
  return impl_->frame.fb;
}

PipelineStats Pipeline::stats() const {
  PipelineStats s = impl_->stats;
  s.fragmentsShaded = impl_->fragments.load();
  return s;
}

}  // namespace lightlab::raster
