// The lighting equation, GL 2.1 §2.14.1:
//   c = e_cm + a_cm·a_cs + Σ_i att_i · spot_i · (a_cm·a_cli + (n⊙VP)·d_cm·d_cli
//                                               + f_i·(n⊙ĥ)^s·s_cm·s_cli)
// with x⊙y = max(x·y, 0) and f_i = 1 when n⊙VP ≠ 0. Evaluated in float, as Mesa does.
#include "lightlab/lighting/shade.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace lightlab {
namespace {

// Clamps to [0,1]; NaN becomes 0 so a degenerate input never yields a NaN colour.
float clamp01(float v) {
  return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}
glm::vec4 clamp01(const glm::vec4& v) {
  return {clamp01(v.x), clamp01(v.y), clamp01(v.z), clamp01(v.w)};
}

// Unit vector along v, or zero for a zero (or non-finite-length) vector.
glm::vec3 safeNormalize(const glm::vec3& v) {
  const float len = glm::length(v);
  return len > 0.0f ? v / len : glm::vec3(0.0f);
}

// The specular power with the spec's limit 0^0 = 1 (shininess 0 means "no falloff"):
// std::pow already returns 1 for pow(x, 0), including x = 0.
float specularPower(float base, float exponent) {
  return std::pow(base, exponent);
}

struct Evaluated {
  glm::vec3 sumPrimary{0.0f};
  glm::vec3 sumSecondary{0.0f};
  SideColors colors;
};

// One light's contribution at eye-space point p with normal n (already negated for the back).
LightContribution evaluateLight(const Light& light, std::size_t index, const MaterialColors& m,
                                const glm::vec3& p, const glm::vec3& n, bool localViewer,
                                LightingVariant variant) {
  LightContribution c;
  c.index = index;
  c.directional = light.isDirectional();
  const glm::vec4& lp = light.position();

  // VP: unit vector from the vertex to the light (GL 2.1 §2.14.1, homogeneous points: a light
  // with w ≠ 0 is the point (x/w, y/w, z/w); with w = 0 it is the direction (x, y, z)).
  glm::vec3 vp;
  if (c.directional) {
    vp = safeNormalize(glm::vec3(lp));
  } else {
    const glm::vec3 toLight = glm::vec3(lp) / lp.w - p;
    c.distance = glm::length(toLight);
    vp = c.distance > 0.0f ? toLight / c.distance : glm::vec3(0.0f);
    const float denom = light.constantAttenuation() + light.linearAttenuation() * c.distance +
                        light.quadraticAttenuation() * c.distance * c.distance;
    c.attenuation = 1.0f / denom;
    if (variant == LightingVariant::Textbook) c.attenuation = std::min(c.attenuation, 1.0f);
  }

  if (light.isSpot()) {
    // The spot applies to directional lights too (GL 2.1 §2.14.1: P_pli·V is then −VP).
    const float cosAngle = glm::dot(-vp, safeNormalize(light.spotDirection()));
    c.spot = cosAngle >= light.cosSpotCutoff()
                 ? specularPower(std::max(cosAngle, 0.0f), light.spotExponent())
                 : 0.0f;
  }

  c.nDotL = std::max(glm::dot(n, vp), 0.0f);
  // The viewer direction: towards the eye-space origin, or (0,0,1) for the infinite viewer.
  const glm::vec3 toEye = localViewer ? safeNormalize(-p) : glm::vec3(0.0f, 0.0f, 1.0f);
  if (variant == LightingVariant::OpenGL) {
    const glm::vec3 h = safeNormalize(vp + toEye);  // Blinn's half vector ĥ
    c.specularDot = std::max(glm::dot(n, h), 0.0f);
  } else {
    const glm::vec3 r = 2.0f * glm::dot(n, vp) * n - vp;  // Phong's reflection vector R
    c.specularDot = std::max(glm::dot(r, toEye), 0.0f);
  }
  c.specularFactor = c.nDotL != 0.0f ? specularPower(c.specularDot, m.shininess) : 0.0f;

  const float scale = c.attenuation * c.spot;
  // A light outside its cone contributes nothing, even where an unnormalized normal makes
  // (n·ĥ)^s overflow to infinity (0·∞ would otherwise be NaN).
  if (scale == 0.0f) return c;
  c.ambient = scale * glm::vec3(m.ambient) * glm::vec3(light.ambient());
  c.diffuse = scale * c.nDotL * glm::vec3(m.diffuse) * glm::vec3(light.diffuse());
  c.specular = scale * c.specularFactor * glm::vec3(m.specular) * glm::vec3(light.specular());
  return c;
}

// One side's colours. `sink` receives every enabled light's contribution (explainShade keeps
// them; shade passes a no-op, so both run this same code).
template <class Sink>
Evaluated evaluateSide(const LightingState& s, const MaterialColors& m, const glm::vec3& p,
                       const glm::vec3& n, LightingVariant variant, Sink&& sink) {
  Evaluated e;
  const bool separate = s.model.colorControl == ColorControl::SeparateSpecularColor;
  e.sumPrimary = glm::vec3(m.emission) + glm::vec3(m.ambient) * glm::vec3(s.model.ambient());
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const Light& light = s.lights[i];
    if (!light.enabled()) continue;
    const LightContribution c = evaluateLight(light, i, m, p, n, s.model.localViewer, variant);
    e.sumPrimary += c.ambient + c.diffuse;
    (separate ? e.sumSecondary : e.sumPrimary) += c.specular;
    sink(c);
  }
  e.colors.primary = clamp01(glm::vec4(e.sumPrimary, m.diffuse.a));
  e.colors.secondary = separate ? clamp01(glm::vec4(e.sumSecondary, 0.0f)) : glm::vec4(0.0f);
  return e;
}

struct NoSink {
  void operator()(const LightContribution&) const {}
};

}  // namespace

MaterialColors effectiveMaterial(const LightingState& state, Face side, const glm::vec4& color) {
  const Material& mat = state.material(side);
  MaterialColors m{mat.ambient(), mat.diffuse(), mat.specular(), mat.emission(), mat.shininess()};
  const ColorMaterial& cm = state.colorMaterial;
  if (cm.enabled && (cm.face == Face::FrontAndBack || cm.face == side)) {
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
  return m;
}

ShadeResult shade(const LightingState& state, const glm::vec3& pEye, const glm::vec3& nEye,
                  const glm::vec4& color, LightingVariant variant) {
  ShadeResult r;
  r.front = evaluateSide(state, effectiveMaterial(state, Face::Front, color), pEye, nEye, variant,
                         NoSink{})
                .colors;
  r.back = state.model.twoSide ? evaluateSide(state, effectiveMaterial(state, Face::Back, color),
                                              pEye, -nEye, variant, NoSink{})
                                     .colors
                               : r.front;
  return r;
}

ShadeBreakdown explainShade(const LightingState& state, const glm::vec3& pEye,
                            const glm::vec3& nEye, const glm::vec4& color,
                            LightingVariant variant) {
  auto explainSide = [&](Face side, const glm::vec3& n) {
    SideBreakdown b;
    b.normal = n;
    b.material = effectiveMaterial(state, side, color);
    b.emission = glm::vec3(b.material.emission);
    b.globalAmbient = glm::vec3(b.material.ambient) * glm::vec3(state.model.ambient());
    const Evaluated e = evaluateSide(state, b.material, pEye, n, variant,
                                     [&](const LightContribution& c) { b.lights.push_back(c); });
    b.sumPrimary = e.sumPrimary;
    b.sumSecondary = e.sumSecondary;
    b.colors = e.colors;
    return b;
  };
  ShadeBreakdown out;
  out.front = explainSide(Face::Front, nEye);
  if (state.model.twoSide) out.back = explainSide(Face::Back, -nEye);
  return out;
}

void shadeBatch(const LightingState& state, const VertexBatch& in, const ShadedBatch& out,
                LightingVariant variant) {
  auto store = [](const ColorPlanes& planes, std::size_t i, const glm::vec4& c) {
    if (planes.r == nullptr) return;
    planes.r[i] = c.r;
    planes.g[i] = c.g;
    planes.b[i] = c.b;
    planes.a[i] = c.a;
  };
  const bool hasColor = in.r != nullptr;
  for (std::size_t i = 0; i < in.count; ++i) {
    const glm::vec3 p(in.px[i], in.py[i], in.pz[i]);
    const glm::vec3 n(in.nx[i], in.ny[i], in.nz[i]);
    const glm::vec4 c =
        hasColor ? glm::vec4(in.r[i], in.g[i], in.b[i], in.a[i]) : kDefaultVertexColor;
    const ShadeResult r = shade(state, p, n, c, variant);
    store(out.front, i, r.front.primary);
    store(out.back, i, r.back.primary);
    store(out.frontSecondary, i, r.front.secondary);
    store(out.backSecondary, i, r.back.secondary);
  }
}

}  // namespace lightlab
