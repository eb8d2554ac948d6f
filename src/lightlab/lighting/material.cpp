#include "lightlab/lighting/material.h"

#include "lightlab/lighting/validate.h"

namespace lightlab {

void Material::setAmbient(const glm::vec4& c) {
  detail::requireFinite(c, "GL_AMBIENT");
  ambient_ = c;
}

void Material::setDiffuse(const glm::vec4& c) {
  detail::requireFinite(c, "GL_DIFFUSE");
  diffuse_ = c;
}

void Material::setAmbientAndDiffuse(const glm::vec4& c) {
  detail::requireFinite(c, "GL_AMBIENT_AND_DIFFUSE");
  ambient_ = c;
  diffuse_ = c;
}

void Material::setSpecular(const glm::vec4& c) {
  detail::requireFinite(c, "GL_SPECULAR");
  specular_ = c;
}

void Material::setEmission(const glm::vec4& c) {
  detail::requireFinite(c, "GL_EMISSION");
  emission_ = c;
}

void Material::setShininess(float s) {
  detail::requireRange(s, 0.0f, 128.0f, "GL_SHININESS");
  shininess_ = s;
}

}  // namespace lightlab
