// std140 mirrors of the lighting state for the GPU renderer's uniform buffers: one struct per
// GLSL block member (a light, a material, the light model), laid out byte for byte as GLSL's
// std140 rules place them (GL 3.3 §2.11.4, "Standard Uniform Block Layout"), with packers from
// the lighting classes. glsl.cpp declares the matching GLSL blocks; static_asserts hold both.
// Private to gpu/ (not installed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "lightlab/lighting/lighting_state.h"

namespace lightlab::gpu {

/// GLSL `struct Light` in block `Lights` (an array of them, one per *enabled* light, in index
/// order). Eye space, as Light stores it.
struct LightStd140 {
  glm::vec4 ambient{0.0f};
  glm::vec4 diffuse{0.0f};
  glm::vec4 specular{0.0f};
  glm::vec4 position{0.0f};             ///< homogeneous; w == 0: directional
  glm::vec4 spotDirection{0.0f};        ///< xyz as given (the shader normalizes); w = spot exponent
  glm::vec4 attenuation{0.0f};          ///< k0, k1, k2, cos(spot cutoff)
  std::int32_t spot = 0;                ///< 1 for a spot light (cutoff ≠ 180), else 0
  std::int32_t padding[3] = {0, 0, 0};  ///< std140 rounds a struct up to 16 bytes
};
static_assert(sizeof(LightStd140) == 112);
static_assert(offsetof(LightStd140, ambient) == 0);
static_assert(offsetof(LightStd140, diffuse) == 16);
static_assert(offsetof(LightStd140, specular) == 32);
static_assert(offsetof(LightStd140, position) == 48);
static_assert(offsetof(LightStd140, spotDirection) == 64);
static_assert(offsetof(LightStd140, attenuation) == 80);
static_assert(offsetof(LightStd140, spot) == 96);

/// GLSL `struct Material`; block `Materials` holds `front` at offset 0 and `back` at 80.
struct MaterialStd140 {
  glm::vec4 ambient{0.0f};
  glm::vec4 diffuse{0.0f};
  glm::vec4 specular{0.0f};
  glm::vec4 emission{0.0f};
  float shininess = 0.0f;
  float padding[3] = {0.0f, 0.0f, 0.0f};
};
static_assert(sizeof(MaterialStd140) == 80);
static_assert(offsetof(MaterialStd140, ambient) == 0);
static_assert(offsetof(MaterialStd140, diffuse) == 16);
static_assert(offsetof(MaterialStd140, specular) == 32);
static_assert(offsetof(MaterialStd140, emission) == 48);
static_assert(offsetof(MaterialStd140, shininess) == 64);

/// Block `Materials`.
struct MaterialsStd140 {
  MaterialStd140 front;
  MaterialStd140 back;
};
static_assert(sizeof(MaterialsStd140) == 160);
static_assert(offsetof(MaterialsStd140, back) == 80);

/// Block `LightModel`: only the global ambient is a value; local viewer, two-side and colour
/// control change the code and are part of the ShaderKey.
struct LightModelStd140 {
  glm::vec4 ambient{0.0f};
};
static_assert(sizeof(LightModelStd140) == 16);

/// GLSL `struct ShadowLight` in block `Shadows` (after `mat4 shadowWorldFromEye`): one light's
/// shadow map as the lookup reads it (raster::LightShadowLookup, eye space), one per light that
/// casts shadow maps, in the order of the shader's lights[].
struct ShadowLightStd140 {
  glm::mat4 clipFromEye[6]{};  ///< per view (cascade or cube face): its clip space from eye space
  glm::vec4 view[6]{};         ///< per view: zA, zB, near, texel (raster::ShadowView)
  glm::vec4 light{0.0f};       ///< eye-space position (spot, point) or unit direction to it
  glm::vec4 cascadeEnd{0.0f};  ///< eye depths (−z) where cascades 0…3 end
  glm::vec4 params{0.0f};      ///< bias, slope bias, taps per side, PCSS radius (0: PCF only)
  glm::ivec4 kind{0};          ///< views, texels per side, perspective (0/1), select (0, 1, 2)
};
static_assert(sizeof(ShadowLightStd140) == 544);
static_assert(offsetof(ShadowLightStd140, view) == 384);
static_assert(offsetof(ShadowLightStd140, light) == 480);
static_assert(offsetof(ShadowLightStd140, cascadeEnd) == 496);
static_assert(offsetof(ShadowLightStd140, params) == 512);
static_assert(offsetof(ShadowLightStd140, kind) == 528);

/// Uniform-block binding points the renderer uses (glUniformBlockBinding).
inline constexpr unsigned kLightsBinding = 0;
inline constexpr unsigned kMaterialsBinding = 1;
inline constexpr unsigned kLightModelBinding = 2;
inline constexpr unsigned kShadowsBinding = 3;
/// Texture units: 0 the object's texture, kShadowUnit + k the k-th shadowed light's maps.
inline constexpr unsigned kShadowUnit = 1;

LightStd140 packLight(const Light& light);
MaterialStd140 packMaterial(const Material& material);
MaterialsStd140 packMaterials(const Material& front, const Material& back);
LightModelStd140 packLightModel(const LightModel& model);

/// The enabled lights of `state`, in index order, packed (the shader's array; its size is
/// ShaderKey::lightCount). Disabled lights are left out, so they cost nothing on the GPU.
std::vector<LightStd140> packEnabledLights(const LightingState& state);

}  // namespace lightlab::gpu
