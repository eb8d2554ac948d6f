#include "lightlab/gpu/shadows.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "lightlab/gpu/glsl.h"
#include "lightlab/gpu/renderer.h"
#include "lightlab/gpu/uniforms.h"

namespace lightlab::gpu {
namespace {

using raster::LightShadowMap;
using raster::ShadowBox;
using raster::ShadowFilterParams;
using raster::ShadowLightType;
using raster::ShadowView;

bool sameFilter(const ShadowFilterParams& a, const ShadowFilterParams& b) {
  return a.bias == b.bias && a.slopeBias == b.slopeBias && a.pcfSize == b.pcfSize &&
         a.pcss == b.pcss && a.radius == b.radius;
}

bool castsShadows(const Object& o) {
  return o.castsShadows && o.mesh != nullptr && !o.mesh->indices.empty();
}

// Everything a light's maps depend on besides the casters (render/shadows.cpp's LightKey).
struct LightKey {
  ShadowLightType type = ShadowLightType::Directional;
  glm::vec3 world{0.0f}, direction{0.0f};
  float cutoff = 180.0f;
  int size = 0, cascades = 0;
  ShadowFilterParams filter;
  bool fitView = false;  // directional, fitted to the view (its views compared apart)
  std::uint64_t casters = 0;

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

// The depth pass: clip position = clipFromWorld · (worldFromObject · p), the two products the
// CPU's depth pass makes (modelview, then projection).
std::string depthVertexShader(bool desktop) {
  return std::string(desktop ? "#version 330 core\n"
                             : "#version 300 es\nprecision highp float;\nprecision highp int;\n") +
         "layout(location = 0) in vec3 position;\n"
         "uniform mat4 worldFromObject;\n"
         "uniform mat4 clipFromWorld;\n"
         "void main() {\n"
         "  gl_Position = clipFromWorld * (worldFromObject * vec4(position, 1.0));\n"
         "}\n";
}
std::string depthFragmentShader(bool desktop) {
  return std::string(desktop ? "#version 330 core\n"
                             : "#version 300 es\nprecision highp float;\nprecision highp int;\n") +
         "void main() {}\n";
}

}  // namespace

ShadowLightRequest shadowLightRequest(const Scene& scene, std::size_t i) {
  const ShadowSettings& g = scene.shadows;
  const LightShadow l = lightShadow(scene.lightShadows, i);
  ShadowLightRequest q;
  q.on = shadowMode(g, l) == ShadowMode::Map;
  q.mapSize = shadowMapSize(g, l);
  q.filter.bias = shadowBias(g, l);
  q.filter.slopeBias = g.slopeBias;
  q.filter.pcfSize = g.filter == ShadowFilter::None ? 1 : g.pcfSize;
  q.filter.pcss = g.filter != ShadowFilter::None && l.radius > 0.0f &&
                  i < scene.lighting.lights.size() && !scene.lighting.lights[i].isDirectional();
  q.filter.radius = l.radius;
  return q;
}

struct ShadowMaps::Impl {
  GLuint program = 0, fbo = 0;
  GLint worldFromObject = -1, clipFromWorld = -1;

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
    GLuint texture = 0;
    int textureSize = 0, textureLayers = 0;
  };
  std::vector<Slot> slots;  // per light (all lights' index)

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

  // The casters, their version and world box, as render/shadows.cpp's gatherCasters.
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

  void ensureProgram(bool desktop) {
    if (program != 0) return;
    program = compileProgram({depthVertexShader(desktop), depthFragmentShader(desktop)},
                             "[shadow depth pass]");
    worldFromObject = glGetUniformLocation(program, "worldFromObject");
    clipFromWorld = glGetUniformLocation(program, "clipFromWorld");
    glGenFramebuffers(1, &fbo);
  }

  // The slot's texture with room for its map's views.
  void ensureTexture(Slot& slot) {
    const int size = slot.map.views.empty() ? 1 : slot.map.views[0].size;
    const int layers = int(slot.map.views.size());
    if (slot.texture != 0 && slot.textureSize == size && slot.textureLayers == layers) return;
    if (slot.texture == 0) glGenTextures(1, &slot.texture);
    glBindTexture(GL_TEXTURE_2D_ARRAY, slot.texture);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_DEPTH_COMPONENT32F, size, size, layers, 0,
                 GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    // Read with texelFetch: no filtering, no comparison (the shader compares).
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    slot.textureSize = size;
    slot.textureLayers = layers;
  }

  // The depth passes of a slot's views (all, or the one `only`), as render/shadows.cpp draws
  // them: every caster, the depth test LESS on a depth cleared to 1, no culling, depth range
  // [0, 1].
  void draw(Slot& slot, bool desktop, const MeshArrays& arrays, int only = -1) {
    ensureTexture(slot);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    const GLenum none = GL_NONE;
    glDrawBuffers(1, &none);
    glUseProgram(program);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (desktop) glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    if (desktop) {
      glDepthRange(0.0, 1.0);
      glClearDepth(1.0);
    } else {
      glDepthRangef(0.0f, 1.0f);
      glClearDepthf(1.0f);
    }
    for (std::size_t layer = 0; layer < slot.map.views.size(); ++layer) {
      if (only >= 0 && int(layer) != only) continue;
      const ShadowView& v = slot.map.views[layer];
      glFramebufferTextureLayer(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, slot.texture, 0,
                                GLint(layer));
      const GLenum status = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
      if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error(fmt::format(
            "the {0}x{0} shadow-map framebuffer is incomplete (status {1:#x}; out of memory?)",
            v.size, status));
      }
      glViewport(0, 0, v.size, v.size);
      glClear(GL_DEPTH_BUFFER_BIT);
      glUniformMatrix4fv(clipFromWorld, 1, GL_FALSE, glm::value_ptr(v.clipFromWorld));
      for (const Caster& c : casters) {
        const std::shared_ptr<const Mesh> mesh = c.mesh.lock();
        if (!mesh || mesh->positions.empty() || mesh->indices.empty()) continue;
        const auto [vao, count] = arrays(mesh);
        glUniformMatrix4fv(worldFromObject, 1, GL_FALSE, glm::value_ptr(c.worldFromObject));
        glBindVertexArray(vao);
        glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
      }
    }
  }
};

ShadowMaps::ShadowMaps() : impl_(std::make_unique<Impl>()) {}
ShadowMaps::~ShadowMaps() = default;

void ShadowMaps::release() {
  Impl& m = *impl_;
  for (Impl::Slot& s : m.slots) {
    if (s.texture != 0) glDeleteTextures(1, &s.texture);
    s.texture = 0;
  }
  m.slots.clear();
  if (m.program != 0) glDeleteProgram(m.program);
  if (m.fbo != 0) glDeleteFramebuffers(1, &m.fbo);
  m.program = m.fbo = 0;
}

const LightShadowMap* ShadowMaps::map(std::size_t light) const {
  return light < impl_->slots.size() && impl_->slots[light].valid ? &impl_->slots[light].map
                                                                  : nullptr;
}

void ShadowMaps::update(const Scene& scene, const LightingState& eyeLights, bool desktop,
                        const MeshArrays& arrays) {
  Impl& m = *impl_;
  viewsDrawn_ = viewsKept_ = 0;
  block_.clear();
  textures_.clear();
  const std::uint64_t mask = shadowMapLights(scene);
  const std::size_t lights = eyeLights.lights.size();
  if (mask == 0) {
    for (Impl::Slot& s : m.slots) {  // nothing casts shadows now: free the textures
      if (s.texture != 0) glDeleteTextures(1, &s.texture);
    }
    m.slots.clear();
    return;
  }
  m.ensureProgram(desktop);
  m.gatherCasters(scene);
  GLint maxSize = 0, maxLayers = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);

  // The fit of render/shadows.cpp's update, step for step (the same matrices as the CPU's).
  const glm::mat4& viewFromWorld = scene.camera.viewFromWorld;
  const glm::mat4 worldFromEye = glm::inverse(viewFromWorld);
  const glm::mat3 rotationToWorld(worldFromEye);
  const float aspect = float(scene.width) / float(scene.height);
  const glm::mat4 clipFromView = scene.camera.clipFromView(aspect);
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
  if (fitView) corners = raster::frustumCorners(worldFromEye, clipFromView, viewNear, viewFar);

  // Block Shadows: the rotation, then a light per set bit.
  const glm::mat4 rotation(rotationToWorld);
  block_.resize(sizeof(glm::mat4));
  std::memcpy(block_.data(), glm::value_ptr(rotation), sizeof(glm::mat4));

  if (m.slots.size() > lights) {
    for (std::size_t i = lights; i < m.slots.size(); ++i) {
      if (m.slots[i].texture != 0) glDeleteTextures(1, &m.slots[i].texture);
    }
  }
  m.slots.resize(lights);
  raster::ShadowFrame frame;
  int enabled = 0;
  for (std::size_t i = 0; i < lights; ++i) {
    Impl::Slot& slot = m.slots[i];
    const Light& light = eyeLights.lights[i];
    const int e = light.enabled() ? enabled++ : -1;
    const bool on = e >= 0 && e < 64 && ((mask >> e) & 1u) != 0;
    if (!on) {
      slot.valid = false;
      if (slot.texture != 0) glDeleteTextures(1, &slot.texture);
      slot.texture = 0;
      continue;
    }
    const ShadowLightRequest r = shadowLightRequest(scene, i);
    LightKey key;
    key.size = std::clamp(r.mapSize, 16, 8192);
    if (key.size > maxSize) {
      throw std::invalid_argument(
          fmt::format("light {}'s shadow map of {} texels per side exceeds what this OpenGL "
                      "context allows (GL_MAX_TEXTURE_SIZE {})",
                      i, key.size, maxSize));
    }
    key.filter = r.filter;
    key.casters = m.castersVersion;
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
      key.cascades = scene.shadows.cascades;
      key.fitView = fitView;
    } else {
      key.world = glm::vec3(p) / p.w;
      if (light.isSpot() && light.spotCutoff() <= raster::kMaxSpotMapCutoff) {
        key.type = ShadowLightType::Spot;
        key.direction = spotWorld;
        key.cutoff = light.spotCutoff();
      } else {
        key.type = ShadowLightType::Point;
      }
    }
    // A directional light fitted to the view is fitted every frame (as render/shadows.cpp): its
    // maps are kept while the fitted views stay the same; only those that changed are redrawn.
    std::optional<LightShadowMap> fitted;
    if (key.type == ShadowLightType::Directional) {
      fitted = raster::directionalShadowMap(
          key.world, m.box,
          fitView ? std::span<const glm::vec3>(corners) : std::span<const glm::vec3>(), viewNear,
          viewFar, key.cascades, key.size, key.filter);
    }
    if (slot.valid && slot.key == key && fitted && fitted->views.size() == slot.map.views.size()) {
      for (std::size_t k = 0; k < fitted->views.size(); ++k) {
        if (sameView(fitted->views[k], slot.map.views[k])) {
          ++viewsKept_;
          continue;
        }
        slot.map.views[k] = std::move(fitted->views[k]);
        m.draw(slot, desktop, arrays, int(k));
        ++viewsDrawn_;
      }
      slot.map.cascadeEnd = fitted->cascadeEnd;
    } else if (!(slot.valid && slot.key == key) || fitted) {
      switch (key.type) {
        case ShadowLightType::Directional:
          slot.map = std::move(*fitted);
          break;
        case ShadowLightType::Spot:
          slot.map = raster::spotShadowMap(key.world, key.direction, key.cutoff, m.box, key.size,
                                           key.filter);
          break;
        case ShadowLightType::Point:
          slot.map = raster::pointShadowMap(key.world, m.box, key.size, key.filter);
          break;
      }
      if (int(slot.map.views.size()) > maxLayers || slot.map.views.size() > 6) {
        throw std::invalid_argument(
            fmt::format("light {}'s {} shadow views exceed what this OpenGL context allows "
                        "(GL_MAX_ARRAY_TEXTURE_LAYERS {})",
                        i, slot.map.views.size(), maxLayers));
      }
      m.draw(slot, desktop, arrays);
      viewsDrawn_ += slot.map.views.size();
      slot.key = std::move(key);
      slot.valid = true;
    } else {
      viewsKept_ += slot.map.views.size();
    }
    // The lookup's matrices from the camera's eye space (raster::ShadowFrame::bind, the CPU's).
    frame.bind(i, &slot.map, viewFromWorld);
    const raster::LightShadowLookup& lookup = frame.lights[i];
    ShadowLightStd140 u;
    const LightShadowMap& map = slot.map;
    for (std::size_t k = 0; k < map.views.size(); ++k) {
      const ShadowView& v = map.views[k];
      u.clipFromEye[k] = lookup.clipFromEye[k];
      u.view[k] = glm::vec4(v.zA, v.zB, v.near, v.texel);
    }
    u.light = glm::vec4(lookup.eye, 0.0f);
    for (std::size_t c = 0; c < 4 && c < map.cascadeEnd.size(); ++c) {
      u.cascadeEnd[int(c)] = map.cascadeEnd[c];
    }
    const bool pcss = map.filter.pcss && map.filter.radius > 0.0f;
    u.params = glm::vec4(map.filter.bias, map.filter.slopeBias,
                         float(std::max(map.filter.pcfSize, 1)), pcss ? map.filter.radius : 0.0f);
    const int select = map.type == ShadowLightType::Point ? 2 : map.views.size() > 1 ? 1 : 0;
    const bool perspective =
        !map.views.empty() && map.views[0].projection == raster::ShadowProjection::Perspective;
    u.kind = glm::ivec4(int(map.views.size()), map.views.empty() ? 1 : map.views[0].size,
                        perspective ? 1 : 0, select);
    const std::size_t at = block_.size();
    block_.resize(at + sizeof u);
    std::memcpy(block_.data() + at, &u, sizeof u);
    textures_.push_back(slot.texture);
  }
}

}  // namespace lightlab::gpu
