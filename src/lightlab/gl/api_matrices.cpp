// The matrix entry points (GL 2.1 §2.11): the matrix mode, loads, products and stacks (api.cpp
// says how every entry point converts and forwards to the current Context).
#include <GL/gl.h>

#include <glm/gtc/type_ptr.hpp>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

namespace {

glm::mat4 matrixOf(const GLdouble* m) {
  glm::mat4 out;
  for (int k = 0; k < 16; ++k) out[k / 4][k % 4] = static_cast<float>(m[k]);
  return out;
}

glm::mat4 matrixOf(const GLfloat* m) {
  return glm::make_mat4(m);
}

}  // namespace

extern "C" {

void GLAPIENTRY glMatrixMode(GLenum mode) {
  record([=](Context& c) { c.matrixMode(mode); });
}
void GLAPIENTRY glLoadIdentity(void) {
  record([](Context& c) { c.loadIdentity(); });
}
// Mesa ignores a NULL matrix before any other check (not even Begin/End's).
void GLAPIENTRY glLoadMatrixf(const GLfloat* m) {
  if (m) record([mat = matrixOf(m)](Context& c) { c.loadMatrix(mat); });
}
void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
  if (m) record([mat = matrixOf(m)](Context& c) { c.loadMatrix(mat); });
}
void GLAPIENTRY glMultMatrixf(const GLfloat* m) {
  if (m) record([mat = matrixOf(m)](Context& c) { c.multMatrix(mat); });
}
void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
  if (m) record([mat = matrixOf(m)](Context& c) { c.multMatrix(mat); });
}
void GLAPIENTRY glPushMatrix(void) {
  record([](Context& c) { c.pushMatrix(); });
}
void GLAPIENTRY glPopMatrix(void) {
  record([](Context& c) { c.popMatrix(); });
}
void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  record([=](Context& c) { c.translate(x, y, z); });
}
void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  glTranslatef(f(x), f(y), f(z));
}
void GLAPIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  record([=](Context& c) { c.rotate(angle, x, y, z); });
}
void GLAPIENTRY glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  glRotatef(f(angle), f(x), f(y), f(z));
}
void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
  record([=](Context& c) { c.scale(x, y, z); });
}
void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
  glScalef(f(x), f(y), f(z));
}
void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble fa) {
  record([=](Context& c) { c.frustum(l, r, b, t, n, fa); });
}
void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble fa) {
  record([=](Context& c) { c.ortho(l, r, b, t, n, fa); });
}

}  // extern "C"
