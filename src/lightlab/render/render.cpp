#include "lightlab/render/render.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>

#include "lightlab/geometry/normals.h"
#include "lightlab/lighting/normals.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/raster/clusters.h"
#include "lightlab/raster/transform.h"
#include "lightlab/raster/x86.h"
#include "lightlab/render/shadows.h"

namespace lightlab::raster {
namespace {

// The hash lanes of Renderer's mesh check over count 32-bit words: lane k takes words k, k + 16,
// …, each (lane ^ word) · an odd constant, a bijection of the lane, so that any one word changed
// changes the hash. Sixteen lanes the compiler vectorizes, also compiled for AVX2 (picked when
// the program loads): 4 µs for `default`'s meshes, serial before the threads start, against 14
// with four 64-bit lanes.
[[gnu::target_clones("avx2", "default")]] void hashWords(const std::uint32_t* w, std::size_t count,
                                                         std::uint32_t (&lanes)[16]) {
  std::uint32_t h[16];  // (locals: the words could alias `lanes` as far as the compiler knows)
  std::copy(lanes, lanes + 16, h);
  std::size_t i = 0;
  for (; i + 16 <= count; i += 16) {
    for (std::size_t k = 0; k < 16; ++k) h[k] = (h[k] ^ w[i + k]) * 0x9e3779b1u;
  }
  for (std::size_t k = 0; i < count; ++i, ++k) h[k] = (h[k] ^ w[i]) * 0x9e3779b1u;
  std::copy(h, h + 16, lanes);
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Deferred per-vertex lighting (Pipeline::DeferredLighting): the pipeline names the stored
// vertices that triangles left after culling use; they are lit here in SIMD batches, gathered
// from and scattered back to the pipeline's storage.
struct VertexLighting {
  const LightingState* state;
  LightingVariant variant;
  // A plan of *state (its lights' and materials' constants, worked out once a frame), or null.
  // (Without one, every batch of at most 256 vertices worked its 8 lights out again: `vertex`
  // lights ~3300 batches a frame.)
  const ShadePlan* plan = nullptr;
  // Non-null for a draw whose fill stored clip positions only (ObjectDraw::lean): the lit
  // vertices' eye-space positions and normals are transformed here from the mesh (storage index =
  // mesh vertex), by the same kernel and so to the same bits, and their colour is the mesh's or,
  // without mesh colours, `color`.
  const detail::TransformParams* transform = nullptr;
  const glm::vec3* positions = nullptr;
  const glm::vec3* normals = nullptr;
  const glm::vec4* colors = nullptr;
  glm::vec4 color{1.0f};
  // Under fog (such a draw's only other input): the lit vertices' eye-space z, their fog
  // coordinate, goes into their stored records' pEye.z (the pipeline lights every corner then).
  bool fogZ = false;

  static void light(void* context, std::span<PipelineVertex> storage,
                    std::span<const std::uint32_t> vertices) {
    lightInto(context, storage, vertices, nullptr, 0);
  }
  // DeferredLighting::lightFront: vertex v's front colour into front + v · stride (the pool records
  // untouched unless two-sided or separate-specular colours go there).
  static void lightInto(void* context, std::span<PipelineVertex> storage,
                        std::span<const std::uint32_t> vertices, float* front, std::size_t stride) {
    const VertexLighting& job = *static_cast<const VertexLighting*>(context);
    const bool twoSide = job.state->model.twoSide;
    constexpr std::size_t kBlock = 256;
    enum Plane { Px, Py, Pz, Nx, Ny, Nz, R, G, B, A, kInputs };
    float in[kInputs][kBlock];
    float out[16][kBlock];  // front, back, front secondary, back secondary × RGBA
    auto planes = [&](int side) {
      return ColorPlanes{out[4 * side], out[4 * side + 1], out[4 * side + 2], out[4 * side + 3]};
    };
    // The rasterizer reads the back colours only under two-sided lighting, the secondary ones
    // only under the colour sum (a separate specular colour): nothing else is computed.
    const bool separate = job.state->model.colorControl == ColorControl::SeparateSpecularColor;
    const ShadedBatch shaded{planes(0), twoSide ? planes(1) : ColorPlanes{},
                             separate ? planes(2) : ColorPlanes{},
                             twoSide && separate ? planes(3) : ColorPlanes{}};
    // The vertex colours matter only to the colour material.
    const bool colors = job.state->colorMaterial.enabled;
    for (std::size_t first = 0; first < vertices.size(); first += kBlock) {
      const std::size_t n = std::min(kBlock, vertices.size() - first);
      if (job.transform != nullptr) {
        alignas(64) glm::vec3 p[kBlock], nrm[kBlock];
        // The marked vertices come in runs (a mesh's visible rows): 16 consecutive ones are
        // copied as one 192-byte block each of positions and normals, the others one by one.
        constexpr std::size_t kRun = 16;
        std::size_t at = 0;
        for (; at + kRun <= n; at += kRun) {
          const std::uint32_t v = vertices[first + at];
          if (vertices[first + at + kRun - 1] - v == kRun - 1) {  // (ascending, each once)
            std::memcpy(&p[at], &job.positions[v], kRun * sizeof(glm::vec3));
            std::memcpy(&nrm[at], &job.normals[v], kRun * sizeof(glm::vec3));
            continue;
          }
          for (std::size_t k = at; k < at + kRun; ++k) {
            const std::uint32_t u = vertices[first + k];
            p[k] = job.positions[u], nrm[k] = job.normals[u];
          }
        }
        for (; at < n; ++at) {
          const std::uint32_t v = vertices[first + at];
          p[at] = job.positions[v], nrm[at] = job.normals[v];
        }
        if (colors) {
          for (std::size_t i = 0; i < n; ++i) {
            const glm::vec4& c =
                job.colors != nullptr ? job.colors[vertices[first + i]] : job.color;
            in[R][i] = c.r, in[G][i] = c.g, in[B][i] = c.b, in[A][i] = c.a;
          }
        }
        const detail::TransformPlanes eye{in[Px], in[Py],  in[Pz],  in[Nx],  in[Ny],
                                          in[Nz], nullptr, nullptr, nullptr, nullptr};
        detail::transformVertices(*job.transform, &p[0].x, &nrm[0].x, n, eye);
      } else {
        for (std::size_t i = 0; i < n; ++i) {
          const PipelineVertex& v = storage[vertices[first + i]];
          const float values[kInputs] = {v.pEye.x, v.pEye.y,  v.pEye.z,  v.nEye.x,  v.nEye.y,
                                         v.nEye.z, v.color.r, v.color.g, v.color.b, v.color.a};
          for (int k = 0; k < kInputs; ++k) in[k][i] = values[k];
        }
      }
      if (job.fogZ) {
        for (std::size_t i = 0; i < n; ++i) storage[vertices[first + i]].pEye.z = in[Pz][i];
      }
      const bool withColors = colors || job.transform == nullptr;
      const VertexBatch batch{n,      in[Px], in[Py], in[Pz],
                              in[Nx], in[Ny], in[Nz], withColors ? in[R] : nullptr,
                              in[G],  in[B],  in[A]};
      if (job.plan != nullptr) {
        shadeBatch(*job.state, *job.plan, batch, shaded, job.variant);
      } else {
        shadeBatch(*job.state, batch, shaded, job.variant);
      }
      std::size_t i = 0;
      // Only the front colours, into the rasterizer's records: four vertices a transpose.
      if (front != nullptr && !separate && !twoSide) {
        const std::uint32_t* const v = vertices.data() + first;
        for (; i + 4 <= n; i += 4) {
          x86::interleave4(out[0] + i, out[1] + i, out[2] + i, out[3] + i, front + v[i] * stride,
                           front + v[i + 1] * stride, front + v[i + 2] * stride,
                           front + v[i + 3] * stride);
        }
      }
      for (; i < n; ++i) {
        PipelineVertex& v = storage[vertices[first + i]];
        auto color = [&](int side) {
          return glm::vec4(out[4 * side][i], out[4 * side + 1][i], out[4 * side + 2][i],
                           out[4 * side + 3][i]);
        };
        if (front != nullptr) {
          float* const to = front + vertices[first + i] * stride;
          to[0] = out[0][i], to[1] = out[1][i], to[2] = out[2][i], to[3] = out[3][i];
        } else {
          v.front = color(0);
        }
        if (separate) v.frontSecondary = glm::vec3(color(2));
        if (twoSide) {
          v.back = color(1);
          if (separate) v.backSecondary = glm::vec3(color(3));
        }
      }
    }
  }
};

}  // namespace

// The SIMD transform reads positions and normals as packed x, y, z triples.
static_assert(sizeof(glm::vec3) == 3 * sizeof(float));

struct Renderer::Impl {
  explicit Impl(const RenderOptions& o) : options(o) {}

  RenderOptions options;
  std::optional<Framebuffer> framebuffer;
  std::unique_ptr<Pipeline> pipeline;
  LightingState eyeLights;  // the frame's lights in eye space (eyeLighting), materials unused
  std::vector<std::shared_ptr<LightingState>> lighting;  // one per object, reused
  std::vector<std::uint32_t> corners;  // interpolated shading: 0, 1, 2, … (one vertex per corner)
  RenderStats frame;
  // Shadow maps (Scene::shadows): the frame's lookups, null when no light casts shadows.
  ShadowMaps shadowMaps;
  std::shared_ptr<const ShadowFrame> shadowFrame;

  void prepare(const Scene& scene) {
    if (!framebuffer || framebuffer->width != scene.width || framebuffer->height != scene.height) {
      pipeline.reset();
      framebuffer.emplace(scene.width, scene.height);
      pipeline =
          std::make_unique<Pipeline>(*framebuffer, PipelineOptions{.threads = options.threads,
                                                                   .progress = options.progress,
                                                                   .simd = options.simd});
    }
    while (lighting.size() < scene.objects.size()) {
      lighting.push_back(std::make_shared<LightingState>());
    }
  }

  // What the vertex stage of one object needs (built on the rendering thread, read by any).
  struct ObjectDraw {
    const Object* obj = nullptr;
    const Mesh* mesh = nullptr;
    glm::mat4 viewFromObject{1.0f}, clipFromView{1.0f};
    NormalTransform nt;
    detail::TransformParams transform{};
    bool perCorner = false, perVertexLighting = true, simdTransform = false;
    // The draw's vertices are given by their clip positions alone (Pipeline::BatchDraw::fillClip):
    // everything else of a stored vertex that its state reads, the colours, deferred lighting
    // computes from the mesh (Gouraud or flat, untextured: the rasterizer reads the lit colours,
    // never the eye-space inputs or texture coordinates, except under fog each corner's eye z,
    // which the lighting stores: VertexLighting::fogZ).
    bool lean = false;
    VertexLighting lighting{};
    ShadePlan plan;  // of the object's lighting state, for `lighting` (memory kept)
    Pipeline::DeferredLighting deferred{};
    // Cluster culling: the mesh's clusters (null: not culled), the triangles and vertices left
    // (capacity kept from frame to frame) and the number of triangles skipped.
    const MeshClusters* clusters = nullptr;
    std::vector<IndexRange> triangleRanges, vertexRanges;
    std::vector<std::uint8_t> verdicts;
    std::size_t skipped = 0;
  };

  // Cluster culling's clusters of each mesh drawn, kept while the mesh lives and its positions
  // and indices hash the same (checked once a frame).
  static constexpr std::size_t kMinClusteredTriangles = 512;
  static constexpr std::uint32_t kTrianglesPerCluster = 16;
  struct CachedClusters {
    std::weak_ptr<const Mesh> mesh;
    std::uint64_t hash = 0;
    std::uint64_t checkedFrame = 0;
    MeshClusters clusters;
  };
  std::unordered_map<const Mesh*, CachedClusters> clusterCache;
  std::uint64_t frameNumber = 0;

  static std::uint64_t hashOf(const Mesh& mesh) {
    std::uint32_t lanes[16];
    for (std::uint32_t k = 0; k < 16; ++k) lanes[k] = 0x243f6a88u + 0x85a308d3u * k;
    static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
    hashWords(reinterpret_cast<const std::uint32_t*>(mesh.positions.data()),
              3 * mesh.positions.size(), lanes);
    hashWords(mesh.indices.data(), mesh.indices.size(), lanes);
    // The lanes folded, each step one-to-one in its lane: any one lane changed changes the hash.
    std::uint64_t h = mesh.positions.size();
    for (const std::uint32_t lane : lanes) h = (h ^ lane) * 0x9e3779b97f4a7c15;
    return h;
  }

  const MeshClusters& clustersOf(const std::shared_ptr<const Mesh>& mesh) {
    CachedClusters& c = clusterCache[mesh.get()];
    const bool same = !c.mesh.owner_before(mesh) && !mesh.owner_before(c.mesh) && !c.mesh.expired();
    if (same && c.checkedFrame == frameNumber) return c.clusters;
    const std::uint64_t hash = hashOf(*mesh);
    if (!same || hash != c.hash) {
      c.mesh = mesh;
      c.hash = hash;
      static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
      c.clusters = buildClusters(mesh->positions, mesh->indices, kTrianglesPerCluster);
    }
    c.checkedFrame = frameNumber;
    return c.clusters;
  }

  // The triangles and vertices of object `objectIndex` that cluster culling leaves, into its
  // draw, if d.clusters was set (any thread); returns the triangles skipped.
  std::size_t cullObject(std::size_t objectIndex) {
    ObjectDraw& d = objectDraws[objectIndex];
    Pipeline::BatchDraw& draw = batch[objectIndex];
    draw.ranged = false;
    if (d.clusters == nullptr) return 0;
    const MeshClusters& clusters = *d.clusters;
    ClusterCullParams q;
    q.viewFromObject = d.viewFromObject;
    q.clipFromView = d.clipFromView;
    q.viewportX = float(draw.state.viewport.x);
    q.viewportY = float(draw.state.viewport.y);
    q.viewportWidth = float(draw.state.viewport.width);
    q.viewportHeight = float(draw.state.viewport.height);
    q.guardBand = kClipGuardBand;
    q.cullBack = draw.state.cull == CullMode::Back || draw.state.cull == CullMode::FrontAndBack;
    q.cullFront = draw.state.cull == CullMode::Front || draw.state.cull == CullMode::FrontAndBack;
    q.ccwFront = draw.state.frontFace == FrontFace::CounterClockwise;
    const ClusterCullStats culled =
        cullClusters(clusters, q, d.triangleRanges, d.vertexRanges, d.verdicts);
    if (d.perCorner) {  // one vertex per corner: triangle t's are 3t, 3t + 1, 3t + 2
      d.vertexRanges.clear();
      for (const IndexRange& r : d.triangleRanges)
        d.vertexRanges.push_back({3 * r.begin, 3 * r.end});
    }
    draw.ranged = true;
    draw.triangles = d.triangleRanges;
    draw.vertices = d.vertexRanges;
    return culled.backFacing + culled.outside;
  }
  std::vector<ObjectDraw> objectDraws;           // one per object, reused
  std::vector<Pipeline::BatchDraw> batch;        // one per object, reused
  std::atomic<std::int64_t> fillNanoseconds{0};  // thread time in fill, this frame

  // The pipeline state and vertex-stage inputs of one object; its draw in `batch`.
  void prepareObject(const Scene& scene, std::size_t objectIndex) {
    const Object& obj = scene.objects[objectIndex];
    const Mesh& mesh = *obj.mesh;
    LightingState& state = *lighting[objectIndex];
    state = eyeLights;
    state.front = obj.front;
    state.back = obj.back;
    state.colorMaterial = obj.colorMaterial;

    PipelineState ps;
    ps.viewport = {0, 0, scene.width, scene.height};
    ps.depthNear = scene.raster.depthNear;
    ps.depthFar = scene.raster.depthFar;
    ps.depthTest = scene.raster.depthTest;
    ps.depthFunc = scene.raster.depthFunc;
    ps.cull = scene.raster.cull;
    ps.frontFace = scene.raster.frontFace;
    ps.ops.blend = scene.blend;
    ps.twoSide = scene.lighting.model.twoSide;
    ps.shadeMode = scene.shading == Shading::Flat    ? ShadeMode::Flat
                   : scene.shading == Shading::Phong ? ShadeMode::PerPixel
                                                     : ShadeMode::Smooth;
    ps.variant = scene.variant;
    if (scene.shading == Shading::Phong) ps.lighting = lighting[objectIndex];
    ps.texture = obj.texture;
    ps.texEnv = obj.texEnv;
    // Shadows: per-pixel lighting looks each light's visibility up per fragment; the per-vertex
    // models light their vertices per light in the rasterizer (shares) and combine per fragment.
    const bool shadowed = shadowFrame != nullptr;
    if (shadowed) {
      ps.shadows = shadowFrame;
      if (scene.shading != Shading::Phong) {
        ps.shadeMode = ShadeMode::PerPixel;
        ps.lighting = lighting[objectIndex];
        ps.shares = scene.shading == Shading::Flat ? PipelineState::Shares::Flat
                                                   : PipelineState::Shares::Smooth;
      }
    }
    // The secondary colour is zero unless the light model separates the specular term: its sum
    // would add exactly zero, so the rasterizer need not read it.
    ps.colorSum = scene.lighting.model.colorControl == ColorControl::SeparateSpecularColor;
    ps.fog = scene.fog;  // (its fog coordinate is the vertices' pEye.z: VertexLighting::fogZ)

    ObjectDraw& d = objectDraws[objectIndex];
    d.obj = &obj;
    d.mesh = &mesh;
    const float aspect = float(scene.width) / float(scene.height);
    d.viewFromObject = scene.camera.viewFromWorld * obj.worldFromObject;
    d.clipFromView = scene.camera.clipFromView(aspect);
    d.nt =
        makeNormalTransform(d.viewFromObject, scene.raster.normalize, scene.raster.rescaleNormal);
    // Interpolated shading lights each triangle corner with the polygon's own normal (lecture: a
    // continuous surface then still looks faceted); the other models share indexed vertices.
    d.perCorner = scene.shading == Shading::Interpolated;
    d.perVertexLighting = scene.shading != Shading::Phong && !shadowed;
    // The SIMD transform's inputs (indexed vertices: one per mesh vertex).
    std::copy_n(&d.viewFromObject[0][0], 16, d.transform.modelview);
    std::copy_n(&d.clipFromView[0][0], 16, d.transform.projection);
    std::copy_n(&d.nt.matrix[0][0], 9, d.transform.normal);
    d.transform.rescale = d.nt.rescale;
    d.transform.normalize = d.nt.normalize;
    d.simdTransform = options.simd && !d.perCorner;
    d.lean = d.simdTransform && d.perVertexLighting && !obj.texture;
    d.lighting = {&state, scene.variant};
    if (d.perVertexLighting) {
      d.plan.rebuild(state);
      d.lighting.plan = &d.plan;
    }
    if (d.lean) {
      d.lighting.transform = &d.transform;
      d.lighting.positions = mesh.positions.data();
      d.lighting.normals = mesh.normals.data();
      d.lighting.colors = mesh.colors.empty() ? nullptr : mesh.colors.data();
      d.lighting.color = obj.color;
      d.lighting.fogZ = scene.fog.has_value();
    }
    d.deferred = {&VertexLighting::light, &d.lighting, &VertexLighting::lightInto};

    Pipeline::BatchDraw& draw = batch[objectIndex];
    draw.state = std::move(ps);
    draw.vertexCount = d.perCorner ? mesh.indices.size() : mesh.positions.size();
    // OpenGL's flat shading takes the last vertex's colour (the provoking vertex).
    draw.provoking = 2;
    draw.indices = d.perCorner ? std::span<const std::uint32_t>(corners.data(), draw.vertexCount)
                               : std::span<const std::uint32_t>(mesh.indices);
    draw.lighting = d.perVertexLighting ? &d.deferred : nullptr;
    draw.fillClip = d.lean ? &Impl::fillClip : nullptr;
  }

  // Pipeline::FillVertices: the vertex stage of object `draw` for its vertices [begin, end):
  // transform and normals (lighting waits for culling).
  static void fill(void* context, std::size_t draw, std::size_t begin, std::size_t end,
                   std::span<PipelineVertex> out) {
    Impl& self = *static_cast<Impl*>(context);
    const auto start = Clock::now();
    const ObjectDraw& d = self.objectDraws[draw];
    const Object& obj = *d.obj;
    const Mesh& mesh = *d.mesh;
    // The rest of a vertex (what the one-vertex code below sets besides positions and normal).
    auto finish = [&](PipelineVertex& v, std::size_t src) {
      v.color = mesh.colors.empty() ? obj.color : mesh.colors[src];
      v.st = mesh.texcoords.empty() ? glm::vec2(0.0f) : mesh.texcoords[src];
      if (!d.perVertexLighting) {
        v.front = v.back = glm::vec4(1.0f);
        v.frontSecondary = v.backSecondary = glm::vec3(0.0f);
      }
    };
    if (d.simdTransform) {
      constexpr std::size_t kBlock = 128;
      alignas(64) float plane[10][kBlock];
      const detail::TransformPlanes planes{plane[0], plane[1], plane[2], plane[3], plane[4],
                                           plane[5], plane[6], plane[7], plane[8], plane[9]};
      for (std::size_t first = begin; first < end; first += kBlock) {
        const std::size_t m = std::min(kBlock, end - first);
        detail::transformVertices(d.transform, &mesh.positions[first].x, &mesh.normals[first].x, m,
                                  planes);
        for (std::size_t k = 0; k < m; ++k) {
          PipelineVertex& v = out[first + k];
          v.pEye = {plane[0][k], plane[1][k], plane[2][k]};
          v.nEye = {plane[3][k], plane[4][k], plane[5][k]};
          v.clip = {plane[6][k], plane[7][k], plane[8][k], plane[9][k]};
          finish(v, first + k);
        }
      }
    } else {
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t src = d.perCorner ? mesh.indices[i] : std::uint32_t(i);
        glm::vec3 nObject;
        if (d.perCorner) {
          nObject = faceNormal(mesh, i / 3);
        } else {
          nObject = mesh.normals[src];
        }
        PipelineVertex& v = out[i];
        v.pEye = glm::vec3(d.viewFromObject * glm::vec4(mesh.positions[src], 1.0f));
        v.nEye = transformNormal(d.nt, nObject);
        v.clip = d.clipFromView * glm::vec4(v.pEye, 1.0f);
        finish(v, src);
      }
    }
    self.fillNanoseconds.fetch_add((Clock::now() - start).count(), std::memory_order_relaxed);
  }

  // Pipeline::FillClip: the clip positions alone of a lean draw's vertices [begin, end).
  // (Not timed here: the pipeline times a lean draw's fill with its projection, as vertex work;
  // PipelineStats::projectionSeconds.)
  static void fillClip(void* context, std::size_t draw, std::size_t begin, std::size_t end,
                       float* x, float* y, float* z, float* w) {
    const Impl& self = *static_cast<const Impl*>(context);
    const ObjectDraw& d = self.objectDraws[draw];
    const detail::TransformPlanes clipOnly{nullptr, nullptr, nullptr, nullptr, nullptr,
                                           nullptr, x,       y,       z,       w};
    detail::transformVertices(d.transform, &d.mesh->positions[begin].x, nullptr, end - begin,
                              clipOnly);
  }

  const Framebuffer& render(const Scene& scene, RenderStats* stats) {
    validateScene(scene);
    prepare(scene);
    eyeLighting(scene, eyeLights);
    frame = {};
    const PipelineStats before = pipeline->stats();
    // The previous frame was flushed: nothing is buffered, so the buffers clear directly.
    pipeline->clearColor(scene.clearColor, false);
    pipeline->clearDepth(scene.raster.clearDepth, false);
    // Interpolated shading draws corners 0, 1, 2, … of each object (one vertex per corner).
    std::size_t cornerCount = 0;
    if (scene.shading == Shading::Interpolated) {
      for (const Object& o : scene.objects)
        cornerCount = std::max(cornerCount, o.mesh->indices.size());
    }
    if (corners.size() < cornerCount) {  // only grows
      const std::size_t had = corners.size();
      corners.resize(cornerCount);
      for (std::size_t i = had; i < cornerCount; ++i) corners[i] = std::uint32_t(i);
    }
    // The shadow maps that changed are drawn first (on the same threads, the pipeline idle: the
    // clears above wait for its flush).
    const ShadowRequest request = shadowRequestOf(scene);
    ShadowStats shadowStats;
    shadowFrame = request.any()
                      ? shadowMaps.update(scene, eyeLights, request, *pipeline, &shadowStats)
                      : nullptr;
    frame.shadowSeconds = shadowStats.seconds;
    frame.shadowViewsDrawn = shadowStats.viewsDrawn;
    const std::size_t objects = scene.objects.size();
    if (objectDraws.size() < objects) objectDraws.resize(objects);  // only grow
    if (batch.size() < objects) batch.resize(objects);
    ++frameNumber;
    for (std::size_t o = 0; o < objects; ++o) {  // (the cache is one thread's)
      const std::shared_ptr<const Mesh>& mesh = scene.objects[o].mesh;
      objectDraws[o].clusters =
          options.cullClusters && mesh->indices.size() / 3 >= kMinClusteredTriangles
              ? &clustersOf(mesh)
              : nullptr;
    }
    // Clusters of meshes gone.
    std::erase_if(clusterCache, [](const auto& entry) { return entry.second.mesh.expired(); });
    // Each object's state and draw, then its cluster culling, on every thread (each object's
    // own: `vertex`'s 100 took 0.1 ms on the calling thread alone, the other waiting).
    pipeline->parallelFor(objects, 4, [&](std::size_t begin, std::size_t end) {
      for (std::size_t o = begin; o < end; ++o) {
        prepareObject(scene, o);
        objectDraws[o].skipped = cullObject(o);
      }
    });
    for (std::size_t o = 0; o < objects; ++o) {
      frame.verticesIn += batch[o].vertexCount;
      frame.trianglesSkipped += objectDraws[o].skipped;
    }
    fillNanoseconds = 0;
    const Clock::time_point start = Clock::now();
    pipeline->drawBatch({batch.data(), objects}, &Impl::fill, this);
    const double submitted = secondsSince(start);
    // The vertex stage's share: its thread time over the threads (fills run on all of them).
    const int threads = pipeline->threads();
    frame.vertexSeconds = double(fillNanoseconds.load()) * 1e-9 / double(threads);
    frame.setupSeconds = std::max(0.0, submitted - frame.vertexSeconds);
    // Large draws rasterize part of their triangles during submission: that counts as raster.
    const double rasterDuringSetup = pipeline->stats().rasterSeconds - before.rasterSeconds;
    pipeline->flush();
    if (stats != nullptr) {
      const PipelineStats s = pipeline->stats();
      *stats = frame;
      // Binning runs in the flushes: it counts as setup work.
      const double binning = s.binningSeconds - before.binningSeconds;
      stats->rasterSeconds = s.rasterSeconds - before.rasterSeconds - binning;
      // Deferred lighting and projection run inside submission: they count as vertex work.
      const double lit = s.lightingSeconds - before.lightingSeconds +
                         (s.projectionSeconds - before.projectionSeconds);
      stats->vertexSeconds = frame.vertexSeconds + lit;
      stats->setupSeconds = std::max(0.0, frame.setupSeconds - rasterDuringSetup - lit) + binning;
      stats->verticesLit = s.verticesLit - before.verticesLit;
      stats->trianglesIn = s.trianglesIn - before.trianglesIn;
      stats->trianglesDrawn = s.trianglesDrawn - before.trianglesDrawn;
      stats->fragmentsShaded = s.fragmentsShaded - before.fragmentsShaded;
    }
    return *framebuffer;
  }
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

const Framebuffer& Renderer::render(const Scene& scene, RenderStats* stats) {
  return impl_->render(scene, stats);
}

Image render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
  Renderer renderer(options);
  return renderer.render(scene, stats).toImage();
}

}  // namespace lightlab::raster
