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
#include "lightlab/raster/shadow_plan.h"
#include "lightlab/scene/light_world.h"

namespace lightlab::gpu {
namespace {

using raster::LightShadowMap;
using raster::ShadowBox;
using raster::ShadowFilterParams;
using raster::ShadowLightType;
using raster::ShadowView;

bool castsShadows(const Object& o) {
  return o.castsShadows && o.mesh != nullptr && !o.mesh->indices.empty();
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

raster::LightShadowRequest shadowLightRequest(const Scene& scene, std::size_t i) {
  return raster::lightShadowRequest(
      scene.shadows, lightShadow(scene.lightShadows, i),
      i < scene.lighting.lights.size() && scene.lighting.lights[i].isDirectional());
}

struct ShadowMaps::Impl {
  GLuint program = 0, fbo = 0;
  GLint worldFromObject = -1, clipFromWorld = -1;

  raster::ShadowCasters casters;
  raster::ShadowPlanner planner;
  std::vector<raster::ShadowPlanLight> planLights;

  // A light's depth texture (its maps are the planner's).
  struct Slot {
    GLuint texture = 0;
    int textureSize = 0, textureLayers = 0;
  };
  std::vector<Slot> slots;  // per light (all lights' index)

  // The casters of `scene`, as render/shadows.cpp gathers them.
  void gatherCasters(const Scene& scene) {
    casters.begin();
    for (const Object& o : scene.objects) {
      if (castsShadows(o)) casters.add(o.mesh, o.worldFromObject);
    }
    casters.end();
  }

  void ensureProgram(bool desktop) {
    if (program != 0) return;
    program = compileProgram({depthVertexShader(desktop), depthFragmentShader(desktop)},
                             "[shadow depth pass]");
    worldFromObject = glGetUniformLocation(program, "worldFromObject");
    clipFromWorld = glGetUniformLocation(program, "clipFromWorld");
    glGenFramebuffers(1, &fbo);
  }

  // The slot's texture with room for the map's views.
  void ensureTexture(Slot& slot, const LightShadowMap& map) {
    const int size = map.views.empty() ? 1 : map.views[0].size;
    const int layers = int(map.views.size());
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
  void draw(Slot& slot, const LightShadowMap& map, bool desktop, const MeshArrays& arrays,
            int only = -1) {
    ensureTexture(slot, map);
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
    for (std::size_t layer = 0; layer < map.views.size(); ++layer) {
      if (only >= 0 && int(layer) != only) continue;
      const ShadowView& v = map.views[layer];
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
      for (const raster::ShadowCasters::Caster& c : casters.casters()) {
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
  m.planner.clear();
  if (m.program != 0) glDeleteProgram(m.program);
  if (m.fbo != 0) glDeleteFramebuffers(1, &m.fbo);
  m.program = m.fbo = 0;
}

const LightShadowMap* ShadowMaps::map(std::size_t light) const {
  return impl_->planner.map(light);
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
    m.planner.clear();
    return;
  }
  m.ensureProgram(desktop);
  m.gatherCasters(scene);
  GLint maxSize = 0, maxLayers = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);

  // The CPU's planner (raster/shadow_plan.h) with the CPU's inputs: the same views, kept and
  // redrawn alike.
  const glm::mat4& viewFromWorld = scene.camera.viewFromWorld;
  const glm::mat4 worldFromEye = glm::inverse(viewFromWorld);
  const glm::mat3 rotationToWorld(worldFromEye);
  raster::ShadowPlanCamera camera;
  camera.viewFromWorld = viewFromWorld;
  camera.clipFromView = scene.camera.clipFromView(float(scene.width) / float(scene.height));
  camera.nearPlane = scene.camera.nearPlane;
  camera.farPlane = scene.camera.farPlane;
  camera.cascades = scene.shadows.cascades;
  m.planLights.resize(lights);
  int enabled = 0;
  for (std::size_t i = 0; i < lights; ++i) {
    const Light& light = eyeLights.lights[i];
    const int e = light.enabled() ? enabled++ : -1;
    raster::ShadowPlanLight& p = m.planLights[i];
    p.on = e >= 0 && e < 64 && ((mask >> e) & 1u) != 0;
    if (!p.on) continue;
    p.request = shadowLightRequest(scene, i);
    const int size = std::clamp(p.request.mapSize, 16, 8192);
    if (size > maxSize) {
      throw std::invalid_argument(
          fmt::format("light {}'s shadow map of {} texels per side exceeds what this OpenGL "
                      "context allows (GL_MAX_TEXTURE_SIZE {})",
                      i, size, maxSize));
    }
    const WorldLight w = worldLight(scene, i, light, worldFromEye);
    p.position = w.position;
    p.spotDirection = w.spotDirection;
    p.spot = light.isSpot();
    p.spotCutoff = light.spotCutoff();
  }
  if (m.slots.size() > lights) {
    for (std::size_t i = lights; i < m.slots.size(); ++i) {
      if (m.slots[i].texture != 0) glDeleteTextures(1, &m.slots[i].texture);
    }
  }
  m.slots.resize(lights);
  for (std::size_t i = 0; i < lights; ++i) {  // lights without maps now: free their textures
    if (!m.planLights[i].on && m.slots[i].texture != 0) {
      glDeleteTextures(1, &m.slots[i].texture);
      m.slots[i] = {};
    }
  }
  // The depth passes the planner asks for, drawn on the GPU into the light's texture layers.
  struct Drawer final : raster::ShadowPlanner::Drawer {
    Impl& m;
    bool desktop;
    const MeshArrays& arrays;
    GLint maxLayers;
    Drawer(Impl& impl, bool d, const MeshArrays& a, GLint layers)
        : m(impl), desktop(d), arrays(a), maxLayers(layers) {}
    void all(std::size_t light, LightShadowMap& map) override {
      if (int(map.views.size()) > maxLayers || map.views.size() > 6) {
        throw std::invalid_argument(
            fmt::format("light {}'s {} shadow views exceed what this OpenGL context allows "
                        "(GL_MAX_ARRAY_TEXTURE_LAYERS {})",
                        light, map.views.size(), maxLayers));
      }
      m.draw(m.slots[light], map, desktop, arrays);
    }
    void one(std::size_t light, LightShadowMap& map, std::size_t view) override {
      m.draw(m.slots[light], map, desktop, arrays, int(view));
    }
  } drawer(m, desktop, arrays, maxLayers);
  const raster::ShadowPlanner::Counts counts =
      m.planner.plan(camera, m.casters, m.planLights, drawer);
  viewsDrawn_ = counts.viewsDrawn;
  viewsKept_ = counts.viewsKept;

  // Block Shadows: the rotation, then a light per set bit.
  const glm::mat4 rotation(rotationToWorld);
  block_.resize(sizeof(glm::mat4));
  std::memcpy(block_.data(), glm::value_ptr(rotation), sizeof(glm::mat4));
  raster::ShadowFrame frame;
  for (std::size_t i = 0; i < lights; ++i) {
    const LightShadowMap* mapped = m.planner.map(i);
    if (mapped == nullptr) continue;
    Impl::Slot& slot = m.slots[i];
    // The lookup's matrices from the camera's eye space (raster::ShadowFrame::bind, the CPU's).
    frame.bind(i, mapped, viewFromWorld);
    const raster::LightShadowLookup& lookup = frame.lights[i];
    ShadowLightStd140 u;
    const LightShadowMap& map = *mapped;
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
