// The OpenGL entry points, split by state group as context_*.cpp split the Context: here
// glBegin/glEnd, the current attributes and the client vertex arrays; api_lighting.cpp,
// api_matrices.cpp, api_pixels.cpp (switches, per-fragment state, pixels), api_query.cpp,
// api_textures.cpp and api_lists.cpp the rest. All have C linkage and the prototypes of the
// system's GL/gl.h (defining them inside extern "C" makes any mismatch with gl.h a compile error).
// Each converts its arguments as GL 2.1 §2.7 and table 2.9 say and forwards to the current Context
// — through dispatch() for the commands display lists record, directly for the others — always
// through guarded() (entry.h): no exception leaves an entry point. Pointer arguments are checked as
// Mesa checks them (glLoadMatrix/glMultMatrix, glGenTextures/glDeleteTextures ignore NULL); where
// Mesa would read through a NULL pointer (the vector setters: glVertex3fv, glLightfv ...) the call
// is ignored, and the getters validate their arguments and write nothing to NULL.
#include <GL/gl.h>

#include <new>
#include <stdexcept>

#include "lightlab/gl/api_common.h"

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

using namespace lightlab::gl::api;

namespace {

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

// glRect (GL 2.1 §2.10): Begin(POLYGON), (x1, y1), (x2, y1), (x2, y2), (x1, y2), End — one
// command, compiled as one; between Begin and End it is GL_INVALID_OPERATION and draws nothing.
void rect(float x1, float y1, float x2, float y2) {
  record([=](Context& c) {
    if (c.refuses()) return;
    c.begin(GL_POLYGON);
    c.vertex({x1, y1, 0.0f, 1.0f});
    c.vertex({x2, y1, 0.0f, 1.0f});
    c.vertex({x2, y2, 0.0f, 1.0f});
    c.vertex({x1, y2, 0.0f, 1.0f});
    c.end();
  });
}

template <class T>
void rectv(const T* v1, const T* v2) {
  guarded([&](Context&) {
    if (v1 && v2) {
      rect(static_cast<float>(v1[0]), static_cast<float>(v1[1]), static_cast<float>(v2[0]),
           static_cast<float>(v2[1]));
    }
  });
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

void GLAPIENTRY glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
  rect(x1, y1, x2, y2);
}
void GLAPIENTRY glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) {
  rect(f(x1), f(y1), f(x2), f(y2));
}
void GLAPIENTRY glRecti(GLint x1, GLint y1, GLint x2, GLint y2) {
  rect(static_cast<float>(x1), static_cast<float>(y1), static_cast<float>(x2),
       static_cast<float>(y2));
}
void GLAPIENTRY glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) {
  rect(x1, y1, x2, y2);
}
void GLAPIENTRY glRectfv(const GLfloat* v1, const GLfloat* v2) {
  rectv(v1, v2);
}
void GLAPIENTRY glRectdv(const GLdouble* v1, const GLdouble* v2) {
  rectv(v1, v2);
}
void GLAPIENTRY glRectiv(const GLint* v1, const GLint* v2) {
  rectv(v1, v2);
}
void GLAPIENTRY glRectsv(const GLshort* v1, const GLshort* v2) {
  rectv(v1, v2);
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
// The other forms (GL 2.1 §2.7: texture coordinates are not normalized).
void GLAPIENTRY glTexCoord1d(GLdouble s) {
  texCoord(f(s), 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord1i(GLint s) {
  texCoord(f(s), 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord1s(GLshort s) {
  texCoord(s, 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord1fv(const GLfloat* v) {
  if (v) texCoord(v[0], 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord1dv(const GLdouble* v) {
  if (v) texCoord(f(v[0]), 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord1iv(const GLint* v) {
  if (v) texCoord(f(v[0]), 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord1sv(const GLshort* v) {
  if (v) texCoord(v[0], 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord2s(GLshort s, GLshort t) {
  texCoord(s, t, 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord2sv(const GLshort* v) {
  if (v) texCoord(v[0], v[1], 0.0f, 1.0f);
}
void GLAPIENTRY glTexCoord3d(GLdouble s, GLdouble t, GLdouble r) {
  texCoord(f(s), f(t), f(r), 1.0f);
}
void GLAPIENTRY glTexCoord3i(GLint s, GLint t, GLint r) {
  texCoord(f(s), f(t), f(r), 1.0f);
}
void GLAPIENTRY glTexCoord3s(GLshort s, GLshort t, GLshort r) {
  texCoord(s, t, r, 1.0f);
}
void GLAPIENTRY glTexCoord3fv(const GLfloat* v) {
  if (v) texCoord(v[0], v[1], v[2], 1.0f);
}
void GLAPIENTRY glTexCoord3dv(const GLdouble* v) {
  if (v) texCoord(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
void GLAPIENTRY glTexCoord3iv(const GLint* v) {
  if (v) texCoord(f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
void GLAPIENTRY glTexCoord3sv(const GLshort* v) {
  if (v) texCoord(v[0], v[1], v[2], 1.0f);
}
void GLAPIENTRY glTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
  texCoord(f(s), f(t), f(r), f(q));
}
void GLAPIENTRY glTexCoord4i(GLint s, GLint t, GLint r, GLint q) {
  texCoord(f(s), f(t), f(r), f(q));
}
void GLAPIENTRY glTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q) {
  texCoord(s, t, r, q);
}
void GLAPIENTRY glTexCoord4fv(const GLfloat* v) {
  if (v) texCoord(v[0], v[1], v[2], v[3]);
}
void GLAPIENTRY glTexCoord4dv(const GLdouble* v) {
  if (v) texCoord(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
void GLAPIENTRY glTexCoord4iv(const GLint* v) {
  if (v) texCoord(f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
void GLAPIENTRY glTexCoord4sv(const GLshort* v) {
  if (v) texCoord(v[0], v[1], v[2], v[3]);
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
    c.dispatch([mode, v = c.fetchIndexed(count, type, indices)](Context& k) {
      k.drawElements(mode, v, true);
    });
  });
}

}  // extern "C"
