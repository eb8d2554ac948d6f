#include "lightlab/raster/raster.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>

#include "lightlab/lighting/normals.h"
#include "lightlab/lighting/shade.h"
#include "lightlab/raster/transform.h"

namespace lightlab::raster {
namespace {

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

  static void light(void* context, std::span<PipelineVertex> storage,
                    std::span<const std::uint32_t> vertices) {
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
    for (std::size_t first = 0; first < vertices.size(); first += kBlock) {
      const std::size_t n = std::min(kBlock, vertices.size() - first);
      for (std::size_t i = 0; i < n; ++i) {
        const PipelineVertex& v = storage[vertices[first + i]];
        const float values[kInputs] = {v.pEye.x, v.pEye.y,  v.pEye.z,  v.nEye.x,  v.nEye.y,
                                       v.nEye.z, v.color.r, v.color.g, v.color.b, v.color.a};
        for (int k = 0; k < kInputs; ++k) in[k][i] = values[k];
      }
      const VertexBatch batch{n,      in[Px], in[Py], in[Pz], in[Nx], in[Ny],
                              in[Nz], in[R],  in[G],  in[B],  in[A]};
      shadeBatch(*job.state, batch, shaded, job.variant);
      for (std::size_t i = 0; i < n; ++i) {
        PipelineVertex& v = storage[vertices[first + i]];
        auto color = [&](int side) {
          return glm::vec4(out[4 * side][i], out[4 * side + 1][i], out[4 * side + 2][i],
                           out[4 * side + 3][i]);
        };
        v.front = color(0);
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
  std::vector<std::shared_ptr<LightingState>> lighting;  // one per object, reused
  std::vector<std::uint32_t> corners;  // interpolated shading: 0, 1, 2, … (one vertex per corner)
  RenderStats frame;
  double vertexFlushSeconds = 0.0;  // of the frame's raster time, flushes for vertex room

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

  // The vertex stage for one object (transform, normals, per-vertex lighting in one batch), then
  // its triangles into the pipeline.
  void submitObject(const Scene& scene, std::size_t objectIndex) {
    const Clock::time_point start = Clock::now();
    const Object& obj = scene.objects[objectIndex];
    const Mesh& mesh = *obj.mesh;
    LightingState& state = *lighting[objectIndex];
    state = scene.lighting;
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
    ps.twoSide = scene.lighting.model.twoSide;
    ps.shadeMode = scene.shading == Shading::Flat    ? ShadeMode::Flat
                   : scene.shading == Shading::Phong ? ShadeMode::PerPixel
                                                     : ShadeMode::Smooth;
    ps.variant = scene.variant;
    if (scene.shading == Shading::Phong) ps.lighting = lighting[objectIndex];
    ps.texture = obj.texture;
    ps.texEnv = obj.texEnv;
    // The secondary colour is zero unless the light model separates the specular term: its sum
    // would add exactly zero, so the rasterizer need not read it.
    ps.colorSum = scene.lighting.model.colorControl == ColorControl::SeparateSpecularColor;
    pipeline->setState(ps);

    const float aspect = float(scene.width) / float(scene.height);
    const glm::mat4 viewFromObject = scene.camera.viewFromWorld * obj.worldFromObject;
    const glm::mat4 clipFromView = scene.camera.clipFromView(aspect);
    const NormalTransform nt =
        makeNormalTransform(viewFromObject, scene.raster.normalize, scene.raster.rescaleNormal);

    // Interpolated shading lights each triangle corner with the polygon's own normal (lecture: a
    // continuous surface then still looks faceted); the other models share indexed vertices.
    const bool perCorner = scene.shading == Shading::Interpolated;
    const bool perVertexLighting = scene.shading != Shading::Phong;
    const std::size_t n = perCorner ? mesh.indices.size() : mesh.positions.size();
    // Room in a full vertex pool comes from a flush: its time is the raster stage's.
    const double rasterBefore = pipeline->stats().rasterSeconds;
    const std::span<PipelineVertex> out = pipeline->vertexStorage(n);
    const double flushSeconds = pipeline->stats().rasterSeconds - rasterBefore;
    // The SIMD transform's inputs (indexed vertices: one per mesh vertex).
    detail::TransformParams transform{};
    std::copy_n(&viewFromObject[0][0], 16, transform.modelview);
    std::copy_n(&clipFromView[0][0], 16, transform.projection);
    std::copy_n(&nt.matrix[0][0], 9, transform.normal);
    transform.rescale = nt.rescale;
    transform.normalize = nt.normalize;
    const bool simdTransform = options.simd && !perCorner;
    // Chunks of vertices on every thread: transform and project (lighting waits for culling).
    pipeline->parallelFor(n, 512, [&](std::size_t begin, std::size_t end) {
      // The rest of a vertex (what the one-vertex code below sets besides positions and normal).
      auto finish = [&](PipelineVertex& v, std::size_t src) {
        v.color = mesh.colors.empty() ? obj.color : mesh.colors[src];
        v.st = mesh.texcoords.empty() ? glm::vec2(0.0f) : mesh.texcoords[src];
        if (!perVertexLighting) {
          v.front = v.back = glm::vec4(1.0f);
          v.frontSecondary = v.backSecondary = glm::vec3(0.0f);
        }
      };
      if (simdTransform) {
        constexpr std::size_t kBlock = 128;
        alignas(64) float plane[10][kBlock];
        const detail::TransformPlanes planes{plane[0], plane[1], plane[2], plane[3], plane[4],
                                             plane[5], plane[6], plane[7], plane[8], plane[9]};
        for (std::size_t first = begin; first < end; first += kBlock) {
          const std::size_t m = std::min(kBlock, end - first);
          detail::transformVertices(transform, &mesh.positions[first].x, &mesh.normals[first].x, m,
                                    planes);
          for (std::size_t k = 0; k < m; ++k) {
            PipelineVertex& v = out[first + k];
            v.pEye = {plane[0][k], plane[1][k], plane[2][k]};
            v.nEye = {plane[3][k], plane[4][k], plane[5][k]};
            v.clip = {plane[6][k], plane[7][k], plane[8][k], plane[9][k]};
            finish(v, first + k);
          }
        }
        pipeline->projectStored(begin, end);
        return;
      }
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t src = perCorner ? mesh.indices[i] : std::uint32_t(i);
        glm::vec3 nObject;
        if (perCorner) {
          const std::size_t t = i - i % 3;
          const glm::vec3& p0 = mesh.positions[mesh.indices[t]];
          const glm::vec3 face = glm::cross(mesh.positions[mesh.indices[t + 1]] - p0,
                                            mesh.positions[mesh.indices[t + 2]] - p0);
          const float len = glm::length(face);
          nObject = len > 0.0f ? face / len : glm::vec3(0.0f);
        } else {
          nObject = mesh.normals[src];
        }
        PipelineVertex& v = out[i];
        v.pEye = glm::vec3(viewFromObject * glm::vec4(mesh.positions[src], 1.0f));
        v.nEye = transformNormal(nt, nObject);
        v.clip = clipFromView * glm::vec4(v.pEye, 1.0f);
        finish(v, src);
      }
      pipeline->projectStored(begin, end);
    });
    const Clock::time_point setup = Clock::now();
    frame.vertexSeconds += std::chrono::duration<double>(setup - start).count() - flushSeconds;
    vertexFlushSeconds += flushSeconds;

    VertexLighting job{&state, scene.variant};
    const Pipeline::DeferredLighting deferred{&VertexLighting::light, &job};
    const Pipeline::DeferredLighting* lit = perVertexLighting ? &deferred : nullptr;
    // OpenGL's flat shading takes the last vertex's colour (the provoking vertex).
    if (perCorner) {
      corners.resize(n);
      for (std::size_t i = 0; i < n; ++i) corners[i] = std::uint32_t(i);
      pipeline->drawStored(corners, 2, lit);
    } else {
      pipeline->drawStored(mesh.indices, 2, lit);
    }
    frame.setupSeconds += secondsSince(setup);
    frame.verticesIn += n;
  }

  const Framebuffer& render(const Scene& scene, RenderStats* stats) {
    validateScene(scene);
    prepare(scene);
    frame = {};
    vertexFlushSeconds = 0.0;
    const PipelineStats before = pipeline->stats();
    // The previous frame was flushed: nothing is buffered, so the buffers clear directly.
    pipeline->clearColor(scene.clearColor, false);
    pipeline->clearDepth(scene.raster.clearDepth, false);
    for (std::size_t o = 0; o < scene.objects.size(); ++o) submitObject(scene, o);
    // Large draws rasterize part of their triangles during submission: that counts as raster.
    const double rasterDuringSetup =
        pipeline->stats().rasterSeconds - before.rasterSeconds - vertexFlushSeconds;
    pipeline->flush();
    if (stats != nullptr) {
      const PipelineStats s = pipeline->stats();
      *stats = frame;
      // Binning runs in the flushes: it counts as setup work.
      const double binning = s.binningSeconds - before.binningSeconds;
      stats->rasterSeconds = s.rasterSeconds - before.rasterSeconds - binning;
      // Deferred lighting runs inside submission: it counts as vertex work.
      const double lit = s.lightingSeconds - before.lightingSeconds;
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
