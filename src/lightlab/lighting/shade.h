// shade(): the lighting equation of OpenGL 2.1 §2.14.1 (and the lecture's textbook variant)
// for one vertex, plus a term-by-term breakdown for teaching, and a batched (structure of
// arrays) form for renderers. Inputs are in eye space; outputs are clamped RGBA colours.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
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

/// Shadows: one point's visibility of each light, the one factor that the renderers beyond the
/// local model (shadow maps, shadow rays) add to the equation. perLight[i] in [0, 1] belongs to
/// LightingState::lights[i]; lights past its end (all of them when it is empty) are fully
/// visible. It multiplies light i's diffuse and specular terms, and its ambient term too when
/// scalesAmbient (by default a light's ambient term and the global ambient light the shadow, as
/// in the classic multi-pass shadowed OpenGL). A visibility of 1 changes no bit.
struct LightVisibility {
  std::span<const float> perLight;
  bool scalesAmbient = false;
};

/// pEye: vertex position in eye space. nEye: eye-space normal, used as given (its length matters
/// unless the caller normalized it, as GL_NORMALIZE does). color: the vertex colour, read only
/// when colour material is enabled. Never throws; non-finite inputs give non-finite-free output
/// (NaN terms clamp to 0).
ShadeResult shade(const LightingState& state, const glm::vec3& pEye, const glm::vec3& nEye,
                  const glm::vec4& color = kDefaultVertexColor,
                  LightingVariant variant = LightingVariant::OpenGL,
                  const LightVisibility& visibility = {});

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
  float visibility = 1.0f;      ///< the light's visibility (LightVisibility), 1 without shadows
  /// The terms, each the light product (a_cm·a_cl etc., ShadePlan::Products) times the factors:
  glm::vec3 ambient{0.0f};   ///< (att·spot)·(a_cm·a_cl) (× visibility if it scales ambient)
  glm::vec3 diffuse{0.0f};   ///< vis·((att·spot·nDotL)·(d_cm·d_cl))
  glm::vec3 specular{0.0f};  ///< vis·((att·spot·specularFactor)·(s_cm·s_cl))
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
                            LightingVariant variant = LightingVariant::OpenGL,
                            const LightVisibility& visibility = {});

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
  /// Shadows (LightVisibility, per vertex): visibility[i] is a plane of `count` values in [0, 1]
  /// for LightingState::lights[i], or null (1 everywhere). Null: no shadows. When set it has an
  /// entry for every light of the state.
  const float* const* visibility = nullptr;
  bool visibilityScalesAmbient = false;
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

/// What shadeBatch works out from the state before its first vertex, worked out once for many
/// batches of one state (the per-pixel rasterizer's batches of at most 64 fragments, where it
/// was a tenth of the default scene's frame): each enabled light's point or unit direction, its
/// negated unit spot direction, attenuation, cut-off, colours and the plan of its spot power,
/// both sides' fixed materials, and each light's products with them (Products). A plan holds
/// copies: after the state changes, rebuild it.
struct ShadePlan {
  /// How base^exponent is computed (an exponent in [0, 128]): 1, repeated squaring of a whole
  /// exponent (`trailing` squarings before its lowest set bit, then the bits of `rest`), or
  /// exp2(exponent · log2 base).
  struct Power {
    enum Kind : unsigned char { kOne, kWhole, kFractional };
    Kind kind = kOne;
    unsigned trailing = 0;
    unsigned rest = 0;
    float exponent = 0.0f;
  };
  struct Light {
    std::size_t index = 0;  ///< in LightingState::lights
    bool directional = false, spot = false;
    glm::vec3 point{0.0f};      ///< positional: (x, y, z)/w
    glm::vec3 direction{0.0f};  ///< directional: unit VP
    /// directional: the half vector ĥ for the viewer at infinity (unit VP + (0, 0, 1), made
    /// unit), the same for every vertex; worked out as the kernel would (the same bits)
    glm::vec3 halfInfinite{0.0f};
    /// −(unit spot direction): the kernel's cosine is VP · this, the products of −VP · (unit
    /// direction) with their signs (the same bits, without negating VP in every lane)
    glm::vec3 minusSpotDirection{0.0f};
    float constant = 1.0f, linear = 0.0f, quadratic = 0.0f, cosCutoff = -1.0f;
    glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
    Power spotExponent;
  };
  struct Material {
    glm::vec4 ambient{0.0f}, diffuse{0.0f}, specular{0.0f}, emission{0.0f};
    Power shininess;
  };
  /// A light's colours times a material's, a_cm·a_cli, d_cm·d_cli and s_cm·s_cli (each product
  /// rounded once, in float): the light's terms are these times the vertex's factors, as in
  /// Mesa's fixed-function vertex program (its light products, STATE_LIGHTPROD).
  struct Products {
    glm::vec3 ambient{0.0f}, diffuse{0.0f}, specular{0.0f};
  };

  ShadePlan() = default;
  explicit ShadePlan(const LightingState& state) { rebuild(state); }
  /// Plans for `state`, in the memory this plan already has (no allocation once it has held as
  /// many enabled lights).
  void rebuild(const LightingState& state);

  std::vector<Light> lights;  ///< the enabled lights, in order
  Material front, back;       ///< the materials before colour material
  /// Per entry of `lights`: its products with the front and the back material (before colour
  /// material; where it tracks a side's colours, the kernels form that side's per vertex).
  std::vector<Products> frontProducts, backProducts;
};

/// shadeBatch(state, in, out, variant) with the constants of `plan` (a plan of `state`): the
/// same bits.
void shadeBatch(const LightingState& state, const ShadePlan& plan, const VertexBatch& in,
                const ShadedBatch& out, LightingVariant variant = LightingVariant::OpenGL);

// Shares: shadows with visibility per fragment and colours per vertex (Gouraud, flat and
// interpolated shading). A shadow's edge inside a triangle cannot be lit at the triangle's
// vertices, so, as the classic multi-pass shadowed OpenGL does (one pass per light, added), each
// vertex's colour is kept split by light, unclamped; the renderer interpolates the parts and
// combines them where it knows the visibility:
//   primary   = clamp01(base + Σ_i v_i · share_i),  alpha = base.a
//   secondary = clamp01(Σ_i v_i · secondaryShare_i)
// base = e_cm + a_cm·a_cs + Σ_i (light i's ambient term, unless the visibility scales it);
// share_i = light i's diffuse term (+ its specular under a single colour, + its ambient when the
// visibility scales it); secondaryShare_i = its specular under separate specular. With every
// v_i = 1 the result equals shade()'s up to float rounding (the sum runs in another order).

/// The planes of shadeShares: base (r, g, b unclamped; a the clamped diffuse alpha), and three
/// planes (r, g, b) per light: light[3·i + c] for LightingState::lights[i] (size 3·lights.size();
/// a disabled light's entries are not written and may be null). lightSecondary has the same
/// layout and is written only under separate specular (it may be empty otherwise).
struct ShareOutput {
  ColorPlanes base;
  std::span<float* const> light;
  std::span<float* const> lightSecondary;
};

/// The shares of every vertex of `in` (its visibility is ignored) for one side: Face::Back is
/// lit with −n and the back material under two-sided lighting, and with the front otherwise (as
/// shadeBatch's back planes). Throws std::invalid_argument if `out` has too few planes.
void shadeShares(const LightingState& state, const VertexBatch& in, Face side, bool scalesAmbient,
                 const ShareOutput& out, LightingVariant variant = LightingVariant::OpenGL);

/// One point's shares (the same values as shadeShares), for the ray tracer and the tests:
/// light[i] and lightSecondary[i] for every light (zero for a disabled light, and lightSecondary
/// zero unless separate specular).
struct PointShares {
  glm::vec4 base{0.0f};
  std::vector<glm::vec3> light;
  std::vector<glm::vec3> lightSecondary;
};
PointShares shadeShares(const LightingState& state, const glm::vec3& pEye, const glm::vec3& nEye,
                        const glm::vec4& color, Face side, bool scalesAmbient,
                        LightingVariant variant = LightingVariant::OpenGL);

/// The colour of shares (interpolated or not) under visibility (LightVisibility's convention:
/// missing entries are 1), as in the formula above.
SideColors combineShares(const PointShares& shares, std::span<const float> visibility,
                         bool separateSpecular);

}  // namespace lightlab
