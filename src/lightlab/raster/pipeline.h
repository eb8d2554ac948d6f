// The primitive pipeline under raster::render and the GL front-end: vertices already through the
// vertex stage (clip position, lit colours, eye-space data for per-pixel lighting) come in as
// triangles, lines and points under a PipelineState; they are clipped, set up in fixed point,
// binned into 64×64 tiles in submission order and rasterized by worker threads into a
// Framebuffer (RGBA8 + float depth, row 0 at the bottom), bit-identical for any thread count.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <new>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include <glm/gtc/type_precision.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/fixed/fog.h"
#include "lightlab/fixed/fragment_ops.h"
#include "lightlab/fixed/raster_state.h"
#include "lightlab/fixed/texture.h"
#include "lightlab/image/image.h"
#include "lightlab/lighting/lighting_state.h"
#include "lightlab/raster/clusters.h"
#include "lightlab/raster/polygon.h"

namespace lightlab::raster {

struct ShadowFrame;  // shadow_map.h

/// A rectangle of window pixels: x, y of its lower-left pixel (GL window coordinates, y up),
/// width and height in pixels (≤ 0: empty).
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  bool operator==(const PixelRect&) const = default;
};

namespace detail {
/// Storage for the pipeline's large buffers: 64-byte aligned; from 2 MiB up, 2 MiB aligned and
/// offered transparent huge pages (madvise on Linux: a frame's random reads of triangles and
/// vertices then miss the TLB far less). freeBuffer takes the size given to allocateBuffer.
void* allocateBuffer(std::size_t bytes);
void freeBuffer(void* p, std::size_t bytes) noexcept;
}  // namespace detail

/// The allocator of those buffers. Cache-line alignment also means that tiles drawn at once by
/// different threads never write the same cache line (a 64-pixel tile row is whole lines).
template <class T>
struct BufferAllocator {
  using value_type = T;
  BufferAllocator() = default;
  template <class U>
  BufferAllocator(const BufferAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(detail::allocateBuffer(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { detail::freeBuffer(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const BufferAllocator<U>&) const {
    return true;
  }
};

/// The colour and depth buffers a Pipeline draws into, as GL's window-system framebuffer:
/// colour[y·width + x] and depth[y·width + x] hold pixel (x, y), row 0 at the bottom.
struct Framebuffer {
  /// width × height pixels of colour (0, 0, 0, 0) and depth 1. Throws std::invalid_argument
  /// unless both are in [1, 16384].
  Framebuffer(int width, int height);

  int width;
  int height;
  using ColorBuffer = std::vector<glm::u8vec4, BufferAllocator<glm::u8vec4>>;
  using DepthBuffer = std::vector<float, BufferAllocator<float>>;
  using StencilBuffer = std::vector<std::uint8_t, BufferAllocator<std::uint8_t>>;
  ColorBuffer color;
  DepthBuffer depth;
  /// 8-bit stencil values, as depth; empty (the default) when the framebuffer has no stencil
  /// buffer: the stencil test then passes and changes nothing (GL 2.1 §4.1.5). addStencil()
  /// makes one of zeros.
  StencilBuffer stencil;
  void addStencil() { stencil.assign(color.size(), 0); }

  /// glClear(GL_COLOR_BUFFER_BIT): sets colour to `rgba` (clamped to [0, 1], rounded to 8 bits)
  /// inside `rect` ∩ the framebuffer (nullopt: everywhere — the scissor test off), writing only
  /// the channels `mask` enables (glColorMask).
  void clearColor(const glm::vec4& rgba, std::optional<PixelRect> rect = std::nullopt,
                  glm::bvec4 mask = glm::bvec4(true));
  /// glClear(GL_DEPTH_BUFFER_BIT): sets depth to `value` clamped to [0, 1] inside `rect` ∩ the
  /// framebuffer; does nothing when `mask` is false (glDepthMask(GL_FALSE)).
  void clearDepth(float value, std::optional<PixelRect> rect = std::nullopt, bool mask = true);
  /// glClear(GL_STENCIL_BUFFER_BIT): the bits of `value` that `writeMask` (glStencilMask) enables,
  /// inside `rect` ∩ the framebuffer; nothing without a stencil buffer.
  void clearStencil(std::uint8_t value, std::optional<PixelRect> rect = std::nullopt,
                    std::uint8_t writeMask = 0xff);

  /// The colour as an Image (top row first).
  Image toImage() const;
};

/// Triangles are clipped against |x|, |y| ≤ kClipGuardBand · w (and the near and far planes).
inline constexpr float kClipGuardBand = 4.0f;
/// User clip planes a PipelineState holds (GL_MAX_CLIP_PLANES: Mesa's 8).
inline constexpr int kMaxClipPlanes = 8;

/// One vertex after the vertex stage: what clipping interpolates (linearly in clip space) and
/// the fragment stage reads.
/// (The members a smooth triangle's rasterization reads come first and side by side: one side's
/// primary and secondary colours mostly share a cache line.)
struct PipelineVertex {
  glm::vec4 clip{0.0f, 0.0f, 0.0f, 1.0f};  ///< clip-space position (projection · modelview · p)
  /// Lit primary colours, front and back (two-sided colour selection picks one); with lighting
  /// off both are the current colour. Lit secondary colours (the separate specular sum), front
  /// and back; zero with lighting off.
  glm::vec4 front{1.0f};
  glm::vec3 frontSecondary{0.0f};
  glm::vec4 back{1.0f};
  glm::vec3 backSecondary{0.0f};
  glm::vec3 pEye{0.0f};   ///< eye-space position (per-pixel lighting)
  glm::vec3 nEye{0.0f};   ///< eye-space normal, normalized or not (per-pixel)
  glm::vec4 color{1.0f};  ///< the vertex (current) colour, colour material's input (per-pixel)
  glm::vec2 st{0.0f};     ///< texture coordinates (s, t), after any texture matrix
};
static_assert(sizeof(PipelineVertex) == 120);

/// A rectangle of pixel fragments, ready for the fragment stage (glDrawPixels, glBitmap and
/// glCopyPixels after unpacking, pixel transfer and zoom: GL 2.1 §3.6.4 and §3.7). Fragment (i, j)
/// is window pixel (x + i, y + j), row j = 0 at the bottom; it takes colour[j·width + i] (or
/// `color` when `colors` is empty), depth[j·width + i] (or `z`) as its window z in [0, 1], and
/// exists only where covered[j·width + i] is non-zero (all of them when `covered` is empty).
/// Colours are unclamped: the fragment stage clamps them as it converts them to 8 bits.
struct PixelFragments {
  int x = 0, y = 0, width = 0, height = 0;
  std::vector<glm::vec4> colors;
  glm::vec4 color{1.0f};
  std::vector<float> depths;
  float z = 0.0f;
  std::vector<std::uint8_t> covered;
  /// Every fragment's texture coordinates and fog factor: the raster position's (GL 2.1
  /// §3.6.5, §3.7: its texture coordinates, its eye distance as the fog coordinate), used when
  /// the state textures or fogs.
  glm::vec2 st{0.0f};
  float fog = 1.0f;
};

/// How fragments get their primary and secondary colours.
enum class ShadeMode {
  Flat,      ///< the provoking vertex's colours (glShadeModel(GL_FLAT))
  Smooth,    ///< the vertex colours interpolated perspective-correctly (GL_SMOOTH)
  PerPixel,  ///< pEye, nEye and colour interpolated, nEye renormalized, lit by shade() per pixel
};

/// Everything that decides how a primitive is drawn, recorded with each primitive.
struct PipelineState {
  /// glViewport: window x = viewport.x + (ndc.x + 1)·width/2, likewise y. May be offset or larger
  /// than the framebuffer (pixels outside are discarded). Width and height in [1, 16384], x and y
  /// in [−32768, 32768]; a primitive drawn under a viewport outside those is dropped.
  PixelRect viewport{0, 0, 1, 1};
  /// glDepthRange: window z = near + (far − near)·(ndc.z + 1)/2, each clamped to [0, 1].
  float depthNear = 0.0f;
  float depthFar = 1.0f;
  bool depthTest = false;  ///< off: depth is neither tested nor written (GL 2.1 §4.1.5)
  DepthFunc depthFunc = DepthFunc::Less;
  bool depthMask = true;                    ///< glDepthMask: write depth when the test passes
  glm::bvec4 colorMask = glm::bvec4(true);  ///< glColorMask
  std::optional<PixelRect> scissor;         ///< the scissor test: nullopt = off
  /// Face culling, for triangles only (GL 2.1 §2.14.1): facing from the window-space signed area
  /// under frontFace, then cull as glCullFace under GL_CULL_FACE (None: disabled).
  CullMode cull = CullMode::None;
  FrontFace frontFace = FrontFace::CounterClockwise;
  /// Two-sided colour selection (GL_LIGHT_MODEL_TWO_SIDE with lighting on): back-facing
  /// triangles take the back colours (PerPixel: the back side of shade()'s result). Lines and
  /// points always take the front colours.
  bool twoSide = false;
  ShadeMode shadeMode = ShadeMode::Smooth;
  /// PerPixel only (must then be non-null): the lighting to call shade() with, and its variant.
  std::shared_ptr<const LightingState> lighting;
  LightingVariant variant = LightingVariant::OpenGL;
  /// Texturing (GL_TEXTURE_2D): null = off. A valid texture (sizes ≥ 1, width·height texels).
  std::shared_ptr<const Texture> texture;
  TexEnvMode texEnv = TexEnvMode::Modulate;
  glm::vec4 texEnvColor{0.0f};  ///< GL_TEXTURE_ENV_COLOR (TexEnvMode::Blend), in [0, 1]
  /// Add the secondary colour after texturing (GL 2.1 §3.9); false ignores it.
  bool colorSum = true;
  /// Fog (GL_FOG, raster/fog.h) after the colour sum; nullopt = off. Needs each vertex's pEye.
  std::optional<Fog> fog;
  /// Shadow maps (shadow_map.h), PerPixel only: each light's visibility from each fragment,
  /// looked up in its maps, multiplies its terms (VertexBatch::visibility). With `shares` the
  /// fragment's colours come instead from its triangle's vertices lit per light (shadeShares: at
  /// the three vertices for smooth, the provoking one for flat shading), interpolated and
  /// combined under the fragment's visibility — Gouraud, flat and interpolated shading with
  /// shadows. Null: no shadows (and `shares` is ignored).
  std::shared_ptr<const ShadowFrame> shadows;
  enum class Shares : std::uint8_t { Off, Smooth, Flat };
  Shares shares = Shares::Off;
  /// The alpha test, the stencil test and its operations, blending and the logical operation
  /// (GL 2.1 §4.1.4–§4.1.10), in the spec's order around the depth test (fragments.h).
  FragmentOps ops;
  /// User clip planes (glClipPlane, GL 2.1 §2.12) in clip space: while bit i of clipPlaneMask
  /// is set, only the points p with clipPlanes[i] · p_clip ≥ 0 are drawn. Applied by triangle(),
  /// triangles(), line() and point() (Mesa's draw module's clipping, clip.h); the stored and
  /// batched draws (drawStored, drawBatch) ignore them.
  std::uint8_t clipPlaneMask = 0;
  std::array<glm::vec4, kMaxClipPlanes> clipPlanes{};
  /// Lines and points (GL 2.1 §3.3–§3.4), drawn as Mesa 22.3's llvmpipe and draw module draw
  /// them (lines.h). lineWidth in [1, 255] pixels: aliased lines are round(lineWidth) pixels
  /// across the minor axis, smooth ones lineWidth. pointSize in (0, 255]: aliased points are
  /// squares of size max(1, round(pointSize)) (.5 rounds down), smooth ones discs.
  float lineWidth = 1.0f;
  float pointSize = 1.0f;
  bool lineSmooth = false;   ///< GL_LINE_SMOOTH: coverage multiplies the fragment's alpha
  bool pointSmooth = false;  ///< GL_POINT_SMOOTH: likewise
  /// GL_LINE_STIPPLE: factor in [1, 256], 0 = off; bit (c / factor) mod 16 of the pattern
  /// decides the pixel c pixels along (GL 2.1 §3.4.2).
  std::uint16_t lineStippleFactor = 0;
  std::uint16_t lineStipplePattern = 0xffff;
  /// Polygon offset of filled triangles (GL_POLYGON_OFFSET_FILL, polygon.h): each triangle's
  /// depth moves by polygonOffsetDepth, clamped to [0, 1] per vertex. Applied by triangle() and
  /// triangles(); the stored and batched draws ignore it. nullopt: off.
  std::optional<PolygonOffset> polygonOffset;
  /// The polygon stipple (GL_POLYGON_STIPPLE, polygon.h): a triangle's fragments are drawn only
  /// where the pattern's bit for their window position is set (lines and points are not
  /// stippled; nor is PerPixel shading). Null: off.
  std::shared_ptr<const PolygonStipple> polygonStipple;

  bool operator==(const PipelineState&) const = default;
};

/// Whether the clip-space position c is inside every enabled user clip plane of s.
bool insideClipPlanes(const PipelineState& s, const glm::vec4& c);

struct PipelineOptions {
  int threads = 0;  ///< worker threads; 0 = every hardware thread
  /// Called during flush() after each finished tile with (tiles done, tiles in all), from worker
  /// threads, never concurrently. Empty: no reports.
  std::function<void(int done, int total)> progress;
  /// false: every pixel goes through the one-pixel path and every vertex through the one-vertex
  /// projection that the SIMD kernels are held equal to bit for bit (for tests and for measuring
  /// what SIMD gains).
  bool simd = true;
  /// Non-null: share that pipeline's worker threads (`threads` is then ignored) instead of
  /// starting others — for a second pipeline that the same thread drives in turn with the first
  /// (never both drawing at once), such as the shadow maps' depth passes beside a renderer's.
  /// It may be destroyed before this one.
  const class Pipeline* workersOf = nullptr;
};

struct PipelineStats {
  std::size_t trianglesIn = 0;      ///< submitted
  std::size_t trianglesDrawn = 0;   ///< after culling, clipping, zero-area and no-pixel rejection
  std::size_t linesIn = 0;          ///< submitted
  std::size_t pointsIn = 0;         ///< submitted
  std::size_t fragmentsShaded = 0;  ///< pixels that passed coverage (before the depth test)
  std::size_t verticesLit = 0;      ///< stored vertices given to DeferredLighting
  double lightingSeconds = 0.0;     ///< wall-clock seconds in DeferredLighting calls
  /// Wall-clock seconds projecting drawBatch's vertices, and for a draw given by its clip
  /// positions (BatchDraw::fillClip) filling them too: fill and projection alternate a block at
  /// a time, timed together (with whole draws per thread, and for lightingSeconds there too:
  /// thread seconds over the threads).
  double projectionSeconds = 0.0;
  /// Wall-clock seconds spent binning, rasterizing and shading buffered primitives (flushes,
  /// including those a large draw makes on its own to bound its memory).
  double rasterSeconds = 0.0;
  /// Of rasterSeconds, the binning of triangles into tiles (it waits for the flush).
  double binningSeconds = 0.0;
};

/// Draws primitives into a Framebuffer it borrows (which must outlive it and keep its size).
/// Primitives are buffered and rasterized, in submission order, by flush(); every member that
/// reads or clears the framebuffer flushes first; destruction discards what was not flushed.
/// A clear of the whole framebuffer is buffered too (each tile clears its pixels in the flush, in
/// cache, before its primitives); flush() and destruction apply it.
/// Not thread-safe: one thread submits. Worker threads start once, at the first flush that has
/// work for them, and stay until destruction.
class Pipeline {
 public:
  explicit Pipeline(Framebuffer& framebuffer, const PipelineOptions& options = {});
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  /// The state the following primitives are drawn under. Cheap when `state` equals the current
  /// one (a comparison); otherwise it is copied once and shared by the primitives that use it.
  void setState(const PipelineState& state);
  const PipelineState& state() const;

  /// A filled triangle (GL_TRIANGLES and, split by the caller, strips, fans, quads, polygons).
  /// `provoking` ∈ {0, 1, 2} names the vertex whose colours flat shading uses (GL 2.1 table 2.12:
  /// the last of a triangle, the last of a quad, the first of a polygon). Clipped against the
  /// near and far planes; triangles with non-finite clip coordinates are skipped.
  void triangle(const PipelineVertex& v0, const PipelineVertex& v1, const PipelineVertex& v2,
                int provoking = 2);
  /// Indexed triangles (glDrawElements(GL_TRIANGLES)): triangle t is vertices[indices[3t]],
  /// vertices[indices[3t + 1]], vertices[indices[3t + 2]], each drawn as triangle() draws it, in
  /// order; a vertex shared by several triangles is transformed to window space once, and large
  /// draws are set up on every worker thread. Throws std::invalid_argument (drawing nothing)
  /// unless indices.size() is a multiple of 3 and every index is below vertices.size().
  void triangles(std::span<const PipelineVertex> vertices, std::span<const std::uint32_t> indices,
                 int provoking = 2);
  /// The same without a copy: vertexStorage(n) gives room for n vertices inside the pipeline,
  /// which the caller fills (from any thread, e.g. under parallelFor) and then draws with
  /// drawStored(indices), indices below n. The storage is valid until drawStored or any other
  /// member call.
  std::span<PipelineVertex> vertexStorage(std::size_t n);
  /// Optional, between vertexStorage and drawStored: projects the stored vertices [begin, end)
  /// (written already: the rasterizer takes their front colour too, unless deferred lighting
  /// replaces it) under the current state, from any thread, while they are in the caller's
  /// cache. When disjoint calls have covered all n, drawStored does not project again.
  void projectStored(std::size_t begin, std::size_t end);
  /// Lighting deferred until culling: the stored vertices' colours (front, back and their
  /// secondaries) are computed by light(context, storage, vertices) for exactly the vertices
  /// whose colours a triangle left after culling and the view-volume test can read — the three
  /// corners of a smooth triangle, the provoking vertex of a flat one; all three of a triangle
  /// that needs clipping (it is culled after clipping) — each vertex once, before any of those
  /// triangles is rasterized. `vertices` are indices into `storage` (the stored vertices, which
  /// the callback may only update: their colours), ascending; calls come from any thread, several
  /// at once, and may be several per draw. The colours of the other stored vertices are never read,
  /// nor are the back colours without `twoSide` or the secondary colours without `colorSum`.
  ///
  /// With `lightFront` set, it is called instead of `light`, to do the same except that each
  /// vertex v's front primary colour (RGBA) goes to the four floats at front + v · stride, not
  /// into storage: straight into the rasterizer's copy, and the stored vertex's record is not
  /// touched for it (its other colours still go into storage).
  struct DeferredLighting {
    void (*light)(void* context, std::span<PipelineVertex> storage,
                  std::span<const std::uint32_t> vertices);
    void* context;
    void (*lightFront)(void* context, std::span<PipelineVertex> storage,
                       std::span<const std::uint32_t> vertices, float* front,
                       std::size_t stride) = nullptr;
  };
  void drawStored(std::span<const std::uint32_t> indices, int provoking = 2,
                  const DeferredLighting* lighting = nullptr);

  /// Draws in order, each as setState(state), vertexStorage(vertexCount), projectStored and
  /// drawStored(indices, provoking, lighting) would draw it: the same pixels, bit for bit, for
  /// any thread count. fill(context, draw, begin, end, storage) writes the stored vertices
  /// [begin, end) of draws[draw] (storage is all of its vertexCount), from any thread. Many
  /// small draws go to the threads whole — each thread fills, projects, stages and lights draws
  /// of its own, so that what it writes it reads from its own cache, and rasterizes mostly the
  /// tiles it staged — a few large ones each over every thread. Throws std::invalid_argument
  /// for indices that are not whole triangles below vertexCount (the draws before the one at
  /// fault, or before its group of whole draws, stay drawn).
  ///
  /// With `ranged`, `triangles` and `vertices` (ascending, disjoint ranges) may spare the work of
  /// triangles that would be dropped anyway: only triangles in `triangles` can be drawn (every
  /// other one lies outside a clip plane or is culled by its facing) and they read only stored
  /// vertices in `vertices`. The draw then fills, projects and stages only those (its other
  /// indices are not checked), and gives the same pixels as without. Ranges past the draw's
  /// triangles or vertices, or out of order, throw std::invalid_argument.
  ///
  /// With `fillClip` (only for a draw with `lighting`, untextured, not ShadeMode::PerPixel) the
  /// draw's stored vertices are given by their clip positions alone: fillClip(context, draw,
  /// begin, end, x, y, z, w) writes those of stored vertices [begin, end) (end − begin ≤
  /// kClipBlock) into four arrays, and fill is not called for the draw. The pipeline projects
  /// them from there, and asks again, a vertex at a time, for those of a triangle it clips (so
  /// fillClip must give the same positions every time it is asked for a vertex during the
  /// draw); the other members of these stored vertices hold whatever they held (lighting must
  /// compute the colours without reading them, and nothing else reads them under such a state),
  /// except under fog (PipelineState::fog): there lighting must also store each vertex's pEye.z,
  /// its fog coordinate, and every corner of a triangle is lit, a flat one's too. Saves writing
  /// and reading the 120-byte records where a vertex needs only its position. A draw that breaks
  /// the conditions throws std::invalid_argument.
  using FillClip = void (*)(void* context, std::size_t draw, std::size_t begin, std::size_t end,
                            float* x, float* y, float* z, float* w);
  static constexpr std::size_t kClipBlock = 256;
  struct BatchDraw {
    PipelineState state;
    std::size_t vertexCount = 0;
    std::span<const std::uint32_t> indices;
    int provoking = 2;
    const DeferredLighting* lighting = nullptr;
    bool ranged = false;
    std::span<const IndexRange> triangles;
    std::span<const IndexRange> vertices;
    FillClip fillClip = nullptr;
  };
  using FillVertices = void (*)(void* context, std::size_t draw, std::size_t begin, std::size_t end,
                                std::span<PipelineVertex> storage);
  void drawBatch(std::span<const BatchDraw> draws, FillVertices fill, void* context);
  /// The threads that draw (PipelineOptions::threads, or every hardware thread for 0).
  int threads() const;

  /// Runs f(begin, end) over [0, count) in chunks of `grain`, on the pipeline's worker threads
  /// and the caller (vertex stages feeding this pipeline use it); returns when all are done.
  template <class F>
  void parallelFor(std::size_t count, std::size_t grain, F&& f) {
    parallelFor(
        count, grain,
        [](void* context, std::size_t begin, std::size_t end) {
          (*static_cast<std::remove_reference_t<F>*>(context))(begin, end);
        },
        &f);
  }
  void parallelFor(std::size_t count, std::size_t grain,
                   void (*f)(void* context, std::size_t begin, std::size_t end), void* context);
  /// A line segment (GL_LINES; strips and loops split by the caller), rasterized as Mesa
  /// llvmpipe does under the state's width, stipple and smoothing (lines.h); clipped to the view
  /// volume, never culled. Colours, texture coordinates and depth interpolate along it; flat
  /// shading takes v1's (the segment's second vertex). The stipple counter restarts at the
  /// segment's (clipped) start unless `continueStipple`: the segments after the first of a strip
  /// or loop, or of a polygon's outline, continue it (Mesa's DRAW_PIPE_RESET_STIPPLE).
  void line(const PipelineVertex& v0, const PipelineVertex& v1, bool continueStipple = false);
  /// A point (GL_POINTS) of the state's size and smoothing, if its position is inside the view
  /// volume (GL 2.1 §2.12: points are clipped as positions); a wide one covers pixels about it
  /// (inside the viewport and scissor box).
  void point(const PipelineVertex& v);

  /// Pixel fragments (PixelFragments) through the fragment stage under the current state, in
  /// submission order with the primitives (the scissor test, the depth test with the depth
  /// mask, the colour masks; no texturing, no culling and no viewport: the state's texture,
  /// cull mode and shading are not read). Fragments outside the framebuffer are discarded.
  /// Throws std::invalid_argument unless width and height are ≥ 0 and the arrays given hold
  /// width·height entries.
  void pixels(std::shared_ptr<const PixelFragments> fragments);

  /// Rasterizes everything submitted so far. Idempotent: a second call has nothing to do.
  void flush();

  /// Flushes, then clears as Framebuffer::clearColor / clearDepth, under the current state's
  /// scissor and masks when `useStateMasks` (GL's glClear), everywhere otherwise. A clear of
  /// every pixel (no scissor or one covering the framebuffer, no colour channel masked) is
  /// buffered until the next flush; a later one of the same buffer replaces it.
  void clearColor(const glm::vec4& rgba, bool useStateMasks = true);
  void clearDepth(float value, bool useStateMasks = true);
  /// Flushes, then clears the stencil buffer as Framebuffer::clearStencil, under the current
  /// state's scissor and stencil write mask when `useStateMasks`.
  void clearStencil(std::uint8_t value, bool useStateMasks = true);

  /// Flushes, then gives the framebuffer (to read pixels, or to copy into a client's buffer).
  const Framebuffer& framebuffer();

  /// Counts since construction; fragmentsShaded counts flushed work only.
  PipelineStats stats() const;

 private:
  // triangle() after the polygon offset.
  void submitTriangle(const PipelineVertex& v0, const PipelineVertex& v1, const PipelineVertex& v2,
                      int provoking);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightlab::raster
