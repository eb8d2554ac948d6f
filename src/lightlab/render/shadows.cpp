#include "lightlab/render/shadows.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <unordered_map>

#include <glm/matrix.hpp>

#include "lightlab/raster/transform.h"
#include "lightlab/scene/light_world.h"

namespace lightlab::raster {
namespace {

using Clock = std::chrono::steady_clock;

// Whether an object casts shadows.
bool castsShadows(const Object& o) {
  return o.castsShadows && o.mesh != nullptr && !o.mesh->indices.empty();
}

}  // namespace

ShadowRequest shadowRequestOf(const Scene& scene) {
  ShadowRequest r;
  const ShadowSettings& g = scene.shadows;
  r.cascades = g.cascades;
  r.scalesAmbient = g.scalesAmbient;
  const std::size_t n = scene.lighting.lights.size();
  if (g.mode != ShadowMode::Map &&
      std::none_of(scene.lightShadows.begin(), scene.lightShadows.end(),
                   [](const LightShadow& l) { return l.mode == ShadowMode::Map; })) {
    return r;  // (no allocation with shadows off)
  }
  r.lights.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    r.lights[i] = lightShadowRequest(g, lightShadow(scene.lightShadows, i),
                                     scene.lighting.lights[i].isDirectional());
  }
  return r;
}

bool ShadowRequest::any() const {
  return std::any_of(lights.begin(), lights.end(),
                     [](const LightShadowRequest& l) { return l.on; });
}

struct ShadowMaps::Impl {
  // One framebuffer and pipeline per map size; a drawn map takes the framebuffer's depth buffer
  // (a swap) and leaves its old one to be cleared by the next pass.
  struct Target {
    std::unique_ptr<Framebuffer> fb;
    std::unique_ptr<Pipeline> pipeline;
  };
  std::map<int, Target> targets;
  const Pipeline* workersOf = nullptr;

  ShadowCasters casters;
  ShadowPlanner planner;
  std::vector<ShadowPlanLight> planLights;

  // The depth pass's draws.
  std::vector<Pipeline::BatchDraw> batch;
  std::vector<detail::TransformParams> params;
  std::vector<const Mesh*> drawnMeshes;
  Pipeline::DeferredLighting noLighting{
      [](void*, std::span<PipelineVertex>, std::span<const std::uint32_t>) {}, nullptr};

  Target& target(int size) {
    Target& t = targets[size];
    if (!t.pipeline) {
      t.fb = std::make_unique<Framebuffer>(size, size);
      PipelineOptions options;
      options.workersOf = workersOf;
      t.pipeline = std::make_unique<Pipeline>(*t.fb, options);
    }
    return t;
  }

  // The casters of `scene` (ShadowCasters: their version bumped when anything changed, their
  // world box).
  void gatherCasters(const Scene& scene) {
    casters.begin();
    for (const Object& o : scene.objects) {
      if (castsShadows(o)) casters.add(o.mesh, o.worldFromObject);
    }
    casters.end();
  }

  static void fillClip(void* context, std::size_t draw, std::size_t begin, std::size_t end,
                       float* x, float* y, float* z, float* w) {
    const Impl& self = *static_cast<const Impl*>(context);
    const detail::TransformPlanes clipOnly{nullptr, nullptr, nullptr, nullptr, nullptr,
                                           nullptr, x,       y,       z,       w};
    detail::transformVertices(self.params[draw], &self.drawnMeshes[draw]->positions[begin].x,
                              nullptr, end - begin, clipOnly);
  }

  // The depth pass of one view: every caster, depth only.
  void draw(ShadowView& v) {
    Target& t = target(v.size);
    Pipeline& p = *t.pipeline;
    p.clearDepth(1.0f, false);
    PipelineState s;
    s.viewport = {0, 0, v.size, v.size};
    s.depthTest = true;
    s.depthFunc = DepthFunc::Less;
    s.colorMask = glm::bvec4(false);
    s.shadeMode = ShadeMode::Flat;
    s.colorSum = false;
    s.cull = CullMode::None;
    batch.clear();
    params.clear();
    drawnMeshes.clear();
    for (const ShadowCasters::Caster& c : casters.casters()) {
      const std::shared_ptr<const Mesh> mesh = c.mesh.lock();
      if (!mesh || mesh->positions.empty()) continue;
      detail::TransformParams tp{};
      std::copy_n(&c.worldFromObject[0][0], 16, tp.modelview);
      std::copy_n(&v.clipFromWorld[0][0], 16, tp.projection);
      const glm::mat3 identity(1.0f);
      std::copy_n(&identity[0][0], 9, tp.normal);
      tp.rescale = 1.0f;
      tp.normalize = false;
      params.push_back(tp);
      drawnMeshes.push_back(mesh.get());
      Pipeline::BatchDraw d;
      d.state = s;
      d.vertexCount = mesh->positions.size();
      d.indices = mesh->indices;
      d.provoking = 2;
      d.lighting = &noLighting;
      d.fillClip = &Impl::fillClip;
      batch.push_back(std::move(d));
    }
    p.drawBatch(
        batch, [](void*, std::size_t, std::size_t, std::size_t, std::span<PipelineVertex>) {},
        this);
    p.flush();
    const std::size_t n = std::size_t(v.size) * std::size_t(v.size);
    if (v.depth.size() != n) v.depth.assign(n, 1.0f);
    std::swap(v.depth, t.fb->depth);
  }
};

ShadowMaps::ShadowMaps() : impl_(std::make_unique<Impl>()) {}
ShadowMaps::~ShadowMaps() = default;

const LightShadowMap* ShadowMaps::map(std::size_t light) const {
  return impl_->planner.map(light);
}

std::shared_ptr<const ShadowFrame> ShadowMaps::update(const Scene& scene,
                                                      const LightingState& eyeLights,
                                                      const ShadowRequest& request,
                                                      const Pipeline& workersOf,
                                                      ShadowStats* stats) {
  Impl& m = *impl_;
  const auto start = Clock::now();
  ShadowStats local;
  if (m.workersOf != &workersOf) {  // pipelines on another renderer's threads
    m.targets.clear();
    m.workersOf = &workersOf;
  }
  if (!request.any()) {
    m.planner.clear();
    if (stats != nullptr) *stats = local;
    return nullptr;
  }
  m.gatherCasters(scene);
  const glm::mat4& viewFromWorld = scene.camera.viewFromWorld;
  const glm::mat4 worldFromEye = glm::inverse(viewFromWorld);
  ShadowPlanCamera camera;
  camera.viewFromWorld = viewFromWorld;
  camera.clipFromView = scene.camera.clipFromView(float(scene.width) / float(scene.height));
  camera.nearPlane = scene.camera.nearPlane;
  camera.farPlane = scene.camera.farPlane;
  camera.cascades = request.cascades;
  const std::size_t lights = eyeLights.lights.size();
  m.planLights.resize(lights);
  for (std::size_t i = 0; i < lights; ++i) {
    const Light& light = eyeLights.lights[i];
    ShadowPlanLight& p = m.planLights[i];
    p.request = i < request.lights.size() ? request.lights[i] : LightShadowRequest{};
    p.on = p.request.on && light.enabled();
    if (!p.on) continue;
    const WorldLight w = worldLight(scene, i, light, worldFromEye);
    p.position = w.position;
    p.spotDirection = w.spotDirection;
    p.spot = light.isSpot();
    p.spotCutoff = light.spotCutoff();
  }
  // The depth passes the planner asks for, drawn by this renderer's own pipeline.
  struct Drawer final : ShadowPlanner::Drawer {
    Impl& m;
    explicit Drawer(Impl& impl) : m(impl) {}
    void all(std::size_t, LightShadowMap& map) override {
      for (ShadowView& v : map.views) m.draw(v);
    }
    void one(std::size_t, LightShadowMap& map, std::size_t view) override {
      m.draw(map.views[view]);
    }
  } drawer(m);
  const ShadowPlanner::Counts counts = m.planner.plan(camera, m.casters, m.planLights, drawer);
  local.viewsDrawn = counts.viewsDrawn;
  local.viewsKept = counts.viewsKept;

  auto frame = std::make_shared<ShadowFrame>();
  frame->scalesAmbient = request.scalesAmbient;
  frame->lights.resize(lights);
  for (std::size_t i = 0; i < lights; ++i) {
    if (const LightShadowMap* map = m.planner.map(i)) frame->bind(i, map, viewFromWorld);
  }
  local.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (stats != nullptr) *stats = local;
  return frame;
}

}  // namespace lightlab::raster
