// Lighting state (GL 2.1 §2.14, tables 6.11–6.12): lights, materials, the light model, colour
// material and the shade model, set and read back through the lighting core's LightingState.
#include "lightlab/gl/context.h"

#include <cmath>

#include "lightlab/gl/glext_lightlab.h"
#include "lightlab/lighting/errors.h"

namespace lightlab::gl {

namespace {

ColorMaterialMode toColorMaterialMode(GLenum mode) {
  return fromGl(kColorMaterialModeNames, mode).value_or(ColorMaterialMode::AmbientAndDiffuse);
}

Face toFace(GLenum face) {
  return fromGl(kFaceNames, face).value_or(Face::FrontAndBack);
}

bool coversSide(Face face, Face side) {
  return face == Face::FrontAndBack || face == side;
}

// Material attributes as bits, to tell which ones colour material tracks (Mesa ignores
// glMaterial for those while GL_COLOR_MATERIAL is on).
enum : unsigned { kAmbient = 1, kDiffuse = 2, kSpecular = 4, kEmission = 8, kShininess = 16 };

unsigned materialBits(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
      return kAmbient;
    case GL_DIFFUSE:
      return kDiffuse;
    case GL_SPECULAR:
      return kSpecular;
    case GL_EMISSION:
      return kEmission;
    case GL_SHININESS:
      return kShininess;
    case GL_AMBIENT_AND_DIFFUSE:
      return kAmbient | kDiffuse;
    default:
      return 0;
  }
}

unsigned trackedBits(ColorMaterialMode mode) {
  switch (mode) {
    case ColorMaterialMode::Emission:
      return kEmission;
    case ColorMaterialMode::Ambient:
      return kAmbient;
    case ColorMaterialMode::Diffuse:
      return kDiffuse;
    case ColorMaterialMode::Specular:
      return kSpecular;
    case ColorMaterialMode::AmbientAndDiffuse:
      break;
  }
  return kAmbient | kDiffuse;
}

void setMaterialBits(Material& m, unsigned bits, const glm::vec4& c, float shininess) {
  if (bits & kAmbient) m.setAmbient(c);
  if (bits & kDiffuse) m.setDiffuse(c);
  if (bits & kSpecular) m.setSpecular(c);
  if (bits & kEmission) m.setEmission(c);
  if (bits & kShininess) m.setShininess(shininess);
}

}  // namespace

GLenum fromColorMaterialMode(ColorMaterialMode mode) {
  return glOf(kColorMaterialModeNames, mode);
}

GLenum fromFace(Face face) {
  return glOf(kFaceNames, face);
}

void Context::applyColorMaterial() {
  const ColorMaterial& cm = lighting_.state.get().colorMaterial;
  if (!cm.enabled) return;
  // GL 2.1 §2.14.3: while enabled, the tracked material parameters follow the current colour.
  const unsigned bits = trackedBits(cm.mode);
  try {
    if (coversSide(cm.face, Face::Front))
      setMaterialBits(lighting_.state.edit().front, bits, current_.color, 0.0f);
    if (coversSide(cm.face, Face::Back))
      setMaterialBits(lighting_.state.edit().back, bits, current_.color, 0.0f);
  } catch (const ParameterError&) {
    // A non-finite colour: the material keeps its previous value.
  }
}

int Context::lightParamCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
      return 4;
    case GL_SPOT_DIRECTION:
      return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
    case GL_SHADOWS_LIGHTLAB:
    case GL_SHADOW_MAP_SIZE_LIGHTLAB:
    case GL_SHADOW_BIAS_LIGHTLAB:
      return 1;
    default:
      return 0;
  }
}

int Context::materialParamCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
      return 4;
    case GL_COLOR_INDEXES:
      return 3;
    case GL_SHININESS:
      return 1;
    default:
      return 0;
  }
}

int Context::lightModelParamCount(GLenum pname) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
    case GL_LIGHT_MODEL_TWO_SIDE:
    case GL_LIGHT_MODEL_COLOR_CONTROL:
    case GL_LIGHT_MODEL_VARIANT_LIGHTLAB:
    case GL_SHADOW_PCF_SIZE_LIGHTLAB:
      return 1;
    default:
      return 0;
  }
}

bool Context::isFace(GLenum face) {
  return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
}

void Context::material(GLenum face, GLenum pname, const GLfloat* p) {
  if (reject(!isFace(face) || materialParamCount(pname) == 0, GL_INVALID_ENUM)) return;
  if (pname == GL_COLOR_INDEXES) {  // kept and reported; they light nothing in RGBA
    if (face != GL_BACK) small.colorIndexes[0] = glm::vec3(p[0], p[1], p[2]);
    if (face != GL_FRONT) small.colorIndexes[1] = glm::vec3(p[0], p[1], p[2]);
    return;
  }
  unsigned bits = materialBits(pname);
  const ColorMaterial& cm = lighting_.state.get().colorMaterial;
  const glm::vec4 c = pname == GL_SHININESS ? glm::vec4(0.0f) : glm::vec4(p[0], p[1], p[2], p[3]);
  const float shininess = p[0];
  Material front = lighting_.state.get().front, back = lighting_.state.get().back;
  try {
    for (Face side : {Face::Front, Face::Back}) {
      if (!coversSide(toFace(face), side)) continue;
      unsigned sideBits = bits;
      // Mesa (main/light.c) leaves the parameters colour material tracks alone.
      if (cm.enabled && coversSide(cm.face, side)) sideBits &= ~trackedBits(cm.mode);
      // Validate even what is skipped, so that a bad value is an error either way.
      Material probe;
      setMaterialBits(probe, bits, c, shininess);
      setMaterialBits(side == Face::Front ? front : back, sideBits, c, shininess);
    }
  } catch (const ParameterError&) {
    error(GL_INVALID_VALUE);
    return;
  }
  LightingState& state = lighting_.state.edit();
  state.front = front;
  state.back = back;
}

void Context::colorMaterial(GLenum face, GLenum mode) {
  if (refuses(!isFace(face) || materialBits(mode) == 0 || mode == GL_SHININESS)) return;
  ColorMaterial& cm = lighting_.state.edit().colorMaterial;
  cm.face = toFace(face);
  cm.mode = toColorMaterialMode(mode);
  applyColorMaterial();
}

void Context::light(GLenum lightName, GLenum pname, const GLfloat* p) {
  if (refuses()) return;
  const int i = static_cast<int>(lightName) - GL_LIGHT0;
  if (reject(i < 0 || i >= kMaxLights || lightParamCount(pname) == 0, GL_INVALID_ENUM)) return;
  // lightlab's shadow parameters (glext_lightlab.h), kept beside the lighting core's light.
  LightShadowParams& shadow = shadows_.lights[static_cast<std::size_t>(i)];
  switch (pname) {
    case GL_SHADOWS_LIGHTLAB:
      shadow.on = p[0] != 0.0f;
      return;
    case GL_SHADOW_MAP_SIZE_LIGHTLAB:
      if (reject(
              !(p[0] >= kMinShadowMapSize && p[0] <= kMaxShadowMapSize) || p[0] != std::floor(p[0]),
              GL_INVALID_VALUE))
        return;
      shadow.mapSize = static_cast<int>(p[0]);
      return;
    case GL_SHADOW_BIAS_LIGHTLAB:
      if (reject(!(p[0] >= 0.0f && p[0] <= kMaxShadowBias), GL_INVALID_VALUE)) return;
      shadow.bias = p[0];
      return;
    default:
      break;
  }
  Light& l = lighting_.state.edit().lights[static_cast<std::size_t>(i)];
  try {
    switch (pname) {
      case GL_AMBIENT:
        l.setAmbient({p[0], p[1], p[2], p[3]});
        break;
      case GL_DIFFUSE:
        l.setDiffuse({p[0], p[1], p[2], p[3]});
        break;
      case GL_SPECULAR:
        l.setSpecular({p[0], p[1], p[2], p[3]});
        break;
      // Stored in eye space, transformed by the modelview in force (GL 2.1 §2.14.1).
      case GL_POSITION:
        l.setPosition({p[0], p[1], p[2], p[3]}, modelview());
        break;
      case GL_SPOT_DIRECTION:
        l.setSpotDirection({p[0], p[1], p[2]}, modelview());
        break;
      case GL_SPOT_EXPONENT:
        l.setSpotExponent(p[0]);
        break;
      case GL_SPOT_CUTOFF:
        l.setSpotCutoff(p[0]);
        break;
      case GL_CONSTANT_ATTENUATION:
        l.setConstantAttenuation(p[0]);
        break;
      case GL_LINEAR_ATTENUATION:
        l.setLinearAttenuation(p[0]);
        break;
      case GL_QUADRATIC_ATTENUATION:
        l.setQuadraticAttenuation(p[0]);
        break;
      default:
        break;
    }
  } catch (const ParameterError&) {
    error(GL_INVALID_VALUE);
  }
}

void Context::lightModel(GLenum pname, const GLfloat* p) {
  if (refuses()) return;
  LightModel& m = lighting_.state.edit().model;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      try {
        m.setAmbient({p[0], p[1], p[2], p[3]});
      } catch (const ParameterError&) {
        error(GL_INVALID_VALUE);
      }
      return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      m.localViewer = p[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_TWO_SIDE:
      m.twoSide = p[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      const auto v = static_cast<GLenum>(p[0]);
      if (v == GL_SINGLE_COLOR) {
        m.colorControl = ColorControl::SingleColor;
      } else if (v == GL_SEPARATE_SPECULAR_COLOR) {
        m.colorControl = ColorControl::SeparateSpecularColor;
      } else {
        error(GL_INVALID_ENUM);
      }
      return;
    }
    case GL_SHADOW_PCF_SIZE_LIGHTLAB:
      if (reject(!(p[0] >= 1.0f && p[0] <= kMaxShadowPcfSize) || p[0] != std::floor(p[0]),
                 GL_INVALID_VALUE))
        return;
      shadows_.pcfSize = static_cast<int>(p[0]);
      return;
    case GL_LIGHT_MODEL_VARIANT_LIGHTLAB: {
      const auto v = static_cast<GLenum>(p[0]);
      if (v == GL_OPENGL_LIGHTLAB) {
        lighting_.variant = LightingVariant::OpenGL;
      } else if (v == GL_TEXTBOOK_LIGHTLAB) {
        lighting_.variant = LightingVariant::Textbook;
      } else {
        error(GL_INVALID_ENUM);
      }
      return;
    }
    default:
      error(GL_INVALID_ENUM);
      return;
  }
}

bool Context::getLight(GLenum lightName, GLenum pname, GLfloat* p) {
  if (refuses()) return false;
  const int i = static_cast<int>(lightName) - GL_LIGHT0;
  if (reject(i < 0 || i >= kMaxLights || lightParamCount(pname) == 0, GL_INVALID_ENUM))
    return false;
  const Light& l = lighting_.state.get().lights[static_cast<std::size_t>(i)];
  auto put4 = [&](const glm::vec4& v) {
    for (int k = 0; k < 4; ++k) p[k] = v[k];
  };
  switch (pname) {
    case GL_AMBIENT:
      put4(l.ambient());
      break;
    case GL_DIFFUSE:
      put4(l.diffuse());
      break;
    case GL_SPECULAR:
      put4(l.specular());
      break;
    case GL_POSITION:
      put4(l.position());
      break;
    case GL_SPOT_DIRECTION:
      for (int k = 0; k < 3; ++k) p[k] = l.spotDirection()[k];
      break;
    case GL_SPOT_EXPONENT:
      p[0] = l.spotExponent();
      break;
    case GL_SPOT_CUTOFF:
      p[0] = l.spotCutoff();
      break;
    case GL_CONSTANT_ATTENUATION:
      p[0] = l.constantAttenuation();
      break;
    case GL_LINEAR_ATTENUATION:
      p[0] = l.linearAttenuation();
      break;
    case GL_QUADRATIC_ATTENUATION:
      p[0] = l.quadraticAttenuation();
      break;
    case GL_SHADOWS_LIGHTLAB:
      p[0] = shadows_.lights[static_cast<std::size_t>(i)].on ? 1.0f : 0.0f;
      break;
    case GL_SHADOW_MAP_SIZE_LIGHTLAB:
      p[0] = static_cast<float>(shadows_.lights[static_cast<std::size_t>(i)].mapSize);
      break;
    case GL_SHADOW_BIAS_LIGHTLAB:
      p[0] = shadows_.lights[static_cast<std::size_t>(i)].bias;
      break;
    default:
      break;
  }
  return true;
}

bool Context::getMaterial(GLenum face, GLenum pname, GLfloat* p) {
  if (refuses((face != GL_FRONT && face != GL_BACK) || materialParamCount(pname) == 0 ||
              pname == GL_AMBIENT_AND_DIFFUSE))
    return false;
  const Material& m = face == GL_FRONT ? lighting_.state.get().front : lighting_.state.get().back;
  auto put4 = [&](const glm::vec4& v) {
    for (int k = 0; k < 4; ++k) p[k] = v[k];
  };
  switch (pname) {
    case GL_AMBIENT:
      put4(m.ambient());
      break;
    case GL_DIFFUSE:
      put4(m.diffuse());
      break;
    case GL_SPECULAR:
      put4(m.specular());
      break;
    case GL_EMISSION:
      put4(m.emission());
      break;
    case GL_SHININESS:
      p[0] = m.shininess();
      break;
    case GL_COLOR_INDEXES:
      for (int k = 0; k < 3; ++k) p[k] = small.colorIndexes[face == GL_FRONT ? 0 : 1][k];
      break;
    default:
      break;
  }
  return true;
}

void Context::shadeModel(GLenum mode) {
  if (refuses(mode != GL_FLAT && mode != GL_SMOOTH && mode != GL_PHONG_LIGHTLAB)) return;
  lighting_.shadeModel = mode;
}

}  // namespace lightlab::gl
