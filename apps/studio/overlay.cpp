#include "overlay.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

namespace lightlab::studio {
namespace {

constexpr float kMinW = 1e-4f;

ImVec2 screenOf(const Projector& p, const glm::vec4& clip) {
  const float x = clip.x / clip.w, y = clip.y / clip.w;
  return {p.origin.x + (x * 0.5f + 0.5f) * p.size.x, p.origin.y + (0.5f - y * 0.5f) * p.size.y};
}

glm::vec3 worldOf(const glm::mat4& worldFromView, const glm::vec3& pView) {
  return glm::vec3(worldFromView * glm::vec4(pView, 1.0f));
}

}  // namespace

std::optional<ImVec2> Projector::toScreen(const glm::vec3& pWorld) const {
  const glm::vec4 c = clipFromWorld * glm::vec4(pWorld, 1.0f);
  if (c.w <= kMinW) return std::nullopt;
  return screenOf(*this, c);
}

void Projector::line(ImDrawList* list, const glm::vec3& a, const glm::vec3& b, ImU32 color,
                     float thickness) const {
  glm::vec4 ca = clipFromWorld * glm::vec4(a, 1.0f);
  glm::vec4 cb = clipFromWorld * glm::vec4(b, 1.0f);
  if (ca.w <= kMinW && cb.w <= kMinW) return;
  // Cut at w = kMinW, the part in front of the eye stays.
  if (ca.w <= kMinW) ca = cb + (ca - cb) * ((cb.w - kMinW) / (cb.w - ca.w));
  if (cb.w <= kMinW) cb = ca + (cb - ca) * ((ca.w - kMinW) / (ca.w - cb.w));
  list->AddLine(screenOf(*this, ca), screenOf(*this, cb), color, thickness);
}

Projector projectorFor(const Scene& scene, ImVec2 origin, ImVec2 size) {
  Projector p;
  const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
  p.clipFromWorld = scene.camera.clipFromView(aspect) * scene.camera.viewFromWorld;
  p.origin = origin;
  p.size = size;
  return p;
}

Scene observed(const Scene& eyeScene, const Camera& observer) {
  Scene world = eyeScene;
  world.camera = observer;
  const glm::mat4 worldFromEye = glm::inverse(eyeScene.camera.viewFromWorld);
  world.lighting = eyeLighting(eyeScene);
  world.lightPlacements.assign(world.lighting.lights.size(), LightPlacement{});
  for (std::size_t i = 0; i < world.lighting.lights.size(); ++i) {
    world.lightPlacements[i].space = LightSpace::World;
    Light& l = world.lighting.lights[i];
    l.setPosition(l.position(), worldFromEye);
    l.setSpotDirection(l.spotDirection(), worldFromEye);
  }
  return world;
}

void drawFrustum(ImDrawList* list, const Projector& p, const Scene& eyeScene, float farShown,
                 ImU32 color) {
  const Camera& cam = eyeScene.camera;
  const glm::mat4 worldFromView = glm::inverse(cam.viewFromWorld);
  const float aspect = static_cast<float>(eyeScene.width) / static_cast<float>(eyeScene.height);
  const float n = cam.nearPlane, f = std::min(cam.farPlane, farShown);
  glm::vec3 corners[8];
  for (int k = 0; k < 2; ++k) {
    const float d = k == 0 ? n : f;
    const float h = cam.projection == Projection::Perspective
                        ? d * std::tan(glm::radians(cam.fovyDegrees) * 0.5f)
                        : cam.orthoHalfHeight;
    const float w = h * aspect;
    corners[4 * k + 0] = worldOf(worldFromView, {-w, -h, -d});
    corners[4 * k + 1] = worldOf(worldFromView, {w, -h, -d});
    corners[4 * k + 2] = worldOf(worldFromView, {w, h, -d});
    corners[4 * k + 3] = worldOf(worldFromView, {-w, h, -d});
  }
  for (int i = 0; i < 4; ++i) {
    p.line(list, corners[i], corners[(i + 1) % 4], color);
    p.line(list, corners[4 + i], corners[4 + (i + 1) % 4], color);
    p.line(list, corners[i], corners[4 + i], color, 1.0f);
  }
  const glm::vec3 eye = worldOf(worldFromView, glm::vec3(0.0f));
  for (int i = 0; i < 4; ++i) p.line(list, eye, corners[i], color, 1.0f);
  if (const auto s = p.toScreen(eye)) list->AddCircleFilled(*s, 5.0f, color);
}

void drawLightGizmo(ImDrawList* list, const Projector& p, const Scene& eyeScene,
                    std::size_t lightIndex, const glm::vec3& center, ImU32 color) {
  const Light light = eyeLight(eyeScene, lightIndex);
  const glm::mat4 worldFromView = glm::inverse(eyeScene.camera.viewFromWorld);
  const glm::vec4 pos = worldFromView * light.position();
  if (light.isDirectional()) {
    // An arrow from far along the direction towards the scene's centre.
    const glm::vec3 d = glm::normalize(glm::vec3(pos));
    const glm::vec3 from = center + 2.5f * d, to = center + 0.9f * d;
    p.line(list, from, to, color, 3.0f);
    const glm::vec3 side = glm::normalize(
        glm::cross(d, std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 up = glm::cross(d, side);
    for (const glm::vec3& s : {side, -side, up, -up})
      p.line(list, to, to + 0.25f * d + 0.12f * s, color, 3.0f);
    if (const auto sp = p.toScreen(from)) {
      list->AddCircleFilled(*sp, 6.0f, color);
      list->AddText(ImVec2(sp->x + 8, sp->y - 8), color, "w = 0");
    }
    return;
  }
  const glm::vec3 at = glm::vec3(pos) / pos.w;
  if (const auto sp = p.toScreen(at)) {
    list->AddCircleFilled(*sp, 7.0f, color);
    for (int k = 0; k < 8; ++k) {
      const float a = static_cast<float>(k) * 0.785398f;
      list->AddLine(ImVec2(sp->x + 10 * std::cos(a), sp->y + 10 * std::sin(a)),
                    ImVec2(sp->x + 15 * std::cos(a), sp->y + 15 * std::sin(a)), color, 2.0f);
    }
  }
  if (light.isSpot()) {
    const glm::vec3 dir = glm::normalize(glm::mat3(worldFromView) * light.spotDirection());
    const float len = 1.5f;
    const float r = len * std::tan(glm::radians(std::min(light.spotCutoff(), 80.0f)));
    const glm::vec3 side = glm::normalize(
        glm::cross(dir, std::abs(dir.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 up = glm::cross(dir, side);
    const glm::vec3 c = at + len * dir;
    constexpr int kSegments = 24;
    glm::vec3 prev = c + r * side;
    for (int k = 1; k <= kSegments; ++k) {
      const float a = static_cast<float>(k) * 6.2831853f / kSegments;
      const glm::vec3 q = c + r * (std::cos(a) * side + std::sin(a) * up);
      p.line(list, prev, q, color, 1.0f);
      if (k % 6 == 0) p.line(list, at, q, color, 1.0f);
      prev = q;
    }
    p.line(list, at, c, color, 2.0f);
  }
}

void drawWireframe(ImDrawList* list, const Projector& p, const Scene& scene, std::size_t object,
                   ImU32 color, std::size_t maxEdges) {
  const Object& o = scene.objects[object];
  const Mesh& m = *o.mesh;
  const std::size_t n = std::min(m.indices.size() / 3, maxEdges / 3);
  for (std::size_t t = 0; t < n; ++t) {
    glm::vec3 w[3];
    for (int k = 0; k < 3; ++k) {
      w[k] = glm::vec3(o.worldFromObject *
                       glm::vec4(m.positions[m.indices[3 * t + std::size_t(k)]], 1.0f));
    }
    for (int k = 0; k < 3; ++k) p.line(list, w[k], w[(k + 1) % 3], color, 1.0f);
  }
}

void drawNormals(ImDrawList* list, const Projector& p, const Scene& scene, std::size_t object,
                 float length, bool faceNormals, ImU32 color, std::size_t maxNormals,
                 float minSpacing) {
  const Object& o = scene.objects[object];
  const Mesh& m = *o.mesh;
  const glm::mat3 normalWorld = glm::inverseTranspose(glm::mat3(o.worldFromObject));
  const glm::vec3 eye = glm::vec3(glm::inverse(scene.camera.viewFromWorld)[3]);
  const int cellsX = minSpacing > 0.0f ? static_cast<int>(p.size.x / minSpacing) + 1 : 0;
  const int cellsY = minSpacing > 0.0f ? static_cast<int>(p.size.y / minSpacing) + 1 : 0;
  std::vector<bool> taken(static_cast<std::size_t>(cellsX) * static_cast<std::size_t>(cellsY));
  auto segment = [&](const glm::vec3& pObject, const glm::vec3& nObject) {
    const glm::vec3 a = glm::vec3(o.worldFromObject * glm::vec4(pObject, 1.0f));
    const glm::vec3 n = normalWorld * nObject;
    const float len = glm::length(n);
    if (len == 0.0f || !std::isfinite(len)) return;
    if (glm::dot(n, eye - a) <= 0.0f) return;  // faces away: behind the surface we see
    if (minSpacing > 0.0f) {
      const auto s = p.toScreen(a);
      if (!s) return;
      const int cx = static_cast<int>((s->x - p.origin.x) / minSpacing);
      const int cy = static_cast<int>((s->y - p.origin.y) / minSpacing);
      if (cx < 0 || cy < 0 || cx >= cellsX || cy >= cellsY) return;
      const std::size_t cell = static_cast<std::size_t>(cy) * static_cast<std::size_t>(cellsX) +
                               static_cast<std::size_t>(cx);
      if (taken[cell]) return;
      taken[cell] = true;
    }
    p.line(list, a, a + (length / len) * n, color, 1.0f);
  };
  if (faceNormals) {
    const std::size_t n = std::min(m.indices.size() / 3, maxNormals);
    for (std::size_t t = 0; t < n; ++t) {
      const glm::vec3& a = m.positions[m.indices[3 * t]];
      const glm::vec3& b = m.positions[m.indices[3 * t + 1]];
      const glm::vec3& c = m.positions[m.indices[3 * t + 2]];
      segment((a + b + c) / 3.0f, glm::cross(b - a, c - a));
    }
    return;
  }
  const std::size_t n = std::min(m.positions.size(), maxNormals);
  for (std::size_t i = 0; i < n && i < m.normals.size(); ++i) segment(m.positions[i], m.normals[i]);
}

}  // namespace lightlab::studio
