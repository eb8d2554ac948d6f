// Normals into eye space as OpenGL transforms them (GL 2.1 §2.11.3): by the inverse transpose
// of the modelview's upper 3×3, then optionally rescaled (GL_RESCALE_NORMAL) and/or normalized
// (GL_NORMALIZE). Without either, the lighting equation sees the normal's length as it is.
#pragma once

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace lightlab {

struct NormalTransform {
  glm::mat3 matrix{1.0f};  ///< transpose(inverse(upper 3×3 of eyeFromObject))
  float rescale = 1.0f;    ///< GL_RESCALE_NORMAL's factor f, or 1 when rescaling is off
  bool normalize = false;  ///< GL_NORMALIZE
};

/// eyeFromObject: the modelview. rescaleNormal: f = 1/|third row of M⁻¹| (GL 2.1 eq. 2.1).
/// A singular modelview yields a matrix of non-finite values (as OpenGL leaves it undefined).
NormalTransform makeNormalTransform(const glm::mat4& eyeFromObject, bool normalize,
                                    bool rescaleNormal);

/// nObject → nEye. A zero normal stays zero under GL_NORMALIZE (it is not made NaN). Inline: the
/// vertex stage calls it for every vertex.
inline glm::vec3 transformNormal(const NormalTransform& t, const glm::vec3& nObject) {
  glm::vec3 n = t.matrix * nObject * t.rescale;
  if (t.normalize) {
    const float len = glm::length(n);
    if (len > 0.0f) n /= len;
  }
  return n;
}

}  // namespace lightlab
