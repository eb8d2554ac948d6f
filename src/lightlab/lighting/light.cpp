#include "lightlab/lighting/light.h"

#include <cmath>
#include <numbers>

#include <glm/mat3x3.hpp>

#include "lightlab/lighting/validate.h"

namespace lightlab {

Light Light::makeDefault(int index) {
  Light l;
  if (index == 0) {
    l.diffuse_ = glm::vec4(1.0f);
    l.specular_ = glm::vec4(1.0f);
  }
  return l;
}

void Light::setAmbient(const glm::vec4& c) {
  detail::requireFinite(c, "GL_AMBIENT");
  ambient_ = c;
}

void Light::setDiffuse(const glm::vec4& c) {
  detail::requireFinite(c, "GL_DIFFUSE");
  diffuse_ = c;
}

void Light::setSpecular(const glm::vec4& c) {
  detail::requireFinite(c, "GL_SPECULAR");
  specular_ = c;
}

void Light::setPosition(const glm::vec4& p, const glm::mat4& eyeFromObject) {
  detail::requireFinite(p, "GL_POSITION");
  const glm::vec4 pEye = eyeFromObject * p;
  detail::requireFinite(pEye, "GL_POSITION (after the modelview)");
  position_ = pEye;
}

void Light::setSpotDirection(const glm::vec3& d, const glm::mat4& eyeFromObject) {
  detail::requireFinite(d, "GL_SPOT_DIRECTION");
  // GL 2.1 §2.14.2: the spot direction is transformed by the upper-left 3×3 of the modelview.
  const glm::vec3 dEye = glm::mat3(eyeFromObject) * d;
  detail::requireFinite(dEye, "GL_SPOT_DIRECTION (after the modelview)");
  spotDirection_ = dEye;
}

void Light::setSpotExponent(float e) {
  detail::requireRange(e, 0.0f, 128.0f, "GL_SPOT_EXPONENT");
  spotExponent_ = e;
}

void Light::setSpotCutoff(float degrees) {
  if (!((degrees >= 0.0f && degrees <= 90.0f) || degrees == 180.0f)) {
    throw ParameterError("GL_SPOT_CUTOFF", detail::formatValue(degrees), "[0, 90] or 180");
  }
  spotCutoff_ = degrees;
  // Mesa (main/light.c) takes the cosine in double and stores it as float; so do we.
  cosSpotCutoff_ = static_cast<float>(std::cos(double{degrees} * std::numbers::pi / 180.0));
}

void Light::setConstantAttenuation(float k) {
  detail::requireNonNegative(k, "GL_CONSTANT_ATTENUATION");
  constantAttenuation_ = k;
}

void Light::setLinearAttenuation(float k) {
  detail::requireNonNegative(k, "GL_LINEAR_ATTENUATION");
  linearAttenuation_ = k;
}

void Light::setQuadraticAttenuation(float k) {
  detail::requireNonNegative(k, "GL_QUADRATIC_ATTENUATION");
  quadraticAttenuation_ = k;
}

}  // namespace lightlab
