// Small meshes for the raster and Mesa tests (the full shape library is the geometry module's).
#pragma once

#include <cmath>
#include <memory>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "lightlab/scene/scene.h"

namespace lightlab::testing {

/// A UV sphere of radius r with analytic normals, `slices` around and `stacks` pole to pole;
/// counter-clockwise seen from outside.
inline std::shared_ptr<Mesh> uvSphere(float r, int slices, int stacks) {
  auto m = std::make_shared<Mesh>();
  const float pi = std::numbers::pi_v<float>;
  for (int j = 0; j <= stacks; ++j) {
    const float v = float(j) / float(stacks), phi = v * pi;
    for (int i = 0; i <= slices; ++i) {
      const float u = float(i) / float(slices), theta = u * 2.0f * pi;
      const glm::vec3 n(std::sin(phi) * std::cos(theta), std::cos(phi),
                        -std::sin(phi) * std::sin(theta));
      m->positions.push_back(r * n);
      m->normals.push_back(n);
      m->texcoords.emplace_back(u, v);
    }
  }
  const auto at = [slices](int i, int j) { return std::uint32_t(j * (slices + 1) + i); };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      if (j != 0) m->indices.insert(m->indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j)});
      if (j != stacks - 1) {
        m->indices.insert(m->indices.end(), {at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)});
      }
    }
  }
  return m;
}

/// A square [−h, h]² in the z = 0 plane facing +z, split into n × n cells (2 triangles each).
inline std::shared_ptr<Mesh> grid(float h, int n) {
  auto m = std::make_shared<Mesh>();
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const float u = float(i) / float(n), v = float(j) / float(n);
      m->positions.emplace_back(-h + 2 * h * u, -h + 2 * h * v, 0.0f);
      m->normals.emplace_back(0.0f, 0.0f, 1.0f);
      m->texcoords.emplace_back(u, v);
    }
  }
  const auto at = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      m->indices.insert(m->indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m->indices.insert(m->indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return m;
}

/// A 96-pixel (or `size`) square of one 24 × 12 sphere at the origin, seen from (0, 0, 3), lit by a
/// directional and a point light: the raster tests' common frame.
inline Scene sphereScene(Shading shading, int size = 96) {
  Scene s;
  s.width = s.height = size;
  s.camera.viewFromWorld = glm::lookAt(glm::vec3(0, 0, 3), glm::vec3(0), glm::vec3(0, 1, 0));
  s.shading = shading;
  s.lighting.lights[0].setEnabled(true);
  s.lighting.lights[0].setPosition(glm::vec4(1, 1, 1, 0));
  s.lighting.lights[1].setEnabled(true);
  s.lighting.lights[1].setPosition(glm::vec4(-2, 0, 1, 1));
  s.lighting.lights[1].setDiffuse(glm::vec4(0.3f, 0.3f, 0.8f, 1));
  Object o;
  o.mesh = uvSphere(1.0f, 24, 12);
  o.front.setSpecular(glm::vec4(0.8f));
  o.front.setShininess(24.0f);
  s.objects.push_back(o);
  return s;
}

}  // namespace lightlab::testing
