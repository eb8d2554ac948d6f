#include "lightlab/lighting/normals.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace lightlab {

NormalTransform makeNormalTransform(const glm::mat4& eyeFromObject, bool normalize,
                                    bool rescaleNormal) {
  NormalTransform t;
  const glm::mat3 inv = glm::inverse(glm::mat3(eyeFromObject));
  // A row vector times M⁻¹ (GL 2.1 eq. 2.1) is M⁻ᵀ times a column vector.
  t.matrix = glm::transpose(inv);
  if (rescaleNormal) {
    // f = 1/sqrt(m31² + m32² + m33²), m_ij of M⁻¹: its third row. GLM is column-major:
    // row 2 is inv[0][2], inv[1][2], inv[2][2].
    const float r =
        std::sqrt(inv[0][2] * inv[0][2] + inv[1][2] * inv[1][2] + inv[2][2] * inv[2][2]);
    t.rescale = 1.0f / r;
  }
  t.normalize = normalize;
  return t;
}

}  // namespace lightlab
