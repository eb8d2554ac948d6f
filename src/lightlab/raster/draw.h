// Submission: draws (indices over vertices in the pool, or batch draws whose vertices a fill
// callback writes) go through the vertex stage (projection, deferred lighting of the vertices
// triangles left after culling use), triangle setup (on every thread, in chunks of kStageChunk
// triangles) and, for the few that cross a clip plane, clipping in submission order on the
// submitting thread. Out: Frame's staged triangles and staged chunks, which binning reads at the
// flush. Also the state table (Frame::states) the primitives index.
// Private to raster/ (not installed).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "lightlab/raster/frame.h"
#include "lightlab/raster/triangle_setup.h"
#include "lightlab/raster/vertex.h"
#include "lightlab/raster/workers.h"

namespace lightlab::raster {

// What a stage asks of the pipeline that owns it when its buffers are full: rasterize what is
// buffered (`keepVertices`: the vertex pool stays, a draw in progress still refers to it).
class Flusher {
 public:
  virtual void flush(bool keepVertices) = 0;

 protected:
  ~Flusher() = default;
};

class DrawStage {
 public:
  DrawStage(Frame& buffered, Workers& threads, VertexStage& vertexStage, TriangleSetup& setup,
            Flusher& owner, PipelineStats& counts, bool useSimd)
      : frame(buffered),
        workers(threads),
        vertex(vertexStage),
        triangleSetup(setup),
        flusher(owner),
        stats(counts),
        simd(useSimd) {}

  // The state the following primitives are drawn under (Pipeline::setState).
  void setState(const PipelineState& state);

  // Room for n vertices at the end of the pool (flushing first, when `mayFlush`, if the pool
  // is full); returns the first one's index.
  std::size_t reserveVertices(std::size_t n, bool mayFlush = true);

  // Triangles over `vertices`: indices, three per triangle, all below vertices.size().
  void drawTriangles(const Vertex* vertices, std::size_t vertexCount, const std::uint32_t* indices,
                     std::size_t indexCount, int provokingIndex);

  // Triangles over the pool's vertices [base, base + vertexCount), projected unless
  // `preProjected` (then projectStored did it), lit after culling by `deferred` if given.
  // `checked`: the indices are known to be whole triangles, each below vertexCount. Otherwise a
  // draw that fits the triangle buffer checks its indices while it stages them (one pass less)
  // and, finding a bad one, throws as checkIndices does, leaving nothing drawn; any other draw
  // is checked first.
  // Where a draw given by BatchDraw::fillClip gets its vertices' clip positions back (their pool
  // records hold none): `fill`(context, draw, v, v + 1, …) for vertex v, the same bits as its
  // fill gave (the kernel's lanes are independent). Only clipping asks (session 42: keeping every
  // vertex's position instead wrote 16 bytes a vertex that a frame of `vertex` never read).
  // (No member initializers: a default argument of this class uses it. {} makes it empty.)
  struct ClipSource {
    Pipeline::FillClip fill;
    void* context;
    std::size_t draw;
  };
  void drawPooled(std::size_t poolBase, std::size_t vertexCount, const std::uint32_t* indices,
                  std::size_t indexCount, int provokingIndex, bool preProjected,
                  const Pipeline::DeferredLighting* deferred, bool checked, bool ranged = false,
                  std::span<const IndexRange> ranges = {}, const ClipSource& clipSource = {});

  // Throws std::invalid_argument unless indices are whole triangles, each index below n (checked
  // on every thread; the first bad one is reported).
  void checkIndices(std::span<const std::uint32_t> indices, std::size_t n);

  // Pipeline::drawBatch: groups of draws that fit the buffers together.
  void drawBatch(std::span<const Pipeline::BatchDraw> draws, Pipeline::FillVertices fill,
                 void* context);

 private:
  // What staging a piece of a draw needs — its triangles indices[0, 3n), their slots from
  // `start`, their chunks from `chunkBase` — and what staging found.
  struct StageJob {
    const PipelineState* s = nullptr;
    std::uint32_t state = 0;
    const std::uint32_t* indices = nullptr;
    std::size_t n = 0, start = 0, chunkBase = 0, chunks = 0;
    std::uint32_t base = 0;  // pool index of the draw's vertex 0
    std::size_t vertexCount = 0;
    int pv = 2;
    bool flat = false, checkWhileStaging = false, mark = false;
    ClipSource clipSource{};  // set for a draw given by BatchDraw::fillClip (giveClipSource)
    // Ranged: only the triangles in `ranges` (of the draw, whose triangle `offset` is this job's
    // first); a whole draw's job stages them into one chunk, as many slots as they are.
    bool ranged = false, whole = false;
    std::size_t offset = 0;
    std::span<const IndexRange> ranges;
    detail::StageParams params{};
    std::atomic<std::size_t> ready{0}, needsClipping{0}, firstBad{0};
    // A whole draw's deferred lighting, shared out in blocks (drawWhole): the first vertex not
    // claimed yet; kLightPending until its staging is done, ≥ the draw's vertex count when
    // nothing is left to claim (or nothing is lit).
    std::atomic<std::size_t> lightNext{0};

    // A draw given by BatchDraw::fillClip (after prepareJob). Under fog its triangles read every
    // corner's eye z, which only deferred lighting gives such a draw: flat ones light all three
    // corners too.
    void giveClipSource(const ClipSource& from) {
      clipSource = from;
      if (from.fill != nullptr && s->fog) flat = false;
    }
  };

  // f(a, b) for each non-empty [a, b) = [begin, end) ∩ a range of `ranges` (ascending), in order.
  template <class F>
  static void forEachIn(std::span<const IndexRange> ranges, std::size_t begin, std::size_t end,
                        F&& f) {
    auto it = std::partition_point(ranges.begin(), ranges.end(),
                                   [&](const IndexRange& r) { return r.end <= begin; });
    for (; it != ranges.end() && it->begin < end; ++it) {
      const std::size_t a = std::max<std::size_t>(it->begin, begin);
      const std::size_t b = std::min<std::size_t>(it->end, end);
      if (a < b) f(a, b);
    }
  }

  // lowest = min(lowest, i), from any thread.
  static void keepLowest(std::atomic<std::size_t>& lowest, std::size_t i);

  [[noreturn]] static void throwIndexOutOfRange(std::size_t i, std::uint32_t index, std::size_t n);

  // Reserves the slots and chunks of a piece of a draw (on the submitting thread).
  void prepareJob(StageJob& job, const PipelineState& s, std::uint32_t state,
                  const std::uint32_t* indices, std::size_t first, std::size_t n,
                  std::uint32_t base, std::size_t vertexCount, int pv, bool checkWhileStaging,
                  bool mark, bool ranged = false, std::span<const IndexRange> ranges = {},
                  bool whole = false);

  // Stages the job's triangles [begin, end) into its slots from begin (begin a multiple of
  // kStageChunk; the range's first chunk records what it kept), on any thread. `owner`: the
  // thread whose cache holds what it read and wrote (rasterization prefers it for their tiles).
  void stageRange(StageJob& job, std::size_t begin, std::size_t end, std::uint32_t owner);

  // Where one stageRange call stands: the slot the next kept triangle takes, the draw's light
  // marks (null without deferred lighting), what it kept so far, and the tile rows its
  // triangles touch.
  struct RangeState {
    std::size_t kept;
    std::uint8_t* marks;
    std::size_t readyHere, clippingHere;
    int rowMin, rowMax;
  };

  // stageRange's steps: the triangles [from, to) of the job (through the SIMD staging in blocks
  // when there are enough, else one at a time); one triangle — dropped, kept set up (its tiles
  // found), or kept to clip.
  void stagePiece(StageJob& job, RangeState& r, std::size_t from, std::size_t to);
  void stageBlocks(StageJob& job, RangeState& r, std::size_t from, std::size_t to);
  void stageOne(StageJob& job, RangeState& r, std::size_t i);

  // After staging (on the submitting thread): the triangles to clip, in order, their pieces
  // after the buffered triangles (binning takes them where their triangle was).
  void finishJob(StageJob& job);

  // A chunk that kept nothing needs no binning (and leaves nothing for a flush to do).
  void dropEmptyChunks(std::size_t from);

  // The vertex stage of batch draw `draw` (d) for its stored vertices [from, to), pool index
  // base + i: the caller's fill, then the projection — of a ranged draw only the vertices in
  // its ranges, which are all its triangles left to stage read.
  void fillAndProject(const Pipeline::BatchDraw& d, Pipeline::FillVertices fill, void* context,
                      std::size_t draw, std::span<PipelineVertex> storage, const PipelineState& s,
                      std::size_t base, std::size_t from, std::size_t to,
                      std::atomic<std::int64_t>& projectionNs);

  // A ranged draw's ranges: ascending, disjoint, within its triangles and vertices.
  static void checkRanges(const Pipeline::BatchDraw& d);

  // One draw over every thread (as the separate calls would draw it).
  void drawSpread(std::span<const Pipeline::BatchDraw> draws, std::size_t k,
                  Pipeline::FillVertices fill, void* context);

  // Draws [i, j) (together within the buffers), each on one thread from its vertices to its
  // staged and lit triangles; then clipping, in order, on this thread.
  void drawWhole(std::span<const Pipeline::BatchDraw> draws, std::size_t i, std::size_t j,
                 Pipeline::FillVertices fill, void* context, std::size_t vertices,
                 std::size_t count);

  // One draw of a group of whole draws, on thread `thread`.
  void drawOneWhole(std::span<const Pipeline::BatchDraw> draws, std::size_t i, std::size_t k,
                    Pipeline::FillVertices fill, void* context, int thread,
                    std::atomic<std::size_t>& lit, std::atomic<std::int64_t>& lightingNs,
                    std::atomic<std::int64_t>& projectionNs);
  // Lights blocks of whole draw k's vertices while its lightNext has some left.
  void lightClaimed(const Pipeline::BatchDraw& d, std::size_t k, std::atomic<std::size_t>& lit,
                    std::atomic<std::int64_t>& lightingNs);
  // Once every draw of the group is taken: lights blocks of the draws still lighting, until
  // none is staging or has blocks left (the draws' last blocks then end together).
  void helpLighting(std::span<const Pipeline::BatchDraw> draws, std::size_t i, std::size_t g,
                    std::atomic<std::size_t>& lit, std::atomic<std::int64_t>& lightingNs);
  static constexpr std::size_t kLightPending = ~std::size_t{0};
  static constexpr std::size_t kLightBlock = 1024;  // vertices

  // After a group of whole draws (on the submitting thread): bad indices, clipping in order,
  // the statistics.
  void finishWhole(std::span<const Pipeline::BatchDraw> draws, std::size_t i, std::size_t g,
                   std::size_t firstTriangle, std::size_t firstChunk,
                   const std::atomic<std::size_t>& lit, const std::atomic<std::int64_t>& lightingNs,
                   const std::atomic<std::int64_t>& projectionNs);

  static constexpr std::size_t kMaxGroupDraws = 1024;

  Frame& frame;
  Workers& workers;
  VertexStage& vertex;
  TriangleSetup& triangleSetup;
  Flusher& flusher;
  PipelineStats& stats;
  bool simd;
  // drawWhole's jobs and pool bases, one per draw of a group (only grow).
  std::unique_ptr<StageJob[]> groupJobs;
  std::size_t groupJobCapacity = 0;
  std::vector<std::size_t> groupBases;
};

}  // namespace lightlab::raster
