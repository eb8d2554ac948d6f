// The small entry points of GL 1.1 and the 1.2–1.3 ones programs call (small_state.h): colour
// index state, edge flags, the draw and read buffers, hints, transpose matrices,
// glDrawRangeElements, GL 1.3's texture unit (one), sample coverage, and the imaging subset and
// 3D and compressed textures answered with Mesa's errors where they are not provided (docs/gl.md
// "Every GL 1.1 command"). api.cpp says how every entry point converts and forwards.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "lightlab/gl/api_common.h"

using namespace lightlab::gl::api;
using lightlab::gl::SmallState;

namespace {

// glIndex: the index as a float (GL 2.1 §2.7: indices are not normalized). Allowed between
// Begin and End; compiled.
void index(float i) {
  record([=](Context& c) { c.small.index = i; });
}

// Mesa keeps glClearIndex's value as an unsigned integer: the float truncated toward zero
// (x86-64's conversion: through a 64-bit integer, out of range or NaN giving 0).
GLint truncatedIndex(float c) {
  if (!(std::fabs(c) < 9.2e18f)) return 0;
  return static_cast<GLint>(static_cast<std::uint32_t>(static_cast<std::int64_t>(c)));
}

// Which glDrawBuffer/glReadBuffer names Mesa's OSMesa context accepts (measured): its one
// colour buffer answers to the left front and back names — GL_BACK draws and reads the same
// pixels as GL_FRONT, though GL_DOUBLEBUFFER is false —, the right, aux and attachment buffers
// do not exist (GL_INVALID_OPERATION), any other name is GL_INVALID_ENUM.
GLenum bufferError(GLenum buffer) {
  switch (buffer) {
    case GL_NONE:
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT:
    case GL_FRONT:
    case GL_BACK:
    case GL_LEFT:
    case GL_FRONT_AND_BACK:
      return GL_NO_ERROR;
    case GL_FRONT_RIGHT:
    case GL_BACK_RIGHT:
    case GL_RIGHT:
      return GL_INVALID_OPERATION;
    default:
      // GL_AUX0..3 exist as names (no buffers: GL_INVALID_OPERATION); GL 3's colour
      // attachments too, as Mesa's compatibility context answers them.
      if ((buffer >= GL_AUX0 && buffer <= GL_AUX3) ||
          (buffer >= 0x8CE0 && buffer <= 0x8CEF))  // GL_COLOR_ATTACHMENT0..15
        return GL_INVALID_OPERATION;
      return GL_INVALID_ENUM;
  }
}

// The current texture coordinates of GL 1.3's glMultiTexCoord: unit 0 is glTexCoord's; the
// other units do not exist here (GL_MAX_TEXTURE_UNITS 1) and their coordinates are dropped —
// Mesa masks the target to its 8 units and raises no error either.
void multiTexCoord(GLenum target, float s, float t, float r, float q) {
  record([=](Context& c) {
    if (target == GL_TEXTURE0) c.texCoord({s, t, r, q});
  });
}

template <class T>
glm::mat4 transposed(const T* m) {
  glm::mat4 out;
  for (int k = 0; k < 16; ++k) out[k % 4][k / 4] = static_cast<float>(m[k]);
  return out;
}

// A command of the imaging subset: Mesa 22.3 keeps the entry points and answers every call
// with GL_INVALID_OPERATION (main/colortab.c, convolve.c, histogram.c); so does this.
void imaging() {
  guarded([](Context& c) { c.error(GL_INVALID_OPERATION); });
}

// 3D and compressed textures are not provided: GL_INVALID_ENUM, as for a target or internal
// format the implementation does not support (Mesa supports them: docs/gl.md lists it).
void unsupportedTexture() {
  guarded([](Context& c) {
    if (!c.refuses()) c.error(GL_INVALID_ENUM);
  });
}

}  // namespace

extern "C" {

// Colour index state (an RGBA context keeps and reports it; nothing draws with it) ----------

void GLAPIENTRY glIndexf(GLfloat c) {
  index(c);
}
void GLAPIENTRY glIndexd(GLdouble c) {
  index(f(c));
}
void GLAPIENTRY glIndexi(GLint c) {
  index(static_cast<float>(c));
}
void GLAPIENTRY glIndexs(GLshort c) {
  index(c);
}
void GLAPIENTRY glIndexub(GLubyte c) {
  index(c);
}
void GLAPIENTRY glIndexfv(const GLfloat* c) {
  if (c) index(c[0]);
}
void GLAPIENTRY glIndexdv(const GLdouble* c) {
  if (c) index(f(c[0]));
}
void GLAPIENTRY glIndexiv(const GLint* c) {
  if (c) index(static_cast<float>(c[0]));
}
void GLAPIENTRY glIndexsv(const GLshort* c) {
  if (c) index(c[0]);
}
void GLAPIENTRY glIndexubv(const GLubyte* c) {
  if (c) index(c[0]);
}
void GLAPIENTRY glClearIndex(GLfloat c) {
  record([=](Context& k) {
    if (!k.refuses()) k.small.clearIndex = truncatedIndex(c);
  });
}
void GLAPIENTRY glIndexMask(GLuint mask) {
  record([=](Context& k) {
    if (!k.refuses()) k.small.indexMask = mask;
  });
}
void GLAPIENTRY glIndexPointer(GLenum type, GLsizei stride, const GLvoid* ptr) {
  guarded([&](Context& c) {
    // GL 2.1 §2.8: the type, then the stride.
    const bool legal = type == GL_UNSIGNED_BYTE || type == GL_SHORT || type == GL_INT ||
                       type == GL_FLOAT || type == GL_DOUBLE;
    if (c.refuses(!legal)) return;
    if (c.reject(stride < 0, GL_INVALID_VALUE)) return;
    c.small.indexArray = {type, stride, ptr, c.small.indexArray.enabled};
  });
}

// Edge flags: the current flag and its array (the polygon mode draws with them) ------------

void GLAPIENTRY glEdgeFlag(GLboolean flag) {
  record([=](Context& c) { c.small.edgeFlag = flag; });
}
void GLAPIENTRY glEdgeFlagv(const GLboolean* flag) {
  if (flag) glEdgeFlag(*flag);
}
void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const GLvoid* ptr) {
  guarded([&](Context& c) {
    if (c.refuses(stride < 0, GL_INVALID_VALUE)) return;
    c.small.edgeFlagArray = {stride, ptr, c.small.edgeFlagArray.enabled};
  });
}

// The draw and read buffers of a single-buffered context (OSMesa's) -------------------------

void GLAPIENTRY glDrawBuffer(GLenum mode) {
  record([=](Context& c) {
    if (c.refuses()) return;
    const GLenum e = bufferError(mode);
    if (c.reject(e != GL_NO_ERROR, e)) return;
    c.small.drawBuffer = mode;
  });
}
void GLAPIENTRY glReadBuffer(GLenum mode) {
  record([=](Context& c) {
    if (c.refuses()) return;
    const GLenum e = bufferError(mode);
    if (c.reject(e != GL_NO_ERROR, e)) return;
    c.small.readBuffer = mode;
  });
}

// Hints change nothing here; GL asks only that the enums be valid, and glGet reports them.
void GLAPIENTRY glHint(GLenum target, GLenum mode) {
  record([=](Context& c) {
    if (c.refuses(mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE)) return;
    SmallState& s = c.small;
    switch (target) {
      case GL_PERSPECTIVE_CORRECTION_HINT:
        s.perspectiveHint = mode;
        return;
      case GL_POINT_SMOOTH_HINT:
        s.pointSmoothHint = mode;
        return;
      case GL_LINE_SMOOTH_HINT:
        s.lineSmoothHint = mode;
        return;
      case GL_POLYGON_SMOOTH_HINT:
        s.polygonSmoothHint = mode;
        return;
      case GL_TEXTURE_COMPRESSION_HINT:
        s.textureCompressionHint = mode;
        return;
      case GL_FOG_HINT:
        c.fog.hint = mode;
        return;
      default:
        c.error(GL_INVALID_ENUM);
        return;
    }
  });
}

// GL 1.3's transpose matrices: row-major, otherwise glLoadMatrix/glMultMatrix (NULL ignored).
void GLAPIENTRY glLoadTransposeMatrixf(const GLfloat* m) {
  if (m) record([mat = transposed(m)](Context& c) { c.loadMatrix(mat); });
}
void GLAPIENTRY glLoadTransposeMatrixd(const GLdouble* m) {
  if (m) record([mat = transposed(m)](Context& c) { c.loadMatrix(mat); });
}
void GLAPIENTRY glMultTransposeMatrixf(const GLfloat* m) {
  if (m) record([mat = transposed(m)](Context& c) { c.multMatrix(mat); });
}
void GLAPIENTRY glMultTransposeMatrixd(const GLdouble* m) {
  if (m) record([mat = transposed(m)](Context& c) { c.multMatrix(mat); });
}

// GL 1.2's glDrawRangeElements: glDrawElements after its own checks (end < start:
// GL_INVALID_VALUE). Indices outside [start, end] are drawn, as Mesa draws them.
void GLAPIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count,
                                    GLenum type, const GLvoid* indices) {
  guarded([&](Context& c) {
    if (c.reject(end < start, GL_INVALID_VALUE)) return;
    glDrawElements(mode, count, type, indices);
  });
}

// GL 1.3: one texture unit ----------------------------------------------------------------

void GLAPIENTRY glActiveTexture(GLenum texture) {
  record([=](Context& c) { c.refuses(texture != GL_TEXTURE0); });
}
void GLAPIENTRY glClientActiveTexture(GLenum texture) {
  guarded([&](Context& c) { c.refuses(texture != GL_TEXTURE0); });
}
void GLAPIENTRY glSampleCoverage(GLclampf value, GLboolean invert) {
  record([=](Context& c) {
    if (c.refuses()) return;
    c.small.sampleCoverageValue = std::clamp(value, 0.0f, 1.0f);
    c.small.sampleCoverageInvert = invert != GL_FALSE;
  });
}

void GLAPIENTRY glMultiTexCoord1d(GLenum target, GLdouble s) {
  multiTexCoord(target, f(s), 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord1dv(GLenum target, const GLdouble* v) {
  if (v) multiTexCoord(target, f(v[0]), 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord1f(GLenum target, GLfloat s) {
  multiTexCoord(target, s, 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord1fv(GLenum target, const GLfloat* v) {
  if (v) multiTexCoord(target, v[0], 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord1i(GLenum target, GLint s) {
  multiTexCoord(target, f(s), 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord1iv(GLenum target, const GLint* v) {
  if (v) multiTexCoord(target, f(v[0]), 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord1s(GLenum target, GLshort s) {
  multiTexCoord(target, s, 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord1sv(GLenum target, const GLshort* v) {
  if (v) multiTexCoord(target, v[0], 0.0f, 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord2d(GLenum target, GLdouble s, GLdouble t) {
  multiTexCoord(target, f(s), f(t), 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord2dv(GLenum target, const GLdouble* v) {
  if (v) multiTexCoord(target, f(v[0]), f(v[1]), 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord2f(GLenum target, GLfloat s, GLfloat t) {
  multiTexCoord(target, s, t, 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord2fv(GLenum target, const GLfloat* v) {
  if (v) multiTexCoord(target, v[0], v[1], 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord2i(GLenum target, GLint s, GLint t) {
  multiTexCoord(target, f(s), f(t), 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord2iv(GLenum target, const GLint* v) {
  if (v) multiTexCoord(target, f(v[0]), f(v[1]), 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord2s(GLenum target, GLshort s, GLshort t) {
  multiTexCoord(target, s, t, 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord2sv(GLenum target, const GLshort* v) {
  if (v) multiTexCoord(target, v[0], v[1], 0.0f, 1.0f);
}
void GLAPIENTRY glMultiTexCoord3d(GLenum target, GLdouble s, GLdouble t, GLdouble r) {
  multiTexCoord(target, f(s), f(t), f(r), 1.0f);
}
void GLAPIENTRY glMultiTexCoord3dv(GLenum target, const GLdouble* v) {
  if (v) multiTexCoord(target, f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
void GLAPIENTRY glMultiTexCoord3f(GLenum target, GLfloat s, GLfloat t, GLfloat r) {
  multiTexCoord(target, s, t, r, 1.0f);
}
void GLAPIENTRY glMultiTexCoord3fv(GLenum target, const GLfloat* v) {
  if (v) multiTexCoord(target, v[0], v[1], v[2], 1.0f);
}
void GLAPIENTRY glMultiTexCoord3i(GLenum target, GLint s, GLint t, GLint r) {
  multiTexCoord(target, f(s), f(t), f(r), 1.0f);
}
void GLAPIENTRY glMultiTexCoord3iv(GLenum target, const GLint* v) {
  if (v) multiTexCoord(target, f(v[0]), f(v[1]), f(v[2]), 1.0f);
}
void GLAPIENTRY glMultiTexCoord3s(GLenum target, GLshort s, GLshort t, GLshort r) {
  multiTexCoord(target, s, t, r, 1.0f);
}
void GLAPIENTRY glMultiTexCoord3sv(GLenum target, const GLshort* v) {
  if (v) multiTexCoord(target, v[0], v[1], v[2], 1.0f);
}
void GLAPIENTRY glMultiTexCoord4d(GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
  multiTexCoord(target, f(s), f(t), f(r), f(q));
}
void GLAPIENTRY glMultiTexCoord4dv(GLenum target, const GLdouble* v) {
  if (v) multiTexCoord(target, f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
void GLAPIENTRY glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  multiTexCoord(target, s, t, r, q);
}
void GLAPIENTRY glMultiTexCoord4fv(GLenum target, const GLfloat* v) {
  if (v) multiTexCoord(target, v[0], v[1], v[2], v[3]);
}
void GLAPIENTRY glMultiTexCoord4i(GLenum target, GLint s, GLint t, GLint r, GLint q) {
  multiTexCoord(target, f(s), f(t), f(r), f(q));
}
void GLAPIENTRY glMultiTexCoord4iv(GLenum target, const GLint* v) {
  if (v) multiTexCoord(target, f(v[0]), f(v[1]), f(v[2]), f(v[3]));
}
void GLAPIENTRY glMultiTexCoord4s(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q) {
  multiTexCoord(target, s, t, r, q);
}
void GLAPIENTRY glMultiTexCoord4sv(GLenum target, const GLshort* v) {
  if (v) multiTexCoord(target, v[0], v[1], v[2], v[3]);
}

// 3D and compressed textures: not provided (GL_INVALID_ENUM) ---------------------------------

void GLAPIENTRY glTexImage3D(GLenum, GLint, GLint, GLsizei, GLsizei, GLsizei, GLint, GLenum, GLenum,
                             const GLvoid*) {
  unsupportedTexture();
}
void GLAPIENTRY glTexSubImage3D(GLenum, GLint, GLint, GLint, GLint, GLsizei, GLsizei, GLsizei,
                                GLenum, GLenum, const GLvoid*) {
  unsupportedTexture();
}
void GLAPIENTRY glCopyTexSubImage3D(GLenum, GLint, GLint, GLint, GLint, GLint, GLint, GLsizei,
                                    GLsizei) {
  unsupportedTexture();
}
void GLAPIENTRY glCompressedTexImage1D(GLenum, GLint, GLenum, GLsizei, GLint, GLsizei,
                                       const GLvoid*) {
  unsupportedTexture();
}
void GLAPIENTRY glCompressedTexImage2D(GLenum, GLint, GLenum, GLsizei, GLsizei, GLint, GLsizei,
                                       const GLvoid*) {
  unsupportedTexture();
}
void GLAPIENTRY glCompressedTexImage3D(GLenum, GLint, GLenum, GLsizei, GLsizei, GLsizei, GLint,
                                       GLsizei, const GLvoid*) {
  unsupportedTexture();
}
void GLAPIENTRY glCompressedTexSubImage1D(GLenum, GLint, GLint, GLsizei, GLenum, GLsizei,
                                          const GLvoid*) {
  unsupportedTexture();
}
void GLAPIENTRY glCompressedTexSubImage2D(GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum,
                                          GLsizei, const GLvoid*) {
  unsupportedTexture();
}
void GLAPIENTRY glCompressedTexSubImage3D(GLenum, GLint, GLint, GLint, GLint, GLsizei, GLsizei,
                                          GLsizei, GLenum, GLsizei, const GLvoid*) {
  unsupportedTexture();
}
void GLAPIENTRY glGetCompressedTexImage(GLenum, GLint, GLvoid*) {
  unsupportedTexture();
}

// The imaging subset (ARB_imaging but glBlendColor/glBlendEquation): Mesa's
// GL_INVALID_OPERATION for every call --------------------------------------------------------

void GLAPIENTRY glColorTable(GLenum, GLenum, GLsizei, GLenum, GLenum, const GLvoid*) {
  imaging();
}
void GLAPIENTRY glColorSubTable(GLenum, GLsizei, GLsizei, GLenum, GLenum, const GLvoid*) {
  imaging();
}
void GLAPIENTRY glColorTableParameteriv(GLenum, GLenum, const GLint*) {
  imaging();
}
void GLAPIENTRY glColorTableParameterfv(GLenum, GLenum, const GLfloat*) {
  imaging();
}
void GLAPIENTRY glCopyColorSubTable(GLenum, GLsizei, GLint, GLint, GLsizei) {
  imaging();
}
void GLAPIENTRY glCopyColorTable(GLenum, GLenum, GLint, GLint, GLsizei) {
  imaging();
}
void GLAPIENTRY glGetColorTable(GLenum, GLenum, GLenum, GLvoid*) {
  imaging();
}
void GLAPIENTRY glGetColorTableParameterfv(GLenum, GLenum, GLfloat*) {
  imaging();
}
void GLAPIENTRY glGetColorTableParameteriv(GLenum, GLenum, GLint*) {
  imaging();
}
void GLAPIENTRY glHistogram(GLenum, GLsizei, GLenum, GLboolean) {
  imaging();
}
void GLAPIENTRY glResetHistogram(GLenum) {
  imaging();
}
void GLAPIENTRY glGetHistogram(GLenum, GLboolean, GLenum, GLenum, GLvoid*) {
  imaging();
}
void GLAPIENTRY glGetHistogramParameterfv(GLenum, GLenum, GLfloat*) {
  imaging();
}
void GLAPIENTRY glGetHistogramParameteriv(GLenum, GLenum, GLint*) {
  imaging();
}
void GLAPIENTRY glMinmax(GLenum, GLenum, GLboolean) {
  imaging();
}
void GLAPIENTRY glResetMinmax(GLenum) {
  imaging();
}
void GLAPIENTRY glGetMinmax(GLenum, GLboolean, GLenum, GLenum, GLvoid*) {
  imaging();
}
void GLAPIENTRY glGetMinmaxParameterfv(GLenum, GLenum, GLfloat*) {
  imaging();
}
void GLAPIENTRY glGetMinmaxParameteriv(GLenum, GLenum, GLint*) {
  imaging();
}
void GLAPIENTRY glConvolutionFilter1D(GLenum, GLenum, GLsizei, GLenum, GLenum, const GLvoid*) {
  imaging();
}
void GLAPIENTRY glConvolutionFilter2D(GLenum, GLenum, GLsizei, GLsizei, GLenum, GLenum,
                                      const GLvoid*) {
  imaging();
}
void GLAPIENTRY glConvolutionParameterf(GLenum, GLenum, GLfloat) {
  imaging();
}
void GLAPIENTRY glConvolutionParameterfv(GLenum, GLenum, const GLfloat*) {
  imaging();
}
void GLAPIENTRY glConvolutionParameteri(GLenum, GLenum, GLint) {
  imaging();
}
void GLAPIENTRY glConvolutionParameteriv(GLenum, GLenum, const GLint*) {
  imaging();
}
void GLAPIENTRY glCopyConvolutionFilter1D(GLenum, GLenum, GLint, GLint, GLsizei) {
  imaging();
}
void GLAPIENTRY glCopyConvolutionFilter2D(GLenum, GLenum, GLint, GLint, GLsizei, GLsizei) {
  imaging();
}
void GLAPIENTRY glGetConvolutionFilter(GLenum, GLenum, GLenum, GLvoid*) {
  imaging();
}
void GLAPIENTRY glGetConvolutionParameterfv(GLenum, GLenum, GLfloat*) {
  imaging();
}
void GLAPIENTRY glGetConvolutionParameteriv(GLenum, GLenum, GLint*) {
  imaging();
}
void GLAPIENTRY glSeparableFilter2D(GLenum, GLenum, GLsizei, GLsizei, GLenum, GLenum, const GLvoid*,
                                    const GLvoid*) {
  imaging();
}
void GLAPIENTRY glGetSeparableFilter(GLenum, GLenum, GLenum, GLvoid*, GLvoid*, GLvoid*) {
  imaging();
}

}  // extern "C"
