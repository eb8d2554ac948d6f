// The state queries (GL 2.1 §6.1): glGetError, glGet* through the Context's table with §6.1.2's
// conversions, and glGetString (api.cpp says how every entry point converts and forwards to the
// current Context).
#include <GL/gl.h>

#include <cmath>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

namespace {

// glGet*v: a NULL out is validated as any call and receives nothing.
template <class T, class Convert>
void getValues(GLenum pname, T* out, Convert convert) {
  guarded([&](Context& c) {
    QueryValue q;
    if (!c.query(pname, q) || out == nullptr) return;
    for (int k = 0; k < q.count; ++k) out[k] = convert(q.kind, q.v[k]);
  });
}

const GLubyte* getString(Context& c, GLenum name) {
  const char* s = nullptr;
  switch (name) {
    case GL_VENDOR:
      s = "lightlab";
      break;
    case GL_RENDERER:
      s = "lightlab CPU rasterizer (OpenGL 1.x lighting subset)";
      break;
    case GL_VERSION:
      s = "1.5 lightlab 0.1.0";
      break;
    case GL_EXTENSIONS:
      s = "GL_EXT_rescale_normal GL_EXT_separate_specular_color GL_LIGHTLAB_per_pixel_lighting "
          "GL_LIGHTLAB_shadows";
      break;
    default:
      c.error(GL_INVALID_ENUM);
      return nullptr;
  }
  if (c.insideBeginEnd()) {
    c.error(GL_INVALID_OPERATION);
    return nullptr;
  }
  return reinterpret_cast<const GLubyte*>(s);
}

}  // namespace

extern "C" {

GLenum GLAPIENTRY glGetError(void) {
  return guarded(GLenum{GL_NO_ERROR}, [](Context& c) { return c.getError(); });
}
void GLAPIENTRY glGetFloatv(GLenum pname, GLfloat* params) {
  getValues(pname, params, [](QueryValue::Kind, double v) { return static_cast<GLfloat>(v); });
}
void GLAPIENTRY glGetDoublev(GLenum pname, GLdouble* params) {
  getValues(pname, params, [](QueryValue::Kind, double v) { return v; });
}
void GLAPIENTRY glGetBooleanv(GLenum pname, GLboolean* params) {
  getValues(pname, params, [](QueryValue::Kind, double v) {
    return static_cast<GLboolean>(v != 0.0 ? GL_TRUE : GL_FALSE);
  });
}
void GLAPIENTRY glGetIntegerv(GLenum pname, GLint* params) {
  getValues(pname, params, [](QueryValue::Kind kind, double v) {
    // GL 2.1 §6.1.2: colours, normals and depth values map linearly, other floats round.
    switch (kind) {
      case QueryValue::Kind::Normalized:
        return floatToInt(v);
      case QueryValue::Kind::Float:
        return static_cast<GLint>(std::lround(v));
      default:
        return static_cast<GLint>(v);
    }
  });
}
void GLAPIENTRY glGetPointerv(GLenum pname, GLvoid** params) {
  guarded([&](Context& c) {
    void* p = nullptr;
    if (c.pointer(pname, p) && params != nullptr) *params = p;
  });
}
const GLubyte* GLAPIENTRY glGetString(GLenum name) {
  return guarded(static_cast<const GLubyte*>(nullptr),
                 [&](Context& c) { return getString(c, name); });
}

}  // extern "C"
