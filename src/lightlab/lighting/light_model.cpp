#include "lightlab/lighting/light_model.h"

#include "lightlab/lighting/validate.h"

namespace lightlab {

void LightModel::setAmbient(const glm::vec4& c) {
  detail::requireFinite(c, "GL_LIGHT_MODEL_AMBIENT");
  ambient_ = c;
}

}  // namespace lightlab
