// LightModel and ColorMaterial: the global lighting switches of OpenGL (glLightModel,
// glColorMaterial; GL 2.1 §2.14.1–§2.14.3). Plain data with OpenGL's defaults.
#pragma once

#include <glm/vec4.hpp>

namespace lightlab {

enum class ColorControl { SingleColor, SeparateSpecularColor };

class LightModel {
 public:
  /// GL_LIGHT_MODEL_AMBIENT: any finite RGBA (default (0.2,0.2,0.2,1)); throws ParameterError.
  void setAmbient(const glm::vec4& c);
  const glm::vec4& ambient() const { return ambient_; }

  /// GL_LIGHT_MODEL_LOCAL_VIEWER: the viewer at the eye-space origin (true) or at (0,0,∞).
  bool localViewer = false;
  /// GL_LIGHT_MODEL_TWO_SIDE: back faces lit with the negated normal and the back material.
  bool twoSide = false;
  /// GL_LIGHT_MODEL_COLOR_CONTROL: specular folded into the primary colour, or kept separate.
  ColorControl colorControl = ColorControl::SingleColor;

  bool operator==(const LightModel&) const = default;

 private:
  glm::vec4 ambient_{0.2f, 0.2f, 0.2f, 1.0f};
};

enum class Face { Front, Back, FrontAndBack };
enum class ColorMaterialMode { Emission, Ambient, Diffuse, Specular, AmbientAndDiffuse };

/// glColorMaterial(face, mode) + glEnable(GL_COLOR_MATERIAL): which material parameters take
/// the vertex colour. Default: disabled, GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE.
struct ColorMaterial {
  bool enabled = false;
  Face face = Face::FrontAndBack;
  ColorMaterialMode mode = ColorMaterialMode::AmbientAndDiffuse;

  bool operator==(const ColorMaterial&) const = default;
};

}  // namespace lightlab
