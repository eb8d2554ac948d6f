#include "lightlab/raster/draw.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "lightlab/raster/x86.h"

namespace lightlab::raster {

void DrawStage::checkIndices(std::span<const std::uint32_t> indices, std::size_t n) {
  if (indices.size() % 3 != 0) {
    throw std::invalid_argument(
        fmt::format("{} triangle indices: expected a multiple of 3", indices.size()));
  }
  std::atomic<std::size_t> firstBad{indices.size()};
  workers.parallelFor(indices.size(), kParallelTriangles, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      if (indices[i] < n) continue;
      keepLowest(firstBad, i);
      return;
    }
  });
  const std::size_t i = firstBad.load();
  if (i < indices.size()) throwIndexOutOfRange(i, indices[i], n);
}

void DrawStage::keepLowest(std::atomic<std::size_t>& lowest, std::size_t i) {
  std::size_t seen = lowest.load();
  while (i < seen && !lowest.compare_exchange_weak(seen, i)) {
  }
}

void DrawStage::throwIndexOutOfRange(std::size_t i, std::uint32_t index, std::size_t n) {
  throw std::invalid_argument(
      fmt::format("index {} = {} is out of range: expected [0, {})", i, index, n));
}

void DrawStage::drawTriangles(const Vertex* vertices, std::size_t vertexCount,
                              const std::uint32_t* indices, std::size_t indexCount,
                              int provokingIndex) {
  if (indexCount < 3 || !validViewport(frame.current().viewport)) {
    stats.trianglesIn += indexCount / 3;
    return;
  }
  const std::size_t base = reserveVertices(vertexCount);
  std::copy(vertices, vertices + vertexCount, frame.vertexPool.begin() + std::ptrdiff_t(base));
  drawPooled(base, vertexCount, indices, indexCount, provokingIndex, false, nullptr, true);
}

void DrawStage::prepareJob(StageJob& job, const PipelineState& s, std::uint32_t state,
                           const std::uint32_t* indices, std::size_t first, std::size_t n,
                           std::uint32_t base, std::size_t vertexCount, int pv,
                           bool checkWhileStaging, bool mark, bool ranged,
                           std::span<const IndexRange> ranges, bool whole) {
  job.s = &s;
  job.state = state;
  job.clipSource = {};
  job.indices = indices + 3 * first;
  job.n = n;
  job.ranged = ranged;
  job.whole = ranged && whole;
  job.offset = first;
  job.ranges = ranges;
  std::size_t slots = n;
  if (job.whole) {
    slots = 0;
    for (const IndexRange& r : ranges) slots += r.end - r.begin;
  }
  job.start = frame.addTriangles(slots);
  // Each chunk of kStageChunk triangles keeps what stays — triangles set up, and those to
  // clip (a marker in tileRects) — in order at the front of its slots, so that binning and
  // rasterization read dense memory. (A whole draw's job is one chunk.)
  job.chunks = job.whole ? 1 : (n + kStageChunk - 1) / kStageChunk;
  job.chunkBase = frame.stagedChunks.size();
  frame.stagedChunks.resize(job.chunkBase + job.chunks);  // reuses the capacity of earlier frames
  job.base = base;
  job.vertexCount = vertexCount;
  job.pv = pv;
  // Flat triangles read their provoking vertex's colours only (clipping interpolates all).
  job.flat = s.shadeMode == ShadeMode::Flat;
  job.checkWhileStaging = checkWhileStaging;
  job.mark = mark;
  Triangle flags, flipped, back;
  flags.set(state, pv, false, 0, true);
  flipped.set(state, pv != 0 ? 3 - pv : pv, false, 0, true);
  back.set(0, 0, true);
  job.params = {base,
                std::uint32_t(vertexCount),
                s.frontFace == FrontFace::CounterClockwise,
                s.cull == CullMode::Front || s.cull == CullMode::FrontAndBack,
                s.cull == CullMode::Back || s.cull == CullMode::FrontAndBack,
                s.twoSide,
                flags.bits,
                flipped.bits,
                back.bits,
                Triangle::kMaskShift,
                frame.fb.width,
                frame.fb.height,
                kTileShift};
  job.ready = 0;
  job.needsClipping = 0;
  job.firstBad = n;
}

namespace {

// The vertices a kept triangle lights: its provoking one (flat) or all three. (Everything by
// value: the loops that call it keep it in registers; inlined where it is called, as the lambda
// it was.)
[[gnu::always_inline]] inline void markLit(std::uint8_t* marks, bool flatOnly, int provoking,
                                           const std::uint32_t* tri) {
  auto mark = [marks](std::uint32_t v) {
    std::atomic_ref<std::uint8_t>(marks[v]).store(kNeeded, std::memory_order_relaxed);
  };
  if (flatOnly) {
    mark(tri[provoking]);
  } else {
    mark(tri[0]), mark(tri[1]), mark(tri[2]);
  }
}

}  // namespace

void DrawStage::stageOne(StageJob& job, RangeState& r, std::size_t i) {
  const std::uint32_t* tri = job.indices + 3 * i;
  if (job.checkWhileStaging &&
      (tri[0] >= job.vertexCount || tri[1] >= job.vertexCount || tri[2] >= job.vertexCount)) {
    keepLowest(job.firstBad, i);
    return;
  }
  const std::uint32_t idx[3] = {job.base + tri[0], job.base + tri[1], job.base + tri[2]};
  Triangle& t = frame.triangles[r.kept];
  const Staged staged = triangleSetup.stage(*job.s, idx, job.pv, job.state, t);
  if (staged == kDropped) return;
  if (staged == kReady) {
    // Set up in triangles[kept]: its tiles (whose rows the range takes in), the vertices it
    // lights.
    const TileRect rect = frame.tileRect(t.fixed.minX, t.fixed.minY, t.fixed.maxX, t.fixed.maxY);
    if (rect.x0 <= rect.x1) {
      r.rowMin = std::min(r.rowMin, int(rect.y0)), r.rowMax = std::max(r.rowMax, int(rect.y1));
    }
    frame.tileRects[r.kept] = rect;
    ++r.readyHere;
    ++r.kept;
    if (r.marks != nullptr) markLit(r.marks, job.flat, job.pv, tri);
    return;
  }
  std::copy(idx, idx + 3, t.v);  // clipped later, in order, on this thread
  t.set(job.state, job.pv, false);
  frame.tileRects[r.kept] = kToClip;
  ++r.clippingHere;
  ++r.kept;
  if (r.marks != nullptr) markLit(r.marks, false, job.pv, tri);
}

void DrawStage::stageBlocks(StageJob& job, RangeState& r, std::size_t from, std::size_t to) {
  // Blocks of triangles through the SIMD staging; what it leaves, one at a time.
  constexpr std::size_t kBlock = 256;
  alignas(64) std::int32_t quarter[4][4 * kBlock];
  alignas(64) std::int32_t code[kBlock];
  alignas(64) std::int32_t keptList[kBlock + 16];
  alignas(64) std::int32_t rects[2 * kBlock];  // TileRect's layout
  const detail::StagedPlanes planes{
      keptList, code, {quarter[0], quarter[1], quarter[2], quarter[3]}, rects};
  static_assert(sizeof(TileRect) == 8 && offsetof(TileRect, y0) == 2 &&
                offsetof(TileRect, x1) == 4 && offsetof(TileRect, y1) == 6);
  static_assert(sizeof(Triangle) == 4 * detail::kRecordWords && offsetof(Triangle, fixed) == 0 &&
                offsetof(FixedTriangle, area2) == 40 && offsetof(Triangle, v) == 48 &&
                offsetof(Triangle, bits) == 60);
  const auto* projectedWords = reinterpret_cast<const std::int64_t*>(frame.projected.data());
  // With other threads, the slots a block will fill were read by another core (binning,
  // rasterizing the last flush): each store then waited for that core to give up its copy, and
  // the store buffer filled (across dies, 4 of vertex's 17 ms; session 40, docs/performance.md).
  // Their ownership is asked for first, while the block is staged. (One thread owns them.)
  const bool claim = workers.threads() > 1 && x86::hasPrefetchWrite();
  for (std::size_t i = from; i < to;) {
    const std::size_t m = std::min(kBlock, to - i);
    if (claim) {
      const auto* record = reinterpret_cast<const unsigned char*>(frame.triangles.data() + r.kept);
      for (std::size_t b = 0; b < m; ++b) x86::prefetchWrite(record + sizeof(Triangle) * b);
      const auto* rect = reinterpret_cast<const unsigned char*>(frame.tileRects.data() + r.kept);
      // (Every line the rectangles touch: the first and the last may be partly another's.)
      for (std::size_t b = 0; b < m * sizeof(TileRect); b += 64) x86::prefetchWrite(rect + b);
      x86::prefetchWrite(rect + m * sizeof(TileRect) - 1);
    }
    std::size_t listed = 0;
    const std::size_t decided = detail::stageSmall(job.params, projectedWords, job.indices + 3 * i,
                                                   m, planes, listed, r.rowMin, r.rowMax);
    // The ready ones, as stageOne would keep them, with what the loop changes in registers
    // (r lives in memory while stageOne may change it).
    auto* const records = reinterpret_cast<unsigned char*>(frame.triangles.data());
    TileRect* const slots = frame.tileRects.data();
    const std::uint32_t* const tris = job.indices + 3 * i;
    // (Copies: read through r and job, they were reread for every triangle.)
    std::uint8_t* const blockMarks = r.marks;
    const bool blockFlat = job.flat;
    const int blockPv = job.pv;
    std::size_t at = r.kept, ready = 0;
    for (std::size_t j = 0; j < listed; ++j) {
      const auto k = std::size_t(keptList[j]);
      if (code[k] != detail::kStageReady) [[unlikely]] {
        r.kept = at, r.readyHere += ready, ready = 0;
        if (code[k] == detail::kStageSlow) {
          stageOne(job, r, i + k);
        } else {
          keepLowest(job.firstBad, i + k);
        }
        at = r.kept;
        continue;
      }
      unsigned char* record = records + sizeof(Triangle) * at;
      for (int q = 0; q < 4; ++q) std::memcpy(record + 16 * q, quarter[q] + 4 * k, 16);
      std::memcpy(slots + at, rects + 2 * k, sizeof(TileRect));  // (its rows taken in)
      ++at, ++ready;
      if (blockMarks != nullptr) markLit(blockMarks, blockFlat, blockPv, tris + 3 * k);
    }
    r.kept = at, r.readyHere += ready;
    for (std::size_t k = decided; k < m; ++k) stageOne(job, r, i + k);
    i += m;
  }
}

void DrawStage::stagePiece(StageJob& job, RangeState& r, std::size_t from, std::size_t to) {
  if (!simd || to - from < 16) {  // (fewer than a vector of lanes: one at a time)
    for (std::size_t i = from; i < to; ++i) stageOne(job, r, i);
    return;
  }
  stageBlocks(job, r, from, to);
}

void DrawStage::stageRange(StageJob& job, std::size_t begin, std::size_t end, std::uint32_t owner) {
  // The draw's light marks, by draw vertex (null without deferred lighting).
  RangeState r{job.start + begin,
               job.mark ? frame.lightMarks.data() + job.base : nullptr,
               0,
               0,
               frame.tilesY,
               -1};
  if (job.ranged) {
    forEachIn(job.ranges, job.offset + begin, job.offset + end, [&](std::size_t a, std::size_t b) {
      stagePiece(job, r, a - job.offset, b - job.offset);
    });
  } else {
    stagePiece(job, r, begin, end);
  }
  frame.stagedChunks[job.chunkBase + begin / kStageChunk] = {
      std::uint32_t(job.start + begin),
      std::uint32_t(r.kept - job.start - begin),
      0,
      std::int16_t(r.rowMin),
      std::int16_t(r.rowMax),
      owner};
  job.ready += r.readyHere;
  job.needsClipping += r.clippingHere;
}

void DrawStage::finishJob(StageJob& job) {
  stats.trianglesDrawn += job.ready.load();
  if (job.needsClipping.load() == 0) return;
  for (std::size_t c = job.chunkBase; c < job.chunkBase + job.chunks; ++c) {
    StagedChunk& chunk = frame.stagedChunks[c];
    chunk.clippedFirst = std::uint32_t(frame.clippedRanges.size());
    for (std::uint32_t i = chunk.first; i < chunk.first + chunk.kept; ++i) {
      if (!frame.toClip(i)) continue;
      const Triangle& t = frame.triangles[i];
      const std::uint32_t idx[3] = {t.v[0], t.v[1], t.v[2]};
      if (const ClipSource& from = job.clipSource; from.fill != nullptr) {
        for (std::uint32_t v : idx) {
          float x, y, z, w;
          const std::size_t k = v - job.base;
          from.fill(from.context, from.draw, k, k + 1, &x, &y, &z, &w);
          frame.vertexPool[v].clip = {x, y, z, w};
        }
      }
      if (job.mark) {  // (DeferredLighting::lightFront left the lit front colour there only)
        for (std::uint32_t v : idx) frame.vertexPool[v].front = frame.rasterVertices[v].front;
      }
      const auto begin = std::uint32_t(frame.triangleCount);
      stats.trianglesDrawn += triangleSetup.clipAndSetup(*job.s, idx, t.provoking(), job.state);
      frame.clippedRanges.push_back({begin, std::uint32_t(frame.triangleCount)});
      for (std::uint32_t piece = begin; piece < frame.triangleCount; ++piece) {
        const TileRect& r = frame.tileRects[piece];
        if (r.x0 > r.x1) continue;
        chunk.rowMin = std::min(chunk.rowMin, r.y0);
        chunk.rowMax = std::max(chunk.rowMax, r.y1);
      }
    }
  }
}

void DrawStage::dropEmptyChunks(std::size_t from) {
  frame.stagedChunks.erase(
      std::remove_if(frame.stagedChunks.begin() + std::ptrdiff_t(from), frame.stagedChunks.end(),
                     [](const StagedChunk& c) { return c.kept == 0; }),
      frame.stagedChunks.end());
}

void DrawStage::drawPooled(std::size_t poolBase, std::size_t vertexCount,
                           const std::uint32_t* indices, std::size_t indexCount, int provokingIndex,
                           bool preProjected, const Pipeline::DeferredLighting* deferred,
                           bool checked, bool ranged, std::span<const IndexRange> ranges,
                           const ClipSource& clipSource) {
  const std::size_t count = indexCount / 3;
  const bool drawable = count > 0 && validViewport(frame.current().viewport);
  const bool checkWhileStaging = !checked && drawable && indexCount % 3 == 0 &&
                                 frame.triangleCount + count <= kMaxBufferedTriangles;
  if (!checked && !checkWhileStaging) checkIndices({indices, indexCount}, vertexCount);
  stats.trianglesIn += count;
  if (!drawable) return;
  if (!preProjected) vertex.projectVertices(frame.current(), poolBase, vertexCount, false);
  const auto base = std::uint32_t(poolBase);
  const int pv = std::clamp(provokingIndex, 0, 2);
  if (deferred != nullptr) {
    // Marks by pool index (only grows).
    frame.growLightMarks(poolBase + vertexCount);
    frame.clearLightMarks(poolBase, vertexCount);
  }
  for (std::size_t first = 0; first < count;) {
    if (frame.triangleCount >= kMaxBufferedTriangles) flusher.flush(true);
    const std::size_t n = std::min(count - first, kMaxBufferedTriangles - frame.triangleCount);
    const PipelineState& s = frame.current();
    const std::uint32_t state = frame.currentIndex();
    StageJob job;
    prepareJob(job, s, state, indices, first, n, base, vertexCount, pv, checkWhileStaging,
               deferred != nullptr, ranged, ranges);
    job.giveClipSource(clipSource);
    // Thread k starts on the k-th part of the chunks (parallelFor): its tiles' likely owner.
    const std::size_t parts = std::size_t(workers.threads());
    auto ownerOf = [&](std::size_t begin) {
      if (parts <= 1 || n < kParallelTriangles) return std::uint32_t(0);
      const std::size_t c = begin / kStageChunk;
      std::size_t p = parts - 1;
      while (p > 0 && job.chunks * p / parts > c) --p;
      return std::uint32_t(p);
    };
    workers.parallelFor(
        n, kParallelTriangles,
        [&](std::size_t begin, std::size_t end) { stageRange(job, begin, end, ownerOf(begin)); },
        kStageChunk);
    if (const std::size_t bad = job.firstBad.load(); bad < n) {
      // Nothing of the draw stays (it is the only piece: nothing was binned yet).
      frame.triangleCount = job.start;
      frame.stagedChunks.resize(job.chunkBase);
      stats.trianglesIn -= count;
      const std::uint32_t* tri = indices + 3 * (first + bad);
      const int k = tri[0] >= vertexCount ? 0 : tri[1] >= vertexCount ? 1 : 2;
      throwIndexOutOfRange(3 * (first + bad) + std::size_t(k), tri[k], vertexCount);
    }
    if (deferred != nullptr) vertex.lightMarked(*deferred, poolBase, vertexCount, stats);
    // Clipping (rare) on this thread; binning waits for the flush.
    finishJob(job);
    dropEmptyChunks(job.chunkBase);
    first += n;
  }
}

void DrawStage::setState(const PipelineState& state) {
  if (state == frame.states.back()) return;
  // Triangles name their state in kStateBits: past that many distinct states, flush first.
  if (frame.stateUsed && frame.states.size() > Triangle::kStateMask) flusher.flush(false);
  if (frame.stateUsed) {
    frame.states.push_back(state);
    frame.stateUsed = false;
  } else {
    frame.states.back() = state;
  }
}

void DrawStage::fillAndProject(const Pipeline::BatchDraw& d, Pipeline::FillVertices fill,
                               void* context, std::size_t draw, std::span<PipelineVertex> storage,
                               const PipelineState& s, std::size_t base, std::size_t from,
                               std::size_t to, std::atomic<std::int64_t>& projectionNs) {
  auto vertices = [&](std::size_t begin, std::size_t end) {
    if (d.fillClip != nullptr) {  // the clip positions alone, projected from their planes
      const detail::ProjectParams params = vertex.projectParams(s);
      constexpr std::size_t kBlock = Pipeline::kClipBlock;
      alignas(64) float in[4][kBlock];
      for (std::size_t first = begin; first < end; first += kBlock) {
        const std::size_t m = std::min(kBlock, end - first);
        d.fillClip(context, draw, first, first + m, in[0], in[1], in[2], in[3]);
        if (simd) {
          vertex.projectBlock(params, base + first, m, in, true);
        } else {
          for (std::size_t i = 0; i < m; ++i) {
            const glm::vec4 clip{in[0][i], in[1][i], in[2][i], in[3][i]};
            vertex.store(base + first + i, vertex.project(s, clip, false), true);
          }
        }
      }
      return;
    }
    fill(context, draw, begin, end, storage);
    const auto start = std::chrono::steady_clock::now();
    vertex.projectRange(s, base + begin, end - begin, d.lighting != nullptr);
    projectionNs.fetch_add((std::chrono::steady_clock::now() - start).count(),
                           std::memory_order_relaxed);
  };
  // A lean draw's fill and projection timed together (per block, the clock reads and a shared
  // counter cost ~1 % of `vertex`: a block of a cluster's vertices is a few hundred ns).
  const auto start = std::chrono::steady_clock::now();
  if (d.ranged) {
    forEachIn(d.vertices, from, to, vertices);
  } else {
    vertices(from, to);
  }
  if (d.fillClip != nullptr) {
    projectionNs.fetch_add((std::chrono::steady_clock::now() - start).count(),
                           std::memory_order_relaxed);
  }
}

void DrawStage::checkRanges(const Pipeline::BatchDraw& d) {
  auto check = [](std::span<const IndexRange> ranges, std::size_t limit, const char* what) {
    std::size_t at = 0;
    for (const IndexRange& r : ranges) {
      if (r.begin < at || r.end < r.begin || r.end > limit) {
        throw std::invalid_argument(
            fmt::format("drawBatch: {} range [{}, {}) is not ascending within [{}, {})", what,
                        r.begin, r.end, at, limit));
      }
      at = r.end;
    }
  };
  check(d.triangles, d.indices.size() / 3, "triangle");
  check(d.vertices, d.vertexCount, "vertex");
}

void DrawStage::drawBatch(std::span<const Pipeline::BatchDraw> draws, Pipeline::FillVertices fill,
                          void* context) {
  for (const Pipeline::BatchDraw& d : draws) {
    if (d.ranged) checkRanges(d);  // (before anything is drawn)
    if (d.fillClip != nullptr &&
        (d.lighting == nullptr || d.state.texture || d.state.shadeMode == ShadeMode::PerPixel)) {
      throw std::invalid_argument(
          "drawBatch: fillClip needs deferred lighting, no texture and per-vertex shading");
    }
  }
  for (std::size_t i = 0; i < draws.size();) {
    std::size_t vertices = 0, count = 0, largest = 0, j = i;
    for (; j < draws.size() && j - i < kMaxGroupDraws; ++j) {
      const std::size_t v = draws[j].vertexCount, t = draws[j].indices.size() / 3;
      if (vertices + v > kMaxPoolVertices || count + t > kMaxBufferedTriangles) break;
      vertices += v, count += t, largest = std::max(largest, t);
    }
    // Whole draws per thread pay when each thread gets two or more and none outweighs a thread's
    // share by more than 30 % (a thread then stages, lights and mostly draws its own draws'
    // triangles, which stay in its cache; `vertex`'s 8 spheres a flush, the last 4 of a frame
    // too: 17.5 → 14.6 ms on 2 threads; the default scene, whose teapot is 6,320 of its 10,352
    // triangles, 1.97 → 1.80 ms with the vCPUs far apart, against spreading the teapot's fill
    // and staging over both: the staging waits a little longer for the teapot's thread, and the
    // tiles read less from the other core), or when every draw is too small for its staging to
    // be spread (fewer than kParallelTriangles: spread, it would stage on the calling thread
    // alone while the others wait; the default scene's floor and spheres).
    const auto parts = std::size_t(workers.threads());
    if (parts > 1 && ((j - i >= 2 * parts && 10 * largest * parts <= 13 * count) ||
                      (j - i >= parts && largest < kParallelTriangles))) {
      drawWhole(draws, i, j, fill, context, vertices, count);
      i = j;
    } else {
      drawSpread(draws, i, fill, context);
      ++i;
    }
  }
}

void DrawStage::drawSpread(std::span<const Pipeline::BatchDraw> draws, std::size_t k,
                           Pipeline::FillVertices fill, void* context) {
  const Pipeline::BatchDraw& d = draws[k];
  setState(d.state);
  const std::size_t n = d.vertexCount;
  const std::size_t base = reserveVertices(n);
  const std::span<PipelineVertex> storage(frame.vertexPool.data() + base, n);
  const PipelineState& s = frame.current();
  std::atomic<std::int64_t> projectionNs{0};
  workers.parallelFor(
      n, 1,
      [&](std::size_t begin, std::size_t end) {
        fillAndProject(d, fill, context, k, storage, s, base, begin, end, projectionNs);
      },
      512);
  stats.projectionSeconds += double(projectionNs.load()) * 1e-9 / double(workers.threads());
  try {
    drawPooled(base, n, d.indices.data(), d.indices.size(), d.provoking, true, d.lighting, false,
               d.ranged, d.triangles,
               d.fillClip != nullptr ? ClipSource{d.fillClip, context, k} : ClipSource{});
  } catch (const std::invalid_argument&) {
    frame.poolUsed = base;  // the stored vertices are dropped with the draw
    throw;
  }
}

void DrawStage::drawWhole(std::span<const Pipeline::BatchDraw> draws, std::size_t i, std::size_t j,
                          Pipeline::FillVertices fill, void* context, std::size_t vertices,
                          std::size_t count) {
  const std::size_t g = j - i;
  if (frame.poolUsed + vertices > kMaxPoolVertices ||
      frame.triangleCount + count > kMaxBufferedTriangles ||
      frame.states.size() + g > Triangle::kStateMask) {
    flusher.flush(false);
  }
  if (groupJobCapacity < g) {  // only grows
    groupJobs = std::make_unique<StageJob[]>(g);
    groupJobCapacity = g;
  }
  groupBases.resize(g);
  // States first (the vector may grow), then the room of every draw, in order.
  for (std::size_t k = 0; k < g; ++k) {
    setState(draws[i + k].state);
    groupJobs[k].state = frame.currentIndex();
    groupBases[k] = reserveVertices(draws[i + k].vertexCount, false);
  }
  frame.growLightMarks(frame.poolUsed);
  const std::size_t firstTriangle = frame.triangleCount, firstChunk = frame.stagedChunks.size();
  for (std::size_t k = 0; k < g; ++k) {
    const Pipeline::BatchDraw& d = draws[i + k];
    const PipelineState& s = frame.states[groupJobs[k].state];
    const std::size_t n = validViewport(s.viewport) ? d.indices.size() / 3 : 0;
    prepareJob(groupJobs[k], s, groupJobs[k].state, d.indices.data(), 0, n,
               std::uint32_t(groupBases[k]), d.vertexCount, std::clamp(d.provoking, 0, 2), true,
               d.lighting != nullptr, d.ranged && n > 0, d.triangles, true);
    if (d.fillClip != nullptr) groupJobs[k].giveClipSource({d.fillClip, context, i + k});
    stats.trianglesIn += d.indices.size() / 3;
  }
  std::atomic<std::size_t> lit{0};
  std::atomic<std::int64_t> lightingNs{0}, projectionNs{0};
  for (std::size_t k = 0; k < g; ++k) groupJobs[k].lightNext.store(kLightPending);
  // Thread t starts on the t-th part of the draws, then helps with the others' rest (as
  // parallelFor): the same draws, pool slots and screen region stay with the same thread from
  // frame to frame. Whole draws are too coarse to end together (`vertex`: 106–131 µs each, and
  // the threads' four differ by ~30 µs), so the last ones' lighting is shared.
  const auto parts = std::size_t(workers.threads());
  workers.resetCursors();
  auto worker = [&](int thread) {
    for (std::size_t t = 0; t < parts; ++t) {
      const std::size_t p = (std::size_t(thread) + t) % parts;
      const std::size_t partBegin = g * p / parts, partSize = g * (p + 1) / parts - partBegin;
      for (std::size_t c; (c = workers.cursor(p).fetch_add(1)) < partSize;) {
        drawOneWhole(draws, i, partBegin + c, fill, context, thread, lit, lightingNs, projectionNs);
      }
    }
    helpLighting(draws, i, g, lit, lightingNs);
  };
  workers.run(worker);
  finishWhole(draws, i, g, firstTriangle, firstChunk, lit, lightingNs, projectionNs);
}

void DrawStage::drawOneWhole(std::span<const Pipeline::BatchDraw> draws, std::size_t i,
                             std::size_t k, Pipeline::FillVertices fill, void* context, int thread,
                             std::atomic<std::size_t>& lit, std::atomic<std::int64_t>& lightingNs,
                             std::atomic<std::int64_t>& projectionNs) {
  const Pipeline::BatchDraw& d = draws[i + k];
  StageJob& job = groupJobs[k];
  const std::size_t base = groupBases[k], n = d.vertexCount;
  const std::span<PipelineVertex> storage(frame.vertexPool.data() + base, n);
  fillAndProject(d, fill, context, i + k, storage, *job.s, base, 0, n, projectionNs);
  if (job.mark) frame.clearLightMarks(base, n);
  if (job.n > 0) stageRange(job, 0, job.n, std::uint32_t(thread));
  if (d.lighting != nullptr && job.firstBad.load() == job.n) {
    job.lightNext.store(0, std::memory_order_release);  // (after the marks staging set)
    lightClaimed(d, k, lit, lightingNs);
  } else {
    job.lightNext.store(n, std::memory_order_release);
  }
}

void DrawStage::lightClaimed(const Pipeline::BatchDraw& d, std::size_t k,
                             std::atomic<std::size_t>& lit, std::atomic<std::int64_t>& lightingNs) {
  StageJob& job = groupJobs[k];
  const std::size_t base = groupBases[k], n = d.vertexCount;
  const auto start = std::chrono::steady_clock::now();
  std::size_t count = 0;
  for (std::size_t b; (b = job.lightNext.fetch_add(kLightBlock, std::memory_order_acq_rel)) < n;) {
    count += vertex.lightRange(*d.lighting, base, n, b, std::min(n, b + kLightBlock));
  }
  lit.fetch_add(count, std::memory_order_relaxed);
  lightingNs.fetch_add((std::chrono::steady_clock::now() - start).count(),
                       std::memory_order_relaxed);
}

void DrawStage::helpLighting(std::span<const Pipeline::BatchDraw> draws, std::size_t i,
                             std::size_t g, std::atomic<std::size_t>& lit,
                             std::atomic<std::int64_t>& lightingNs) {
  // Every draw is taken (by this thread or another, which sets its lightNext before it ends):
  // this waits for those still staging, as the end of the step would.
  for (bool pending = true; pending;) {
    pending = false;
    for (std::size_t k = 0; k < g; ++k) {
      const std::size_t next = groupJobs[k].lightNext.load(std::memory_order_acquire);
      if (next == kLightPending) {
        pending = true;
      } else if (next < draws[i + k].vertexCount) {
        lightClaimed(draws[i + k], k, lit, lightingNs);
      }
    }
    if (pending) x86::pause();
  }
}

void DrawStage::finishWhole(std::span<const Pipeline::BatchDraw> draws, std::size_t i,
                            std::size_t g, std::size_t firstTriangle, std::size_t firstChunk,
                            const std::atomic<std::size_t>& lit,
                            const std::atomic<std::int64_t>& lightingNs,
                            const std::atomic<std::int64_t>& projectionNs) {
  for (std::size_t k = 0; k < g; ++k) {
    StageJob& job = groupJobs[k];
    if (const std::size_t bad = job.firstBad.load(); bad < job.n) {
      // Nothing of the group stays (nothing of it was binned yet).
      frame.triangleCount = firstTriangle;
      frame.stagedChunks.resize(firstChunk);
      frame.poolUsed = groupBases[0];
      for (std::size_t d = 0; d < g; ++d) stats.trianglesIn -= draws[i + d].indices.size() / 3;
      const std::uint32_t* tri = job.indices + 3 * bad;
      const std::size_t vc = job.vertexCount;
      const int c = tri[0] >= vc ? 0 : tri[1] >= vc ? 1 : 2;
      throwIndexOutOfRange(3 * bad + std::size_t(c), tri[c], vc);
    }
  }
  for (std::size_t k = 0; k < g; ++k) finishJob(groupJobs[k]);
  dropEmptyChunks(firstChunk);
  stats.verticesLit += lit.load();
  // Thread-seconds over the threads: a wall-clock share, as lightMarked reports.
  stats.lightingSeconds += double(lightingNs.load()) * 1e-9 / double(workers.threads());
  stats.projectionSeconds += double(projectionNs.load()) * 1e-9 / double(workers.threads());
}

std::size_t DrawStage::reserveVertices(std::size_t n, bool mayFlush) {
  if (mayFlush && frame.poolUsed > 0 && frame.poolUsed + n > kMaxPoolVertices) flusher.flush(false);
  return frame.growPool(n);
}

}  // namespace lightlab::raster
