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

namespace lightlab::raster {
namespace {

using Clock = std::chrono::steady_clock;

bool sameFilter(const ShadowFilterParams& a, const ShadowFilterParams& b) {
  return a.bias == b.bias && a.slopeBias == b.slopeBias && a.pcfSize == b.pcfSize &&
         a.pcss == b.pcss && a.radius == b.radius;
}

// Whether an object casts shadows.
bool castsShadows(const Object& o) {
  return o.castsShadows && o.mesh != nullptr && !o.mesh->indices.empty();
}

// Everything a light's maps depend on besides the casters.
struct LightKey {
  ShadowLightType type = ShadowLightType::Directional;
  glm::vec3 world{0.0f}, direction{0.0f};
  float cutoff = 180.0f;
  int size = 0, cascades = 0;
  ShadowFilterParams filter;
  bool fitView = false;       // directional, fitted to the view (its views compared apart)
  std::uint64_t casters = 0;  // the casters' version

  bool operator==(const LightKey& o) const {
    return type == o.type && world == o.world && direction == o.direction && cutoff == o.cutoff &&
           size == o.size && cascades == o.cascades && sameFilter(filter, o.filter) &&
           fitView == o.fitView && casters == o.casters;
  }
};

// Whether two fittings of a view are the same (what its depth pass draws).
bool sameView(const ShadowView& u, const ShadowView& v) {
  return u.clipFromWorld == v.clipFromWorld && u.size == v.size && u.near == v.near &&
         u.far == v.far;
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
    const LightShadow l = lightShadow(scene.lightShadows, i);
    LightShadowRequest& q = r.lights[i];
    q.on = shadowMode(g, l) == ShadowMode::Map;
    q.mapSize = shadowMapSize(g, l);
    q.filter.bias = shadowBias(g, l);
    q.filter.slopeBias = g.slopeBias;
    q.filter.pcfSize = g.filter == ShadowFilter::None ? 1 : g.pcfSize;
    // Soft shadows for a spot or point light with a radius (as the ray tracer, whose shadow rays
    // sample the light's sphere; a directional light's stay hard there and here).
    q.filter.pcss = g.filter != ShadowFilter::None && l.radius > 0.0f &&
                    !scene.lighting.lights[i].isDirectional();
    q.filter.radius = l.radius;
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

  struct Caster {
    std::weak_ptr<const Mesh> mesh;
    const Mesh* raw = nullptr;
    glm::mat4 worldFromObject{1.0f};
  };
  std::vector<Caster> casters, nextCasters;
  std::uint64_t castersVersion = 0;
  ShadowBox box;
  struct MeshBounds {
    std::weak_ptr<const Mesh> mesh;
    ShadowBox box;
    bool empty = true;
  };
  std::unordered_map<const Mesh*, MeshBounds> meshBounds;

  struct Slot {
    bool valid = false;
    LightKey key;
    LightShadowMap map;
  };
  std::vector<Slot> slots;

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

  const MeshBounds& boundsOf(const std::shared_ptr<const Mesh>& mesh) {
    MeshBounds& b = meshBounds[mesh.get()];
    const bool same = !b.mesh.owner_before(mesh) && !mesh.owner_before(b.mesh) && !b.mesh.expired();
    if (same) return b;
    b.mesh = mesh;
    b.empty = mesh->positions.empty();
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const glm::vec3& p : mesh->positions) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    b.empty = b.empty || lo.x > hi.x;
    b.box = {lo, hi};
    return b;
  }

  // The casters of `scene`, their version (bumped when anything changed) and their world box.
  void gatherCasters(const Scene& scene) {
    nextCasters.clear();
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const Object& o : scene.objects) {
      if (!castsShadows(o)) continue;
      nextCasters.push_back({o.mesh, o.mesh.get(), o.worldFromObject});
      const MeshBounds& b = boundsOf(o.mesh);
      if (b.empty) continue;
      for (int k = 0; k < 8; ++k) {
        const glm::vec3 c((k & 1) ? b.box.max.x : b.box.min.x, (k & 2) ? b.box.max.y : b.box.min.y,
                          (k & 4) ? b.box.max.z : b.box.min.z);
        const glm::vec3 w(o.worldFromObject * glm::vec4(c, 1.0f));
        lo = glm::min(lo, w), hi = glm::max(hi, w);
      }
    }
    if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
    bool same = nextCasters.size() == casters.size();
    for (std::size_t i = 0; same && i < casters.size(); ++i) {
      const Caster &a = casters[i], &b = nextCasters[i];
      same = a.raw == b.raw && !a.mesh.expired() && !a.mesh.owner_before(b.mesh) &&
             !b.mesh.owner_before(a.mesh) && a.worldFromObject == b.worldFromObject;
    }
    if (!same) ++castersVersion;
    std::swap(casters, nextCasters);
    box = {lo, hi};
    std::erase_if(meshBounds, [](const auto& e) { return e.second.mesh.expired(); });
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
    for (const Caster& c : casters) {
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
  return light < impl_->slots.size() && impl_->slots[light].valid ? &impl_->slots[light].map
                                                                  : nullptr;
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
    m.slots.clear();
    if (stats != nullptr) *stats = local;
    return nullptr;
  }
  m.gatherCasters(scene);
  const glm::mat4& viewFromWorld = scene.camera.viewFromWorld;
  const glm::mat4 worldFromEye = glm::inverse(viewFromWorld);
  const glm::mat3 rotationToWorld(worldFromEye);
  const float aspect = float(scene.width) / float(scene.height);
  const glm::mat4 clipFromView = scene.camera.clipFromView(aspect);
  // The part of the view in front of the casters: their box's eye depths within the camera's.
  float viewNear = std::numeric_limits<float>::max(), viewFar = 0.0f;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 c((k & 1) ? m.box.max.x : m.box.min.x, (k & 2) ? m.box.max.y : m.box.min.y,
                      (k & 4) ? m.box.max.z : m.box.min.z);
    const float d = -(viewFromWorld * glm::vec4(c, 1.0f)).z;
    viewNear = std::min(viewNear, d), viewFar = std::max(viewFar, d);
  }
  viewNear = std::max(viewNear, scene.camera.nearPlane);
  viewFar = std::min(viewFar, scene.camera.farPlane);
  const bool fitView = viewFar > viewNear;
  std::array<glm::vec3, 8> corners{};
  if (fitView) corners = frustumCorners(worldFromEye, clipFromView, viewNear, viewFar);

  auto frame = std::make_shared<ShadowFrame>();
  frame->scalesAmbient = request.scalesAmbient;
  const std::size_t lights = eyeLights.lights.size();
  m.slots.resize(lights);
  frame->lights.resize(lights);
  for (std::size_t i = 0; i < lights; ++i) {
    Impl::Slot& slot = m.slots[i];
    const Light& light = eyeLights.lights[i];
    const LightShadowRequest r =
        i < request.lights.size() ? request.lights[i] : LightShadowRequest{};
    if (!r.on || !light.enabled()) {
      slot.valid = false;
      continue;
    }
    LightKey key;
    key.size = std::clamp(r.mapSize, 16, 8192);
    key.filter = r.filter;
    key.casters = m.castersVersion;
    // Where the light is in the world: from its placement where that is world space, so that
    // moving the camera leaves the key's bits alone; else from eye space.
    glm::vec4 p = light.position();
    glm::vec3 spotWorld = rotationToWorld * light.spotDirection();
    const LightPlacement* placement =
        i < scene.lightPlacements.size() ? &scene.lightPlacements[i] : nullptr;
    const bool worldPlaced = placement != nullptr && placement->space == LightSpace::World;
    if (worldPlaced && placement->positionGiven) {
      p = scene.lighting.lights[i].position();
    } else {
      p = worldFromEye * p;
    }
    if (worldPlaced && placement->spotDirectionGiven) {
      spotWorld = scene.lighting.lights[i].spotDirection();
    }
    if (light.isDirectional()) {
      key.type = ShadowLightType::Directional;
      key.world = glm::vec3(p);
      key.cascades = request.cascades;
      key.fitView = fitView;
    } else {
      key.world = glm::vec3(p) / p.w;
      if (light.isSpot() && light.spotCutoff() <= kMaxSpotMapCutoff) {
        key.type = ShadowLightType::Spot;
        key.direction = spotWorld;
        key.cutoff = light.spotCutoff();
      } else {
        key.type = ShadowLightType::Point;
      }
    }
    // A directional light fitted to the view is fitted every frame: its maps are kept while the
    // fitted views stay the same (their bounds move in whole texels, in steps of size), and only
    // the eye depths at which the cascades meet follow the camera.
    std::optional<LightShadowMap> fitted;
    if (key.type == ShadowLightType::Directional) {
      fitted = directionalShadowMap(
          key.world, m.box,
          fitView ? std::span<const glm::vec3>(corners) : std::span<const glm::vec3>(), viewNear,
          viewFar, key.cascades, key.size, key.filter);
    }
    if (slot.valid && slot.key == key && fitted && fitted->views.size() == slot.map.views.size()) {
      // Each view that came out the same keeps its depths; the others are redrawn.
      for (std::size_t k = 0; k < fitted->views.size(); ++k) {
        ShadowView& v = slot.map.views[k];
        if (sameView(fitted->views[k], v)) {
          ++local.viewsKept;
          continue;
        }
        fitted->views[k].depth = std::move(v.depth);
        v = std::move(fitted->views[k]);
        m.draw(v);
        ++local.viewsDrawn;
      }
      slot.map.cascadeEnd = fitted->cascadeEnd;
    } else if (!(slot.valid && slot.key == key) || fitted) {
      // The old maps' depth buffers are reused (no allocation while a light is dragged).
      std::vector<Framebuffer::DepthBuffer> old;
      for (ShadowView& v : slot.map.views) old.push_back(std::move(v.depth));
      switch (key.type) {
        case ShadowLightType::Directional:
          slot.map = std::move(*fitted);
          break;
        case ShadowLightType::Spot:
          slot.map =
              spotShadowMap(key.world, key.direction, key.cutoff, m.box, key.size, key.filter);
          break;
        case ShadowLightType::Point:
          slot.map = pointShadowMap(key.world, m.box, key.size, key.filter);
          break;
      }
      for (std::size_t k = 0; k < slot.map.views.size() && k < old.size(); ++k) {
        slot.map.views[k].depth = std::move(old[k]);
      }
      for (ShadowView& v : slot.map.views) m.draw(v);
      local.viewsDrawn += slot.map.views.size();
      slot.key = std::move(key);
      slot.valid = true;
    } else {
      local.viewsKept += slot.map.views.size();
    }
    frame->bind(i, &slot.map, viewFromWorld);
  }
  local.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (stats != nullptr) *stats = local;
  return frame;
}

}  // namespace lightlab::raster
