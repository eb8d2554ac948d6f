#include "lightlab/scene/scene.h"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

namespace lightlab {

namespace {

// The largest of n indices (0 for none), in a loop the compiler vectorizes; also compiled for
// AVX2, picked when the program loads (baseline x86-64 has no unsigned 32-bit max: its loop
// took 21 µs of `default`'s frame, serial, before the threads start; 3 with AVX2).
[[gnu::target_clones("avx2", "default")]] std::uint32_t largestIndex(const std::uint32_t* p,
                                                                     std::size_t n) {
  std::uint32_t largest = 0;
  for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, p[i]);
  return largest;
}

}  // namespace

glm::mat4 Camera::clipFromView(float aspect) const {
  if (projection == Projection::Orthographic) {
    const float h = orthoHalfHeight, w = orthoHalfHeight * aspect;
    return glm::ortho(-w, w, -h, h, nearPlane, farPlane);
  }
  return glm::perspective(glm::radians(fovyDegrees), aspect, nearPlane, farPlane);
}

void validateScene(const Scene& scene) {
  auto checkSize = [](const char* name, int v) {
    if (v < 1 || v > Image::kMaxSize) {
      throw std::invalid_argument(
          fmt::format("scene {} = {} is invalid: expected [1, {}]", name, v, Image::kMaxSize));
    }
  };
  checkSize("width", scene.width);
  checkSize("height", scene.height);
  const Mesh* checked = nullptr;  // objects in a row often share a mesh: it is checked once
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const Object& obj = scene.objects[o];
    if (!obj.mesh) throw std::invalid_argument(fmt::format("object {}: no mesh", o));
    const Mesh& m = *obj.mesh;
    const std::size_t n = m.positions.size();
    if (m.normals.size() != n) {
      throw std::invalid_argument(
          fmt::format("object {}: {} normals for {} positions (expected one per position)", o,
                      m.normals.size(), n));
    }
    if (!m.colors.empty() && m.colors.size() != n) {
      throw std::invalid_argument(
          fmt::format("object {}: {} colors for {} positions (expected none or one per position)",
                      o, m.colors.size(), n));
    }
    if (!m.texcoords.empty() && m.texcoords.size() != n) {
      throw std::invalid_argument(fmt::format(
          "object {}: {} texcoords for {} positions (expected none or one per position)", o,
          m.texcoords.size(), n));
    }
    if (obj.texture) {
      const Texture& t = *obj.texture;
      if (t.width < 1 || t.height < 1 || t.width > Image::kMaxSize || t.height > Image::kMaxSize ||
          t.texels.size() != std::size_t(t.width) * std::size_t(t.height)) {
        throw std::invalid_argument(fmt::format(
            "object {}: texture {}x{} with {} texels is invalid: expected sizes in [1, 16384] "
            "and width*height texels",
            o, t.width, t.height, t.texels.size()));
      }
    }
    if (m.indices.size() % 3 != 0) {
      throw std::invalid_argument(fmt::format(
          "object {}: {} indices is not a multiple of 3 (triangles)", o, m.indices.size()));
    }
    if (&m == checked) continue;
    // The largest index first (a loop the compiler vectorizes), the culprit only if it is bad.
    if (largestIndex(m.indices.data(), m.indices.size()) >= n) {
      for (std::size_t i = 0; i < m.indices.size(); ++i) {
        if (m.indices[i] >= n) {
          throw std::invalid_argument(fmt::format(
              "object {}: index {} at position {} is out of range [0, {})", o, m.indices[i], i, n));
        }
      }
    }
    checked = &m;
  }
}

glm::mat4 eyeFromLightPlacement(const Scene& scene, std::size_t light) {
  if (light >= scene.lightPlacements.size()) return glm::mat4(1.0f);
  const LightPlacement& p = scene.lightPlacements[light];
  glm::mat4 worldFromObject(1.0f);
  if (p.space == LightSpace::Object) {
    if (p.object >= scene.objects.size()) {
      throw std::invalid_argument(
          fmt::format("light {} rides on object {}, but the scene has {} object(s)", light,
                      p.object, scene.objects.size()));
    }
    const Object& o = scene.objects[p.object];
    worldFromObject = o.modelFrame.value_or(o.worldFromObject);
  }
  return eyeFromLightSpace(p.space, scene.camera.viewFromWorld, worldFromObject);
}

Light eyeLight(const Scene& scene, std::size_t light) {
  Light l = scene.lighting.lights.at(light);
  if (light >= scene.lightPlacements.size()) return l;
  const LightPlacement& p = scene.lightPlacements[light];
  if (p.space == LightSpace::Eye) return l;
  const glm::mat4 eyeFromSpace = eyeFromLightPlacement(scene, light);
  if (p.positionGiven) l.setPosition(l.position(), eyeFromSpace);
  if (p.spotDirectionGiven) l.setSpotDirection(l.spotDirection(), eyeFromSpace);
  return l;
}

void eyeLighting(const Scene& scene, LightingState& out) {
  out = scene.lighting;
  const std::size_t n = std::min(scene.lightPlacements.size(), out.lights.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (scene.lightPlacements[i].space != LightSpace::Eye) out.lights[i] = eyeLight(scene, i);
  }
}

LightingState eyeLighting(const Scene& scene) {
  LightingState s;
  eyeLighting(scene, s);
  return s;
}

}  // namespace lightlab
