// The OpenGL entry points: C linkage and the prototypes of the system's GL/gl.h (defining them
// inside extern "C" makes any mismatch with gl.h a compile error). Each converts its arguments
// as GL 2.1 §2.7 and table 2.9 say and forwards to the current Context — through dispatch() for
// the commands display lists record, directly for the others — always through guarded()
// (entry.h): no exception leaves an entry point. Pointer arguments are checked as Mesa checks
// them (glLoadMatrix/glMultMatrix, glGenTextures/glDeleteTextures ignore NULL); where Mesa would
// read through a NULL pointer (the vector setters: glVertex3fv, glLightfv ...) the call is
// ignored, and the getters validate their arguments and write nothing to NULL.
#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <new>
#include <stdexcept>
#include <utility>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "lightlab/gl/entry.h"

namespace lightlab::gl {

GLenum errorForCurrentException() noexcept {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    return GL_OUT_OF_MEMORY;
  } catch (const std::length_error&) {
    return GL_OUT_OF_MEMORY;
  } catch (...) {
    return GL_INVALID_OPERATION;
  }
}

}  // namespace lightlab::gl

namespace {

using lightlab::gl::ArrayVertex;
using lightlab::gl::Context;
using lightlab::gl::guarded;
using lightlab::gl::QueryValue;
using lightlab::gl::TexImage;

// The helpers the entry points call first: each runs through guarded() itself (gl_test's
// GlEntryPoints test knows them by name).

/// Runs (or records into the display list being compiled) a command on the current context.
template <class F>
void record(F&& command) {
  guarded([&](Context& c) { c.dispatch(std::forward<F>(command)); });
}

// GL 2.1 table 2.9: a signed integer colour component c maps to (2c + 1)/(2^32 − 1).
float intToFloat(GLint c) {
  return static_cast<float>((2.0 * c + 1.0) / 4294967295.0);
}

// Mesa's FLOAT_TO_INT, for colours returned as integers (GL 2.1 §6.1.2).
GLint floatToInt(double v) {
  return static_cast<GLint>(2147483647.0 * v);
}

float ub(GLubyte c) {
  return static_cast<float>(c) / 255.0f;
}

// The rest of table 2.9: signed b-bit c → (2c + 1)/(2^b − 1), unsigned c → c/(2^b − 1).
float sb(GLbyte c) {
  return static_cast<float>((2.0 * c + 1.0) / 255.0);
}
float ss(GLshort c) {
  return static_cast<float>((2.0 * c + 1.0) / 65535.0);
}
float us(GLushort c) {
  return static_cast<float>(c / 65535.0);
}
float ui(GLuint c) {
  return static_cast<float>(c / 4294967295.0);
}

float f(double v) {
  return static_cast<float>(v);
}

glm::mat4 matrixOf(const GLdouble* m) {
  glm::mat4 out;
  for (int k = 0; k < 16; ++k) out[k / 4][k % 4] = static_cast<float>(m[k]);
  return out;
}

glm::mat4 matrixOf(const GLfloat* m) {
  return glm::make_mat4(m);
}

void color(float r, float g, float b, float a) {
  record([=](Context& c) { c.color({r, g, b, a}); });
}

void vertex(float x, float y, float z, float w) {
  record([=](Context& c) { c.vertex({x, y, z, w}); });
}

void normal(float x, float y, float z) {
  record([=](Context& c) { c.normal({x, y, z}); });
}

void texCoord(float s, float t, float r, float q) {
  record([=](Context& c) { c.texCoord({s, t, r, q}); });
}

// The vector setters copy as many values as pname takes, at call time (a display list keeps
// the values, not the pointer). count 0 (an unknown pname) copies nothing: the call then fails
// with GL_INVALID_ENUM when it runs.
std::array<GLfloat, 4> copyParams(const GLfloat* p, int count) {
  std::array<GLfloat, 4> out{};
  for (int k = 0; k < count && p; ++k) out[static_cast<std::size_t>(k)] = p[k];
  return out;
}

bool isColorParam(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
         pname == GL_EMISSION || pname == GL_AMBIENT_AND_DIFFUSE || pname == GL_LIGHT_MODEL_AMBIENT;
}

// An integer vector as floats: colours linearly (table 2.9), everything else as is.
std::array<GLfloat, 4> intParams(GLenum pname, const GLint* p, int count) {
  std::array<GLfloat, 4> out{};
  for (int k = 0; k < count && p; ++k) {
    out[static_cast<std::size_t>(k)] =
        isColorParam(pname) ? intToFloat(p[k]) : static_cast<float>(p[k]);
  }
  return out;
}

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
      s = "GL_EXT_rescale_normal GL_EXT_separate_specular_color GL_LIGHTLAB_per_pixel_lighting";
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

// Begin/End and current attributes ----------------------------------------------------------

void GLAPIENTRY glBegin(GLenum mode) {
  record([=](Context& c) { c.begin(mode); });
}
void GLAPIENTRY glEnd(void) {
  record([](Context& c) { c.end(); });
}

void GLAPIENTRY glVertex2f(GLfloat x, GLfloat y) {
  vertex(x, y, 0.0f, 1.0f);
}
void GLAPIENTRY glVertex2d(GLdouble x, GLdouble y) {
  vertex(f(x), f(y), 0.0f, 1.0f);
}
void GLAPIENTRY glVertex2i(GLint x, GLint y) {
  vertex(f(x), f(y), 0.0f, 1.0f);
}
void GLAPIENTRY glVertex2s(GLshort x, GLshort y) {
  vertex(x, y, 0.0f, 1.0f);
}
void GLAPIENTRY glVertex2fv(const GLfloat* v) {
  if (v) vertex(v[0], v[1], 0.0f, 1.0f);
}
void GLAPIENTRY glVertex2dv(const GLdouble* v) {
  if (v) vertex(f(v[0]), f(v[1]), 0.0f, 1.0f);
}
void GLAPIENTRY glVertex2iv(const GLint* v) {
  if (v) vertex(f(v[0]), f(v[1]), 0.0f, 1.0f);
}
void GLAPIENTRY glVertex2sv(const GLshort* v) {
  if (v) vertex(v[0], v[1], 0.0f, 1.0f);
}
void GLAPIENTRY glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
  vertex(x, y, z, 1.0f);
}
void GLAPIENTRY glVertex3d(GLdouble x, GLdouble y, GLdouble z) {
  vertex(f(x), f(y), f(z), 1.0f);
}
void GLAPIENTRY glVertex3i(GLint x, GLint y, GLint z) {
  vertex(f(x), f(y), f(z), 1.0f);
}
void GLAPIENTRY glVertex3s(GLshort x, GLshort y, GLshort z) {
  vertex(x, y, z, 1.0f);
}
void GLAPIENTRY glVertex3fv(const GLfloat* v) {
  if (v) vertex(v[0], v[1], v[2], 1.0f);
}
void GLAPIENTRY glVertex3dv(const GLdouble* v) {
  if (v) vertex(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
void GLAPIENTRY glVertex3iv(const GLint* v) {
  if (v) vertex(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
void GLAPIENTRY glVertex3sv(const GLshort* v) {
  if (v) vertex(v[0], v[1], v[2], 1.0f);
}
void GLAPIENTRY glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
  vertex(x, y, z, w);
}
void GLAPIENTRY glVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  vertex(f(x), f(y), f(z), f(w));
}
void GLAPIENTRY glVertex4i(GLint x, GLint y, GLint z, GLint w) {
  vertex(f(x), f(y), f(z), f(w));
}
void GLAPIENTRY glVertex4fv(const GLfloat* v) {
  if (v) vertex(v[0], v[1], v[2], v[3]);
}
void GLAPIENTRY glVertex4dv(const GLdouble* v) {
  if (v) vertex(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
void GLAPIENTRY glVertex4iv(const GLint* v) {
  if (v) vertex(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}

void GLAPIENTRY glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
  normal(x, y, z);
}
void GLAPIENTRY glNormal3d(GLdouble x, GLdouble y, GLdouble z) {
  normal(f(x), f(y), f(z));
}
void GLAPIENTRY glNormal3fv(const GLfloat* v) {
  if (v) normal(v[0], v[1], v[2]);
}
void GLAPIENTRY glNormal3dv(const GLdouble* v) {
  if (v) normal(f(v[0]), f(v[1]), f(v[2]));
}
void GLAPIENTRY glNormal3i(GLint x, GLint y, GLint z) {
  normal(intToFloat(x), intToFloat(y), intToFloat(z));
}
void GLAPIENTRY glNormal3iv(const GLint* v) {
  if (v) normal(intToFloat(v[0]), intToFloat(v[1]), intToFloat(v[2]));
}

void GLAPIENTRY glColor3f(GLfloat r, GLfloat g, GLfloat b) {
  color(r, g, b, 1.0f);
}
void GLAPIENTRY glColor3d(GLdouble r, GLdouble g, GLdouble b) {
  color(f(r), f(g), f(b), 1.0f);
}
void GLAPIENTRY glColor3ub(GLubyte r, GLubyte g, GLubyte b) {
  color(ub(r), ub(g), ub(b), 1.0f);
}
void GLAPIENTRY glColor3i(GLint r, GLint g, GLint b) {
  color(intToFloat(r), intToFloat(g), intToFloat(b), 1.0f);
}
void GLAPIENTRY glColor3fv(const GLfloat* v) {
  if (v) color(v[0], v[1], v[2], 1.0f);
}
void GLAPIENTRY glColor3dv(const GLdouble* v) {
  if (v) color(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
void GLAPIENTRY glColor3ubv(const GLubyte* v) {
  if (v) color(ub(v[0]), ub(v[1]), ub(v[2]), 1.0f);
}
void GLAPIENTRY glColor3iv(const GLint* v) {
  if (v) color(intToFloat(v[0]), intToFloat(v[1]), intToFloat(v[2]), 1.0f);
}
void GLAPIENTRY glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  color(r, g, b, a);
}
void GLAPIENTRY glColor4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) {
  color(f(r), f(g), f(b), f(a));
}
void GLAPIENTRY glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  color(ub(r), ub(g), ub(b), ub(a));
}
void GLAPIENTRY glColor4fv(const GLfloat* v) {
  if (v) color(v[0], v[1], v[2], v[3]);
}
void GLAPIENTRY glColor4dv(const GLdouble* v) {
  if (v) color(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
void GLAPIENTRY glColor4ubv(const GLubyte* v) {
  if (v) color(ub(v[0]), ub(v[1]), ub(v[2]), ub(v[3]));
}

void GLAPIENTRY glColor3b(GLbyte r, GLbyte g, GLbyte b) {
  color(sb(r), sb(g), sb(b), 1.0f);
}
void GLAPIENTRY glColor3bv(const GLbyte* v) {
  if (v) color(sb(v[0]), sb(v[1]), sb(v[2]), 1.0f);
}
void GLAPIENTRY glColor3s(GLshort r, GLshort g, GLshort b) {
  color(ss(r), ss(g), ss(b), 1.0f);
}
void GLAPIENTRY glColor3sv(const GLshort* v) {
  if (v) color(ss(v[0]), ss(v[1]), ss(v[2]), 1.0f);
}
void GLAPIENTRY glColor3us(GLushort r, GLushort g, GLushort b) {
  color(us(r), us(g), us(b), 1.0f);
}
void GLAPIENTRY glColor3usv(const GLushort* v) {
  if (v) color(us(v[0]), us(v[1]), us(v[2]), 1.0f);
}
void GLAPIENTRY glColor3ui(GLuint r, GLuint g, GLuint b) {
  color(ui(r), ui(g), ui(b), 1.0f);
}
void GLAPIENTRY glColor3uiv(const GLuint* v) {
  if (v) color(ui(v[0]), ui(v[1]), ui(v[2]), 1.0f);
}
void GLAPIENTRY glColor4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a) {
  color(sb(r), sb(g), sb(b), sb(a));
}
void GLAPIENTRY glColor4bv(const GLbyte* v) {
  if (v) color(sb(v[0]), sb(v[1]), sb(v[2]), sb(v[3]));
}
void GLAPIENTRY glColor4s(GLshort r, GLshort g, GLshort b, GLshort a) {
  color(ss(r), ss(g), ss(b), ss(a));
}
void GLAPIENTRY glColor4sv(const GLshort* v) {
  if (v) color(ss(v[0]), ss(v[1]), ss(v[2]), ss(v[3]));
}
void GLAPIENTRY glColor4i(GLint r, GLint g, GLint b, GLint a) {
  color(intToFloat(r), intToFloat(g), intToFloat(b), intToFloat(a));
}
void GLAPIENTRY glColor4iv(const GLint* v) {
  if (v) color(intToFloat(v[0]), intToFloat(v[1]), intToFloat(v[2]), intToFloat(v[3]));
}
void GLAPIENTRY glColor4us(GLushort r, GLushort g, GLushort b, GLushort a) {
  color(us(r), us(g), us(b), us(a));
}
void GLAPIENTRY glColor4usv(const GLushort* v) {
  if (v) color(us(v[0]), us(v[1]), us(v[2]), us(v[3]));
}
void GLAPIENTRY glColor4ui(GLuint r, GLuint g, GLuint b, GLuint a) {
  color(ui(r), ui(g), ui(b), ui(a));
}
void GLAPIENTRY glColor4uiv(const GLuint* v) {
  if (v) color(ui(v[0]), ui(v[1]), ui(v[2]), ui(v[3]));
}

void GLAPIENTRY glNormal3b(GLbyte x, GLbyte y, GLbyte z) {
  normal(sb(x), sb(y), sb(z));
}
void GLAPIENTRY glNormal3bv(const GLbyte* v) {
  if (v) normal(sb(v[0]), sb(v[1]), sb(v[2]));
}
void GLAPIENTRY glNormal3s(GLshort x, GLshort y, GLshort z) {
  normal(ss(x), ss(y), ss(z));
}
void GLAPIENTRY glNormal3sv(const GLshort* v) {
  if (v) normal(ss(v[0]), ss(v[1]), ss(v[2]));
}

void GLAPIENTRY glVertex4s(GLshort x, GLshort y, GLshort z, GLshort w) {
  vertex(x, y, z, w);
}
void GLAPIENTRY glVertex4sv(const GLshort* v) {
  if (v) vertex(v[0], v[1], v[2], v[3]);
}

void GLAPIENTRY glTexCoord1f(GLfloat s) {
  texCoord(s, 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t) {
  texCoord(s, t, 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord2d(GLdouble s, GLdouble t) {
  texCoord(f(s), f(t), 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord2i(GLint s, GLint t) {
  texCoord(f(s), f(t), 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord2fv(const GLfloat* v) {
  if (v) texCoord(v[0], v[1], 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord2dv(const GLdouble* v) {
  if (v) texCoord(f(v[0]), f(v[1]), 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord2iv(const GLint* v) {
  if (v) texCoord(f(v[0]), f(v[1]), 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord3f(GLfloat s, GLfloat t, GLfloat r) {
  texCoord(s, t, r, 1.0f);
}
void GLAPIENTRY glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  texCoord(s, t, r, q);
}

// Lighting -------------------------------------------------------------------------------------

void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  if (params) {
    record([=, p = copyParams(params, Context::materialParamCount(pname))](Context& c) {
      c.material(face, pname, p.data());
    });
  }
}
void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  // The scalar form takes GL_SHININESS only (GL 2.1 §2.14.2).
  record([=](Context& c) {
    if (pname != GL_SHININESS) {
      c.error(GL_INVALID_ENUM);
      return;
    }
    c.material(face, pname, &param);
  });
}
void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  if (params) {
    record([=, p = intParams(pname, params, Context::materialParamCount(pname))](Context& c) {
      c.material(face, pname, p.data());
    });
  }
}
void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param) {
  glMaterialf(face, pname, static_cast<GLfloat>(param));
}
void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) {
  record([=](Context& c) { c.colorMaterial(face, mode); });
}

void GLAPIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  if (params) {
    record([=, p = copyParams(params, Context::lightParamCount(pname))](Context& c) {
      c.light(light, pname, p.data());
    });
  }
}
void GLAPIENTRY glLightf(GLenum light, GLenum pname, GLfloat param) {
  record([=](Context& c) {
    // The scalar form takes the scalar parameters only.
    if (Context::lightParamCount(pname) != 1) {
      c.error(GL_INVALID_ENUM);
      return;
    }
    c.light(light, pname, &param);
  });
}
void GLAPIENTRY glLightiv(GLenum light, GLenum pname, const GLint* params) {
  if (params) {
    record([=, p = intParams(pname, params, Context::lightParamCount(pname))](Context& c) {
      c.light(light, pname, p.data());
    });
  }
}
void GLAPIENTRY glLighti(GLenum light, GLenum pname, GLint param) {
  glLightf(light, pname, static_cast<GLfloat>(param));
}

void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
  if (params) {
    record([=, p = copyParams(params, Context::lightModelParamCount(pname))](Context& c) {
      c.lightModel(pname, p.data());
    });
  }
}
void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param) {
  record([=](Context& c) {
    if (Context::lightModelParamCount(pname) != 1) {
      c.error(GL_INVALID_ENUM);
      return;
    }
    c.lightModel(pname, &param);
  });
}
void GLAPIENTRY glLightModeliv(GLenum pname, const GLint* params) {
  if (params) {
    record([=, p = intParams(pname, params, Context::lightModelParamCount(pname))](Context& c) {
      c.lightModel(pname, p.data());
    });
  }
}
void GLAPIENTRY glLightModeli(GLenum pname, GLint param) {
  glLightModelf(pname, static_cast<GLfloat>(param));
}

// The getters read into a local array first: a NULL params is validated and receives nothing.
void GLAPIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  guarded([&](Context& c) {
    GLfloat v[4];
    if (!c.getLight(light, pname, v) || params == nullptr) return;
    std::copy_n(v, Context::lightParamCount(pname), params);
  });
}
void GLAPIENTRY glGetLightiv(GLenum light, GLenum pname, GLint* params) {
  guarded([&](Context& c) {
    GLfloat v[4];
    if (!c.getLight(light, pname, v) || params == nullptr) return;
    for (int k = 0; k < Context::lightParamCount(pname); ++k) {
      params[k] =
          isColorParam(pname) ? floatToInt(static_cast<double>(v[k])) : static_cast<GLint>(v[k]);
    }
  });
}
void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  guarded([&](Context& c) {
    GLfloat v[4];
    if (!c.getMaterial(face, pname, v) || params == nullptr) return;
    std::copy_n(v, Context::materialParamCount(pname), params);
  });
}
void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  guarded([&](Context& c) {
    GLfloat v[4];
    if (!c.getMaterial(face, pname, v) || params == nullptr) return;
    for (int k = 0; k < Context::materialParamCount(pname); ++k) {
      params[k] = isColorParam(pname) ? floatToInt(static_cast<double>(v[k]))
                                      : static_cast<GLint>(std::lround(v[k]));
    }
  });
}

// Switches and per-fragment state ---------------------------------------------------------

void GLAPIENTRY glEnable(GLenum cap) {
  record([=](Context& c) { c.enable(cap, true); });
}
void GLAPIENTRY glDisable(GLenum cap) {
  record([=](Context& c) { c.enable(cap, false); });
}
GLboolean GLAPIENTRY glIsEnabled(GLenum cap) {
  return guarded(GLboolean{GL_FALSE},
                 [&](Context& c) -> GLboolean { return c.isEnabled(cap) ? GL_TRUE : GL_FALSE; });
}
void GLAPIENTRY glShadeModel(GLenum mode) {
  record([=](Context& c) { c.shadeModel(mode); });
}
void GLAPIENTRY glFrontFace(GLenum mode) {
  record([=](Context& c) { c.frontFace(mode); });
}
void GLAPIENTRY glCullFace(GLenum mode) {
  record([=](Context& c) { c.cullFace(mode); });
}
void GLAPIENTRY glDepthFunc(GLenum func) {
  record([=](Context& c) { c.depthFunc(func); });
}
void GLAPIENTRY glDepthMask(GLboolean flag) {
  record([=](Context& c) { c.depthMask(flag != GL_FALSE); });
}
void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  record(
      [=](Context& c) { c.colorMask(r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE); });
}
void GLAPIENTRY glDepthRange(GLclampd zNear, GLclampd zFar) {
  record([=](Context& c) { c.depthRange(zNear, zFar); });
}
void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  record([=](Context& c) { c.viewport(x, y, width, height); });
}
void GLAPIENTRY glPointSize(GLfloat size) {
  record([=](Context& c) { c.pointSize(size); });
}
void GLAPIENTRY glLineWidth(GLfloat width) {
  record([=](Context& c) { c.lineWidth(width); });
}
void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  record([=](Context& c) { c.scissor(x, y, width, height); });
}
void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  record([=](Context& c) { c.clearColor({r, g, b, a}); });
}
void GLAPIENTRY glClearDepth(GLclampd depth) {
  record([=](Context& c) { c.clearDepth(depth); });
}
void GLAPIENTRY glClear(GLbitfield mask) {
  record([=](Context& c) { c.clear(mask); });
}
void GLAPIENTRY glHint(GLenum target, GLenum mode) {
  // Hints change nothing here; GL only asks that the enums be valid.
  record([=](Context& c) {
    const bool targetOk = target == GL_PERSPECTIVE_CORRECTION_HINT ||
                          target == GL_POINT_SMOOTH_HINT || target == GL_LINE_SMOOTH_HINT ||
                          target == GL_POLYGON_SMOOTH_HINT || target == GL_FOG_HINT;
    const bool modeOk = mode == GL_FASTEST || mode == GL_NICEST || mode == GL_DONT_CARE;
    c.refuses(!targetOk || !modeOk);
  });
}

// Matrices ---------------------------------------------------------------------------------------

void GLAPIENTRY glMatrixMode(GLenum mode) {
  record([=](Context& c) { c.matrixMode(mode); });
}
void GLAPIENTRY glLoadIdentity(void) {
  record([](Context& c) { c.loadIdentity(); });
}
// Mesa ignores a NULL matrix before any other check (not even Begin/End's).
void GLAPIENTRY glLoadMatrixf(const GLfloat* m) {
  if (m) record([mat = matrixOf(m)](Context& c) { c.loadMatrix(mat); });
}
void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
  if (m) record([mat = matrixOf(m)](Context& c) { c.loadMatrix(mat); });
}
void GLAPIENTRY glMultMatrixf(const GLfloat* m) {
  if (m) record([mat = matrixOf(m)](Context& c) { c.multMatrix(mat); });
}
void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
  if (m) record([mat = matrixOf(m)](Context& c) { c.multMatrix(mat); });
}
void GLAPIENTRY glPushMatrix(void) {
  record([](Context& c) { c.pushMatrix(); });
}
void GLAPIENTRY glPopMatrix(void) {
  record([](Context& c) { c.popMatrix(); });
}
void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  record([=](Context& c) { c.translate(x, y, z); });
}
void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  glTranslatef(f(x), f(y), f(z));
}
void GLAPIENTRY glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
  record([=](Context& c) { c.rotate(angle, x, y, z); });
}
void GLAPIENTRY glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
  glRotatef(f(angle), f(x), f(y), f(z));
}
void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) {
  record([=](Context& c) { c.scale(x, y, z); });
}
void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) {
  glScalef(f(x), f(y), f(z));
}
void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble fa) {
  record([=](Context& c) { c.frustum(l, r, b, t, n, fa); });
}
void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble fa) {
  record([=](Context& c) { c.ortho(l, r, b, t, n, fa); });
}

// Vertex arrays (client state: never compiled; the draws compile the elements they read) ------

void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  guarded([&](Context& c) { c.vertexPointer(size, type, stride, ptr); });
}
void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  guarded([&](Context& c) { c.normalPointer(type, stride, ptr); });
}
void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  guarded([&](Context& c) { c.colorPointer(size, type, stride, ptr); });
}
void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  guarded([&](Context& c) { c.texCoordPointer(size, type, stride, ptr); });
}
void GLAPIENTRY glEnableClientState(GLenum cap) {
  guarded([&](Context& c) { c.clientState(cap, true); });
}
void GLAPIENTRY glDisableClientState(GLenum cap) {
  guarded([&](Context& c) { c.clientState(cap, false); });
}
void GLAPIENTRY glArrayElement(GLint i) {
  guarded([&](Context& c) {
    const ArrayVertex v = c.fetch(i);
    c.dispatch([=](Context& k) { k.arrayElement(v); });
  });
}
void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  guarded([&](Context& c) {
    if (count < 0 || first < 0) {
      c.error(GL_INVALID_VALUE);
      return;
    }
    c.dispatch([mode, v = c.fetchRange(first, count)](Context& k) { k.drawElements(mode, v); });
  });
}
void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) {
  guarded([&](Context& c) {
    if (count < 0) {
      c.error(GL_INVALID_VALUE);
      return;
    }
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT) {
      c.error(GL_INVALID_ENUM);
      return;
    }
    c.dispatch(
        [mode, v = c.fetchIndexed(count, type, indices)](Context& k) { k.drawElements(mode, v); });
  });
}

// Display lists --------------------------------------------------------------------------------

void GLAPIENTRY glNewList(GLuint list, GLenum mode) {
  guarded([&](Context& c) { c.newList(list, mode); });
}
void GLAPIENTRY glEndList(void) {
  guarded([&](Context& c) { c.endList(); });
}
void GLAPIENTRY glCallList(GLuint list) {
  record([=](Context& c) { c.callList(list); });
}
GLuint GLAPIENTRY glGenLists(GLsizei range) {
  return guarded(GLuint{0}, [&](Context& c) { return c.genLists(range); });
}
void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range) {
  guarded([&](Context& c) { c.deleteLists(list, range); });
}
GLboolean GLAPIENTRY glIsList(GLuint list) {
  return guarded(GLboolean{GL_FALSE},
                 [&](Context& c) -> GLboolean { return c.isList(list) ? GL_TRUE : GL_FALSE; });
}

// Textures ---------------------------------------------------------------------------------------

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

// Queries, pixels, synchronization ---------------------------------------------------------------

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
const GLubyte* GLAPIENTRY glGetString(GLenum name) {
  return guarded(static_cast<const GLubyte*>(nullptr),
                 [&](Context& c) { return getString(c, name); });
}
void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) {
  guarded([&](Context& c) { c.pixelStore(pname, param); });
}
void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param) {
  glPixelStorei(pname, static_cast<GLint>(std::lround(param)));
}
void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                             GLenum type, GLvoid* pixels) {
  guarded([&](Context& c) { c.readPixels(x, y, width, height, format, type, pixels); });
}
void GLAPIENTRY glFlush(void) {
  guarded([&](Context& c) { c.finish(); });
}
void GLAPIENTRY glFinish(void) {
  guarded([&](Context& c) { c.finish(); });
}

}  // extern "C"
