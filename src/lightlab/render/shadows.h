// The CPU renderer's shadow maps: for each light that casts shadows, its maps (shadow_map.h)
// drawn by a pipeline of their own (sharing the renderer's worker threads) through the depth-only
// path, and kept from frame to frame while nothing they depend on changes (the light, the
// filter, the casters and their transforms; a directional light fitted to the view: each of its
// views, refitted every frame, moving in whole texels). Out: the frame's lookups
// (raster::ShadowFrame), which PipelineState::shadows carries to the per-pixel and share paths.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>

#include "lightlab/lighting/lighting_state.h"
#include "lightlab/raster/pipeline.h"
#include "lightlab/raster/shadow_map.h"
#include "lightlab/raster/shadow_plan.h"
#include "lightlab/scene/scene.h"

namespace lightlab::raster {

/// What the scene asks of each light (from Scene::shadows and Scene::lightShadows, by
/// shadow_plan.h's lightShadowRequest).
struct ShadowRequest {
  std::vector<LightShadowRequest> lights;  ///< parallel to LightingState::lights
  int cascades = 0;                        ///< directional lights (0: automatic)
  bool scalesAmbient = false;
  bool any() const;
};

/// The request of `scene`: the lights whose shadow mode (theirs, else the scene's) is "map";
/// PCF unless the filter is "none" (one tap), PCSS for a spot or point light with a radius
/// unless "none" (a directional light's shadows stay hard, as the ray tracer's).
ShadowRequest shadowRequestOf(const Scene& scene);

struct ShadowStats {
  std::size_t viewsDrawn = 0;  ///< depth passes drawn this frame (kept maps are not counted)
  std::size_t viewsKept = 0;
  double seconds = 0.0;  ///< wall-clock seconds fitting and drawing maps
};

class ShadowMaps {
 public:
  ShadowMaps();
  ~ShadowMaps();
  ShadowMaps(const ShadowMaps&) = delete;
  ShadowMaps& operator=(const ShadowMaps&) = delete;

  /// The frame's lookups for `scene` (its objects cast shadows unless castsShadows is false) lit
  /// by `eyeLights` (eye space, as eyeLighting gives them), drawing the maps that changed, on
  /// the worker threads of `workersOf` (which must not be drawing meanwhile). Null when no light
  /// casts shadows.
  std::shared_ptr<const ShadowFrame> update(const Scene& scene, const LightingState& eyeLights,
                                            const ShadowRequest& request, const Pipeline& workersOf,
                                            ShadowStats* stats = nullptr);

  /// The maps of the last update, per light (null: none).
  const LightShadowMap* map(std::size_t light) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightlab::raster
