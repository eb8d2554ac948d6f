// The user clip planes' entry points (GL 2.1 §2.12; api.cpp says how every entry point converts
// and forwards to the current Context): glClipPlane compiles into display lists with a copy of
// its equation, glGetClipPlane runs at once. A NULL pointer makes either do nothing (Mesa reads
// or writes through it).
#include <GL/gl.h>

#include <glm/vec4.hpp>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

namespace {

// Mesa keeps the equation in float (the copy a display list keeps, too).
void clipPlane(GLenum plane, const GLdouble* equation) {
  record([plane, e = glm::vec4{f(equation[0]), f(equation[1]), f(equation[2]), f(equation[3])}](
             Context& c) { c.clipPlane(plane, e); });
}

}  // namespace

extern "C" {

void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble* equation) {
  if (equation) clipPlane(plane, equation);
}

void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble* equation) {
  guarded([&](Context& c) {
    glm::dvec4 e;
    if (!c.getClipPlane(plane, e) || equation == nullptr) return;
    for (int k = 0; k < 4; ++k) equation[k] = e[k];
  });
}

}  // extern "C"
