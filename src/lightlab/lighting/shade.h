// shade(): the lighting equation of OpenGL 2.1 §2.14.1 (and the lecture's textbook variant)
// for one vertex, plus a term-by-term breakdown for teaching, and a batched (structure of
// arrays) form for renderers. Inputs are in eye space; outputs are clamped RGBA colours.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lightlab/lighting/lighting_state.h"

namespace lightlab {

struct SideColors {
  glm::vec4 primary{0.0f};    ///< clamped to [0,1]; alpha = material diffuse alpha
  glm::vec4 secondary{0.0f};  ///< specular sum under separate specular, else (0,0,0,0)
};

struct ShadeResult {
  SideColors front;
  /// Lit with −n and the back material under two-sided lighting; otherwise equal to front
  /// (OpenGL colours back-facing polygons with the front colour when two-side is off).
  SideColors back;
};

/// The current vertex colour that colour material reads; OpenGL's default is white.
inline constexpr glm::vec4 kDefaultVertexColor{1.0f, 1.0f, 1.0f, 1.0f};

/// pEye: vertex position in eye space. nEye: eye-space normal, used as given (its length matters
/// unless the caller normalized it, as GL_NORMALIZE does). color: the vertex colour, read only
/// when colour material is enabled. Never throws; non-finite inputs give non-finite-free output
/// (NaN terms clamp to 0).
ShadeResult shade(const LightingState& state, const glm::vec3& pEye, const glm::vec3& nEye,
                  const glm::vec4& color = kDefaultVertexColor,
                  LightingVariant variant = LightingVariant::OpenGL);

/// The material after colour material has replaced the tracked parameter(s) on `side`.
struct MaterialColors {
  glm::vec4 ambient, diffuse, specular, emission;
  float shininess;
};
MaterialColors effectiveMaterial(const LightingState& state, Face side, const glm::vec4& color);

/// One light's part of the sum, every factor kept for display.
struct LightContribution {
  std::size_t index = 0;     ///< position in LightingState::lights
  bool directional = false;  ///< position.w == 0
  float distance = 0.0f;     ///< |VP| for positional lights, 0 for directional
  float attenuation = 1.0f;  ///< 1/(k0 + k1·d + k2·d²) (textbook: min(…, 1)); 1 if directional
  float spot = 1.0f;         ///< spot factor: 1 if not a spot; 0 outside the cone
  float nDotL = 0.0f;        ///< max(n·L, 0)
  float specularDot = 0.0f;  ///< max(n·ĥ, 0) (OpenGL) or max(R·V, 0) (textbook)
  float specularFactor = 0.0f;  ///< specularDot^shininess if n·L > 0, else 0 (0^0 = 1)
  glm::vec3 ambient{0.0f};      ///< att·spot·a_cm·a_cl
  glm::vec3 diffuse{0.0f};      ///< att·spot·nDotL·d_cm·d_cl
  glm::vec3 specular{0.0f};     ///< att·spot·specularFactor·s_cm·s_cl
};

struct SideBreakdown {
  glm::vec3 normal{0.0f};  ///< the normal this side was lit with (n, or −n for the back)
  MaterialColors material{};
  glm::vec3 emission{0.0f};               ///< e_cm
  glm::vec3 globalAmbient{0.0f};          ///< a_cm · a_cs
  std::vector<LightContribution> lights;  ///< enabled lights only, in index order
  glm::vec3 sumPrimary{0.0f};             ///< before clamping
  glm::vec3 sumSecondary{0.0f};           ///< before clamping (zero unless separate specular)
  SideColors colors;                      ///< the same values shade() returns
};

struct ShadeBreakdown {
  SideBreakdown front;
  std::optional<SideBreakdown> back;  ///< present only under two-sided lighting
};

/// The same evaluation as shade(), term by term (it runs the same code).
ShadeBreakdown explainShade(const LightingState& state, const glm::vec3& pEye,
                            const glm::vec3& nEye, const glm::vec4& color = kDefaultVertexColor,
                            LightingVariant variant = LightingVariant::OpenGL);

/// Structure-of-arrays input: `count` eye-space vertices. Colour planes may be null (then
/// kDefaultVertexColor is used).
struct VertexBatch {
  std::size_t count = 0;
  const float* px = nullptr;
  const float* py = nullptr;
  const float* pz = nullptr;
  const float* nx = nullptr;
  const float* ny = nullptr;
  const float* nz = nullptr;
  const float* r = nullptr;
  const float* g = nullptr;
  const float* b = nullptr;
  const float* a = nullptr;
};

/// Four output planes; a plane set whose r is null is not written.
struct ColorPlanes {
  float* r = nullptr;
  float* g = nullptr;
  float* b = nullptr;
  float* a = nullptr;
};

struct ShadedBatch {
  ColorPlanes front, back, frontSecondary, backSecondary;
};

/// Shades every vertex of `in`; element i of each output plane equals what shade() returns for
/// vertex i (bit for bit).
void shadeBatch(const LightingState& state, const VertexBatch& in, const ShadedBatch& out,
                LightingVariant variant = LightingVariant::OpenGL);

}  // namespace lightlab
