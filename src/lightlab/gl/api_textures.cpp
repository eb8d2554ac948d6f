// The texture entry points (GL 2.1 §3.8): names, binding, glTexImage2D, parameters and the
// texture environment (api.cpp says how every entry point converts and forwards to the current
// Context).
#include <GL/gl.h>

#include <array>
#include <utility>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

namespace {

// A parameter vector as floats: a colour's four components (`color`; integers by GL 2.1
// table 2.9, as Mesa's INT_TO_FLOAT) or one value.
std::array<GLfloat, 4> vectorParam(bool color, const GLfloat* p) {
  if (color) return {p[0], p[1], p[2], p[3]};
  return {p[0], 0.0f, 0.0f, 0.0f};
}
std::array<GLfloat, 4> vectorParam(bool color, const GLint* p) {
  if (color) return {intToFloat(p[0]), intToFloat(p[1]), intToFloat(p[2]), intToFloat(p[3])};
  return {static_cast<GLfloat>(p[0]), 0.0f, 0.0f, 0.0f};
}

}  // namespace

extern "C" {

void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  guarded([&](Context& c) { c.genTextures(n, textures); });
}
void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  guarded([&](Context& c) { c.deleteTextures(n, textures); });
}
GLboolean GLAPIENTRY glIsTexture(GLuint texture) {
  return guarded(GLboolean{GL_FALSE}, [&](Context& c) -> GLboolean {
    return c.isTexture(texture) ? GL_TRUE : GL_FALSE;
  });
}
void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) {
  record([=](Context& c) { c.bindTexture(target, texture); });
}
void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                             GLsizei height, GLint border, GLenum format, GLenum type,
                             const GLvoid* pixels) {
  guarded([&](Context& c) {
    // Unpacked now, under the unpack state in force (GL 2.1 §5.4: lists keep the pixel values),
    // and only once the arguments are valid: a call GL rejects allocates nothing, and its error
    // is the command's, recorded in a list as the command would run.
    TexImage image{target, level, internalFormat, width, height, border, format, type, {}};
    if (Context::texImageError(image) == GL_NO_ERROR) {
      image.texels = c.unpackTexImage(width, height, format, pixels);
    }
    c.dispatch([image = std::move(image)](Context& k) { k.texImage2D(image); });
  });
}
// glTexParameter*: every form as floats (enum values are exact), as Mesa's
// _mesa_texture_parameter* convert them: an integer vector's colour by GL 2.1 table 2.9.
void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  record([=](Context& c) { c.texParameter(target, pname, {param, 0.0f, 0.0f, 0.0f}, false); });
}
void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  glTexParameterf(target, pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (!params) return;
  record([=, v = vectorParam(pname == GL_TEXTURE_BORDER_COLOR, params)](Context& c) {
    c.texParameter(target, pname, v, true);
  });
}
void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  if (!params) return;
  record([=, v = vectorParam(pname == GL_TEXTURE_BORDER_COLOR, params)](Context& c) {
    c.texParameter(target, pname, v, true);
  });
}
// glTexEnv*: as Mesa, every form through the float vector (a scalar GL_TEXTURE_ENV_COLOR sets
// (param, 0, 0, 0)).
void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  record([=](Context& c) { c.texEnv(target, pname, {param, 0.0f, 0.0f, 0.0f}); });
}
void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  glTexEnvf(target, pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (!params) return;
  record([=, v = vectorParam(pname == GL_TEXTURE_ENV_COLOR, params)](Context& c) {
    c.texEnv(target, pname, v);
  });
}
void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  if (!params) return;
  record([=, v = vectorParam(pname == GL_TEXTURE_ENV_COLOR, params)](Context& c) {
    c.texEnv(target, pname, v);
  });
}

}  // extern "C"
