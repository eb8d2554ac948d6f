// The attribute stacks' entry points and glInterleavedArrays (api.cpp says how every entry
// point converts and forwards to the current Context). GL 1.1 §5.4: glPushAttrib and
// glPopAttrib compile into display lists; glPushClientAttrib, glPopClientAttrib and
// glInterleavedArrays are client state and run at once, also while a list is compiled.
#include <GL/gl.h>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

extern "C" {

void GLAPIENTRY glPushAttrib(GLbitfield mask) {
  record([=](Context& c) { c.pushAttrib(mask); });
}
void GLAPIENTRY glPopAttrib(void) {
  record([](Context& c) { c.popAttrib(); });
}
void GLAPIENTRY glPushClientAttrib(GLbitfield mask) {
  guarded([&](Context& c) { c.pushClientAttrib(mask); });
}
void GLAPIENTRY glPopClientAttrib(void) {
  guarded([](Context& c) { c.popClientAttrib(); });
}
void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* pointer) {
  guarded([&](Context& c) { c.interleavedArrays(format, stride, pointer); });
}

}  // extern "C"
