// The lighting equation, GL 2.1 §2.14.1:
//   c = e_cm + a_cm·a_cs + Σ_i att_i · spot_i · (a_cm·a_cli + (n⊙VP)·d_cm·d_cli
//                                               + f_i·(n⊙ĥ)^s·s_cm·s_cli)
// with x⊙y = max(x·y, 0) and f_i = 1 when n⊙VP ≠ 0. Evaluated in float, as Mesa does.
//
// One implementation, in SIMD lanes (Highway, compiled for each x86 target and chosen at run
// time): shadeBatch runs it over whole vectors of vertices; shade() and explainShade() run the
// very same code with the one vertex in lane 0, so every entry point gives the same bits. The
// lanes never interact and the code uses only IEEE-exact operations (+ − × ÷ √, compare,
// select; no fused multiply-add: the module builds with -ffp-contract=off), so the result does
// not depend on the target either.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lightlab/lighting/shade.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "lightlab/lighting/shade.h"
#include "lightlab/lighting/shade_viewer.h"
#include "lightlab/lighting/simd.h"

// Outside the per-target code: this file is compiled once per SIMD target.
#ifndef LIGHTLAB_SHADE_COLOR_MATERIAL
#define LIGHTLAB_SHADE_COLOR_MATERIAL
namespace lightlab {
// Whether the colour material tracks the vertex colour on `side`.
HWY_INLINE bool tracksSide(const ColorMaterial& cm, Face side) {
  return cm.enabled && (cm.face == Face::FrontAndBack || cm.face == side);
}

// Colour material: the tracked material parameter(s) of `side` become the vertex colour (for the
// scalar MaterialColors and for the kernel's vectors alike).

template <class Color, class Materials>
HWY_INLINE void applyColorMaterial(const ColorMaterial& cm, Face side, const Color& color,
                                   Materials& m) {
  if (!tracksSide(cm, side)) return;
  switch (cm.mode) {
    case ColorMaterialMode::Emission:
      m.emission = color;
      break;
    case ColorMaterialMode::Ambient:
      m.ambient = color;
      break;
    case ColorMaterialMode::Diffuse:
      m.diffuse = color;
      break;
    case ColorMaterialMode::Specular:
      m.specular = color;
      break;
    case ColorMaterialMode::AmbientAndDiffuse:
      m.ambient = color;
      m.diffuse = color;
      break;
  }
}

// What every batch of a state shares, in scalars (ShadePlan; the kernels splat it).
// Unit vector along v, or zero for a zero (or non-finite-length) vector.
inline glm::vec3 unitOrZero(const glm::vec3& v) {
  const float length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  return length > 0.0f ? v * (1.0f / length) : glm::vec3(0.0f);
}

// base^exponent's plan (see power()).
inline ShadePlan::Power planPower(float exponent) {
  ShadePlan::Power p;
  p.exponent = exponent;
  if (exponent == 0.0f) return p;
  if (exponent == std::floor(exponent) && exponent <= 128.0f) {
    const auto e = static_cast<unsigned>(exponent);
    p.kind = ShadePlan::Power::kWhole;
    p.trailing = unsigned(std::countr_zero(e));
    p.rest = e >> (p.trailing + 1);
    return p;
  }
  p.kind = ShadePlan::Power::kFractional;
  return p;
}

inline ShadePlan::Light planLight(const Light& light, std::size_t index) {
  ShadePlan::Light l;
  const glm::vec4& lp = light.position();
  l.index = index;
  l.directional = light.isDirectional();
  l.spot = light.isSpot();
  if (l.directional) {
    l.direction = unitOrZero(glm::vec3(lp));
    // As evaluateLight's safeNormalize(add(vp, toEye)) with toEye = (0, 0, 1): x + 0 as the
    // lanes add it (−0 becomes +0), the same dot, square root, reciprocal and products.
    l.halfInfinite = unitOrZero(l.direction + glm::vec3(0.0f, 0.0f, 1.0f));
  } else {
    l.point = glm::vec3(lp) / lp.w;
  }
  l.minusSpotDirection = -unitOrZero(light.spotDirection());
  l.constant = light.constantAttenuation();
  l.linear = light.linearAttenuation();
  l.quadratic = light.quadraticAttenuation();
  l.cosCutoff = light.cosSpotCutoff();
  l.ambient = glm::vec3(light.ambient());
  l.diffuse = glm::vec3(light.diffuse());
  l.specular = glm::vec3(light.specular());
  l.spotExponent = planPower(light.spotExponent());
  return l;
}

inline ShadePlan::Material planMaterial(const Material& mat) {
  return {mat.ambient(), mat.diffuse(), mat.specular(), mat.emission(), planPower(mat.shininess())};
}

// (Float products, as the lanes form them where a material tracks the vertex colours.)
inline ShadePlan::Products planProducts(const ShadePlan::Material& m, const ShadePlan::Light& l) {
  return {glm::vec3(m.ambient) * l.ambient, glm::vec3(m.diffuse) * l.diffuse,
          glm::vec3(m.specular) * l.specular};
}
}  // namespace lightlab
#endif

HWY_BEFORE_NAMESPACE();
namespace lightlab {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;
using DI = hn::RebindToSigned<D>;
using VI = hn::Vec<DI>;

struct V3 {
  V x, y, z;
};
struct V4 {
  V x, y, z, w;
};

HWY_INLINE V splat(float c) {
  return hn::Set(D(), c);
}
HWY_INLINE V3 splat3(const glm::vec3& c) {
  return {splat(c.x), splat(c.y), splat(c.z)};
}
HWY_INLINE V4 splat4(const glm::vec4& c) {
  return {splat(c.x), splat(c.y), splat(c.z), splat(c.w)};
}
HWY_INLINE V3 add(const V3& a, const V3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
HWY_INLINE V3 sub(const V3& a, const V3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
HWY_INLINE V3 mul(const V3& a, const V3& b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}
HWY_INLINE V3 scale(const V& s, const V3& a) {
  return {s * a.x, s * a.y, s * a.z};
}
HWY_INLINE V3 neg(const V3& a) {
  return {hn::Neg(a.x), hn::Neg(a.y), hn::Neg(a.z)};
}
HWY_INLINE V3 rgb(const V4& a) {
  return {a.x, a.y, a.z};
}
HWY_INLINE V dot(const V3& a, const V3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
HWY_INLINE V3 zeroUnless(const M& m, const V3& a) {
  return {hn::IfThenElseZero(m, a.x), hn::IfThenElseZero(m, a.y), hn::IfThenElseZero(m, a.z)};
}
// max(a, 0) as std::max(a, 0.0f) computes it: (a < 0) ? 0 : a (NaN stays NaN).
// On x86 one instruction: MAXPS(0, a) is (0 > a) ? 0 : a, the same lanes (NaN, −0 kept).
HWY_INLINE V max0(const V& a) {
#if HWY_TARGET == HWY_AVX3
  return V{_mm512_max_ps(_mm512_setzero_ps(), a.raw)};
#elif HWY_TARGET == HWY_AVX2
  return V{_mm256_max_ps(_mm256_setzero_ps(), a.raw)};
#else
  return hn::IfThenZeroElse(a < hn::Zero(D()), a);
#endif
}
// Clamps to [0,1]; NaN becomes 0 so a degenerate input never yields a NaN colour.
HWY_INLINE V clamp01(const V& v) {
  const V one = splat(1.0f);
  return hn::IfThenElseZero(v > hn::Zero(D()), hn::IfThenElse(v < one, v, one));
}
// Unit vector along v, or zero for a zero (or non-finite-length) vector.
HWY_INLINE V3 safeNormalize(const V3& v, V& length) {
  length = hn::Sqrt(dot(v, v));
  const M ok = length > hn::Zero(D());
  const V inverse = splat(1.0f) / length;
  const V3 unit = scale(inverse, v);
  // (Where every length is positive, the mask would change nothing.)
  return hn::AllTrue(D(), ok) ? unit : zeroUnless(ok, unit);
}
HWY_INLINE V3 safeNormalize(const V3& v) {
  V length;
  return safeNormalize(v, length);
}

// log2 of a positive finite x (subnormals included): exponent plus log2 of the mantissa m in
// [√½, √2), log(m) = 2·atanh(t) = 2(t + t³/3 + t⁵/5 + t⁷/7 + t⁹/9), t = (m − 1)/(m + 1), |t| <
// 0.172 (the next term is below 4e-10 relative).
HWY_INLINE V log2Positive(V x) {
  const DI di;
  const M subnormal = x < splat(1.17549435e-38f);
  x = hn::IfThenElse(subnormal, x * splat(8388608.0f), x);  // × 2^23
  const VI bits = hn::BitCast(di, x);
  VI e = hn::ShiftRight<23>(bits) - hn::Set(di, 127);
  V m = hn::BitCast(D(), hn::Or(hn::And(bits, hn::Set(di, 0x007fffff)), hn::Set(di, 0x3f800000)));
  const M high = m > splat(1.41421356f);
  m = hn::IfThenElse(high, m * splat(0.5f), m);
  e = hn::IfThenElse(hn::RebindMask(di, high), e + hn::Set(di, 1), e);
  e = hn::IfThenElse(hn::RebindMask(di, subnormal), e - hn::Set(di, 23), e);
  const V t = (m - splat(1.0f)) / (m + splat(1.0f));
  const V t2 = t * t;
  V series = splat(1.0f / 9.0f);
  series = series * t2 + splat(1.0f / 7.0f);
  series = series * t2 + splat(1.0f / 5.0f);
  series = series * t2 + splat(1.0f / 3.0f);
  series = series * t2 + splat(1.0f);
  // 2/ln 2 = 2.88539008.
  return hn::ConvertTo(D(), e) + t * series * splat(2.88539008f);
}

// 2^z: z = i + f with i = round(z), |f| ≤ ½; 2^f by its Taylor series in u = f·ln 2 to the 7th
// power (error below 6e-9), times 2^i built in two halves so that results down to 2^-150
// (subnormal) and up to overflow (∞) come out right. NaN stays NaN.
HWY_INLINE V exp2(V z) {
  const DI di;
  const M nan = hn::IsNaN(z);
  z = hn::IfThenElse(z < splat(-151.0f), splat(-151.0f), z);
  z = hn::IfThenElse(z > splat(129.0f), splat(129.0f), z);
  const VI i = hn::NearestInt(z);
  const V u = (z - hn::ConvertTo(D(), i)) * splat(0.693147181f);
  V p = splat(1.0f / 5040.0f);
  p = p * u + splat(1.0f / 720.0f);
  p = p * u + splat(1.0f / 120.0f);
  p = p * u + splat(1.0f / 24.0f);
  p = p * u + splat(1.0f / 6.0f);
  p = p * u + splat(0.5f);
  p = p * u + splat(1.0f);
  p = p * u + splat(1.0f);
  const VI i1 = hn::ShiftRight<1>(i);  // arithmetic: floor(i / 2)
  const VI i2 = i - i1;
  auto pow2 = [&](const VI& k) {
    return hn::BitCast(D(), hn::ShiftLeft<23>(k + hn::Set(di, 127)));
  };
  return hn::IfThenElse(nan, z, p * pow2(i1) * pow2(i2));
}

// base^exponent for base ≥ 0 (or NaN) and exponent in [0, 128], with the spec's limit 0^0 = 1
// (shininess 0 means "no falloff"): 1 when exponent is 0, 0 for base 0, ∞ for base ∞.
// A whole exponent (the usual shininess and spot exponent) by repeated squaring: a few
// multiplications, each rounded once (at most 7 of them for exponents up to 128, and for 40 a
// relative error of a few float ulps against the ~1e-7·|exponent·log2 base| of exp2(log2)).
// The exponent's case is decided once per kernel call or plan (planPower), not at every power.
using PowerPlan = ShadePlan::Power;

HWY_INLINE V power(const V& base, const PowerPlan& plan) {
  if (plan.kind == PowerPlan::kOne) return splat(1.0f);
  if (plan.kind == PowerPlan::kWhole) {
    V square = base;
    for (unsigned t = plan.trailing; t != 0; --t) square = square * square;
    V r = square;  // the lowest set bit's power
    for (unsigned e = plan.rest; e != 0; e >>= 1) {
      square = square * square;
      if ((e & 1u) != 0) r = r * square;
    }
    return r;
  }
  const V zero = hn::Zero(D());
  const M positive = base > zero;
  const V safe = hn::IfThenElse(positive, base, splat(1.0f));
  V r = exp2(log2Positive(safe) * splat(plan.exponent));
  r = hn::IfThenElseZero(positive, r);
  r = hn::IfThenElse(hn::IsInf(base), base, r);
  return hn::IfThenElse(hn::IsNaN(base), base, r);
}

struct MaterialV {
  V4 ambient, diffuse, specular, emission;
  PowerPlan shininess;
};

HWY_INLINE MaterialV splatMaterial(const ShadePlan::Material& p) {
  return {splat4(p.ambient), splat4(p.diffuse), splat4(p.specular), splat4(p.emission),
          p.shininess};
}

MaterialV materialFor(const LightingState& s, Face side, const V4& color) {
  MaterialV m = splatMaterial(planMaterial(s.material(side)));
  applyColorMaterial(s.colorMaterial, side, color, m);
  return m;
}

// One light's factors and terms, every lane.
struct LightTerms {
  V distance, attenuation, spot, nDotL, specularDot, specularFactor;
  V visibility;  // set by the caller of evaluateLight (shadows), 1 without
  V3 ambient, diffuse, specular;
};

// A light's constant in lanes: its scalar (ShadePlan::Light) broadcast where it is used — an
// operand of the instruction that reads it under AVX-512, one load under AVX2. (Kept as vectors
// instead, 21 a light, every batch first stored them all: for the per-pixel rasterizer's
// batches of at most 64 fragments, 40 % of lights32's frame; session 39, docs/performance.md.)
HWY_INLINE V lanes(float f) {
  return splat(f);
}
HWY_INLINE V3 lanes(const glm::vec3& v) {
  return splat3(v);
}

// What a light's first part (lightHead) leaves for its second (lightTail).
struct LightHead {
  V s;             // attenuation × spot (1 in every lane where unscaled)
  M lit, facing;   // s ≠ 0; n⊙VP ≠ 0
  bool anyFacing;  // whether the specular power is computed (some lane faces, or kAllTerms)
};

// `eyeAtInfinity`: toEye is (0, 0, 1) in every lane (OpenGL's infinite viewer), so a
// directional light's half vector is the plan's (halfInfinite), not worked out per vertex.
// kUnscaled: the light is directional without a spot (the caller checks), so its attenuation
// and spot are 1 and so is their product s in every lane; 1·x = x exactly (−0, ∞ and NaN
// included), so the products by s are left out and every lane is lit: the same bits.
// A light is evaluated in two parts: lightHead, up to n⊙ĥ, and lightTail, the specular power
// and the terms. evaluateSide runs the heads of several lights and then their tails, so that
// the powers' chains of squarings (latency, each product waits for the last) of different
// lights are next to each other in the program and overlap (session 42, docs/performance.md);
// evaluateLight runs one light's two. Either way each lane sees the same operations.
template <bool kAllTerms, bool kUnscaled = false>
HWY_INLINE bool lightHead(const ShadePlan::Light& prep, const V3& p, const V3& n, const V3& toEye,
                          bool eyeAtInfinity, LightingVariant variant, LightTerms& c,
                          LightHead& h) {
  const V zero = hn::Zero(D());
  c.distance = zero;
  c.attenuation = splat(1.0f);
  c.spot = splat(1.0f);
  // (Set on every path: a head that returns false leaves its slot unread, which GCC cannot see.)
  c.nDotL = c.specularDot = c.specularFactor = zero;
  h.anyFacing = false;

  // VP: unit vector from the vertex to the light (GL 2.1 §2.14.1, homogeneous points: a light
  // with w ≠ 0 is the point (x/w, y/w, z/w); with w = 0 it is the direction (x, y, z)).
  V3 vp;
  if (kUnscaled || prep.directional) {
    vp = lanes(prep.direction);
  } else {
    const V3 toLight = sub(lanes(prep.point), p);
    vp = safeNormalize(toLight, c.distance);
    const V d = c.distance;
    const V denom = lanes(prep.constant) + lanes(prep.linear) * d + lanes(prep.quadratic) * d * d;
    c.attenuation = splat(1.0f) / denom;
    if (variant == LightingVariant::Textbook) {
      c.attenuation = hn::IfThenElse(splat(1.0f) < c.attenuation, splat(1.0f), c.attenuation);
    }
  }

  if (!kUnscaled && prep.spot) {
    // The spot applies to directional lights too (GL 2.1 §2.14.1: P_pli·V is then −VP).
    const V cosAngle = dot(vp, lanes(prep.minusSpotDirection));
    const M inCone = cosAngle >= lanes(prep.cosCutoff);
    c.spot = kAllTerms || !hn::AllFalse(D(), inCone)
                 ? hn::IfThenElseZero(inCone, power(max0(cosAngle), prep.spotExponent))
                 : zero;
  }

  // A light outside its cone contributes nothing, even where an unnormalized normal makes
  // (n·ĥ)^s overflow to infinity (0·∞ would otherwise be NaN).
  // (Without a spot, spot is 1 and attenuation · 1 is the attenuation, NaN included.)
  h.s = kUnscaled ? splat(1.0f) : prep.spot ? c.attenuation * c.spot : c.attenuation;
  h.lit = h.s != zero;
  h.facing = h.lit;
  if (!kUnscaled && !kAllTerms && hn::AllFalse(D(), h.lit)) return false;

  const V nDotVP = dot(n, vp);
  c.nDotL = max0(nDotVP);
  h.facing = c.nDotL != zero;
  h.anyFacing = kAllTerms || !hn::AllFalse(D(), h.facing);
  if (h.anyFacing) {
    if (variant == LightingVariant::OpenGL) {
      // Blinn's half vector ĥ
      const V3 hv = prep.directional && eyeAtInfinity ? lanes(prep.halfInfinite)
                                                      : safeNormalize(add(vp, toEye));
      c.specularDot = max0(dot(n, hv));
    } else {
      const V3 r = sub(scale(splat(2.0f) * nDotVP, n), vp);  // Phong's reflection vector R
      c.specularDot = max0(dot(r, toEye));
    }
  }
  return true;
}

// The rest of a light that lightHead found contributing: its terms, the light's products with
// the material times the vertex's factors (GL 2.1 §2.14.1's a_cm·a_cli etc. formed first, as
// Mesa's light products). `products`: the light's with this side's material, or null where the
// material tracks the vertex colours (then formed here, lane by lane: the same bits).
// (kTracked, a template argument: chosen per vertex, the choice cost more than it saved.)
template <bool kAllTerms, bool kUnscaled, bool kTracked>
HWY_INLINE void lightTail(const ShadePlan::Light& prep, const MaterialV& m,
                          const ShadePlan::Products* products, const LightHead& h, LightTerms& c) {
  if (h.anyFacing)
    c.specularFactor = hn::IfThenElseZero(h.facing, power(c.specularDot, m.shininess));
  V3 ambient, diffuse, specular;
  if constexpr (kTracked) {
    ambient = mul(rgb(m.ambient), lanes(prep.ambient));
    diffuse = mul(rgb(m.diffuse), lanes(prep.diffuse));
    specular = mul(rgb(m.specular), lanes(prep.specular));
  } else {
    ambient = lanes(products->ambient);
    diffuse = lanes(products->diffuse);
    specular = lanes(products->specular);
  }
  if constexpr (kUnscaled) {
    c.ambient = ambient;
    c.diffuse = scale(c.nDotL, diffuse);
    c.specular = scale(c.specularFactor, specular);
    return;
  }
  c.ambient = scale(h.s, ambient);
  c.diffuse = scale(h.s * c.nDotL, diffuse);
  c.specular = scale(h.s * c.specularFactor, specular);
  // (Where every lane is lit, the masks would change nothing.)
  if (kAllTerms || !hn::AllTrue(D(), h.lit)) {
    c.ambient = zeroUnless(h.lit, c.ambient);
    c.diffuse = zeroUnless(h.lit, c.diffuse);
    c.specular = zeroUnless(h.lit, c.specular);
  }
}

// One light's contribution at eye-space points p with normals n (already negated for the back).
// Powers and the half vector are skipped where no lane would use them (outside the spot cone,
// unlit, facing away): their lanes are zeroed by a mask anyway, so the bits are the same.
// kAllTerms computes every factor regardless, for explainShade.
// Returns false, leaving the terms unset, when no lane is lit (never with kAllTerms): the caller
// then adds zero instead of them.
template <bool kAllTerms>
HWY_INLINE bool evaluateLight(const ShadePlan::Light& prep, const MaterialV& m,
                              const ShadePlan::Products* products, const V3& p, const V3& n,
                              const V3& toEye, bool eyeAtInfinity, LightingVariant variant,
                              LightTerms& c) {
  LightHead h;
  if (!lightHead<kAllTerms>(prep, p, n, toEye, eyeAtInfinity, variant, c, h)) return false;
  if (products != nullptr) {
    lightTail<kAllTerms, false, false>(prep, m, products, h, c);
  } else {
    lightTail<kAllTerms, false, true>(prep, m, nullptr, h, c);
  }
  return true;
}

// Loads lanes [i, i + N) of a plane; past `count` the last element repeats (the lanes are
// computed and discarded).
// (The partial vector out of line: inlined, its 16 clamped indices were worked out at every
// vector, a tenth of a one-light batch.)
// On AVX2 and AVX-512 a masked load (which reads no lane past the mask) and the last element
// broadcast: the scalar loop's 16 stores, then a vector load of them, waited for the stores
// (session 42).
HWY_NOINLINE V loadTail(const float* plane, std::size_t i, std::size_t count) {
  const D d;
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
  const M valid = hn::FirstN(d, count - i);
  return hn::IfThenElse(valid, hn::MaskedLoad(valid, d, plane + i), hn::Set(d, plane[count - 1]));
#else
  HWY_ALIGN float buffer[hn::MaxLanes(d)];
  for (std::size_t k = 0; k < hn::Lanes(d); ++k) buffer[k] = plane[std::min(i + k, count - 1)];
  return hn::Load(d, buffer);
#endif
}
HWY_INLINE V loadPlane(const float* plane, float fallback, std::size_t i, std::size_t count) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  if (plane == nullptr) return hn::Set(d, fallback);
  if (i + lanes <= count) [[likely]]
    return hn::LoadU(d, plane + i);
  return loadTail(plane, i, count);
}

HWY_INLINE void storePlane(float* plane, const V& v, std::size_t i, std::size_t count) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  if (i + lanes <= count) {
    hn::StoreU(v, d, plane + i);
    return;
  }
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2  // (a masked store writes no lane past the mask)
  hn::BlendedStore(v, hn::FirstN(d, count - i), d, plane + i);
#else
  HWY_ALIGN float buffer[hn::MaxLanes(d)];
  hn::Store(v, d, buffer);
  for (std::size_t k = 0; i + k < count; ++k) plane[i + k] = buffer[k];
#endif
}

// The lights' visibility at lanes [i, i + N) (shadows): VertexBatch::visibility.
struct VisibilityIn {
  const float* const* planes = nullptr;
  std::size_t i = 0, count = 0;
  bool scalesAmbient = false;

  // Scales light `index`'s terms by its visibility (no change, not even a bit, without one).
  HWY_INLINE void apply(std::size_t index, LightTerms& c) const {
    c.visibility = splat(1.0f);
    if (planes == nullptr || planes[index] == nullptr) return;
    c.visibility = loadPlane(planes[index], 1.0f, i, count);
    c.diffuse = scale(c.visibility, c.diffuse);
    c.specular = scale(c.visibility, c.specular);
    if (scalesAmbient) c.ambient = scale(c.visibility, c.ambient);
  }
};

struct SideV {
  V3 sumPrimary, sumSecondary;
  V4 primary, secondary;
};

// One side's colours. `sink(i, terms)` receives every enabled light's terms (explainShade keeps
// them; the others pass a no-op, so all run this same code).
// The enabled lights, prepared (the first kPrepared of them; the rest on the fly).
struct PreparedLights {
  static constexpr std::size_t kPrepared = 64;
  // (Storage a batch does not initialize: only the enabled lights' slots are written.)
  union Slot {
    Slot() {}
    ShadePlan::Light light;
  };
  union ProductSlot {
    ProductSlot() {}
    ShadePlan::Products products;
  };
  Slot slots[kPrepared];
  ProductSlot frontSlots[kPrepared], backSlots[kPrepared];
  const ShadePlan::Light* lights = nullptr;  // a plan's, or the first `count` slots
  // Each light's products with the front and the back material (before colour material).
  const ShadePlan::Products* frontProducts = nullptr;
  const ShadePlan::Products* backProducts = nullptr;
  std::size_t count = 0;
  std::size_t rest = 0;  // where the lights after them start in LightingState::lights
  explicit PreparedLights(const LightingState& s) {
    rest = s.lights.size();
    const ShadePlan::Material front = planMaterial(s.material(Face::Front));
    const ShadePlan::Material back = planMaterial(s.material(Face::Back));
    for (std::size_t i = 0; i < s.lights.size(); ++i) {
      if (!s.lights[i].enabled()) continue;
      if (count == kPrepared) {
        rest = i;
        break;
      }
      slots[count].light = planLight(s.lights[i], i);
      frontSlots[count].products = planProducts(front, slots[count].light);
      backSlots[count].products = planProducts(back, slots[count].light);
      ++count;
    }
    lights = &slots[0].light;
    frontProducts = &frontSlots[0].products;
    backProducts = &backSlots[0].products;
  }
  // From a plan of s: its lights as they are (no square root or division per batch, nor a copy).
  PreparedLights(const LightingState& s, const ShadePlan& plan)
      : lights(plan.lights.data()),
        frontProducts(plan.frontProducts.data()),
        backProducts(plan.backProducts.data()),
        count(plan.lights.size()),
        rest(s.lights.size()) {
    // (rebuild keeps them in step; a plan edited by hand might not.)
    assert(plan.frontProducts.size() == count && plan.backProducts.size() == count);
  }
  PreparedLights(const PreparedLights&) = delete;
  // The products of `side`'s material, or null where the colour material tracks it (the
  // kernels then form them from the vertex colours).
  const ShadePlan::Products* products(const LightingState& s, Face side) const {
    if (tracksSide(s.colorMaterial, side)) return nullptr;
    return side == Face::Back ? backProducts : frontProducts;
  }
};

// How many lights evaluateSide takes through their heads before their tails.
constexpr std::size_t kLightGroup = 4;

// What the production kernel passes: no term is kept, so evaluateLight may skip unused ones.
struct NoSink {
  void operator()(std::size_t, const LightTerms&) const {}
};

// `viewer`: the unit direction toward each lane's viewer, or null for OpenGL's.
// `products`: PreparedLights::products of the side (null where its colours are tracked, and
// then kTracked).
template <bool kTracked, class Sink>
HWY_INLINE SideV evaluateSide(const LightingState& s, const PreparedLights& lights,
                              const MaterialV& m, const ShadePlan::Products* products, const V3& p,
                              const V3& n, LightingVariant variant, const VisibilityIn& visibility,
                              const V3* viewer, Sink&& sink) {
  const V zero = hn::Zero(D());
  SideV e;
  const bool separate = s.model.colorControl == ColorControl::SeparateSpecularColor;
  e.sumPrimary = add(rgb(m.emission), mul(rgb(m.ambient), splat3(glm::vec3(s.model.ambient()))));
  e.sumSecondary = {zero, zero, zero};
  // The viewer direction: towards the eye-space origin, or (0,0,1) for the infinite viewer
  // (unless the caller gives each lane's).
  const V3 toEye = viewer != nullptr     ? *viewer
                   : s.model.localViewer ? safeNormalize(neg(p))
                                         : V3{zero, zero, splat(1.0f)};
  const bool eyeAtInfinity = viewer == nullptr && !s.model.localViewer;
  // The lights go through lightHead and lightTail in groups: the group's every head, then its
  // every tail in order, each added to the sums as it is done (the sums' order is the lights').
  // (head and tail inlined: called, `one` — a light's whole evaluation before session 42 — kept
  // the sums in memory, the closure, and reread p, n and the material through references.)
  constexpr bool kAllTerms = !std::is_same_v<std::decay_t<Sink>, NoSink>;
  struct Slot {
    LightTerms c;
    LightHead h;
    bool unscaled, contributes;
  };
  auto head = [&](const ShadePlan::Light& prep, Slot& l) LIGHTLAB_KERNEL_INLINE {
    l.unscaled = prep.directional && !prep.spot;
    l.contributes =
        l.unscaled ? lightHead<kAllTerms, true>(prep, p, n, toEye, eyeAtInfinity, variant, l.c, l.h)
                   : lightHead<kAllTerms>(prep, p, n, toEye, eyeAtInfinity, variant, l.c, l.h);
  };
  // `formed`: std::true_type where the products are formed in the lanes (from m).
  auto tail = [&](const ShadePlan::Light& prep, const ShadePlan::Products* product, Slot& l,
                  auto formed) LIGHTLAB_KERNEL_INLINE {
    constexpr bool kFormed = decltype(formed)::value;
    if (l.contributes) {
      LightTerms& c = l.c;
      if (l.unscaled) {
        lightTail<kAllTerms, true, kFormed>(prep, m, product, l.h, c);
      } else {
        lightTail<kAllTerms, false, kFormed>(prep, m, product, l.h, c);
      }
      visibility.apply(prep.index, c);
      e.sumPrimary = add(e.sumPrimary, add(c.ambient, c.diffuse));
      if (separate) {
        e.sumSecondary = add(e.sumSecondary, c.specular);
      } else {
        e.sumPrimary = add(e.sumPrimary, c.specular);
      }
      sink(prep.index, c);
    } else {
      // Every term is zero: the sums as adding them would leave them (x + 0, as −0 + 0 = +0).
      const V3 none{zero, zero, zero};
      e.sumPrimary = add(e.sumPrimary, none);
      if (separate) e.sumSecondary = add(e.sumSecondary, none);
    }
  };
  // kLightGroup lights at a time, then what is left one at a time.
  std::size_t k = 0;
  for (; k + kLightGroup <= lights.count; k += kLightGroup) {
    Slot l[kLightGroup];
#pragma GCC unroll 16
    for (std::size_t j = 0; j < kLightGroup; ++j) head(lights.lights[k + j], l[j]);
#pragma GCC unroll 16
    for (std::size_t j = 0; j < kLightGroup; ++j) {
      tail(lights.lights[k + j], kTracked ? nullptr : products + k + j, l[j],
           std::bool_constant<kTracked>{});
    }
  }
  for (; k < lights.count; ++k) {
    Slot l0;
    head(lights.lights[k], l0);
    tail(lights.lights[k], kTracked ? nullptr : products + k, l0, std::bool_constant<kTracked>{});
  }
  // The lights past PreparedLights::kPrepared: their products formed in the lanes (from the
  // splatted material where it is not tracked: the same bits as the plan's).
  for (std::size_t i = lights.rest; i < s.lights.size(); ++i) {
    if (!s.lights[i].enabled()) continue;
    const ShadePlan::Light prep = planLight(s.lights[i], i);
    Slot l0;
    head(prep, l0);
    tail(prep, nullptr, l0, std::true_type{});
  }
  e.primary = {clamp01(e.sumPrimary.x), clamp01(e.sumPrimary.y), clamp01(e.sumPrimary.z),
               clamp01(m.diffuse.w)};
  e.secondary = separate ? V4{clamp01(e.sumSecondary.x), clamp01(e.sumSecondary.y),
                              clamp01(e.sumSecondary.z), zero}
                         : V4{zero, zero, zero, zero};
  return e;
}

HWY_INLINE void storeColors(const ColorPlanes& planes, const V4& c, std::size_t i,
                            std::size_t count) {
  if (planes.r == nullptr) return;
  storePlane(planes.r, c.x, i, count);
  storePlane(planes.g, c.y, i, count);
  storePlane(planes.b, c.z, i, count);
  storePlane(planes.a, c.w, i, count);
}

struct Inputs {
  V3 p, n;
  V4 color;
};

HWY_INLINE Inputs loadInputs(const VertexBatch& in, std::size_t i) {
  const std::size_t n = in.count;
  const glm::vec4& c = kDefaultVertexColor;
  return {
      {loadPlane(in.px, 0.0f, i, n), loadPlane(in.py, 0.0f, i, n), loadPlane(in.pz, 0.0f, i, n)},
      {loadPlane(in.nx, 0.0f, i, n), loadPlane(in.ny, 0.0f, i, n), loadPlane(in.nz, 0.0f, i, n)},
      {loadPlane(in.r, c.r, i, n), loadPlane(in.r ? in.g : nullptr, c.g, i, n),
       loadPlane(in.r ? in.b : nullptr, c.b, i, n), loadPlane(in.r ? in.a : nullptr, c.a, i, n)}};
}

// `plan`: a ShadePlan of s, or null to work its constants out here.
void ShadeBatchKernel(const LightingState& s, const ShadePlan* plan, const VertexBatch& in,
                      const ViewerPlanes& viewers, const ShadedBatch& out,
                      LightingVariant variant) {
  const std::size_t lanes = hn::Lanes(D());
  const PreparedLights lights = plan != nullptr ? PreparedLights(s, *plan) : PreparedLights(s);
  const bool wantBack = out.back.r != nullptr || out.backSecondary.r != nullptr;
  const bool backSide = s.model.twoSide && wantBack;
  // OpenGL colours back-facing polygons with the front colour when two-side is off.
  const bool frontSide =
      out.front.r != nullptr || out.frontSecondary.r != nullptr || (wantBack && !backSide);
  // A side's material, the same for every batch unless the colour material tracks the vertex
  // colours on it.
  const bool frontTracked = tracksSide(s.colorMaterial, Face::Front);
  const bool backTracked = tracksSide(s.colorMaterial, Face::Back);
  const V zero = hn::Zero(D());
  const V4 unused{zero, zero, zero, zero};
  // (Built in place: a lambda returning either copied the kilobyte of vectors, 4 % of a
  // per-pixel batch.)
  MaterialV frontFixed =
      plan != nullptr ? splatMaterial(plan->front) : materialFor(s, Face::Front, unused);
  MaterialV backFixed =
      plan != nullptr ? splatMaterial(plan->back) : materialFor(s, Face::Back, unused);
  if (plan != nullptr) {
    applyColorMaterial(s.colorMaterial, Face::Front, unused, frontFixed);
    applyColorMaterial(s.colorMaterial, Face::Back, unused, backFixed);
  }
  MaterialV frontTracking, backTracking;  // set before use where tracked
  const ShadePlan::Products* const frontProducts = lights.products(s, Face::Front);
  const ShadePlan::Products* const backProducts = lights.products(s, Face::Back);
  for (std::size_t i = 0; i < in.count; i += lanes) {
    const Inputs x = loadInputs(in, i);
    const VisibilityIn visibility{in.visibility, i, in.count, in.visibilityScalesAmbient};
    V3 viewerLanes;
    const V3* viewer = nullptr;
    if (viewers.x != nullptr) {
      viewerLanes = {loadPlane(viewers.x, 0.0f, i, in.count),
                     loadPlane(viewers.y, 0.0f, i, in.count),
                     loadPlane(viewers.z, 1.0f, i, in.count)};
      viewer = &viewerLanes;
    }
    // (evaluateSide<kTracked> chosen at each call: a helper returning either one, inlined,
    // made 8 mixed lights 22 → 26 µs.)
    if (frontSide) {
      if (frontTracked) frontTracking = materialFor(s, Face::Front, x.color);
      const SideV front = frontTracked
                              ? evaluateSide<true>(s, lights, frontTracking, nullptr, x.p, x.n,
                                                   variant, visibility, viewer, NoSink{})
                              : evaluateSide<false>(s, lights, frontFixed, frontProducts, x.p, x.n,
                                                    variant, visibility, viewer, NoSink{});
      storeColors(out.front, front.primary, i, in.count);
      storeColors(out.frontSecondary, front.secondary, i, in.count);
      if (!backSide) {
        storeColors(out.back, front.primary, i, in.count);
        storeColors(out.backSecondary, front.secondary, i, in.count);
      }
    }
    if (backSide) {
      if (backTracked) backTracking = materialFor(s, Face::Back, x.color);
      const SideV back = backTracked
                             ? evaluateSide<true>(s, lights, backTracking, nullptr, x.p, neg(x.n),
                                                  variant, visibility, viewer, NoSink{})
                             : evaluateSide<false>(s, lights, backFixed, backProducts, x.p,
                                                   neg(x.n), variant, visibility, viewer, NoSink{});
      storeColors(out.back, back.primary, i, in.count);
      storeColors(out.backSecondary, back.secondary, i, in.count);
    }
  }
}

// shadeShares: the equation's sum kept split by light (shade.h), one side, unclamped.
void SharesKernel(const LightingState& s, const VertexBatch& in, Face side, bool scalesAmbient,
                  const ShareOutput& out, LightingVariant variant) {
  const std::size_t lanes = hn::Lanes(D());
  const bool back = side == Face::Back && s.model.twoSide;
  const Face lit = back ? Face::Back : Face::Front;
  const bool tracked = tracksSide(s.colorMaterial, lit);
  const bool separate = s.model.colorControl == ColorControl::SeparateSpecularColor;
  const V zero = hn::Zero(D());
  const V3 none{zero, zero, zero};
  const MaterialV fixed = materialFor(s, lit, V4{zero, zero, zero, zero});
  const V3 globalAmbient = splat3(glm::vec3(s.model.ambient()));
  const PreparedLights lights(s);
  const ShadePlan::Products* const products = lights.products(s, lit);
  auto store3 = [&](std::span<float* const> planes, std::size_t light, const V3& c, std::size_t i) {
    storePlane(planes[3 * light], c.x, i, in.count);
    storePlane(planes[3 * light + 1], c.y, i, in.count);
    storePlane(planes[3 * light + 2], c.z, i, in.count);
  };
  for (std::size_t i = 0; i < in.count; i += lanes) {
    const Inputs x = loadInputs(in, i);
    const MaterialV m = tracked ? materialFor(s, lit, x.color) : fixed;
    const V3 n = back ? neg(x.n) : x.n;
    const V3 toEye = s.model.localViewer ? safeNormalize(neg(x.p)) : V3{zero, zero, splat(1.0f)};
    V3 base = add(rgb(m.emission), mul(rgb(m.ambient), globalAmbient));
    auto one = [&](const ShadePlan::Light& prep, const ShadePlan::Products* product) {
      LightTerms c;
      V3 share = none, secondary = none;
      if (evaluateLight<false>(prep, m, product, x.p, n, toEye, !s.model.localViewer, variant, c)) {
        if (scalesAmbient) {
          share = add(c.ambient, c.diffuse);
        } else {
          base = add(base, c.ambient);
          share = c.diffuse;
        }
        if (separate) {
          secondary = c.specular;
        } else {
          share = add(share, c.specular);
        }
      }
      store3(out.light, prep.index, share, i);
      if (separate) store3(out.lightSecondary, prep.index, secondary, i);
    };
    for (std::size_t k = 0; k < lights.count; ++k) {
      one(lights.lights[k], products != nullptr ? products + k : nullptr);
    }
    for (std::size_t k = lights.rest; k < s.lights.size(); ++k) {
      if (s.lights[k].enabled()) one(planLight(s.lights[k], k), nullptr);
    }
    storePlane(out.base.r, base.x, i, in.count);
    storePlane(out.base.g, base.y, i, in.count);
    storePlane(out.base.b, base.z, i, in.count);
    storePlane(out.base.a, clamp01(m.diffuse.w), i, in.count);
  }
}

glm::vec3 lane0(const V3& v) {
  return {hn::GetLane(v.x), hn::GetLane(v.y), hn::GetLane(v.z)};
}
glm::vec4 lane0(const V4& v) {
  return {hn::GetLane(v.x), hn::GetLane(v.y), hn::GetLane(v.z), hn::GetLane(v.w)};
}

// explainShade: the same evaluation for the vertex in lane 0, every term kept.
void ExplainKernel(const LightingState& s, const VertexBatch& in, LightingVariant variant,
                   ShadeBreakdown& out) {
  const Inputs x = loadInputs(in, 0);
  const PreparedLights lights(s);
  const VisibilityIn visibility{in.visibility, 0, in.count, in.visibilityScalesAmbient};
  auto explainSide = [&](Face side, const V3& n) {
    SideBreakdown b;
    b.normal = lane0(n);
    const glm::vec4 color{hn::GetLane(x.color.x), hn::GetLane(x.color.y), hn::GetLane(x.color.z),
                          hn::GetLane(x.color.w)};
    b.material = effectiveMaterial(s, side, color);
    const MaterialV m = materialFor(s, side, x.color);
    b.emission = lane0(rgb(m.emission));
    b.globalAmbient = lane0(mul(rgb(m.ambient), splat3(glm::vec3(s.model.ambient()))));
    auto sink = [&](std::size_t i, const LightTerms& c) {
      LightContribution l;
      l.index = i;
      l.directional = s.lights[i].isDirectional();
      l.distance = hn::GetLane(c.distance);
      l.attenuation = hn::GetLane(c.attenuation);
      l.spot = hn::GetLane(c.spot);
      l.nDotL = hn::GetLane(c.nDotL);
      l.specularDot = hn::GetLane(c.specularDot);
      l.specularFactor = hn::GetLane(c.specularFactor);
      l.visibility = hn::GetLane(c.visibility);
      l.ambient = lane0(c.ambient);
      l.diffuse = lane0(c.diffuse);
      l.specular = lane0(c.specular);
      b.lights.push_back(l);
    };
    const ShadePlan::Products* const products = lights.products(s, side);
    const SideV e = products == nullptr ? evaluateSide<true>(s, lights, m, nullptr, x.p, n, variant,
                                                             visibility, nullptr, sink)
                                        : evaluateSide<false>(s, lights, m, products, x.p, n,
                                                              variant, visibility, nullptr, sink);
    b.sumPrimary = lane0(e.sumPrimary);
    b.sumSecondary = lane0(e.sumSecondary);
    b.colors.primary = lane0(e.primary);
    b.colors.secondary = lane0(e.secondary);
    return b;
  };
  out.front = explainSide(Face::Front, x.n);
  if (s.model.twoSide) out.back = explainSide(Face::Back, neg(x.n));
}

}  // namespace HWY_NAMESPACE
}  // namespace lightlab
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace lightlab {
HWY_EXPORT(ShadeBatchKernel);
HWY_EXPORT(ExplainKernel);
HWY_EXPORT(SharesKernel);

namespace {
// One vertex as a batch of one.
struct OneVertex {
  float p[3], n[3], c[4];
  OneVertex(const glm::vec3& pEye, const glm::vec3& nEye, const glm::vec4& color)
      : p{pEye.x, pEye.y, pEye.z},
        n{nEye.x, nEye.y, nEye.z},
        c{color.r, color.g, color.b, color.a} {}
  VertexBatch batch() const {
    return {1, &p[0], &p[1], &p[2], &n[0], &n[1], &n[2], &c[0], &c[1], &c[2], &c[3]};
  }
};

// A LightVisibility as VertexBatch planes of one vertex: a pointer per light of the state.
class OneVisibility {
 public:
  OneVisibility(const LightingState& state, const LightVisibility& v) {
    if (v.perLight.empty()) return;
    planes_.assign(state.lights.size(), nullptr);
    for (std::size_t i = 0; i < planes_.size() && i < v.perLight.size(); ++i) {
      planes_[i] = &v.perLight[i];
    }
  }
  void into(VertexBatch& batch, const LightVisibility& v) const {
    if (planes_.empty()) return;
    batch.visibility = planes_.data();
    batch.visibilityScalesAmbient = v.scalesAmbient;
  }

 private:
  std::vector<const float*> planes_;
};
}  // namespace

MaterialColors effectiveMaterial(const LightingState& state, Face side, const glm::vec4& color) {
  const Material& mat = state.material(side);
  MaterialColors m{mat.ambient(), mat.diffuse(), mat.specular(), mat.emission(), mat.shininess()};
  applyColorMaterial(state.colorMaterial, side, color, m);
  return m;
}

ShadeResult shade(const LightingState& state, const glm::vec3& pEye, const glm::vec3& nEye,
                  const glm::vec4& color, LightingVariant variant,
                  const LightVisibility& visibility) {
  const OneVertex v(pEye, nEye, color);
  VertexBatch batch = v.batch();
  const OneVisibility visibilityPlanes(state, visibility);
  visibilityPlanes.into(batch, visibility);
  float out[16];
  auto planes = [&](int k) { return ColorPlanes{&out[k], &out[k + 1], &out[k + 2], &out[k + 3]}; };
  HWY_DYNAMIC_DISPATCH(ShadeBatchKernel)
  (state, nullptr, batch, ViewerPlanes{}, {planes(0), planes(4), planes(8), planes(12)}, variant);
  auto color4 = [&](int k) { return glm::vec4(out[k], out[k + 1], out[k + 2], out[k + 3]); };
  return {{color4(0), color4(8)}, {color4(4), color4(12)}};
}

ShadeBreakdown explainShade(const LightingState& state, const glm::vec3& pEye,
                            const glm::vec3& nEye, const glm::vec4& color, LightingVariant variant,
                            const LightVisibility& visibility) {
  const OneVertex v(pEye, nEye, color);
  VertexBatch batch = v.batch();
  const OneVisibility visibilityPlanes(state, visibility);
  visibilityPlanes.into(batch, visibility);
  ShadeBreakdown out;
  HWY_DYNAMIC_DISPATCH(ExplainKernel)(state, batch, variant, out);
  return out;
}

void shadeBatch(const LightingState& state, const VertexBatch& in, const ShadedBatch& out,
                LightingVariant variant) {
  if (in.count == 0) return;
  HWY_DYNAMIC_DISPATCH(ShadeBatchKernel)(state, nullptr, in, ViewerPlanes{}, out, variant);
}

void ShadePlan::rebuild(const LightingState& state) {
  lights.clear();
  for (std::size_t i = 0; i < state.lights.size(); ++i) {
    if (state.lights[i].enabled()) lights.push_back(planLight(state.lights[i], i));
  }
  front = planMaterial(state.material(Face::Front));
  back = planMaterial(state.material(Face::Back));
  frontProducts.clear();
  backProducts.clear();
  for (const Light& l : lights) {
    frontProducts.push_back(planProducts(front, l));
    backProducts.push_back(planProducts(back, l));
  }
}

void shadeBatch(const LightingState& state, const ShadePlan& plan, const VertexBatch& in,
                const ShadedBatch& out, LightingVariant variant) {
  if (in.count == 0) return;
  HWY_DYNAMIC_DISPATCH(ShadeBatchKernel)(state, &plan, in, ViewerPlanes{}, out, variant);
}

void shadeBatchFromViewers(const LightingState& state, const VertexBatch& in,
                           const ViewerPlanes& viewers, const ShadedBatch& out,
                           LightingVariant variant) {
  if (in.count == 0) return;
  HWY_DYNAMIC_DISPATCH(ShadeBatchKernel)(state, nullptr, in, viewers, out, variant);
}

void shadeShares(const LightingState& state, const VertexBatch& in, Face side, bool scalesAmbient,
                 const ShareOutput& out, LightingVariant variant) {
  const std::size_t planes = 3 * state.lights.size();
  const bool separate = state.model.colorControl == ColorControl::SeparateSpecularColor;
  if (out.light.size() < planes || (separate && out.lightSecondary.size() < planes)) {
    throw std::invalid_argument("shadeShares: need 3 share planes per light (" +
                                std::to_string(planes) + ")");
  }
  if (in.count == 0) return;
  HWY_DYNAMIC_DISPATCH(SharesKernel)(state, in, side, scalesAmbient, out, variant);
}

PointShares shadeShares(const LightingState& state, const glm::vec3& pEye, const glm::vec3& nEye,
                        const glm::vec4& color, Face side, bool scalesAmbient,
                        LightingVariant variant) {
  const OneVertex v(pEye, nEye, color);
  const std::size_t n = state.lights.size();
  PointShares r;
  r.light.assign(n, glm::vec3(0.0f));
  r.lightSecondary.assign(n, glm::vec3(0.0f));
  std::vector<float*> light(3 * n), secondary(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      light[3 * i + c] = &r.light[i][c];
      secondary[3 * i + c] = &r.lightSecondary[i][c];
    }
  }
  const ShareOutput out{{&r.base.r, &r.base.g, &r.base.b, &r.base.a}, light, secondary};
  HWY_DYNAMIC_DISPATCH(SharesKernel)(state, v.batch(), side, scalesAmbient, out, variant);
  return r;
}

SideColors combineShares(const PointShares& shares, std::span<const float> visibility,
                         bool separateSpecular) {
  // As the kernel's clamp01: NaN becomes 0.
  auto clamp01 = [](float x) { return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f; };
  glm::vec3 primary(shares.base), secondary(0.0f);
  for (std::size_t i = 0; i < shares.light.size(); ++i) {
    const float v = i < visibility.size() ? visibility[i] : 1.0f;
    primary += v * shares.light[i];
    if (separateSpecular && i < shares.lightSecondary.size()) {
      secondary += v * shares.lightSecondary[i];
    }
  }
  SideColors out;
  out.primary = {clamp01(primary.r), clamp01(primary.g), clamp01(primary.b), shares.base.a};
  if (separateSpecular) {
    out.secondary = {clamp01(secondary.r), clamp01(secondary.g), clamp01(secondary.b), 0.0f};
  }
  return out;
}

}  // namespace lightlab
#endif  // HWY_ONCE
