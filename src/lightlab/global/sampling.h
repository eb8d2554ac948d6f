// Monte Carlo building blocks of the global renderers (the path tracer, photon mapping): a small
// seedable random number generator (PCG32), the warps (cosine-weighted hemisphere, uniform
// triangle, orthonormal basis) and the scene's emitters in eye space — its emissive triangles
// (material emission, picked by a power CDF) and its enabled OpenGL lights (directional, point,
// spot, with OpenGL's attenuation and spot factor) — sampled from a point, as next-event
// estimation asks, or from themselves, as photon emission asks.
//
// Units (docs/radiosity.md "Units", docs/pathtrace.md): every radiance here is π × radiance, the
// value a picture shows. An emissive material of emission E has radiance E (it shows E); an
// OpenGL light of diffuse colour I lights a point at distance d with the delta "radiance"
// π·I·att(d)·spot, so that a Lambertian surface of reflectance ρ (BRDF ρ/π) shows OpenGL's diffuse
// term ρ·I·att·spot·(n·L).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "lightlab/scene/scene.h"

namespace lightlab::global {

inline constexpr float kPi = 3.14159265358979323846f;

/// PCG32 (O'Neill 2014, pcg32_random_r): 64-bit state, 32-bit output, period 2^64 per stream.
/// Deterministic: the same (state, stream) gives the same numbers on every machine.
class Pcg32 {
 public:
  Pcg32() : Pcg32(0x853c49e6748fea9bULL, 0xda3e39cb94b95bdbULL) {}
  Pcg32(std::uint64_t initState, std::uint64_t stream) { seed(initState, stream); }
  void seed(std::uint64_t initState, std::uint64_t stream) {
    state_ = 0;
    inc_ = (stream << 1u) | 1u;
    next();
    state_ += initState;
    next();
  }
  std::uint32_t next() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    const auto xorshifted = std::uint32_t(((old >> 18u) ^ old) >> 27u);
    const auto rot = std::uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31u));
  }
  /// Uniform in [0, 1): the top 24 bits, so that 1 is never returned.
  float uniform() { return float(next() >> 8) * 0x1p-24f; }
  glm::vec2 uniform2() {
    const float a = uniform();
    return {a, uniform()};
  }

 private:
  std::uint64_t state_ = 0, inc_ = 1;
};

/// SplitMix64's finaliser: a well-mixed 64-bit hash of x.
std::uint64_t mix64(std::uint64_t x);

/// The generator of one sample of one pixel: a function of (seed, pixel, sample) only, so a
/// render is the same for any thread count or tile order, and sample k of a progressive render is
/// the same whether it came in the first batch or a later one.
Pcg32 sampleRng(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample);

/// An orthonormal basis (t, b, n) around a unit n (Duff et al. 2017, branchless).
struct Basis {
  glm::vec3 t, b, n;
  explicit Basis(const glm::vec3& n);
  glm::vec3 toWorld(const glm::vec3& local) const {
    return t * local.x + b * local.y + n * local.z;
  }
  glm::vec3 toLocal(const glm::vec3& v) const;
};

/// Shirley & Chiu's concentric map of the unit square onto the unit disc.
glm::vec2 concentricDisc(glm::vec2 u);
/// Malley's method: a direction of the hemisphere z > 0 with pdf cos θ / π (per solid angle).
glm::vec3 cosineHemisphere(glm::vec2 u);
inline float cosineHemispherePdf(float cosTheta) {
  return cosTheta > 0.0f ? cosTheta / kPi : 0.0f;
}
/// A uniform direction of the unit sphere (pdf 1 / 4π).
glm::vec3 uniformSphere(glm::vec2 u);
/// A uniform point of a triangle as barycentric weights (w0, w1, w2), p = w0·a + w1·b + w2·c
/// (the square-root map; pdf 1 / area).
glm::vec3 uniformTriangle(glm::vec2 u);

/// One of the scene's OpenGL lights in eye space, as OpenGL lights (GL 2.1 §2.14.1).
struct EyeLight {
  std::size_t index = 0;  ///< in Scene::lighting.lights
  bool directional = false;
  glm::vec3 position{0.0f};   ///< positional: the point (x, y, z)/w
  glm::vec3 toLight{0.0f};    ///< directional: unit direction toward the light
  glm::vec3 intensity{0.0f};  ///< the diffuse colour (RGB), the intensity in the shared units
  float k0 = 1.0f, k1 = 0.0f, k2 = 0.0f;  ///< constant, linear, quadratic attenuation
  bool spot = false;
  glm::vec3 spotDirection{0.0f, 0.0f, -1.0f};  ///< unit
  float spotExponent = 0.0f;
  float cosCutoff = -1.0f;
  /// 1 / (k0 + k1·d + k2·d²) for a positional light, 1 for a directional one.
  float attenuation(float d) const;
  /// OpenGL's spot factor for light leaving along unit `fromLight` (−VP): max(fromLight·s, 0)^e
  /// inside the cone, 0 outside, 1 for a light that is not a spot (a directional spot too).
  float spotFactor(const glm::vec3& fromLight) const;
};

/// One emissive triangle, eye space.
struct EmissiveTriangle {
  glm::vec3 p0{0.0f}, e1{0.0f}, e2{0.0f};  ///< corner 0 and the edges to corners 1 and 2
  glm::vec3 normal{0.0f};                  ///< unit, the counter-clockwise side: the one that emits
  float area = 0.0f;
  glm::vec3 emission{0.0f};  ///< E: its radiance in the shared units (its exitance is π·E)
  std::uint32_t object = 0, prim = 0;
  /// The density per area with which Emitters::sampleAreaPoint picks a point of it (the pick's
  /// probability / area; 0 for a triangle of zero area), and (E.r + E.g + E.b) / areaPower():
  /// the same density as areaPdf needs it. Set by Emitters, once its total power is known.
  float pdfArea = 0.0f, powerShare = 0.0f;
};

/// What light reaches a point x from one emitter sample.
struct LightSample {
  glm::vec3 wi{0.0f};  ///< unit, from x toward the emitter
  /// To the sampled point (for the shadow ray's tfar); +∞ for a directional light.
  float distance = std::numeric_limits<float>::infinity();
  /// Incident radiance (area lights: the emission E) or, for an OpenGL light, the delta
  /// radiance π·I·att·spot: either way the contribution is f(wo, wi)·|n·wi|·li / pdf.
  glm::vec3 li{0.0f};
  float pdf = 0.0f;  ///< per solid angle for an area light (pick × area → solid angle); 1: delta
  bool delta = false;
};

/// A point on an emissive triangle, picked by power (for photon emission or light paths).
struct AreaPoint {
  glm::vec3 p{0.0f}, normal{0.0f}, emission{0.0f};
  float pdfArea = 0.0f;  ///< the pick's probability / the triangle's area
  std::uint32_t triangle = 0;
};

/// The scene's emitters: its emissive triangles (each object's front material emission, after
/// colour material with the triangle's mean vertex colour) and its enabled OpenGL lights whose
/// diffuse colour is not black, all in eye space (eyeLighting, the camera's view).
class Emitters {
 public:
  Emitters() = default;
  explicit Emitters(const Scene& scene);

  const std::vector<EmissiveTriangle>& triangles() const { return triangles_; }
  const std::vector<EyeLight>& lights() const { return lights_; }
  bool hasArea() const { return totalPower_ > 0.0; }
  /// Σ area · (E.r + E.g + E.b) over the triangles: the CDF's total (exitance without the π).
  double areaPower() const { return totalPower_; }

  /// Picks a triangle by power with u ∈ [0, 1), then a uniform point of it with uv: the
  /// triangle's index, point, normal, emission and density per area. Requires hasArea().
  AreaPoint sampleAreaPoint(float u, glm::vec2 uv) const;
  /// Next-event estimation toward the area lights from x: a point picked as sampleAreaPoint
  /// picks it. False (nothing to add) where x sees the back of the sampled triangle or hasArea()
  /// is false.
  bool sampleArea(const glm::vec3& x, float u, glm::vec2 uv, LightSample& out) const;
  /// The solid-angle density with which sampleArea picks the direction from x to the point y of
  /// the emissive triangle (object, prim) of unit normal ny: for MIS weights of a BSDF ray that
  /// hit it. 0 for a triangle that does not emit or a back side.
  float areaPdf(std::uint32_t object, std::uint32_t prim, const glm::vec3& x,
                const glm::vec3& y) const;
  /// The emissive triangle (object, prim), or null.
  const EmissiveTriangle* triangleOf(std::uint32_t object, std::uint32_t prim) const;
  /// OpenGL light `light` (into lights()) seen from x: always delta. False where its terms are
  /// zero (outside the spot's cone, zero attenuation).
  bool sampleLight(std::size_t light, const glm::vec3& x, LightSample& out) const;

 private:
  std::vector<EmissiveTriangle> triangles_;
  std::vector<double> cdf_;  ///< running Σ power, cdf_.back() = totalPower_
  double totalPower_ = 0.0;
  /// Per object: its first triangle in triangles_ (all of its triangles are there, in index
  /// order, when it emits), or −1.
  std::vector<std::int64_t> objectFirst_;
  std::vector<EyeLight> lights_;
};

}  // namespace lightlab::global
