// The evaluators' entry points (GL 1.1 §5.1; api.cpp says how every entry point converts and
// forwards to the current Context). glMap1/glMap2 read the caller's control points at once —
// a display list keeps its own copy (GL 2.1 §5.4) — when the arguments allow reading them (a
// valid target, order and stride); otherwise the command is recorded without them and fails as
// it executes. glMapGrid, glEvalCoord, glEvalPoint and glEvalMesh compile into lists; glGetMap
// runs at once. Double arguments become floats first, as Mesa keeps them.
#include <GL/gl.h>

#include <cmath>
#include <vector>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;
using lightlab::gl::evalComponents;
using lightlab::gl::kMaxEvalOrder;

namespace {

// The value Context::map* receives for a given pointer it will not read (the arguments fail).
constexpr float kUnread = 0.0f;

template <class T>
void mapCurve(GLenum target, T u1, T u2, GLint stride, GLint order, const T* points) {
  const int k = evalComponents(target);
  const bool readable =
      points != nullptr && k > 0 && stride >= k && order >= 1 && order <= kMaxEvalOrder;
  std::vector<float> packed;
  if (readable) {
    packed.resize(static_cast<std::size_t>(order * k));
    for (int i = 0; i < order; ++i) {
      for (int c = 0; c < k; ++c) {
        packed[static_cast<std::size_t>(i * k + c)] =
            static_cast<float>(points[static_cast<std::ptrdiff_t>(i) * stride + c]);
      }
    }
  }
  const bool given = points != nullptr;
  const GLint packedStride = readable ? k : stride;
  record([=, packed = std::move(packed)](Context& c) {
    c.map1(target, static_cast<float>(u1), static_cast<float>(u2), packedStride, order,
           given ? (readable ? packed.data() : &kUnread) : nullptr);
  });
}

template <class T>
void mapSurface(GLenum target, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2, GLint vstride,
                GLint vorder, const T* points) {
  const int k = evalComponents(target);
  const bool readable = points != nullptr && k > 0 && ustride >= k && vstride >= k && uorder >= 1 &&
                        uorder <= kMaxEvalOrder && vorder >= 1 && vorder <= kMaxEvalOrder;
  std::vector<float> packed;
  if (readable) {
    packed.resize(static_cast<std::size_t>(uorder * vorder * k));
    auto out = packed.begin();
    for (int i = 0; i < uorder; ++i) {
      for (int j = 0; j < vorder; ++j) {
        const T* p = points + static_cast<std::ptrdiff_t>(i) * ustride +
                     static_cast<std::ptrdiff_t>(j) * vstride;
        for (int c = 0; c < k; ++c) *out++ = static_cast<float>(p[c]);
      }
    }
  }
  const bool given = points != nullptr;
  const GLint us = readable ? vorder * k : ustride, vs = readable ? k : vstride;
  record([=, packed = std::move(packed)](Context& c) {
    c.map2(target, static_cast<float>(u1), static_cast<float>(u2), us, uorder,
           static_cast<float>(v1), static_cast<float>(v2), vs, vorder,
           given ? (readable ? packed.data() : &kUnread) : nullptr);
  });
}

// glGetMap*v: out receives nothing when null (Mesa would write through it).
template <class T, class Convert>
void getMap(Context& c, GLenum target, GLenum query, T* v, Convert convert) {
  std::vector<float> values;
  if (!c.getMap(target, query, values) || v == nullptr) return;
  for (std::size_t i = 0; i < values.size(); ++i) v[i] = convert(values[i]);
}

}  // namespace

extern "C" {

void GLAPIENTRY glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order,
                        const GLfloat* points) {
  guarded([&](Context&) { mapCurve(target, u1, u2, stride, order, points); });
}
void GLAPIENTRY glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order,
                        const GLdouble* points) {
  guarded([&](Context&) { mapCurve(target, u1, u2, stride, order, points); });
}
void GLAPIENTRY glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder,
                        GLfloat v1, GLfloat v2, GLint vstride, GLint vorder,
                        const GLfloat* points) {
  guarded([&](Context&) {
    mapSurface(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
  });
}
void GLAPIENTRY glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder,
                        GLdouble v1, GLdouble v2, GLint vstride, GLint vorder,
                        const GLdouble* points) {
  guarded([&](Context&) {
    mapSurface(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
  });
}

void GLAPIENTRY glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
  record([=](Context& c) { c.mapGrid1(un, u1, u2); });
}
void GLAPIENTRY glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) {
  record([=](Context& c) { c.mapGrid1(un, f(u1), f(u2)); });
}
void GLAPIENTRY glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  record([=](Context& c) { c.mapGrid2(un, u1, u2, vn, v1, v2); });
}
void GLAPIENTRY glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1,
                            GLdouble v2) {
  record([=](Context& c) { c.mapGrid2(un, f(u1), f(u2), vn, f(v1), f(v2)); });
}

void GLAPIENTRY glEvalCoord1f(GLfloat u) {
  record([=](Context& c) { c.evalCoord1(u); });
}
void GLAPIENTRY glEvalCoord1d(GLdouble u) {
  record([=](Context& c) { c.evalCoord1(f(u)); });
}
void GLAPIENTRY glEvalCoord1fv(const GLfloat* u) {
  if (u) glEvalCoord1f(u[0]);
}
void GLAPIENTRY glEvalCoord1dv(const GLdouble* u) {
  if (u) glEvalCoord1d(u[0]);
}
void GLAPIENTRY glEvalCoord2f(GLfloat u, GLfloat v) {
  record([=](Context& c) { c.evalCoord2(u, v); });
}
void GLAPIENTRY glEvalCoord2d(GLdouble u, GLdouble v) {
  record([=](Context& c) { c.evalCoord2(f(u), f(v)); });
}
void GLAPIENTRY glEvalCoord2fv(const GLfloat* u) {
  if (u) glEvalCoord2f(u[0], u[1]);
}
void GLAPIENTRY glEvalCoord2dv(const GLdouble* u) {
  if (u) glEvalCoord2d(u[0], u[1]);
}
void GLAPIENTRY glEvalPoint1(GLint i) {
  record([=](Context& c) { c.evalPoint1(i); });
}
void GLAPIENTRY glEvalPoint2(GLint i, GLint j) {
  record([=](Context& c) { c.evalPoint2(i, j); });
}
void GLAPIENTRY glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
  record([=](Context& c) { c.evalMesh1(mode, i1, i2); });
}
void GLAPIENTRY glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  record([=](Context& c) { c.evalMesh2(mode, i1, i2, j1, j2); });
}

void GLAPIENTRY glGetMapfv(GLenum target, GLenum query, GLfloat* v) {
  guarded([&](Context& c) { getMap(c, target, query, v, [](float x) { return x; }); });
}
void GLAPIENTRY glGetMapdv(GLenum target, GLenum query, GLdouble* v) {
  guarded([&](Context& c) {
    getMap(c, target, query, v, [](float x) { return static_cast<GLdouble>(x); });
  });
}
void GLAPIENTRY glGetMapiv(GLenum target, GLenum query, GLint* v) {
  // Mesa rounds coefficients and domains with lroundf (halves away from zero); orders are exact.
  guarded([&](Context& c) {
    getMap(c, target, query, v, [](float x) { return static_cast<GLint>(std::lround(x)); });
  });
}

}  // extern "C"
