// The display list entry points (GL 2.1 §5.4) (api.cpp says how every entry point converts and
// forwards to the current Context).
#include <GL/gl.h>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

extern "C" {

void GLAPIENTRY glNewList(GLuint list, GLenum mode) {
  guarded([&](Context& c) { c.newList(list, mode); });
}
void GLAPIENTRY glEndList(void) {
  guarded([&](Context& c) { c.endList(); });
}
void GLAPIENTRY glCallList(GLuint list) {
  record([=](Context& c) { c.callList(list); });
}
void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
  guarded([&](Context& c) { c.callLists(n, type, lists); });
}
void GLAPIENTRY glListBase(GLuint base) {
  guarded([&](Context& c) { c.listBase(base); });
}
GLuint GLAPIENTRY glGenLists(GLsizei range) {
  return guarded(GLuint{0}, [&](Context& c) { return c.genLists(range); });
}
void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range) {
  guarded([&](Context& c) { c.deleteLists(list, range); });
}
GLboolean GLAPIENTRY glIsList(GLuint list) {
  return guarded(GLboolean{GL_FALSE}, [&](Context& c) -> GLboolean {
    if (c.refuses()) return GL_FALSE;
    return c.isList(list) ? GL_TRUE : GL_FALSE;
  });
}

}  // extern "C"
