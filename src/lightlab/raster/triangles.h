// Triangle rasterization, by the shapes a triangle takes in a tile: small bounds (the coverage
// mask staging found: batches of small triangles shaded by detail::shadeSmall; without SIMD the
// narrow path), narrow (under kSpanMinWidth pixels: exact edge values per pixel), wide (the
// SIMD span kernel, span.h) and the reference one-pixel-at-a-time path the others are held equal
// to bit for bit; and per-pixel (Phong) lighting, perpixel.cpp. In: a tile's rectangle, a
// Triangle and the pool records it names; out: fragments through the fragment stage.
// Private to raster/ (not installed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lightlab/lighting/shade.h"
#include "lightlab/raster/fragments.h"
#include "lightlab/raster/frame.h"
#include "lightlab/raster/setup.h"
#include "lightlab/raster/small.h"
#include "lightlab/raster/span.h"

namespace lightlab::raster {

// Which triangle's fragment each pixel of a tile keeps (visible-only shading): a depth pre-pass
// (TriangleRasterizer::markOwners, the tile's triangles in their order, with their depth tests
// and writes) leaves at each pixel the id of the last fragment that passed its test — the one
// whose colour a replacing colour write leaves there — and the lit pass then shades that fragment
// alone (rasterizePerPixel with `owners`).
struct TileOwners {
  static constexpr std::uint32_t kNone = 0xffffffffu;
  int x0 = 0, y0 = 0;  // the tile's first pixel
  std::uint32_t id[kTileSize * kTileSize];
  std::uint32_t& at(int x, int y) { return id[(y - y0) * kTileSize + (x - x0)]; }
  std::uint32_t at(int x, int y) const { return id[(y - y0) * kTileSize + (x - x0)]; }
};

// Reads the pool and triangle records of one flush (valid while it rasterizes: nothing grows
// then) and writes fragments. Shared by the threads (it holds no mutable state).
class TriangleRasterizer : public Fragments {
 public:
  TriangleRasterizer(Framebuffer& target, const Frame& frame, bool useSimd)
      : Fragments{target},
        vertexPool(frame.vertexPool.data()),
        rasterVertices(frame.rasterVertices.data()),
        triangles(frame.triangles.data()),
        simd(useSimd) {}

  // Triangles with small bounds, queued in a tile's order: detail::shadeSmall
  // computes their pixels' depths and colours a batch at a time, drawSmall tests and writes them
  // in order (the same pixels as one triangle at a time).
  struct SmallQueue {
    detail::SmallBatch batch;
    const PipelineState* state[detail::kSmallBatch];
    bool lessWrite[detail::kSmallBatch];  // its state tests GL_LESS and writes depth
    std::size_t n = 0;
    bool smooth = false;
    std::optional<Fog> fog;  // the queued triangles' (one fog per batch)
    detail::SmallShaded shaded;
  };
  // Whether a batch (with SIMD) draws t: small bounds with their coverage
  // mask, flat (unfogged) or smooth without the colour sum, untextured, unmasked.
  static bool takesSmallPath(const Triangle& t, const PipelineState& s) {
    return t.hasMask() && takesSmallPath(s);
  }
  // The state's part of it.
  static bool takesSmallPath(const PipelineState& s) {
    return !s.texture && plainWrite(s) && !s.polygonStipple &&
           ((s.shadeMode == ShadeMode::Flat && !s.fog) ||
            (s.shadeMode == ShadeMode::Smooth && !s.colorSum));
  }

  // The run of small triangles of state `stateIndex` from bin[b] (whose state takes the small
  // path, flat or smooth as kSmooth, its rectangle [x0, x1] × [y0, y1] within the tile not empty),
  // queued (and drawn a batch at a time) by a loop of its own, kept out of line so that the tile
  // loop's state does not crowd it. Returns the entry after the run; `count` gains the pixels of
  // the batches drawn.
  template <bool kSmooth>
  [[gnu::noinline]] std::size_t queueSmallRun(SmallQueue& q, const std::vector<std::uint32_t>& bin,
                                              std::size_t b, std::uint32_t stateIndex,
                                              const PipelineState& s, int x0, int y0, int x1,
                                              int y1, std::size_t& count);

  std::size_t drawSmall(SmallQueue& q);

  std::size_t rasterizeTriangle(const Triangle& t, const PipelineState& s, int x0, int y0, int x1,
                                int y1);

  // Per-pixel lighting: fragments that pass the depth test collect in a batch (their depth
  // written at once: a triangle covers each pixel once) and are lit together by the SIMD kernel;
  // the SIMD span kernel finds and interpolates them where the triangle is a few pixels wide.
  // With `owners`, the fragments owners marks as ownerId's are lit and written (no depth test
  // or write: markOwners made them).
  // A tile's run of per-pixel triangles shades their fragments in shared batches (the lighting
  // kernel's per-batch constants and its partly filled vectors were a fifth of `default`'s frame
  // with batches of one triangle's, 23 fragments on average): rasterizePerPixel with a carry
  // leaves its fragments pending there (unless it needs shadow lookups, the late depth test, a
  // level of detail or visible-only shading), after shading those of another state or facing.
  // flushCarry shades and writes them; the caller does so before anything else draws in the
  // tile. The same pixels in the same order as one triangle at a time.
  struct PerPixelCarry {
    detail::FragmentSink sink;
    const PipelineState* state = nullptr;
    const ShadePlan* plan = nullptr;
    bool back = false;
  };
  std::size_t rasterizePerPixel(const Triangle& t, const PipelineState& s, int x0, int y0, int x1,
                                int y1, const TileOwners* owners = nullptr,
                                std::uint32_t ownerId = 0, PerPixelCarry* carry = nullptr);
  void flushCarry(PerPixelCarry& c);

  // The depth pre-pass of visible-only shading: t's depth test and write over the tile's pixels
  // in [x0, x1] × [y0, y1], with the depths rasterizePerPixel computes (its depth plane), and
  // `ownerId` at each pixel whose test passed. No colour is computed or written. Returns the
  // covered pixels (rasterizePerPixel's count).
  std::size_t markOwners(const Triangle& t, const PipelineState& s, int x0, int y0, int x1, int y1,
                         TileOwners& owners, std::uint32_t ownerId);

  // Every colour channel masked (glColorMask all false: a shadow map's depth pass, a depth
  // pre-pass): the depth test and write alone, with the depths the colour paths compute
  // (depth.cpp). No colour, texture or lighting is computed.
  // (Under the alpha or stencil test the colours decide the depth and stencil writes.)
  static bool depthOnly(const PipelineState& s) {
    return !glm::any(s.colorMask) && !s.ops.beforeDepth() && !s.polygonStipple;
  }
  // Whether the span kernel draws the state's colours: no channel masked, no alpha or stencil
  // test (blending and the logical operation it applies itself, but not after fog: its fog
  // kernel writes plainly, so fog with an operation takes the one-pixel path).
  static bool spanWrites(const PipelineState& s) {
    return glm::all(s.colorMask) && !s.ops.beforeDepth() && !(s.fog && !s.ops.none()) &&
           !s.polygonStipple;
  }
  std::size_t rasterizeDepth(const Triangle& t, const PipelineState& s, int x0, int y0, int x1,
                             int y1);

  void prefetchTriangle(std::uint32_t entry) const {
    if (Kind(entry >> kKindShift) == kTriangle) {
      __builtin_prefetch(&triangles[entry & kIndexMask]);  // one line
    }
  }

 private:
  // Every plane of a triangle is evaluated from one reference pixel of the triangle (not of the
  // tile): a pixel's values do not depend on which tile or path draws it.
  DepthPlane depthPlaneOf(const Triangle& t) const {
    const float z[3] = {rasterVertices[t.v[0]].window.z, rasterVertices[t.v[1]].window.z,
                        rasterVertices[t.v[2]].window.z};
    return depthPlane(t.fixed, z, t.fixed.minX, t.fixed.minY);
  }

  // The planes times the area (twice the signed area of the unsnapped triangle): perspective
  // weights renormalize, so the narrow path's need no division per plane.
  [[gnu::always_inline]] void edgePlanesOf(const Triangle& t, glm::vec3 (&plane)[3]) const {
    glm::vec2 v[3];
    for (int k = 0; k < 3; ++k) v[k] = glm::vec2(rasterVertices[t.v[k]].window);
    for (int k = 0; k < 3; ++k) {
      const glm::vec2& a = v[(k + 1) % 3];
      const glm::vec2& b = v[(k + 2) % 3];
      plane[k] = glm::vec3(a.y - b.y, b.x - a.x, a.x * b.y - b.x * a.y);
    }
  }

  // The barycentric planes λ_k(x, y) = plane[k]·(x, y, 1) from the unsnapped window positions
  // (computed where the triangle is rasterized: a small triangle is drawn in one tile, and the
  // triangle stays small in memory).
  [[gnu::always_inline]] void planesOf(const Triangle& t, glm::vec3 (&plane)[3]) const {
    edgePlanesOf(t, plane);
    const glm::vec2 v0(rasterVertices[t.v[0]].window), v1(rasterVertices[t.v[1]].window),
        v2(rasterVertices[t.v[2]].window);
    const float area = (v1.x - v0.x) * (v2.y - v0.y) - (v2.x - v0.x) * (v1.y - v0.y);
    for (int k = 0; k < 3; ++k) plane[k] /= area;
  }

  // The texture coordinates over a triangle from its planes (planesOf or edgePlanesOf), for
  // the level of detail.
  static TexCoordField texCoordFieldOf(const glm::vec3 (&plane)[3], const float (&invW)[3],
                                       const Vertex* const (&v)[3]) {
    TexCoordField f;
    for (int k = 0; k < 3; ++k) {
      f.plane[k] = plane[k];
      f.invW[k] = invW[k];
      f.st[k] = v[k]->st;
    }
    return f;
  }

  // A flat triangle's bytes (its provoking vertex's colours on the side it shows, summed and
  // converted), as one 32-bit word.
  std::uint32_t flatWordOf(const Triangle& t, const PipelineState& s) const {
    // The secondary colour is read only for the colour sum.
    const glm::vec4& primary = primaryOf(t, t.provoking());
    if (!s.colorSum) return x86::unorm8Word(&primary.x);
    const Vertex& provoking = vertexPool[t.provoking()];
    const glm::vec3& sum = t.backFacing() ? provoking.backSecondary : provoking.frontSecondary;
    return x86::unorm8Word(&primary.x, &sum.x);
  }

  // The primary colour of vertex v on the side triangle t shows.
  [[gnu::always_inline]] const glm::vec4& primaryOf(const Triangle& t, std::uint32_t v) const {
    return t.backFacing() ? vertexPool[v].back : rasterVertices[v].front;
  }

  // The perspective-correct weights at pixel (x, y) (GL 2.1 eq. 3.6): barycentrics over w,
  // renormalized (per-pixel lighting and texture coordinates).
  struct Weights {
    float b[3];
  };
  [[gnu::always_inline]] static Weights weightsAt(const glm::vec3 (&plane)[3],
                                                  const float (&invW)[3], int x, int y) {
    Weights w;
    const glm::vec3 c(float(x) + 0.5f, float(y) + 0.5f, 1.0f);
    w.b[0] = glm::dot(plane[0], c) * invW[0];
    w.b[1] = glm::dot(plane[1], c) * invW[1];
    w.b[2] = glm::dot(plane[2], c) * invW[2];
    const float sum = 1.0f / (w.b[0] + w.b[1] + w.b[2]);
    w.b[0] *= sum, w.b[1] *= sum, w.b[2] *= sum;
    return w;
  }

  // The coverage, depth and weight part of a span job for the triangle within
  // [x0, x1] × [y0, y1].
  void spanCoverage(const Triangle& t, const PipelineState& s, int x0, int y0, int x1, int y1,
                    bool weighted, detail::SpanJob& j) {
    j.x0 = x0;
    j.y0 = y0;
    j.x1 = x1;
    j.y1 = y1;
    j.triangle = &t.fixed;
    j.depthPlane = depthPlaneOf(t);
    if (weighted) {
      planesOf(t, j.plane);
      for (int k = 0; k < 3; ++k) j.invW[k] = rasterVertices[t.v[k]].invW;
    }
    j.depthTest = s.depthTest;
    j.depthWrite = s.depthTest && s.depthMask;
    j.depthFunc = s.depthFunc;
    j.depth = fb.depth.data();
    static_assert(sizeof(glm::u8vec4) == sizeof(std::uint32_t));
    j.color = reinterpret_cast<std::uint32_t*>(fb.color.data());
    j.stride = std::size_t(fb.width);
  }

  // A smooth triangle's colours as planes (SmoothColors), from its unsnapped window positions
  // and the colours of the side it shows.
  detail::SmoothColors smoothColorsOf(const Triangle& t, bool colorSum) const;

  // A flat or Gouraud triangle over at least a few pixels per row, untextured and without colour
  // masks, fogged or not, is drawn by the SIMD span kernel (the same arithmetic, several pixels at
  // a time).
  std::size_t rasterizeSpans(const Triangle& t, const PipelineState& s, int x0, int y0, int x1,
                             int y1);

  // A triangle under kSpanMinWidth pixels wide (most of a dense mesh's; never drawn by the span
  // kernel, in any tile) skips the depth and colour planes: their setup would cost more than its
  // few pixels. Its depth comes from the exact edge values at each pixel, its colours from the
  // perspective weights of edgePlanesOf (the same quantities in another order of operations).
  std::size_t rasterizeNarrow(const Triangle& t, const PipelineState& s, int x0, int y0, int x1,
                              int y1);
  // Its body; kStipple: the polygon stipple masks the pixels (a path of its own, so that the
  // unstippled one is the code it was).
  template <bool kStipple>
  std::size_t rasterizeNarrowPixels(const Triangle& t, const PipelineState& s, int x0, int y0,
                                    int x1, int y1);

  // The sink's fragments (of a triangle of state s facing `back`) lit and written, with the
  // shadow visibility planes when given.
  void shadeFragments(detail::FragmentSink& sink, const PipelineState& s,
                      const LightingState& lighting, const ShadePlan* plan, bool back, bool late,
                      const TexCoordField* field, const float* const* visibility,
                      bool scalesAmbient);

  const Vertex* vertexPool;
  const RasterVertex* rasterVertices;
  const Triangle* triangles;
  bool simd;

 public:
  // Per state index, the ShadePlan of each per-pixel state with its own lighting (the tile loop
  // plans them once per flush), or null: rasterizePerPixel then shades without one.
  const ShadePlan* shadePlans = nullptr;
};

}  // namespace lightlab::raster
