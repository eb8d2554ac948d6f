// The pixel entry points (GL 2.1 §2.13, §3.6–3.7, §4.2.4): glRasterPos in its 24 forms,
// glBitmap, glDrawPixels, glCopyPixels, glPixelZoom, glPixelTransfer, glAccum and glClearAccum
// (api.cpp says how every entry point converts and forwards to the current Context). glBitmap and
// glDrawPixels unpack the client's pixels when called, under the unpack modes then current, so
// that a display list keeps the pixels (GL 2.1 §5.4), and validate the rest when they run.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;

namespace {

template <class T>
void pixelMap(Context& c, GLenum map, GLsizei size, const T* values, double max) {
  std::vector<float> v;
  // Read only what Context::pixelMap will take: a known table, a size in range, a power of two
  // for the index tables (so that an erroneous size never reads past the caller's array).
  const bool known = map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_A_TO_A;
  const bool sizeOk = size >= 1 && size <= lightlab::gl::kMaxPixelMapTable &&
                      (map > GL_PIXEL_MAP_I_TO_A || (size & (size - 1)) == 0);
  if (values != nullptr && known && sizeOk) {
    const bool index = map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
    v.resize(std::size_t(size));
    for (std::size_t i = 0; i < v.size(); ++i) {
      // In float, as Mesa's UINT_TO_FLOAT and USHORT_TO_FLOAT.
      v[i] = max == 0.0 || index ? static_cast<float>(values[i])
                                 : static_cast<float>(values[i]) * (1.0f / static_cast<float>(max));
    }
  }
  c.dispatch([=](Context& k) { k.pixelMap(map, size, v.empty() ? nullptr : v.data()); });
}
// glGetPixelMap*: the table's values into out (GL 2.1 §6.1.3): floats as stored; the integer
// forms' colour tables as Mesa converts them (FLOAT_TO_UINT; to shorts rounded), index tables
// the integers (clamped to the type).
template <class T>
void getPixelMap(Context& c, GLenum map, T* out, double max) {
  {
    const std::vector<float>* t = c.pixelMapTable(map);
    if (t == nullptr || out == nullptr) return;
    const bool index = map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
    for (std::size_t i = 0; i < t->size(); ++i) {
      const double v = (*t)[i];
      if (max == 0.0) {
        out[i] = static_cast<T>(v);
      } else if (index) {
        out[i] = static_cast<T>(std::clamp(v, 0.0, max));
      } else if (max == 65535.0) {
        out[i] = static_cast<T>(std::nearbyint(float(std::clamp(v, 0.0, 1.0)) * 65535.0f));
      } else {
        out[i] = static_cast<T>(std::clamp(v, 0.0, 1.0) * max);
      }
    }
  }
}

}  // namespace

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
// glPixelMap*: compiled with the values (GL 2.1 §5.4), as floats: the integer forms' colour
// tables normalized (Mesa's UINT_TO_FLOAT, USHORT_TO_FLOAT), their index tables the integers.
// Only a size glPixelMap takes is read; another is the command's error.

void GLAPIENTRY glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) {
  guarded([&](Context& c) { pixelMap(c, map, mapsize, values, 0.0); });
}
void GLAPIENTRY glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
  guarded([&](Context& c) { pixelMap(c, map, mapsize, values, 4294967295.0); });
}
void GLAPIENTRY glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
  guarded([&](Context& c) { pixelMap(c, map, mapsize, values, 65535.0); });
}
void GLAPIENTRY glGetPixelMapfv(GLenum map, GLfloat* values) {
  guarded([&](Context& c) { getPixelMap(c, map, values, 0.0); });
}
void GLAPIENTRY glGetPixelMapuiv(GLenum map, GLuint* values) {
  guarded([&](Context& c) { getPixelMap(c, map, values, 4294967295.0); });
}
void GLAPIENTRY glGetPixelMapusv(GLenum map, GLushort* values) {
  guarded([&](Context& c) { getPixelMap(c, map, values, 65535.0); });
}
void GLAPIENTRY glAccum(GLenum op, GLfloat value) {
  record([=](Context& c) { c.accum(op, value); });
}
void GLAPIENTRY glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  record([=](Context& c) { c.clearAccum({red, green, blue, alpha}); });
}

}  // extern "C"
