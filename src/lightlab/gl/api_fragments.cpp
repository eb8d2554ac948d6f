// The per-fragment operations' entry points: the alpha test, stencil, blending (with the imaging
// subset's glBlendEquation and glBlendColor) and the logical operation. Each is compiled into a
// display list as GL 2.1 §5.4 says (api.cpp says how entry points convert and forward).
#include <GL/gl.h>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

extern "C" {

void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref) {
  record([=](Context& c) { c.alphaFunc(func, ref); });
}
void GLAPIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  record([=](Context& c) { c.stencilFunc(func, ref, mask); });
}
void GLAPIENTRY glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  record([=](Context& c) { c.stencilOp(fail, zfail, zpass); });
}
void GLAPIENTRY glStencilMask(GLuint mask) {
  record([=](Context& c) { c.stencilMask(mask); });
}
void GLAPIENTRY glClearStencil(GLint s) {
  record([=](Context& c) { c.clearStencil(s); });
}
void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
  record([=](Context& c) { c.blendFunc(sfactor, dfactor); });
}
void GLAPIENTRY glBlendEquation(GLenum mode) {
  record([=](Context& c) { c.blendEquation(mode); });
}
void GLAPIENTRY glBlendColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha) {
  record([=](Context& c) { c.blendColor({red, green, blue, alpha}); });
}
void GLAPIENTRY glLogicOp(GLenum opcode) {
  record([=](Context& c) { c.logicOp(opcode); });
}

}  // extern "C"
