// Shared by the Mesa differential tests and bench/: lightlab's state handed to OpenGL 1.x as a
// program would hand it (enums, materials, lights in eye space under an identity modelview, the
// light model, the frame and raster state). No test framework here (image_match.h has the image
// tests' verdict).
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

/// Every light (already in eye space: set under the identity modelview) and the light model.
inline void setLighting(const LightingState& s) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const Light& l = s.lights[i];
    const GLenum id = GLenum(GL_LIGHT0 + i);
    glLightfv(id, GL_AMBIENT, glm::value_ptr(l.ambient()));
    glLightfv(id, GL_DIFFUSE, glm::value_ptr(l.diffuse()));
    glLightfv(id, GL_SPECULAR, glm::value_ptr(l.specular()));
    glLightfv(id, GL_POSITION, glm::value_ptr(l.position()));
    glLightfv(id, GL_SPOT_DIRECTION, glm::value_ptr(l.spotDirection()));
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
  const LightModel& lm = s.model;
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(lm.ambient()));
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, lm.localViewer);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, lm.twoSide);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, lm.colorControl == ColorControl::SingleColor
                                                  ? GL_SINGLE_COLOR
                                                  : GL_SEPARATE_SPECULAR_COLOR);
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

}  // namespace lightlab::testing
