// The texture entry points (GL 2.1 §3.8): names, binding, glTexImage2D, parameters and the
// texture environment (api.cpp says how every entry point converts and forwards to the current
// Context).
#include <GL/gl.h>

#include <utility>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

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
void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  record([=](Context& c) { c.texParameter(target, pname, param); });
}
void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  glTexParameteri(target, pname, static_cast<GLint>(param));
}
void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  if (params) glTexParameteri(target, pname, params[0]);
}
void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (params) glTexParameteri(target, pname, static_cast<GLint>(params[0]));
}
void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  record([=](Context& c) { c.texEnv(target, pname, param); });
}
void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  glTexEnvi(target, pname, static_cast<GLint>(param));
}

}  // extern "C"
