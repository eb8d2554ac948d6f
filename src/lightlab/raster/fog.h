// The fog stage of the fragment operations (GL 2.1 §3.10): each fragment's fog coordinate — the
// eye distance |z_eye| of its vertices, interpolated perspective-correctly — gives a factor f
// in [0, 1], and the colour after texturing and the colour sum, clamped, becomes
// f·C + (1 − f)·C_fog in RGB (alpha unchanged), before the fragment operations that follow.
// This is what Mesa's llvmpipe computes: its fixed-function vertex program writes |z_eye| as the
// fog coordinate (GL_EYE_PLANE_ABSOLUTE_NV, the default fog distance), the fragment program
// computes f per fragment from the interpolated coordinate with the constants below, whatever
// GL_FOG_HINT says. fogFactor is the one-fragment form; fogFactors computes the same bits for
// a batch of fragments in SIMD lanes (fog.cpp), for the per-pixel path's batches.
// Private to raster/ (not installed).
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <glm/vec4.hpp>

#include "lightlab/fixed/fog.h"

namespace lightlab::raster {

/// The factor's constants, as Mesa forms them once per state (STATE_FOG_PARAMS_OPTIMIZED):
/// linear f = z·scale + bias with scale = −1/(end − start) — 1 when start = end, where GL leaves
/// the factor undefined and Mesa's f = z − end then clamps to 0 or 1 — and bias = −end·scale;
/// exp f = 2^(−z·k), k = density/ln 2; exp2 f = 2^(−(z·k)²), k = density/√(ln 2).
struct FogConstants {
  FogMode mode = FogMode::Exp;
  float scale = 0.0f, bias = 0.0f, k = 0.0f;
  explicit FogConstants(const Fog& fog) : mode(fog.mode) {
    scale = fog.end == fog.start ? 1.0f : -1.0f / (fog.end - fog.start);
    bias = fog.end * -scale;
    k = mode == FogMode::Exp ? float(double(fog.density) * 1.4426950408889634)   // 1/ln 2
                             : float(double(fog.density) * 1.2011224087864498);  // 1/√(ln 2)
  }
};

namespace detail {
// 2^r on [−½, ½]: Taylor's series of e^(r·ln 2) to degree 7 (relative error below 1e-8, far under
// what an 8-bit colour resolves), in Horner's form; kFogExp2[i] = (ln 2)^i / i!.
inline constexpr float kFogExp2[8] = {1.0f,
                                      0.693147180559945f,
                                      0.240226506959101f,
                                      0.0555041086648216f,
                                      0.00961812910762848f,
                                      0.00133335581464284f,
                                      0.000154035303933816f,
                                      0.0000152527338040598f};
// 1.5·2^23: x + it − it rounds x (|x| < 2^22) to the nearest integer, ties to even.
inline constexpr float kRoundBias = 12582912.0f;
}  // namespace detail

/// 2^x for x ≤ 0 (x below −126, or NaN, as −126: the factor is then 0 to any colour's
/// precision), with the float operations fogFactors' lanes perform: x = n + r, n an integer,
/// |r| ≤ ½, 2^r by its series, 2^n by its exponent bits.
inline float fogExp2(float x) {
  x = x > -126.0f ? x : -126.0f;
  const float n = (x + detail::kRoundBias) - detail::kRoundBias;
  const float r = x - n;
  float p = detail::kFogExp2[7];
  for (int i = 6; i >= 0; --i) p = p * r + detail::kFogExp2[i];
  return p * std::bit_cast<float>((std::int32_t(n) + 127) << 23);
}

/// The fog factor f ∈ [0, 1] of a fragment of fog coordinate z (its eye distance, ≥ 0).
inline float fogFactor(const FogConstants& c, float z) {
  float f;
  switch (c.mode) {
    case FogMode::Linear:
      f = z * c.scale + c.bias;
      break;
    case FogMode::Exp:
      f = fogExp2(-(z * c.k));
      break;
    default: {
      const float t = z * c.k;
      f = fogExp2(-(t * t));
      break;
    }
  }
  return std::min(std::max(f, 0.0f), 1.0f);
}
inline float fogFactor(const Fog& fog, float z) {
  return fogFactor(FogConstants(fog), z);
}

/// The fog coordinate of a fragment from its vertices' eye positions and its perspective-correct
/// weights b (as Fragments::interp interpolates, relative to the first vertex): |z_eye|.
template <int N, class V>
[[gnu::always_inline]] inline float fogCoordinate(const V* const* v, const float* b) {
  const float z0 = v[0]->pEye.z;
  float z = z0;
  for (int k = 1; k < N; ++k) z = z + (v[k]->pEye.z - z0) * b[k];
  return std::fabs(z);
}

/// The colour c after the colour sum, clamped to [0, 1] (GL 2.1 §3.9), fogged by factor f:
/// RGB f·c + (1 − f)·fog colour, alpha unchanged (§3.10).
inline glm::vec4 fogged(const Fog& fog, glm::vec4 c, float f) {
  const float g = 1.0f - f;
  for (int k = 0; k < 3; ++k) {
    c[k] = std::min(std::max(c[k], 0.0f), 1.0f) * f + fog.color[k] * g;
  }
  c.a = std::min(std::max(c.a, 0.0f), 1.0f);
  return c;
}

/// fogFactor of n fragments at once: f[i] = fogFactor(c, |zEye[i]|) bit for bit, i < n, in the
/// widest SIMD lanes the CPU has (Highway's dispatch). zEye and f may be read and written up to
/// one vector past n (pad them by 64 floats).
void fogFactors(const FogConstants& c, const float* zEye, std::size_t n, float* f);

}  // namespace lightlab::raster
