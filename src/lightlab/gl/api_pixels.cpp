// The switches, rasterization and per-fragment state entry points (glEnable, culling, depth,
// masks, viewport, scissor, clear), the pixel store, glReadPixels and synchronization (api.cpp
// says how every entry point converts and forwards to the current Context).
#include <GL/gl.h>

#include <cmath>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

extern "C" {

void GLAPIENTRY glEnable(GLenum cap) {
  record([=](Context& c) { c.enable(cap, true); });
}
void GLAPIENTRY glDisable(GLenum cap) {
  record([=](Context& c) { c.enable(cap, false); });
}
GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
  return guarded(GLboolean{GL_FALSE},
                 [&](Context& c) -> GLboolean { return c.isEnabled(cap) ? GL_TRUE : GL_FALSE; });
}
void GLAPIENTRY glShadeModel(GLenum mode) {
  record([=](Context& c) { c.shadeModel(mode); });
}
void GLAPIENTRY glFrontFace(GLenum mode) {
  record([=](Context& c) { c.frontFace(mode); });
}
void GLAPIENTRY glCullFace(GLenum mode) {
  record([=](Context& c) { c.cullFace(mode); });
}
void GLAPIENTRY glDepthFunc(GLenum func) {
  record([=](Context& c) { c.depthFunc(func); });
}
void GLAPIENTRY glDepthMask(GLboolean flag) {
  record([=](Context& c) { c.depthMask(flag != GL_FALSE); });
}
void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  record(
      [=](Context& c) { c.colorMask(r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE); });
}
void GLAPIENTRY glDepthRange(GLclampd zNear, GLclampd zFar) {
  record([=](Context& c) { c.depthRange(zNear, zFar); });
}
void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  record([=](Context& c) { c.viewport(x, y, width, height); });
}
void GLAPIENTRY glPointSize(GLfloat size) {
  record([=](Context& c) { c.pointSize(size); });
}
void GLAPIENTRY glLineWidth(GLfloat width) {
  record([=](Context& c) { c.lineWidth(width); });
}
void GLAPIENTRY glLineStipple(GLint factor, GLushort pattern) {
  record([=](Context& c) { lightlab::gl::LineAttrib::setStipple(c, factor, pattern); });
}
void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  record([=](Context& c) { c.scissor(x, y, width, height); });
}
void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  record([=](Context& c) { c.clearColor({r, g, b, a}); });
}
void GLAPIENTRY glClearDepth(GLclampd depth) {
  record([=](Context& c) { c.clearDepth(depth); });
}
void GLAPIENTRY glClear(GLbitfield mask) {
  record([=](Context& c) { c.clear(mask); });
}
// glHint: api_small.cpp.

void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) {
  guarded([&](Context& c) { c.pixelStore(pname, param); });
}
void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param) {
  glPixelStorei(pname, static_cast<GLint>(std::lround(param)));
}
void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                             GLenum type, GLvoid* pixels) {
  guarded([&](Context& c) {
    // glReadBuffer(GL_NONE): nothing to read from (Mesa: GL_INVALID_OPERATION, after the size).
    if (c.small.readBuffer == GL_NONE && !c.insideBeginEnd() && width >= 0 && height >= 0) {
      c.error(GL_INVALID_OPERATION);
      return;
    }
    c.readPixels(x, y, width, height, format, type, pixels);
  });
}
void GLAPIENTRY glFlush(void) {
  guarded([&](Context& c) { c.finish(); });
}
void GLAPIENTRY glFinish(void) {
  guarded([&](Context& c) { c.finish(); });
}

}  // extern "C"
