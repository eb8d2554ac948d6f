#include "lightlab/global/sampling.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "lightlab/lighting/shade.h"

namespace lightlab::global {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30u)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27u)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31u);
}

Pcg32 sampleRng(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample) {
  return Pcg32(mix64(seed ^ mix64(pixel)), mix64(sample ^ (seed << 1u)));
}

Basis::Basis(const glm::vec3& normal) : n(normal) {
  // Duff, Burgess, Christensen, Hery, Kensler, Liani & Villemin, "Building an Orthonormal Basis,
  // Revisited" (JCGT 2017).
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float xy = n.x * n.y * a;
  t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * xy, -sign * n.x);
  b = glm::vec3(xy, sign + n.y * n.y * a, -n.y);
}

glm::vec3 Basis::toLocal(const glm::vec3& v) const {
  return {glm::dot(v, t), glm::dot(v, b), glm::dot(v, n)};
}

glm::vec2 concentricDisc(glm::vec2 u) {
  const glm::vec2 o = 2.0f * u - 1.0f;
  if (o.x == 0.0f && o.y == 0.0f) return glm::vec2(0.0f);
  float r, theta;
  if (std::abs(o.x) > std::abs(o.y)) {
    r = o.x;
    theta = kPi / 4.0f * (o.y / o.x);
  } else {
    r = o.y;
    theta = kPi / 2.0f - kPi / 4.0f * (o.x / o.y);
  }
  return r * glm::vec2(std::cos(theta), std::sin(theta));
}

glm::vec3 cosineHemisphere(glm::vec2 u) {
  const glm::vec2 d = concentricDisc(u);
  const float z = std::sqrt(std::max(0.0f, 1.0f - d.x * d.x - d.y * d.y));
  return {d.x, d.y, z};
}

glm::vec3 uniformSphere(glm::vec2 u) {
  const float z = 1.0f - 2.0f * u.x;
  const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  const float phi = 2.0f * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

glm::vec3 uniformTriangle(glm::vec2 u) {
  const float s = std::sqrt(u.x);
  const float w1 = s * (1.0f - u.y), w2 = s * u.y;
  return {1.0f - w1 - w2, w1, w2};
}

float EyeLight::attenuation(float d) const {
  if (directional) return 1.0f;
  const float denom = k0 + k1 * d + k2 * d * d;
  return denom > 0.0f ? 1.0f / denom : 0.0f;
}

float EyeLight::spotFactor(const glm::vec3& fromLight) const {
  if (!spot) return 1.0f;
  const float c = glm::dot(fromLight, spotDirection);
  if (!(c >= cosCutoff)) return 0.0f;
  return spotExponent == 0.0f ? 1.0f : std::pow(std::max(c, 0.0f), spotExponent);
}

Emitters::Emitters(const Scene& scene) {
  // OpenGL's lights as they light (eyeLighting: positions and spot directions in eye space).
  const LightingState eye = eyeLighting(scene);
  for (std::size_t i = 0; i < eye.lights.size(); ++i) {
    const Light& l = eye.lights[i];
    const glm::vec3 intensity = glm::max(glm::vec3(l.diffuse()), glm::vec3(0.0f));
    if (!l.enabled() || intensity == glm::vec3(0.0f)) continue;
    EyeLight e;
    e.index = i;
    e.directional = l.isDirectional();
    const glm::vec4& p = l.position();
    if (e.directional) {
      const float len = glm::length(glm::vec3(p));
      if (!(len > 0.0f)) continue;
      e.toLight = glm::vec3(p) / len;
    } else {
      e.position = glm::vec3(p) / p.w;
    }
    e.intensity = intensity;
    e.k0 = l.constantAttenuation();
    e.k1 = l.linearAttenuation();
    e.k2 = l.quadraticAttenuation();
    e.spot = l.isSpot();
    const float sl = glm::length(l.spotDirection());
    e.spotDirection = sl > 0.0f ? l.spotDirection() / sl : glm::vec3(0.0f);
    e.spotExponent = l.spotExponent();
    e.cosCutoff = l.cosSpotCutoff();
    lights_.push_back(e);
  }

  // Emissive triangles: each object's front material emission (after colour material, with the
  // triangle's mean vertex colour), its eye-space triangles.
  LightingState lit = scene.lighting;
  objectFirst_.assign(scene.objects.size(), -1);
  for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
    const Object& o = scene.objects[oi];
    const Mesh& mesh = *o.mesh;
    lit.front = o.front;
    lit.colorMaterial = o.colorMaterial;
    const bool perVertex = o.colorMaterial.enabled && !mesh.colors.empty();
    const glm::vec3 objectEmission =
        glm::max(glm::vec3(effectiveMaterial(lit, Face::Front, o.color).emission), 0.0f);
    if (!perVertex && objectEmission == glm::vec3(0.0f)) continue;
    const glm::mat4 eyeFromObject = scene.camera.viewFromWorld * o.worldFromObject;
    objectFirst_[oi] = std::int64_t(triangles_.size());
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      std::array<glm::vec3, 3> p;
      glm::vec4 colour(0.0f);
      for (std::size_t k = 0; k < 3; ++k) {
        const std::uint32_t v = mesh.indices[t + k];
        const glm::vec4 e = eyeFromObject * glm::vec4(mesh.positions[v], 1.0f);
        p[k] = glm::vec3(e) / e.w;
        if (perVertex) colour += mesh.colors[v] / 3.0f;
      }
      EmissiveTriangle tri;
      tri.p0 = p[0];
      tri.e1 = p[1] - p[0];
      tri.e2 = p[2] - p[0];
      const glm::vec3 c = glm::cross(tri.e1, tri.e2);
      const float len = glm::length(c);
      tri.area = 0.5f * len;
      tri.normal = len > 0.0f ? c / len : glm::vec3(0.0f, 0.0f, 1.0f);
      tri.emission =
          perVertex
              ? glm::max(glm::vec3(effectiveMaterial(lit, Face::Front, colour).emission), 0.0f)
              : objectEmission;
      tri.object = std::uint32_t(oi);
      tri.prim = std::uint32_t(t / 3);
      if (!(tri.area > 0.0f) || !std::isfinite(tri.area)) tri.area = 0.0f;
      triangles_.push_back(tri);
      const double power =
          double(tri.area) * double(tri.emission.r + tri.emission.g + tri.emission.b);
      totalPower_ += power;
      cdf_.push_back(totalPower_);
    }
  }
  // The densities the samplers use, once per triangle rather than once per sample.
  for (EmissiveTriangle& t : triangles_) {
    const double perArea = double(t.emission.r + t.emission.g + t.emission.b);
    const double power = double(t.area) * perArea;
    t.pdfArea = t.area > 0.0f ? float(power / totalPower_ / double(t.area)) : 0.0f;
    t.powerShare = totalPower_ > 0.0 ? float(perArea / totalPower_) : 0.0f;
  }
}

AreaPoint Emitters::sampleAreaPoint(float u, glm::vec2 uv) const {
  const double target = double(u) * totalPower_;
  auto it = std::upper_bound(cdf_.begin(), cdf_.end(), target);
  std::size_t i =
      std::size_t(std::min<std::ptrdiff_t>(it - cdf_.begin(), std::ptrdiff_t(cdf_.size()) - 1));
  // A triangle of zero power can only be landed on at its CDF step's edge: step past it.
  while (i + 1 < cdf_.size() && triangles_[i].area == 0.0f) ++i;
  const EmissiveTriangle& t = triangles_[i];
  const glm::vec3 w = uniformTriangle(uv);
  AreaPoint a;
  a.p = t.p0 + t.e1 * w.y + t.e2 * w.z;
  a.normal = t.normal;
  a.emission = t.emission;
  a.pdfArea = t.pdfArea;
  a.triangle = std::uint32_t(i);
  return a;
}

bool Emitters::sampleArea(const glm::vec3& x, float u, glm::vec2 uv, LightSample& out) const {
  if (!hasArea()) return false;
  const AreaPoint a = sampleAreaPoint(u, uv);
  const glm::vec3 d = a.p - x;
  const float dist2 = glm::dot(d, d);
  if (!(dist2 > 0.0f) || !(a.pdfArea > 0.0f)) return false;
  const float dist = std::sqrt(dist2);
  const glm::vec3 wi = d * (1.0f / dist);
  const float cosY = -glm::dot(wi, a.normal);
  if (!(cosY > 0.0f)) return false;  // x sees its back: it does not emit that way
  out.wi = wi;
  out.distance = dist;
  out.li = a.emission;
  out.pdf = a.pdfArea * dist2 / cosY;
  out.delta = false;
  return true;
}

const EmissiveTriangle* Emitters::triangleOf(std::uint32_t object, std::uint32_t prim) const {
  if (object >= objectFirst_.size() || objectFirst_[object] < 0) return nullptr;
  const std::size_t i = std::size_t(objectFirst_[object]) + prim;
  if (i >= triangles_.size() || triangles_[i].object != object) return nullptr;
  return &triangles_[i];
}

float Emitters::areaPdf(std::uint32_t object, std::uint32_t prim, const glm::vec3& x,
                        const glm::vec3& y) const {
  const EmissiveTriangle* t = triangleOf(object, prim);
  if (t == nullptr || !(t->area > 0.0f) || !hasArea()) return 0.0f;
  const glm::vec3 d = y - x;
  const float dist2 = glm::dot(d, d);
  const float cosY = -glm::dot(d, t->normal) / std::sqrt(dist2);
  if (!(cosY > 0.0f)) return 0.0f;
  return t->powerShare * dist2 / cosY;
}

bool Emitters::sampleLight(std::size_t light, const glm::vec3& x, LightSample& out) const {
  const EyeLight& l = lights_[light];
  glm::vec3 wi;
  float dist;
  if (l.directional) {
    wi = l.toLight;
    dist = std::numeric_limits<float>::infinity();
  } else {
    const glm::vec3 d = l.position - x;
    dist = glm::length(d);
    if (!(dist > 0.0f)) return false;
    wi = d / dist;
  }
  const float factor = l.attenuation(l.directional ? 0.0f : dist) * l.spotFactor(-wi);
  if (!(factor > 0.0f)) return false;
  out.wi = wi;
  out.distance = dist;
  out.li = kPi * factor * l.intensity;
  out.pdf = 1.0f;
  out.delta = true;
  return true;
}

}  // namespace lightlab::global
