// Shadow maps: depth images of the scene drawn from a light (by the pipeline's depth-only path,
// render/shadows.cpp), and the lookup that gives a point's visibility of that light (0…1) from
// them, the factor the lighting core multiplies the light's terms by. In: a light in world space
// (directional, spot or point) and the bounds of what casts shadows (and of the view); out: the
// views to draw (clip-from-world matrices, the map's texels) and, per fragment, the visibility:
// with a constant bias (world units along the ray to the light), a slope-scaled bias (in texels
// of the map, as glPolygonOffset's factor), PCF and, for a light with a radius, PCSS.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "lightlab/lighting/light.h"
#include "lightlab/raster/pipeline.h"
#include "lightlab/raster/shadow_lookup.h"

namespace lightlab::raster {

enum class ShadowProjection { Orthographic, Perspective };

/// One depth image from a light: a directional light's (or one of its cascades), a spot light's,
/// or one face of a point light's cube.
struct ShadowView {
  /// The light's clip space from world space: the depth pass draws with it (depth range [0, 1]).
  glm::mat4 clipFromWorld{1.0f};
  ShadowProjection projection = ShadowProjection::Orthographic;
  int size = 0;  ///< texels per side
  /// The light's view depth a (world units along its axis) as NDC depth: perspective
  /// z = zA + zB / a, orthographic z = zA + zB · a (window depth (z + 1) / 2).
  float zA = 0.0f, zB = 1.0f;
  float near = 0.0f, far = 1.0f;  ///< the view depths of its near and far planes
  /// A texel's width in world units: orthographic, everywhere; perspective, at view depth 1.
  float texel = 1.0f;
  /// size × size window depths, texel (i, j) at [j·size + i], row 0 at the bottom; 1: nothing.
  Framebuffer::DepthBuffer depth;
};

/// Which lights a shadow map serves and how.
enum class ShadowLightType { Directional, Spot, Point };

struct ShadowFilterParams {
  float bias = 0.002f;     ///< world units, along the ray from the receiver to the light
  float slopeBias = 1.0f;  ///< × the receiver's depth slope per texel (glPolygonOffset's factor)
  int pcfSize = 3;         ///< taps per side (1: one tap, hard shadows)
  /// Soft shadows (PCSS) for a light with radius > 0: world units for a spot or point light; for
  /// a directional light the tangent of its angular radius (the sun: 0.0047).
  bool pcss = false;
  float radius = 0.0f;
};

/// A light's shadow maps in world space (kept between frames while nothing they depend on
/// changes).
struct LightShadowMap {
  ShadowLightType type = ShadowLightType::Directional;
  /// Spot and point: the light's position; directional: the unit direction towards the light.
  glm::vec3 world{0.0f};
  /// Directional: its cascades, nearest first; spot: one; point: six, the faces +x, −x, +y, −y,
  /// +z, −z (world axes).
  std::vector<ShadowView> views;
  /// Directional: cascade k serves eye depths (−z) up to cascadeEnd[k] (the last one: all).
  std::vector<float> cascadeEnd;
  ShadowFilterParams filter;
};

/// The views of a light's map, fitted (their depth buffers empty: the caller draws them).
/// `casters`: the world-space box (min, max) of what casts shadows and receives them.
/// `viewCorners` (directional only, may be empty): the 8 world-space corners of the camera's
/// view frustum (near face then far, as frustumCorners gives them) — the map then covers only
/// the part of `casters` the view sees, in `cascades` slices (1: no cascades; 0: chosen from the
/// depth of the view) split at `viewNear`·(viewFar/viewNear)^(k/n) blended with a uniform split
/// (λ = 0.75), each of `size` texels per side; without corners one view covers all of `casters`.
/// Fitted to the view, each slice's square is stable: the casters' square, or the square around
/// the sphere through the slice's corners, its half-width a power of 2^(1/8), its centre on whole
/// texels of the light's view (a camera move shifts it by whole texels; docs/shadow-maps.md).
struct ShadowBox {
  glm::vec3 min{0.0f}, max{0.0f};
};
LightShadowMap directionalShadowMap(const glm::vec3& towardLight, const ShadowBox& casters,
                                    std::span<const glm::vec3> viewCorners, float viewNear,
                                    float viewFar, int cascades, int size,
                                    const ShadowFilterParams& filter);
/// A spot light's map: a perspective view down `direction` over its cone (cutoff in degrees,
/// ≤ kMaxSpotMapCutoff; wider spots take a point light's cube), near and far planes fitted to
/// `casters`.
inline constexpr float kMaxSpotMapCutoff = 60.0f;
LightShadowMap spotShadowMap(const glm::vec3& position, const glm::vec3& direction,
                             float cutoffDegrees, const ShadowBox& casters, int size,
                             const ShadowFilterParams& filter);
/// A point light's cube: six perspective views of a little more than 90° (the PCF kernel's
/// margin), near and far fitted to `casters`.
LightShadowMap pointShadowMap(const glm::vec3& position, const ShadowBox& casters, int size,
                              const ShadowFilterParams& filter);

/// The automatic cascade count for a view that sees eye depths [near, far] of the casters: 1
/// unless far/near exceeds 16, then one more per factor of 8, at most 4.
int automaticCascades(float near, float far);

/// The world-space corners of a camera's frustum between eye depths `near` and `far` (near face
/// first, each face (−1,−1), (1,−1), (−1,1), (1,1) in NDC), from the inverse of
/// clipFromView · viewFromWorld and the view's own near and far NDC mapping.
std::array<glm::vec3, 8> frustumCorners(const glm::mat4& worldFromView,
                                        const glm::mat4& clipFromView, float near, float far);

/// What a frame's lookup reads of one light: its map(s) with matrices from the camera's eye space.
struct LightShadowLookup {
  const LightShadowMap* map = nullptr;  ///< null: the light casts no shadow (visibility 1)
  std::vector<glm::mat4> clipFromEye;   ///< per view
  glm::vec3 eye{0.0f};  ///< position (spot, point) or unit direction towards the light, eye space
  glm::mat3 worldFromEye{1.0f};  ///< rotation (a point light's face is chosen in world axes)
};

/// The shadows of one frame, indexed as LightingState::lights (PipelineState::shadows).
struct ShadowFrame {
  std::vector<LightShadowLookup> lights;
  bool scalesAmbient = false;
  /// Binds each light's map to the camera: viewFromWorld is the camera's.
  void bind(std::size_t light, const LightShadowMap* map, const glm::mat4& viewFromWorld);
};

/// Light `light`'s visibility from eye-space point pEye on a surface of eye-space unit normal
/// nEye (the plane's: its slope sets the receiver-plane depth across the filter's taps and the
/// slope-scaled bias). 1 outside every map, beyond their depth range, and for a light without a
/// map.
float shadowVisibility(const LightShadowLookup& light, const glm::vec3& pEye,
                       const glm::vec3& nEye);
/// Many fragments of one planar receiver (a triangle) of unit normal nPlane (eye space): their
/// eye-space positions, and optionally their shading normals and the light (eye space), which
/// spare the lookup of fragments whose light terms are zero anyway — outside a spot light's cone
/// and, unless the visibility scales the ambient term, facing away (n·L ≤ 0; with `back`, the
/// back side's −n). Those get 1.
struct ShadowFragments {
  std::size_t count = 0;
  const float *x = nullptr, *y = nullptr, *z = nullptr;
  const float *nx = nullptr, *ny = nullptr, *nz = nullptr;
  bool back = false;
  const Light* light = nullptr;
  bool ambientScales = false;
  /// A point of the receiver plane (a corner of the triangle): its slope is found there, the same
  /// whichever fragments come first. Null: at the first fragment in each view.
  const glm::vec3* planePoint = nullptr;
  /// x … nz may be read a whole vector of 16 floats past count (the lookup reads its last
  /// vector whole and leaves out the lanes past count).
  bool padded = false;
};
/// out[i]: fragment i's visibility, as shadowVisibility gives it (to float rounding, and a tap
/// that ties), computed in SIMD lanes for PCF, the receiver plane's slope once per view.
void shadowVisibilities(const LightShadowLookup& light, const ShadowFragments& fragments,
                        const glm::vec3& nPlane, float* out);

/// The lookup of one planar receiver's fragments in one light, prepared once (the views'
/// constants, and each view's slope of the plane once found at its planePoint) for the batches
/// in which its fragments come: the same visibilities as shadowVisibilities gives each batch.
struct ShadowReceiver {
  enum class Mode { Unshadowed, Points, Lanes } mode = Mode::Unshadowed;
  const LightShadowLookup* light = nullptr;
  ShadowFragments fragments;  ///< its count and point planes unused
  glm::vec3 nPlane{0.0f}, planePoint{0.0f};
  bool hasPlanePoint = false;
  detail::ShadowLightParams params;
};
/// Prepares `r` for `light` and the fragments `f` describes (its count and planes are not read;
/// its light, normals' presence, side and planePoint are); `light` must outlive r's use.
void prepareShadowReceiver(const LightShadowLookup& light, const ShadowFragments& f,
                           const glm::vec3& nPlane, ShadowReceiver& r);
/// out[i] for i < count: the visibility of point i (x, y, z; normals nx, ny, nz where f had them).
void shadowVisibilities(ShadowReceiver& r, std::size_t count, const float* x, const float* y,
                        const float* z, const float* nx, const float* ny, const float* nz,
                        float* out);

}  // namespace lightlab::raster
