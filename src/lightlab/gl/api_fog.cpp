// The fog entry points (glFogf, glFogfv, glFogi, glFogiv): each converts its arguments to
// floats as Mesa's main/fog.c does — an integer colour as a signed normalized value (GL 2.1
// table 2.9), every other integer as its value — and records or runs FogAttrib::set, so that
// display lists compile them (GL 2.1 §5.4).
#include <array>
#include <type_traits>

#include "lightlab/gl/api_common.h"
#include "lightlab/gl/context.h"

using namespace lightlab::gl::api;
using lightlab::gl::FogAttrib;

namespace {

using Params = std::array<GLfloat, 4>;

// The values pname takes from a caller's array (4 for the colour, else 1), the rest zero.
template <class T>
Params copyFog(GLenum pname, const T* params) {
  Params p{};
  for (int k = 0; k < FogAttrib::paramCount(pname); ++k) {
    const auto i = static_cast<std::size_t>(k);
    if constexpr (std::is_same_v<T, GLint>) {
      p[i] = pname == GL_FOG_COLOR ? intToFloat(params[k]) : static_cast<GLfloat>(params[k]);
    } else {
      p[i] = params[k];
    }
  }
  return p;
}

}  // namespace

extern "C" {

// A single value for any pname, the others zero (Mesa's _mesa_Fogf: glFogf(GL_FOG_COLOR, r)
// sets (r, 0, 0, 0)).
void GLAPIENTRY glFogf(GLenum pname, GLfloat param) {
  record(
      [=, p = Params{param, 0.0f, 0.0f, 0.0f}](Context& c) { FogAttrib::set(c, pname, p.data()); });
}
void GLAPIENTRY glFogi(GLenum pname, GLint param) {
  glFogf(pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glFogfv(GLenum pname, const GLfloat* params) {
  if (params) {
    record([=, p = copyFog(pname, params)](Context& c) { FogAttrib::set(c, pname, p.data()); });
  }
}
void GLAPIENTRY glFogiv(GLenum pname, const GLint* params) {
  if (params) {
    record([=, p = copyFog(pname, params)](Context& c) { FogAttrib::set(c, pname, p.data()); });
  }
}

}  // extern "C"
