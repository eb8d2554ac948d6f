// Material: the OpenGL fixed-function surface description (GL 2.1 §2.14.1, Table 2.10).
// Plain data behind validating setters: every value a Material holds is one OpenGL accepts.
// Colours are RGBA and may be negative or above 1 (OpenGL clamps results, never inputs).
#pragma once

#include <glm/vec4.hpp>

namespace lightlab {

class Material {
 public:
  /// OpenGL's defaults: ambient (0.2,0.2,0.2,1), diffuse (0.8,0.8,0.8,1), specular (0,0,0,1),
  /// emission (0,0,0,1), shininess 0.
  Material() = default;

  const glm::vec4& ambient() const { return ambient_; }
  const glm::vec4& diffuse() const { return diffuse_; }
  const glm::vec4& specular() const { return specular_; }
  const glm::vec4& emission() const { return emission_; }
  float shininess() const { return shininess_; }

  /// Colours: any finite RGBA; throws ParameterError on NaN or infinity.
  void setAmbient(const glm::vec4& c);
  void setDiffuse(const glm::vec4& c);
  void setAmbientAndDiffuse(const glm::vec4& c);  // GL_AMBIENT_AND_DIFFUSE
  void setSpecular(const glm::vec4& c);
  void setEmission(const glm::vec4& c);
  /// GL_SHININESS: the specular exponent, in [0, 128]; throws ParameterError outside.
  void setShininess(float s);

  bool operator==(const Material&) const = default;

 private:
  glm::vec4 ambient_{0.2f, 0.2f, 0.2f, 1.0f};
  glm::vec4 diffuse_{0.8f, 0.8f, 0.8f, 1.0f};
  glm::vec4 specular_{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 emission_{0.0f, 0.0f, 0.0f, 1.0f};
  float shininess_ = 0.0f;
};

}  // namespace lightlab
