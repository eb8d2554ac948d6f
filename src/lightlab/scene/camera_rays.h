// The rasterizer's camera as rays, for every renderer that traces them (the ray tracer, the path
// tracer, the linear view of a radiosity solution): clipFromView at the viewport's aspect
// inverted, each ray from the near plane's point to the far plane's through a window position
// (GL's window coordinates), so that t ∈ [0, 1] is exactly the view volume's depth range.
#pragma once

#include <cstddef>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace lightlab {

struct CameraRays {
  int width = 0, height = 0;
  glm::mat4 clipFromView{1.0f};
  glm::dmat4 viewFromClip{1.0};
  /// viewFromClip's z and w columns applied to (z_ndc, w) = (∓1, 1): the same for every ray.
  glm::dvec4 nearZw{0.0}, farZw{0.0};
  void setProjection(const glm::mat4& clipFromView);
  /// The ray through window position (xw, yw) (origin bottom left, pixel centres at half
  /// integers) under the viewport (0, 0, width, height): org on the near plane, org + dir on the
  /// far plane, eye space.
  void ray(double xw, double yw, glm::vec3& org, glm::vec3& dir) const;
  /// ray() for each of n window positions pos[i] (the same bits), in chunks whose divisions the
  /// compiler can do several at once; a row's y term is computed once.
  void rays(const glm::dvec2* pos, std::size_t n, glm::vec3* org, glm::vec3* dir) const;
};

}  // namespace lightlab
