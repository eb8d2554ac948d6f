#include "lightlab/raster/shadow_plan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace lightlab::raster {

namespace {

bool sameFilter(const ShadowFilterParams& a, const ShadowFilterParams& b) {
  return a.bias == b.bias && a.slopeBias == b.slopeBias && a.pcfSize == b.pcfSize &&
         a.pcss == b.pcss && a.radius == b.radius;
}

// Whether two fittings of a view are the same (what its depth pass draws).
bool sameView(const ShadowView& u, const ShadowView& v) {
  return u.clipFromWorld == v.clipFromWorld && u.size == v.size && u.near == v.near &&
         u.far == v.far;
}

}  // namespace

LightShadowRequest lightShadowRequest(const ShadowSettings& g, const LightShadow& l,
                                      bool directional) {
  LightShadowRequest q;
  q.on = shadowMode(g, l) == ShadowMode::Map;
  q.mapSize = shadowMapSize(g, l);
  q.filter.bias = shadowBias(g, l);
  q.filter.slopeBias = g.slopeBias;
  q.filter.pcfSize = g.filter == ShadowFilter::None ? 1 : g.pcfSize;
  q.filter.pcss = g.filter != ShadowFilter::None && l.radius > 0.0f && !directional;
  q.filter.radius = l.radius;
  return q;
}

const ShadowCasters::MeshBounds& ShadowCasters::boundsOf(const std::shared_ptr<const Mesh>& mesh) {
  MeshBounds& b = meshBounds_[mesh.get()];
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

void ShadowCasters::begin() {
  next_.clear();
  lo_ = glm::vec3(std::numeric_limits<float>::max());
  hi_ = glm::vec3(-std::numeric_limits<float>::max());
}

void ShadowCasters::add(const std::shared_ptr<const Mesh>& mesh, const glm::mat4& worldFromObject) {
  next_.push_back({mesh, mesh.get(), worldFromObject});
  const MeshBounds& b = boundsOf(mesh);
  if (b.empty) return;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 c((k & 1) ? b.box.max.x : b.box.min.x, (k & 2) ? b.box.max.y : b.box.min.y,
                      (k & 4) ? b.box.max.z : b.box.min.z);
    const glm::vec3 w(worldFromObject * glm::vec4(c, 1.0f));
    lo_ = glm::min(lo_, w), hi_ = glm::max(hi_, w);
  }
}

void ShadowCasters::end() {
  if (lo_.x > hi_.x) lo_ = hi_ = glm::vec3(0.0f);
  bool same = next_.size() == casters_.size();
  for (std::size_t i = 0; same && i < casters_.size(); ++i) {
    const Caster &a = casters_[i], &b = next_[i];
    same = a.raw == b.raw && !a.mesh.expired() && !a.mesh.owner_before(b.mesh) &&
           !b.mesh.owner_before(a.mesh) && a.worldFromObject == b.worldFromObject;
  }
  if (!same) ++version_;
  std::swap(casters_, next_);
  box_ = {lo_, hi_};
  std::erase_if(meshBounds_, [](const auto& e) { return e.second.mesh.expired(); });
}

bool ShadowPlanner::Key::operator==(const Key& o) const {
  return type == o.type && world == o.world && direction == o.direction && cutoff == o.cutoff &&
         size == o.size && cascades == o.cascades && sameFilter(filter, o.filter) &&
         fitView == o.fitView && casters == o.casters;
}

const LightShadowMap* ShadowPlanner::map(std::size_t light) const {
  return light < slots_.size() && slots_[light].valid ? &slots_[light].map : nullptr;
}

LightShadowMap* ShadowPlanner::map(std::size_t light) {
  return light < slots_.size() && slots_[light].valid ? &slots_[light].map : nullptr;
}

ShadowPlanner::Counts ShadowPlanner::plan(const ShadowPlanCamera& camera,
                                          const ShadowCasters& casters,
                                          std::span<const ShadowPlanLight> lights, Drawer& drawer) {
  Counts counts;
  const ShadowBox& box = casters.box();
  const glm::mat4& viewFromWorld = camera.viewFromWorld;
  const glm::mat4 worldFromEye = glm::inverse(viewFromWorld);
  // The part of the view in front of the casters: their box's eye depths within the camera's.
  float viewNear = std::numeric_limits<float>::max(), viewFar = 0.0f;
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 c((k & 1) ? box.max.x : box.min.x, (k & 2) ? box.max.y : box.min.y,
                      (k & 4) ? box.max.z : box.min.z);
    const float d = -(viewFromWorld * glm::vec4(c, 1.0f)).z;
    viewNear = std::min(viewNear, d), viewFar = std::max(viewFar, d);
  }
  viewNear = std::max(viewNear, camera.nearPlane);
  viewFar = std::min(viewFar, camera.farPlane);
  const bool fitView = viewFar > viewNear;
  std::array<glm::vec3, 8> corners{};
  if (fitView) corners = frustumCorners(worldFromEye, camera.clipFromView, viewNear, viewFar);

  slots_.resize(lights.size());
  for (std::size_t i = 0; i < lights.size(); ++i) {
    Slot& slot = slots_[i];
    const ShadowPlanLight& light = lights[i];
    if (!light.on) {
      slot.valid = false;
      continue;
    }
    Key key;
    key.size = std::clamp(light.request.mapSize, 16, 8192);
    key.filter = light.request.filter;
    key.casters = casters.version();
    const glm::vec4& p = light.position;
    if (p.w == 0.0f) {
      key.type = ShadowLightType::Directional;
      key.world = glm::vec3(p);
      key.cascades = camera.cascades;
      key.fitView = fitView;
    } else {
      key.world = glm::vec3(p) / p.w;
      if (light.spot && light.spotCutoff <= kMaxSpotMapCutoff) {
        key.type = ShadowLightType::Spot;
        key.direction = light.spotDirection;
        key.cutoff = light.spotCutoff;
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
          key.world, box,
          fitView ? std::span<const glm::vec3>(corners) : std::span<const glm::vec3>(), viewNear,
          viewFar, key.cascades, key.size, key.filter);
    }
    if (slot.valid && slot.key == key && fitted && fitted->views.size() == slot.map.views.size()) {
      // Each view that came out the same keeps its depths; the others are redrawn.
      for (std::size_t k = 0; k < fitted->views.size(); ++k) {
        ShadowView& v = slot.map.views[k];
        if (sameView(fitted->views[k], v)) {
          ++counts.viewsKept;
          continue;
        }
        fitted->views[k].depth = std::move(v.depth);
        v = std::move(fitted->views[k]);
        drawer.one(i, slot.map, k);
        ++counts.viewsDrawn;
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
          slot.map = spotShadowMap(key.world, key.direction, key.cutoff, box, key.size, key.filter);
          break;
        case ShadowLightType::Point:
          slot.map = pointShadowMap(key.world, box, key.size, key.filter);
          break;
      }
      for (std::size_t k = 0; k < slot.map.views.size() && k < old.size(); ++k) {
        slot.map.views[k].depth = std::move(old[k]);
      }
      slot.valid = false;  // until drawn: a draw that throws leaves no half-drawn maps kept
      drawer.all(i, slot.map);
      counts.viewsDrawn += slot.map.views.size();
      slot.key = std::move(key);
      slot.valid = true;
    } else {
      counts.viewsKept += slot.map.views.size();
    }
  }
  return counts;
}

}  // namespace lightlab::raster
