// Which shadow maps a frame needs and which of last frame's it can keep — the part of drawing
// shadow maps that every renderer shares (the CPU renderer's render/shadows.cpp, the GPU
// renderer's gpu/shadows.cpp), so that both fit the same views from the same inputs and redraw
// the same ones. In: plain data — each light's request (from fixed/shadow.h's settings), where it
// is in the world, the camera, the shadow casters. Out: each light's fitted maps (shadow_map.h),
// with a call back for each view whose depth pass must be drawn; the caller draws it its own way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/fixed/shadow.h"
#include "lightlab/geometry/mesh.h"
#include "lightlab/lighting/light.h"
#include "lightlab/raster/shadow_map.h"

namespace lightlab::raster {

/// What a scene asks of one light.
struct LightShadowRequest {
  bool on = false;
  int mapSize = 2048;
  ShadowFilterParams filter;
};

/// The rule: on where the light's shadow mode (its own, else the scene's) is "map"; PCF unless
/// the filter is "none" (one tap); PCSS for a spot or point light (not `directional`) with a
/// radius unless "none" (a directional light's shadows stay hard, as the ray tracer's).
LightShadowRequest lightShadowRequest(const ShadowSettings& scene, const LightShadow& light,
                                      bool directional);

/// The objects that cast shadows this frame, their world box, and a version that changes when
/// any of them (its mesh or its transform) did. Fill it each frame between begin() and end().
class ShadowCasters {
 public:
  struct Caster {
    std::weak_ptr<const Mesh> mesh;
    const Mesh* raw = nullptr;
    glm::mat4 worldFromObject{1.0f};
  };
  void begin();
  void add(const std::shared_ptr<const Mesh>& mesh, const glm::mat4& worldFromObject);
  void end();

  std::span<const Caster> casters() const { return casters_; }
  const ShadowBox& box() const { return box_; }  ///< (0, 0) when there are none
  std::uint64_t version() const { return version_; }

 private:
  struct MeshBounds {
    std::weak_ptr<const Mesh> mesh;
    ShadowBox box;
    bool empty = true;
  };
  const MeshBounds& boundsOf(const std::shared_ptr<const Mesh>& mesh);

  std::vector<Caster> casters_, next_;
  std::uint64_t version_ = 0;
  ShadowBox box_;
  glm::vec3 lo_{0.0f}, hi_{0.0f};
  std::unordered_map<const Mesh*, MeshBounds> meshBounds_;
};

/// One light as the planner sees it.
struct ShadowPlanLight {
  bool on = false;  ///< it casts shadow maps (requested and enabled)
  LightShadowRequest request;
  /// World space: the position (w = 0: the direction towards the light) and the spot direction.
  glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};
  glm::vec3 spotDirection{0.0f, 0.0f, -1.0f};
  bool spot = false;  ///< a spot light (cutoff ≠ 180)
  float spotCutoff = 180.0f;
};

/// The camera the directional maps are fitted to.
struct ShadowPlanCamera {
  glm::mat4 viewFromWorld{1.0f};
  glm::mat4 clipFromView{1.0f};
  float nearPlane = 0.1f, farPlane = 100.0f;
  int cascades = 0;  ///< directional lights' cascades (0: automatic)
};

/// Keeps each light's maps from frame to frame: a light's maps are refitted when anything they
/// depend on changed (the light, its request, the casters; a directional light fitted to the view
/// is refitted every frame, and keeps each view that came out the same).
class ShadowPlanner {
 public:
  /// How the caller draws depth passes (no allocation: an interface, not std::function).
  class Drawer {
   public:
    /// Light i's maps were (re)fitted: every view of `map` is to be drawn (its depth buffers, if
    /// any, are last frame's, for reuse).
    virtual void all(std::size_t light, LightShadowMap& map) = 0;
    /// Only view k of light i's `map` changed (a directional light fitted to the view).
    virtual void one(std::size_t light, LightShadowMap& map, std::size_t view) = 0;

   protected:
    ~Drawer() = default;
  };
  struct Counts {
    std::size_t viewsDrawn = 0, viewsKept = 0;
  };

  /// Plans the frame: lights[i] for LightingState::lights[i]; the lights that are not `on` lose
  /// their maps. Returns the views drawn and kept.
  Counts plan(const ShadowPlanCamera& camera, const ShadowCasters& casters,
              std::span<const ShadowPlanLight> lights, Drawer& drawer);
  /// Forgets every light's maps.
  void clear() { slots_.clear(); }

  /// Light i's maps after plan (null: none).
  const LightShadowMap* map(std::size_t light) const;
  LightShadowMap* map(std::size_t light);

 private:
  struct Key {
    ShadowLightType type = ShadowLightType::Directional;
    glm::vec3 world{0.0f}, direction{0.0f};
    float cutoff = 180.0f;
    int size = 0, cascades = 0;
    ShadowFilterParams filter;
    bool fitView = false;       ///< directional, fitted to the view (its views compared apart)
    std::uint64_t casters = 0;  ///< the casters' version
    bool operator==(const Key&) const;
  };
  struct Slot {
    bool valid = false;
    Key key;
    LightShadowMap map;
  };
  std::vector<Slot> slots_;
};

}  // namespace lightlab::raster
