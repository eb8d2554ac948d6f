/* GL 1.1's small entry points against Mesa (issue 28): glDrawBuffer/glReadBuffer with every
 * buffer name a single-buffered OSMesa context can be given (errors and what GL_DRAW_BUFFER /
 * GL_READ_BUFFER report, GL_NONE drawing nothing and reading nothing), the glIndex forms,
 * glClearIndex's truncation, glIndexMask, glIndexPointer's and glEdgeFlagPointer's errors, the
 * edge flag and index set by glArrayElement and left alone by glDrawArrays, glDrawRangeElements'
 * errors, the transpose matrices, GL 1.3's texture unit and sample coverage, the imaging
 * subset's GL_INVALID_OPERATION, every new command between glBegin and glEnd. Where the library
 * departs from Mesa on purpose (one texture unit, no 3D or compressed textures: docs/gl.md) the
 * line is recorded with '#', not compared. */
#include <stdio.h>

#include "harness.h"

static void logInt(const char* label, GLenum pname) {
  GLint v[16];
  glGetIntegerv(pname, v);
  logInts(label, 1, v);
}

static void logFloat(const char* label, GLenum pname) {
  GLfloat v[16];
  glGetFloatv(pname, v);
  logFloats(label, 1, v);
}

static void buffers(void) {
  static const GLenum names[] = {GL_NONE,        GL_FRONT_LEFT,
                                 GL_FRONT_RIGHT, GL_BACK_LEFT,
                                 GL_BACK_RIGHT,  GL_FRONT,
                                 GL_BACK,        GL_LEFT,
                                 GL_RIGHT,       GL_FRONT_AND_BACK,
                                 GL_AUX0,        GL_AUX3,
                                 GL_AUX3 + 1,    0x8CE0 /* GL_COLOR_ATTACHMENT0 */,
                                 0x1234};
  char label[64];
  unsigned k;
  for (k = 0; k < sizeof names / sizeof names[0]; ++k) {
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
    glDrawBuffer(names[k]);
    snprintf(label, sizeof label, "glDrawBuffer(0x%04x)", names[k]);
    logError(label);
    logInt("  GL_DRAW_BUFFER", GL_DRAW_BUFFER);
    glReadBuffer(names[k]);
    snprintf(label, sizeof label, "glReadBuffer(0x%04x)", names[k]);
    logError(label);
    logInt("  GL_READ_BUFFER", GL_READ_BUFFER);
  }
  glDrawBuffer(GL_FRONT);
  glReadBuffer(GL_NONE);
  {
    GLubyte px[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    logError("glReadPixels with GL_READ_BUFFER GL_NONE");
  }
  glReadBuffer(GL_FRONT);
  /* GL_NONE: the clear writes nothing (the cleared red stays black) */
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawBuffer(GL_NONE);
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(0.0f, 1.0f);
  glEnd();
  glDrawBuffer(GL_FRONT);
  expectPixel("nothing drawn under GL_NONE", 8, 8, 0, 0, 0, 255, 0);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
}

static void indices(void) {
  static GLfloat ia[8];
  static GLboolean ea[8];
  GLint mask;
  glIndexf(3.7f);
  logFloat("glIndexf(3.7)", GL_CURRENT_INDEX);
  logInt("  as integer", GL_CURRENT_INDEX);
  glIndexi(-5);
  logFloat("glIndexi(-5)", GL_CURRENT_INDEX);
  glIndexub(200);
  logFloat("glIndexub(200)", GL_CURRENT_INDEX);
  glIndexs(-3);
  logFloat("glIndexs(-3)", GL_CURRENT_INDEX);
  glIndexd(12.25);
  logFloat("glIndexd(12.25)", GL_CURRENT_INDEX);
  {
    const GLfloat fv = 2.5f;
    const GLdouble dv = 4.5;
    const GLint iv = 9;
    const GLshort sv = 11;
    const GLubyte ubv = 13;
    glIndexfv(&fv);
    logFloat("glIndexfv", GL_CURRENT_INDEX);
    glIndexdv(&dv);
    logFloat("glIndexdv", GL_CURRENT_INDEX);
    glIndexiv(&iv);
    logFloat("glIndexiv", GL_CURRENT_INDEX);
    glIndexsv(&sv);
    logFloat("glIndexsv", GL_CURRENT_INDEX);
    glIndexubv(&ubv);
    logFloat("glIndexubv", GL_CURRENT_INDEX);
  }
  glRasterPos2f(0.0f, 0.0f);
  logFloat("GL_CURRENT_RASTER_INDEX", GL_CURRENT_RASTER_INDEX);
  glClearIndex(2.6f);
  logFloat("glClearIndex(2.6)", GL_INDEX_CLEAR_VALUE);
  glClearIndex(-3.5f);
  logFloat("glClearIndex(-3.5)", GL_INDEX_CLEAR_VALUE);
  glIndexMask(0x12345678u);
  logInt("glIndexMask(0x12345678)", GL_INDEX_WRITEMASK);
  glIndexMask(0xffffff00u);
  glGetIntegerv(GL_INDEX_WRITEMASK, &mask);
  logInts("glIndexMask(0xffffff00)", 1, &mask);
  glEdgeFlag(GL_FALSE);
  logInt("glEdgeFlag(GL_FALSE)", GL_EDGE_FLAG);
  glEdgeFlag(5);
  logInt("glEdgeFlag(5)", GL_EDGE_FLAG);
  {
    const GLboolean t = GL_TRUE;
    glEdgeFlagv(&t);
    logInt("glEdgeFlagv(GL_TRUE)", GL_EDGE_FLAG);
  }
  glIndexPointer(GL_BYTE, 0, ia);
  logError("glIndexPointer(GL_BYTE)");
  glIndexPointer(GL_UNSIGNED_BYTE, 0, ia);
  logError("glIndexPointer(GL_UNSIGNED_BYTE)");
  logInt("  GL_INDEX_ARRAY_TYPE", GL_INDEX_ARRAY_TYPE);
  glIndexPointer(GL_SHORT, 2, ia);
  logError("glIndexPointer(GL_SHORT)");
  glIndexPointer(GL_INT, 4, ia);
  logError("glIndexPointer(GL_INT)");
  glIndexPointer(GL_DOUBLE, 8, ia);
  logError("glIndexPointer(GL_DOUBLE)");
  glIndexPointer(GL_UNSIGNED_SHORT, 0, ia);
  logError("glIndexPointer(GL_UNSIGNED_SHORT)");
  glIndexPointer(GL_FLOAT, 12, ia);
  logError("glIndexPointer(GL_FLOAT, 12)");
  logInt("  GL_INDEX_ARRAY_STRIDE", GL_INDEX_ARRAY_STRIDE);
  glIndexPointer(GL_FLOAT, -1, ia);
  logError("glIndexPointer(stride -1)");
  glEdgeFlagPointer(-4, ea);
  logError("glEdgeFlagPointer(stride -4)");
  glEdgeFlagPointer(3, ea);
  logError("glEdgeFlagPointer(stride 3)");
  logInt("  GL_EDGE_FLAG_ARRAY_STRIDE", GL_EDGE_FLAG_ARRAY_STRIDE);
}

static void arrays(void) {
  static const GLfloat v[8] = {-0.5f, -0.5f, 0.5f, -0.5f, 0.5f, 0.5f, -0.5f, 0.5f};
  static const GLboolean ef[4] = {GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE};
  static const GLshort ix[4] = {5, 6, 7, 8};
  static const GLubyte idx[4] = {0, 1, 2, 3};
  glVertexPointer(2, GL_FLOAT, 0, v);
  glEnable(GL_VERTEX_ARRAY); /* Mesa's compatibility context takes glEnable for the arrays */
  logError("glEnable(GL_VERTEX_ARRAY)");
  logInt("  GL_VERTEX_ARRAY", GL_VERTEX_ARRAY);
  glEdgeFlagPointer(0, ef);
  glEnableClientState(GL_EDGE_FLAG_ARRAY);
  glIndexPointer(GL_SHORT, 0, ix);
  glEnableClientState(GL_INDEX_ARRAY);
  glEdgeFlag(GL_TRUE);
  glIndexf(1.0f);
  glBegin(GL_POINTS);
  glArrayElement(2);
  glEnd();
  logInt("GL_EDGE_FLAG after glArrayElement(2)", GL_EDGE_FLAG);
  logFloat("GL_CURRENT_INDEX after glArrayElement(2)", GL_CURRENT_INDEX);
  glDrawArrays(GL_POINTS, 0, 4);
  logInt("GL_EDGE_FLAG after glDrawArrays", GL_EDGE_FLAG);
  logFloat("GL_CURRENT_INDEX after glDrawArrays", GL_CURRENT_INDEX);
  glDisable(GL_EDGE_FLAG_ARRAY);
  glDisableClientState(GL_INDEX_ARRAY);
  logInt("GL_EDGE_FLAG_ARRAY after glDisable", GL_EDGE_FLAG_ARRAY);
  glColor3f(0.0f, 1.0f, 0.0f);
  glDrawRangeElements(GL_QUADS, 0, 3, 4, GL_UNSIGNED_BYTE, idx);
  logError("glDrawRangeElements");
  expectPixel("the range's quad", 8, 8, 0, 255, 0, 255, 0);
  glDrawRangeElements(GL_POINTS, 3, 0, 4, GL_UNSIGNED_BYTE, idx);
  logError("glDrawRangeElements(end < start)");
  glDrawRangeElements(GL_POINTS, 0, 3, -1, GL_UNSIGNED_BYTE, idx);
  logError("glDrawRangeElements(count -1)");
  glDrawRangeElements(GL_POINTS, 0, 3, 4, GL_FLOAT, idx);
  logError("glDrawRangeElements(GL_FLOAT)");
  glDrawRangeElements(0x99, 0, 3, 4, GL_UNSIGNED_BYTE, idx);
  logError("glDrawRangeElements(mode 0x99)");
  glDrawRangeElements(GL_POINTS, 0, 1, 4, GL_UNSIGNED_BYTE, idx);
  logError("glDrawRangeElements(indices outside the range)");
  glDisableClientState(GL_VERTEX_ARRAY);
}

static void matrices(void) {
  GLfloat m[16], r[16];
  GLdouble d[16];
  int k;
  for (k = 0; k < 16; ++k) {
    m[k] = (float)(k + 1) * 0.25f;
    d[k] = (double)(k % 5) - 1.5;
  }
  glLoadTransposeMatrixf(m);
  glGetFloatv(GL_MODELVIEW_MATRIX, r);
  logFloats("glLoadTransposeMatrixf", 16, r);
  glMultTransposeMatrixd(d);
  glGetFloatv(GL_MODELVIEW_MATRIX, r);
  logFloats("glMultTransposeMatrixd", 16, r);
  glGetFloatv(GL_TRANSPOSE_MODELVIEW_MATRIX, r);
  logFloats("GL_TRANSPOSE_MODELVIEW_MATRIX", 16, r);
  glLoadTransposeMatrixd(d);
  glMultTransposeMatrixf(m);
  glGetFloatv(GL_MODELVIEW_MATRIX, r);
  logFloats("glLoadTransposeMatrixd, glMultTransposeMatrixf", 16, r);
  glLoadTransposeMatrixf(NULL);
  logError("glLoadTransposeMatrixf(NULL)");
  glLoadIdentity();
}

static void units(void) {
  GLfloat tc[4];
  char text[64];
  GLint v;
  glActiveTexture(GL_TEXTURE0);
  logError("glActiveTexture(GL_TEXTURE0)");
  logInt("  GL_ACTIVE_TEXTURE", GL_ACTIVE_TEXTURE);
  glClientActiveTexture(GL_TEXTURE0);
  logError("glClientActiveTexture(GL_TEXTURE0)");
  glClientActiveTexture(GL_TEXTURE0 + 8);
  logError("glClientActiveTexture(GL_TEXTURE8)");
  glActiveTexture(GL_TEXTURE1);
  logInfoError("glActiveTexture(GL_TEXTURE1): Mesa has 8 units, here 1");
  glActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_MAX_TEXTURE_UNITS, &v);
  snprintf(text, sizeof text, "%d", (int)v);
  logInfo("GL_MAX_TEXTURE_UNITS", text);
  glMultiTexCoord4f(GL_TEXTURE0, 0.5f, 0.25f, 0.125f, 2.0f);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc);
  logFloats("glMultiTexCoord4f(GL_TEXTURE0)", 4, tc);
  glMultiTexCoord2s(GL_TEXTURE0, 3, 4);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc);
  logFloats("glMultiTexCoord2s(GL_TEXTURE0)", 4, tc);
  glMultiTexCoord2f(GL_TEXTURE0 + 9, 0.1f, 0.2f);
  logError("glMultiTexCoord2f(GL_TEXTURE9)");
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc);
  logFloats("  unit 0's coordinates after", 4, tc);
  glSampleCoverage(1.5f, GL_TRUE);
  logError("glSampleCoverage(1.5, GL_TRUE)");
  logFloat("  GL_SAMPLE_COVERAGE_VALUE", GL_SAMPLE_COVERAGE_VALUE);
  logInt("  GL_SAMPLE_COVERAGE_INVERT", GL_SAMPLE_COVERAGE_INVERT);
  glSampleCoverage(-0.5f, GL_FALSE);
  logFloat("glSampleCoverage(-0.5)", GL_SAMPLE_COVERAGE_VALUE);
  glSampleCoverage(1.0f, GL_FALSE);
  glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST);
  logError("glHint(GL_TEXTURE_COMPRESSION_HINT)");
  logInt("  GL_TEXTURE_COMPRESSION_HINT", GL_TEXTURE_COMPRESSION_HINT);
  glHint(0x1234, GL_NICEST);
  logError("glHint(bad target)");
  glHint(GL_FOG_HINT, 0x1234);
  logError("glHint(bad mode)");
}

static void unsupported(void) {
  static GLubyte data[64];
  glColorTable(GL_COLOR_TABLE, GL_RGBA, 4, GL_RGBA, GL_UNSIGNED_BYTE, data);
  logError("glColorTable");
  glColorSubTable(GL_COLOR_TABLE, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, data);
  logError("glColorSubTable");
  glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, data);
  logError("glConvolutionFilter2D");
  glConvolutionParameteri(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REDUCE);
  logError("glConvolutionParameteri");
  glSeparableFilter2D(GL_SEPARABLE_2D, GL_RGBA, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, data, data);
  logError("glSeparableFilter2D");
  glHistogram(GL_HISTOGRAM, 16, GL_RGBA, GL_FALSE);
  logError("glHistogram");
  glResetHistogram(GL_HISTOGRAM);
  logError("glResetHistogram");
  glGetHistogram(GL_HISTOGRAM, GL_FALSE, GL_RGBA, GL_UNSIGNED_BYTE, data);
  logError("glGetHistogram");
  glMinmax(GL_MINMAX, GL_RGBA, GL_FALSE);
  logError("glMinmax");
  glGetMinmax(GL_MINMAX, GL_FALSE, GL_RGBA, GL_UNSIGNED_BYTE, data);
  logError("glGetMinmax");
  glEnable(GL_COLOR_TABLE);
  logError("glEnable(GL_COLOR_TABLE)");
  glEnable(GL_HISTOGRAM);
  logError("glEnable(GL_HISTOGRAM)");
  glEnable(GL_CONVOLUTION_2D);
  logError("glEnable(GL_CONVOLUTION_2D)");
  {
    GLfloat m[16];
    glGetFloatv(GL_COLOR_MATRIX, m);
    logError("glGet(GL_COLOR_MATRIX)");
  }
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 16, data);
  logError("glCompressedTexImage2D(GL_RGBA)");
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
  logInfoError("glTexImage3D: Mesa takes it, here GL_INVALID_ENUM");
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, 0x83F1, 4, 4, 0, 8, data);
  logInfoError("glCompressedTexImage2D(DXT1): Mesa takes it, here GL_INVALID_ENUM");
}

/* each command of this program once between glBegin and glEnd (GL_INVALID_OPERATION but for
 * the per-vertex ones: glIndex, glEdgeFlag, glMultiTexCoord, glTexCoord) */
static void beginEnd(void) {
  static const GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  static GLfloat ia[4];
  GLfloat tc[4];
#define INSIDE(call, label) \
  glBegin(GL_POINTS);       \
  call;                     \
  glEnd();                  \
  logError(label)
  INSIDE(glIndexf(9.0f), "glIndexf inside");
  INSIDE(glEdgeFlag(GL_FALSE), "glEdgeFlag inside");
  INSIDE(glTexCoord3s(1, 2, 3), "glTexCoord3s inside");
  INSIDE(glMultiTexCoord1i(GL_TEXTURE0, 4), "glMultiTexCoord1i inside");
  INSIDE(glClearIndex(1.0f), "glClearIndex inside");
  INSIDE(glIndexMask(1u), "glIndexMask inside");
  INSIDE(glDrawBuffer(GL_FRONT), "glDrawBuffer inside");
  INSIDE(glReadBuffer(GL_FRONT), "glReadBuffer inside");
  INSIDE(glHint(GL_FOG_HINT, GL_NICEST), "glHint inside");
  INSIDE(glLoadTransposeMatrixf(m), "glLoadTransposeMatrixf inside");
  INSIDE(glActiveTexture(GL_TEXTURE0), "glActiveTexture inside");
  INSIDE(glSampleCoverage(0.5f, GL_FALSE), "glSampleCoverage inside");
  INSIDE(glIndexPointer(GL_FLOAT, 0, ia), "glIndexPointer inside");
  logFloat("GL_CURRENT_INDEX after", GL_CURRENT_INDEX);
  logInt("GL_EDGE_FLAG after", GL_EDGE_FLAG);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tc);
  logFloats("GL_CURRENT_TEXTURE_COORDS after", 4, tc);
  logFloat("GL_SAMPLE_COVERAGE_VALUE after", GL_SAMPLE_COVERAGE_VALUE);
#undef INSIDE
}

static void draw(void) {
  buffers();
  indices();
  arrays();
  matrices();
  units();
  unsupported();
  beginEnd();
  glGetError();
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 16, 16, draw);
}
