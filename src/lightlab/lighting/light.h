// Light: one OpenGL light source (GL 2.1 §2.14.1, Table 2.10), stored as OpenGL stores it:
// position and spot direction in eye space, already transformed by the modelview in force when
// they were set. position.w == 0 makes a directional light; spotCutoff == 180 makes it not a spot.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace lightlab {

class Light {
 public:
  /// The defaults of GL_LIGHT0..7 differ: light 0's diffuse and specular are white (1,1,1,1),
  /// every other light's are black (0,0,0,1). All lights start disabled.
  static Light makeDefault(int index);

  /// The defaults of a light other than GL_LIGHT0.
  Light() = default;

  const glm::vec4& ambient() const { return ambient_; }
  const glm::vec4& diffuse() const { return diffuse_; }
  const glm::vec4& specular() const { return specular_; }
  /// Eye-space homogeneous position; w == 0: a direction towards the light.
  const glm::vec4& position() const { return position_; }
  /// Eye-space spot direction (not normalized: OpenGL normalizes it when lighting).
  const glm::vec3& spotDirection() const { return spotDirection_; }
  float spotExponent() const { return spotExponent_; }
  /// Degrees, in [0, 90] or exactly 180.
  float spotCutoff() const { return spotCutoff_; }
  /// cos(spotCutoff), computed once when the cutoff is set (as Mesa does).
  float cosSpotCutoff() const { return cosSpotCutoff_; }
  float constantAttenuation() const { return constantAttenuation_; }
  float linearAttenuation() const { return linearAttenuation_; }
  float quadraticAttenuation() const { return quadraticAttenuation_; }
  bool enabled() const { return enabled_; }
  bool isDirectional() const { return position_.w == 0.0f; }
  bool isSpot() const { return spotCutoff_ != 180.0f; }

  /// Colours: any finite RGBA; throws ParameterError on NaN or infinity.
  void setAmbient(const glm::vec4& c);
  void setDiffuse(const glm::vec4& c);
  void setSpecular(const glm::vec4& c);
  /// GL_POSITION: stores eyeFromObject · p, as glLightfv transforms by the current modelview.
  /// Any finite homogeneous position.
  void setPosition(const glm::vec4& p, const glm::mat4& eyeFromObject = glm::mat4(1.0f));
  /// GL_SPOT_DIRECTION: stores the upper-left 3×3 of eyeFromObject times d (GL 2.1 §2.14.1).
  void setSpotDirection(const glm::vec3& d, const glm::mat4& eyeFromObject = glm::mat4(1.0f));
  /// GL_SPOT_EXPONENT in [0, 128].
  void setSpotExponent(float e);
  /// GL_SPOT_CUTOFF in degrees: [0, 90] or exactly 180 (not a spot light).
  void setSpotCutoff(float degrees);
  /// GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION: each ≥ 0.
  void setConstantAttenuation(float k);
  void setLinearAttenuation(float k);
  void setQuadraticAttenuation(float k);
  /// glEnable(GL_LIGHTi) / glDisable(GL_LIGHTi).
  void setEnabled(bool on) { enabled_ = on; }

  bool operator==(const Light&) const = default;

 private:
  glm::vec4 ambient_{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 diffuse_{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 specular_{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 position_{0.0f, 0.0f, 1.0f, 0.0f};
  glm::vec3 spotDirection_{0.0f, 0.0f, -1.0f};
  float spotExponent_ = 0.0f;
  float spotCutoff_ = 180.0f;
  float cosSpotCutoff_ = -1.0f;
  float constantAttenuation_ = 1.0f;
  float linearAttenuation_ = 0.0f;
  float quadraticAttenuation_ = 0.0f;
  bool enabled_ = false;
};

}  // namespace lightlab
