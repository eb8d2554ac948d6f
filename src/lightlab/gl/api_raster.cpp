// The pixel entry points (GL 2.1 §2.13, §3.6–3.7, §4.2.4): glRasterPos in its 24 forms,
// glBitmap, glDrawPixels, glCopyPixels, glPixelZoom, glPixelTransfer, glAccum and glClearAccum
// (api.cpp says how every entry point converts and forwards to the current Context). glBitmap and
// glDrawPixels unpack the client's pixels when called, under the unpack modes then current, so
// that a display list keeps the pixels (GL 2.1 §5.4), and validate the rest when they run.
#include <GL/gl.h>

#include <memory>
#include <vector>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

extern "C" {

void GLAPIENTRY glRasterPos2s(GLshort x, GLshort y) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), 0.0f, 1.0f}](Context& c) {
    c.rasterPos(p);
  });
}
void GLAPIENTRY glRasterPos2sv(const GLshort* v) {
  if (v) {
    record([p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]), 0.0f, 1.0f}](
               Context& c) { c.rasterPos(p); });
  }
}
void GLAPIENTRY glRasterPos2i(GLint x, GLint y) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), 0.0f, 1.0f}](Context& c) {
    c.rasterPos(p);
  });
}
void GLAPIENTRY glRasterPos2iv(const GLint* v) {
  if (v) {
    record([p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]), 0.0f, 1.0f}](
               Context& c) { c.rasterPos(p); });
  }
}
void GLAPIENTRY glRasterPos2f(GLfloat x, GLfloat y) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), 0.0f, 1.0f}](Context& c) {
    c.rasterPos(p);
  });
}
void GLAPIENTRY glRasterPos2fv(const GLfloat* v) {
  if (v) {
    record([p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]), 0.0f, 1.0f}](
               Context& c) { c.rasterPos(p); });
  }
}
void GLAPIENTRY glRasterPos2d(GLdouble x, GLdouble y) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), 0.0f, 1.0f}](Context& c) {
    c.rasterPos(p);
  });
}
void GLAPIENTRY glRasterPos2dv(const GLdouble* v) {
  if (v) {
    record([p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]), 0.0f, 1.0f}](
               Context& c) { c.rasterPos(p); });
  }
}
void GLAPIENTRY glRasterPos3s(GLshort x, GLshort y, GLshort z) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 1.0f}](
             Context& c) { c.rasterPos(p); });
}
void GLAPIENTRY glRasterPos3sv(const GLshort* v) {
  if (v) {
    record([p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]),
                          static_cast<float>(v[2]), 1.0f}](Context& c) { c.rasterPos(p); });
  }
}
void GLAPIENTRY glRasterPos3i(GLint x, GLint y, GLint z) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 1.0f}](
             Context& c) { c.rasterPos(p); });
}
void GLAPIENTRY glRasterPos3iv(const GLint* v) {
  if (v) {
    record([p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]),
                          static_cast<float>(v[2]), 1.0f}](Context& c) { c.rasterPos(p); });
  }
}
void GLAPIENTRY glRasterPos3f(GLfloat x, GLfloat y, GLfloat z) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 1.0f}](
             Context& c) { c.rasterPos(p); });
}
void GLAPIENTRY glRasterPos3fv(const GLfloat* v) {
  if (v) {
    record([p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]),
                          static_cast<float>(v[2]), 1.0f}](Context& c) { c.rasterPos(p); });
  }
}
void GLAPIENTRY glRasterPos3d(GLdouble x, GLdouble y, GLdouble z) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), 1.0f}](
             Context& c) { c.rasterPos(p); });
}
void GLAPIENTRY glRasterPos3dv(const GLdouble* v) {
  if (v) {
    record([p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]),
                          static_cast<float>(v[2]), 1.0f}](Context& c) { c.rasterPos(p); });
  }
}
void GLAPIENTRY glRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
                        static_cast<float>(w)}](Context& c) { c.rasterPos(p); });
}
void GLAPIENTRY glRasterPos4sv(const GLshort* v) {
  if (v) {
    record(
        [p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                       static_cast<float>(v[3])}](Context& c) { c.rasterPos(p); });
  }
}
void GLAPIENTRY glRasterPos4i(GLint x, GLint y, GLint z, GLint w) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
                        static_cast<float>(w)}](Context& c) { c.rasterPos(p); });
}
void GLAPIENTRY glRasterPos4iv(const GLint* v) {
  if (v) {
    record(
        [p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                       static_cast<float>(v[3])}](Context& c) { c.rasterPos(p); });
  }
}
void GLAPIENTRY glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
                        static_cast<float>(w)}](Context& c) { c.rasterPos(p); });
}
void GLAPIENTRY glRasterPos4fv(const GLfloat* v) {
  if (v) {
    record(
        [p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                       static_cast<float>(v[3])}](Context& c) { c.rasterPos(p); });
  }
}
void GLAPIENTRY glRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  record([p = glm::vec4{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
                        static_cast<float>(w)}](Context& c) { c.rasterPos(p); });
}
void GLAPIENTRY glRasterPos4dv(const GLdouble* v) {
  if (v) {
    record(
        [p = glm::vec4{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                       static_cast<float>(v[3])}](Context& c) { c.rasterPos(p); });
  }
}

void GLAPIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                         GLfloat ymove, const GLubyte* bitmap) {
  guarded([&](Context& c) {
    auto bits = std::make_shared<const std::vector<float>>(lightlab::gl::unpackImage(
        c.unpackModes(), width, height, GL_COLOR_INDEX, GL_BITMAP, bitmap));
    c.dispatch([=](Context& k) { k.bitmap(width, height, xorig, yorig, xmove, ymove, *bits); });
  });
}
void GLAPIENTRY glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type,
                             const GLvoid* pixels) {
  guarded([&](Context& c) {
    // Unpacked only when the arguments are valid (the command reports the error when it runs).
    const bool valid = width >= 0 && height >= 0 && c.drawPixelsError(format, type) == GL_NO_ERROR;
    auto values = std::make_shared<const std::vector<float>>(
        valid ? lightlab::gl::unpackImage(c.unpackModes(), width, height, format, type, pixels)
              : std::vector<float>());
    c.dispatch([=](Context& k) { k.drawPixels(width, height, format, type, *values); });
  });
}
void GLAPIENTRY glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  record([=](Context& c) { c.copyPixels(x, y, width, height, type); });
}
void GLAPIENTRY glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  record([=](Context& c) { c.pixelZoom(xfactor, yfactor); });
}
void GLAPIENTRY glPixelTransferf(GLenum pname, GLfloat param) {
  record([=](Context& c) { c.pixelTransfer(pname, param); });
}
void GLAPIENTRY glPixelTransferi(GLenum pname, GLint param) {
  glPixelTransferf(pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glAccum(GLenum op, GLfloat value) {
  record([=](Context& c) { c.accum(op, value); });
}
void GLAPIENTRY glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  record([=](Context& c) { c.clearAccum({red, green, blue, alpha}); });
}

}  // extern "C"
