// Shared by the Mesa differential tests and bench/: lightlab's scene handed to OpenGL 1.x as a
// program would hand it — enums, the frame and raster state, lights in eye space under an
// identity modelview, the light model, and per object its materials, modelview and texture. How
// the vertices are sent (glBegin in the tests, buffer objects in the bench) stays with each. No
// test framework here (image_match.h has the image tests' verdict).
#pragma once

#include <GL/gl.h>

#include <glm/gtc/type_ptr.hpp>

#include "lightlab/fixed/names.h"
#include "lightlab/scene/scene.h"

namespace lightlab::testing {

inline GLenum glFace(Face f) {
  return glOf(kFaceNames, f);
}

inline GLenum glMode(ColorMaterialMode m) {
  return glOf(kColorMaterialModeNames, m);
}

inline void setMaterial(GLenum face, const Material& m) {
  glMaterialfv(face, GL_AMBIENT, glm::value_ptr(m.ambient()));
  glMaterialfv(face, GL_DIFFUSE, glm::value_ptr(m.diffuse()));
  glMaterialfv(face, GL_SPECULAR, glm::value_ptr(m.specular()));
  glMaterialfv(face, GL_EMISSION, glm::value_ptr(m.emission()));
  glMaterialf(face, GL_SHININESS, m.shininess());
}

/// Light `id`'s parameters and its enable, with position and spot direction as given (they are
/// transformed by the modelview in force).
inline void setLight(GLenum id, const Light& l, const glm::vec4& position,
                     const glm::vec3& spotDirection) {
  glLightfv(id, GL_AMBIENT, glm::value_ptr(l.ambient()));
  glLightfv(id, GL_DIFFUSE, glm::value_ptr(l.diffuse()));
  glLightfv(id, GL_SPECULAR, glm::value_ptr(l.specular()));
  glLightfv(id, GL_POSITION, glm::value_ptr(position));
  glLightfv(id, GL_SPOT_DIRECTION, glm::value_ptr(spotDirection));
  glLightf(id, GL_SPOT_EXPONENT, l.spotExponent());
  glLightf(id, GL_SPOT_CUTOFF, l.spotCutoff());
  glLightf(id, GL_CONSTANT_ATTENUATION, l.constantAttenuation());
  glLightf(id, GL_LINEAR_ATTENUATION, l.linearAttenuation());
  glLightf(id, GL_QUADRATIC_ATTENUATION, l.quadraticAttenuation());
  if (l.enabled())
    glEnable(id);
  else
    glDisable(id);
}

inline void setLightModel(const LightModel& lm) {
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(lm.ambient()));
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, lm.localViewer);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, lm.twoSide);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, lm.colorControl == ColorControl::SingleColor
                                                  ? GL_SINGLE_COLOR
                                                  : GL_SEPARATE_SPECULAR_COLOR);
}

/// Every light (already in eye space: set under the identity modelview) and the light model.
inline void setLighting(const LightingState& s) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const Light& l = s.lights[i];
    setLight(GLenum(GL_LIGHT0 + i), l, l.position(), l.spotDirection());
  }
  setLightModel(s.model);
}

/// Viewport, clear, projection and the raster state of the scene.
inline void setFrame(const Scene& s) {
  glViewport(0, 0, s.width, s.height);
  glClearColor(s.clearColor.r, s.clearColor.g, s.clearColor.b, s.clearColor.a);
  glClearDepth(static_cast<double>(s.raster.clearDepth));
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(s.camera.clipFromView(float(s.width) / float(s.height))));
  if (s.raster.depthTest)
    glEnable(GL_DEPTH_TEST);
  else
    glDisable(GL_DEPTH_TEST);
  glDepthFunc(glOf(kDepthFuncNames, s.raster.depthFunc));
  glDepthRange(static_cast<double>(s.raster.depthNear), static_cast<double>(s.raster.depthFar));
  if (s.raster.cull != CullMode::None) {
    glEnable(GL_CULL_FACE);
    glCullFace(glOf(kCullNames, s.raster.cull));
  }
  glFrontFace(glOf(kFrontFaceNames, s.raster.frontFace));
  if (s.raster.normalize)
    glEnable(GL_NORMALIZE);
  else
    glDisable(GL_NORMALIZE);
  if (s.raster.rescaleNormal)
    glEnable(GL_RESCALE_NORMAL);
  else
    glDisable(GL_RESCALE_NORMAL);
}

/// The fixed-function pipeline set up for the scene: its frame (setFrame), its lights and light
/// model (setLighting), GL_LIGHTING on and the shade model (GL_FLAT for Flat, else GL_SMOOTH).
inline void setFixedFunction(const Scene& s) {
  setFrame(s);
  setLighting(eyeLighting(s));
  glEnable(GL_LIGHTING);
  glShadeModel(s.shading == Shading::Flat ? GL_FLAT : GL_SMOOTH);
}

/// An object's front and back materials and its colour material. Colour material is off while
/// the materials are set (it would redirect glMaterial's tracked parameters), on again after
/// when the object enables it.
inline void setObjectMaterials(const Object& o) {
  glDisable(GL_COLOR_MATERIAL);
  setMaterial(GL_FRONT, o.front);
  setMaterial(GL_BACK, o.back);
  glColorMaterial(glFace(o.colorMaterial.face), glMode(o.colorMaterial.mode));
  if (o.colorMaterial.enabled) glEnable(GL_COLOR_MATERIAL);
}

/// The modelview an object is drawn with: viewFromWorld · worldFromObject.
inline void loadModelview(const Scene& s, const Object& o) {
  glLoadMatrixf(glm::value_ptr(s.camera.viewFromWorld * o.worldFromObject));
}

/// The texels, filter and wrap modes of `t` into the bound GL_TEXTURE_2D (no mipmaps: one filter
/// for minification and magnification).
inline void setTextureImage(const Texture& t) {
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               t.texels.data());
  const GLint filter = GLint(glOf(kTextureFilterNames, t.filter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  auto wrap = [](TextureWrap w) { return GLint(glOf(kTextureWrapNames, w)); };
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap(t.wrapS));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap(t.wrapT));
}

/// Fixed-function texturing on, with the texture environment `env`, for the bound texture.
inline void enableTexturing(TexEnvMode env) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(glOf(kTexEnvNames, env)));
  glEnable(GL_TEXTURE_2D);
}

}  // namespace lightlab::testing
