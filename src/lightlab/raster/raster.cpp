#include "lightlab/raster/raster.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>

#include "lightlab/lighting/normals.h"
#include "lightlab/lighting/shade.h"

namespace lightlab::raster {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Structure-of-arrays scratch for one object's vertex stage: eye-space inputs and lit outputs
// (shadeBatch's layout), reused from object to object and frame to frame.
struct VertexPlanes {
  enum Plane { Px, Py, Pz, Nx, Ny, Nz, R, G, B, A, kInputs };
  static constexpr int kOutputs = 16;  // front, back, front secondary, back secondary × RGBA
  std::vector<float> data;
  std::size_t count = 0;

  void resize(std::size_t n) {
    count = n;
    if (data.size() < n * (kInputs + kOutputs)) data.resize(n * (kInputs + kOutputs));
  }
  float* plane(int k) { return data.data() + std::size_t(k) * count; }
  VertexBatch batch() {
    return {count,     plane(Px), plane(Py), plane(Pz), plane(Nx), plane(Ny),
            plane(Nz), plane(R),  plane(G),  plane(B),  plane(A)};
  }
  ColorPlanes output(int side) {
    float* p = plane(kInputs + 4 * side);
    return {p, p + count, p + 2 * count, p + 3 * count};
  }
  glm::vec4 color(int side, std::size_t i) {
    const ColorPlanes o = output(side);
    return {o.r[i], o.g[i], o.b[i], o.a[i]};
  }
};

}  // namespace

struct Renderer::Impl {
  explicit Impl(const RenderOptions& o) : options(o) {}

  RenderOptions options;
  std::optional<Framebuffer> framebuffer;
  std::unique_ptr<Pipeline> pipeline;
  std::vector<std::shared_ptr<LightingState>> lighting;  // one per object, reused
  VertexPlanes planes;
  std::vector<std::uint32_t> corners;  // interpolated shading: 0, 1, 2, … (one vertex per corner)
  RenderStats frame;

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
    planes.resize(n);
    const std::span<PipelineVertex> out = pipeline->vertexStorage(n);
    // Chunks of vertices on every thread: transform, then light the chunk in one batch.
    pipeline->parallelFor(n, 1024, [&](std::size_t begin, std::size_t end) {
      float* in[VertexPlanes::kInputs];
      for (int k = 0; k < VertexPlanes::kInputs; ++k) in[k] = planes.plane(k);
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
        const glm::vec4 pEye = viewFromObject * glm::vec4(mesh.positions[src], 1.0f);
        const glm::vec3 nEye = transformNormal(nt, nObject);
        const glm::vec4 color = mesh.colors.empty() ? obj.color : mesh.colors[src];
        const float values[VertexPlanes::kInputs] = {pEye.x, pEye.y,  pEye.z,  nEye.x,  nEye.y,
                                                     nEye.z, color.r, color.g, color.b, color.a};
        for (int k = 0; k < VertexPlanes::kInputs; ++k) in[k][i] = values[k];
      }
      const std::size_t count = end - begin;
      auto at = [&](float* plane) { return plane + begin; };
      if (perVertexLighting) {
        auto outputs = [&](int side) {
          const ColorPlanes o = planes.output(side);
          return ColorPlanes{at(o.r), at(o.g), at(o.b), at(o.a)};
        };
        const VertexBatch batch{count,     at(in[0]), at(in[1]), at(in[2]), at(in[3]), at(in[4]),
                                at(in[5]), at(in[6]), at(in[7]), at(in[8]), at(in[9])};
        shadeBatch(state, batch, {outputs(0), outputs(1), outputs(2), outputs(3)}, scene.variant);
      }
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t src = perCorner ? mesh.indices[i] : std::uint32_t(i);
        PipelineVertex& v = out[i];
        v.pEye = {in[VertexPlanes::Px][i], in[VertexPlanes::Py][i], in[VertexPlanes::Pz][i]};
        v.nEye = {in[VertexPlanes::Nx][i], in[VertexPlanes::Ny][i], in[VertexPlanes::Nz][i]};
        v.clip = clipFromView * glm::vec4(v.pEye, 1.0f);
        v.color = {in[VertexPlanes::R][i], in[VertexPlanes::G][i], in[VertexPlanes::B][i],
                   in[VertexPlanes::A][i]};
        v.st = mesh.texcoords.empty() ? glm::vec2(0.0f) : mesh.texcoords[src];
        if (perVertexLighting) {
          v.front = planes.color(0, i);
          v.back = planes.color(1, i);
          v.frontSecondary = glm::vec3(planes.color(2, i));
          v.backSecondary = glm::vec3(planes.color(3, i));
        } else {
          v.front = v.back = glm::vec4(1.0f);
          v.frontSecondary = v.backSecondary = glm::vec3(0.0f);
        }
      }
      pipeline->projectStored(begin, end);
    });
    const Clock::time_point setup = Clock::now();
    frame.vertexSeconds += std::chrono::duration<double>(setup - start).count();

    // OpenGL's flat shading takes the last vertex's colour (the provoking vertex).
    if (perCorner) {
      corners.resize(n);
      for (std::size_t i = 0; i < n; ++i) corners[i] = std::uint32_t(i);
      pipeline->drawStored(corners, 2);
    } else {
      pipeline->drawStored(mesh.indices, 2);
    }
    frame.setupSeconds += secondsSince(setup);
  }

  const Framebuffer& render(const Scene& scene, RenderStats* stats) {
    validateScene(scene);
    prepare(scene);
    frame = {};
    const PipelineStats before = pipeline->stats();
    // The previous frame was flushed: nothing is buffered, so the buffers clear directly.
    pipeline->clearColor(scene.clearColor, false);
    pipeline->clearDepth(scene.raster.clearDepth, false);
    for (std::size_t o = 0; o < scene.objects.size(); ++o) submitObject(scene, o);
    // Large draws rasterize part of their triangles during submission: that counts as raster.
    const double rasterDuringSetup = pipeline->stats().rasterSeconds - before.rasterSeconds;
    pipeline->flush();
    if (stats != nullptr) {
      const PipelineStats s = pipeline->stats();
      *stats = frame;
      stats->rasterSeconds = s.rasterSeconds - before.rasterSeconds;
      stats->setupSeconds = std::max(0.0, frame.setupSeconds - rasterDuringSetup);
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
