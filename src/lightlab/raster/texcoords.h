// A triangle's texture coordinates as a function of the window position (GL 2.1 eq. 3.6: the
// perspective-correct barycentrics), for the level of detail, which needs them at the pixels
// of a 2×2 quad whether or not the triangle covers them (llvmpipe's helper fragments).
// Private to raster/ (not installed).
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace lightlab::raster {

struct TexCoordField {
  glm::vec3 plane[3];  ///< barycentric planes λ_k = plane[k]·(x, y, 1), any common scale
  float invW[3];       ///< the vertices' 1/w_clip
  glm::vec2 st[3];     ///< the vertices' texture coordinates

  /// The texture coordinates at the centre of pixel (x, y), as the rasterizers interpolate them
  /// (relative to the first vertex).
  glm::vec2 at(int x, int y) const {
    const glm::vec3 c(float(x) + 0.5f, float(y) + 0.5f, 1.0f);
    const float b0 = glm::dot(plane[0], c) * invW[0], b1 = glm::dot(plane[1], c) * invW[1],
                b2 = glm::dot(plane[2], c) * invW[2];
    const float sum = 1.0f / (b0 + b1 + b2);
    return st[0] + (st[1] - st[0]) * (b1 * sum) + (st[2] - st[0]) * (b2 * sum);
  }
};

}  // namespace lightlab::raster
