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
  /// ray() for each of n window positions pos[i] (the same bits): raysInline.
  void rays(const glm::dvec2* pos, std::size_t n, glm::vec3* org, glm::vec3* dir) const;
  /// rays()' body, forced inline so that a caller compiled for a SIMD target (the ray tracer's
  /// per-target code, trace/tiles.h) vectorizes it for that target: ray()'s operations in the
  /// same order, plane by plane over chunks of positions (every step a loop the compiler
  /// vectorizes), then the conversions.
  [[gnu::always_inline]] inline void raysInline(const glm::dvec2* pos, std::size_t n,
                                                glm::vec3* org, glm::vec3* dir) const {
    constexpr std::size_t kChunk = 16;
    double x[kChunk], y[kChunk], nearP[4][kChunk], farP[4][kChunk];
    const double w = double(width), h = double(height);
    for (std::size_t first = 0; first < n; first += kChunk) {
      const std::size_t m = n - first < kChunk ? n - first : kChunk;
      const glm::dvec2* p = pos + first;
      for (std::size_t i = 0; i < m; ++i) {
        x[i] = 2.0 * p[i].x / w - 1.0;
        y[i] = 2.0 * p[i].y / h - 1.0;
      }
      // GLM's M·v for (x, y, ∓1, 1): (M[0]·x + M[1]·y) + the constant z, w half (nearZw, farZw).
      for (int k = 0; k < 4; ++k) {
        const double cx = viewFromClip[0][k], cy = viewFromClip[1][k];
        const double zn = nearZw[k], zf = farZw[k];
        for (std::size_t i = 0; i < m; ++i) {
          const double xy = cx * x[i] + cy * y[i];
          nearP[k][i] = xy + zn;
          farP[k][i] = xy + zf;
        }
      }
      for (int k = 0; k < 3; ++k) {
        for (std::size_t i = 0; i < m; ++i) {
          nearP[k][i] /= nearP[3][i];
          farP[k][i] /= farP[3][i];
        }
      }
      for (std::size_t i = 0; i < m; ++i) {
        org[first + i] = glm::vec3(float(nearP[0][i]), float(nearP[1][i]), float(nearP[2][i]));
        dir[first + i] = glm::vec3(float(farP[0][i] - nearP[0][i]), float(farP[1][i] - nearP[1][i]),
                                   float(farP[2][i] - nearP[2][i]));
      }
    }
  }
};

}  // namespace lightlab
