// The selection and feedback entry points (GL 1.1 §5.2, §5.3) (api.cpp says how every entry
// point converts and forwards to the current Context). Display lists (GL 2.1 §5.4): glRenderMode,
// glSelectBuffer and glFeedbackBuffer run at once; the name stack and glPassThrough are compiled.
#include <GL/gl.h>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

extern "C" {

GLint GLAPIENTRY glRenderMode(GLenum mode) {
  return guarded(GLint{0}, [&](Context& c) { return c.renderMode(mode); });
}
void GLAPIENTRY glSelectBuffer(GLsizei size, GLuint* buffer) {
  guarded([&](Context& c) { c.selectBuffer(size, buffer); });
}
void GLAPIENTRY glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  guarded([&](Context& c) { c.feedbackBuffer(size, type, buffer); });
}
void GLAPIENTRY glInitNames(void) {
  record([](Context& c) { c.initNames(); });
}
void GLAPIENTRY glLoadName(GLuint name) {
  record([=](Context& c) { c.loadName(name); });
}
void GLAPIENTRY glPushName(GLuint name) {
  record([=](Context& c) { c.pushName(name); });
}
void GLAPIENTRY glPopName(void) {
  record([](Context& c) { c.popName(); });
}
void GLAPIENTRY glPassThrough(GLfloat token) {
  record([=](Context& c) { c.passThrough(token); });
}

}  // extern "C"
