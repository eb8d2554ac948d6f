// The GPU renderer's shadow maps: for each light whose shadow mode is "map", the views that
// raster/shadow_map.h fits (from the inputs the CPU renderer's render/shadows.cpp gives it, so the
// same matrices), drawn on the GPU into a depth texture (GL_DEPTH_COMPONENT32F, a 2D array with a
// layer per cascade or cube face) by a depth-only program, and kept between frames while nothing
// they depend on changes. Out: the std140 block `Shadows` and each light's texture for the lit
// pass (glsl.h's shadowLookup reads them). Private to gpu/ (not installed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "lightlab/lighting/lighting_state.h"
#include "lightlab/raster/shadow_map.h"
#include "lightlab/raster/shadow_plan.h"
#include "lightlab/scene/scene.h"

namespace lightlab::gpu {

/// What the scene asks of light i (raster/shadow_plan.h's lightShadowRequest, the rule the CPU
/// renderer applies).
raster::LightShadowRequest shadowLightRequest(const Scene& scene, std::size_t light);

class ShadowMaps {
 public:
  ShadowMaps();
  ~ShadowMaps();  ///< call release() first, with the context current
  ShadowMaps(const ShadowMaps&) = delete;
  ShadowMaps& operator=(const ShadowMaps&) = delete;

  /// A mesh's vertex array (positions at location 0, indexed) and index count.
  using MeshArrays = std::function<std::pair<unsigned, int>(const std::shared_ptr<const Mesh>&)>;

  /// Fits the maps of the lights that shadowMapLights(scene) marks (eyeLights: eyeLighting's,
  /// all lights), draws those that changed into their textures (changing the draw framebuffer,
  /// program, vertex array, viewport and depth state: the caller sets its own afterwards) and
  /// fills block() and textures(). Throws std::invalid_argument when a map size exceeds
  /// GL_MAX_TEXTURE_SIZE or a light's views exceed GL_MAX_ARRAY_TEXTURE_LAYERS.
  void update(const Scene& scene, const LightingState& eyeLights, bool desktop,
              const MeshArrays& arrays);

  /// Block Shadows: mat4 shadowWorldFromEye, then ShadowLightStd140 per light with maps, in the
  /// order of the shader's lights[].
  const std::vector<unsigned char>& block() const { return block_; }
  /// Per light with maps, in the same order: its GL_TEXTURE_2D_ARRAY.
  const std::vector<unsigned>& textures() const { return textures_; }
  /// The last update's views drawn and kept (for tests).
  std::size_t viewsDrawn() const { return viewsDrawn_; }
  std::size_t viewsKept() const { return viewsKept_; }
  /// The fitted maps of light i (all lights' index) after update, null without (for tests).
  const raster::LightShadowMap* map(std::size_t light) const;

  /// Deletes the GL objects (the context current).
  void release();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<unsigned char> block_;
  std::vector<unsigned> textures_;
  std::size_t viewsDrawn_ = 0, viewsKept_ = 0;
};

}  // namespace lightlab::gpu
