/* glBitmap (GL 2.1 §3.7) on random state: 120 random bitmaps under random unpack modes
 * (ALIGNMENT, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS — a bit offset —, LSB_FIRST), fractional
 * origins and moves, in the raster colour (lit or not) and depth (with the depth test); the
 * raster position's advance logged; a bitmap at an invalid raster position draws nothing and
 * does not advance; bitmaps compiled into a display list keep the unpack modes of compile time;
 * and the pixel-store state is read back with glGet. */
#include <stdio.h>

#include "harness.h"

static unsigned seed = 4242u;
static unsigned next(void) {
  seed = seed * 1664525u + 1013904223u;
  return seed;
}
static int irnd(int n) {
  return (int)((next() >> 8) % (unsigned)n);
}
static float rnd(float lo, float hi) {
  return lo + (hi - lo) * (float)(next() >> 8) / 16777216.0f;
}

static void logStore(void) {
  static const GLenum names[] = {GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH,
                                 GL_UNPACK_SKIP_ROWS,  GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT,
                                 GL_PACK_SWAP_BYTES,   GL_PACK_LSB_FIRST,   GL_PACK_ROW_LENGTH,
                                 GL_PACK_SKIP_ROWS,    GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT};
  GLint v[12];
  int k;
  for (k = 0; k < 12; ++k) glGetIntegerv(names[k], &v[k]);
  logInts("pixel store (unpack swap lsb row skiprows skippixels align, pack ...)", 12, v);
}

static void draw(void) {
  static GLubyte bits[64 * 8];
  GLfloat pos[4];
  GLboolean valid;
  int n, k;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  logStore();
  glEnable(GL_DEPTH_TEST);
  for (n = 0; n < 120; ++n) {
    char label[80];
    const int width = 1 + irnd(20), height = 1 + irnd(12);
    for (k = 0; k < (int)sizeof bits; ++k) bits[k] = (GLubyte)(next() >> 24);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1 << irnd(4));
    glPixelStorei(GL_UNPACK_ROW_LENGTH, irnd(3) == 0 ? width + irnd(9) : 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, irnd(3));
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, irnd(11));
    glPixelStorei(GL_UNPACK_LSB_FIRST, irnd(2));
    glColor3f(rnd(0.2f, 1.0f), rnd(0.2f, 1.0f), rnd(0.2f, 1.0f));
    if (irnd(5) == 0) {
      glRasterPos3f(rnd(0.0f, 128.0f), rnd(0.0f, 128.0f), rnd(-1.0f, 1.0f));
    } else if (irnd(8) == 0) {
      glRasterPos2f(rnd(-50.0f, -1.0f), 10.0f); /* invalid: outside the view volume */
    }
    glBitmap(width, height, rnd(-4.0f, 4.0f), rnd(-4.0f, 4.0f), rnd(-8.0f, 24.0f),
             rnd(-8.0f, 16.0f), bits);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    sprintf(label, "%d raster position", n);
    logFloats(label, 4, pos);
    logBools("  valid", 1, &valid);
    if (pos[0] > 120.0f || pos[1] > 120.0f || pos[0] < 0.0f || pos[1] < 0.0f || !valid) {
      glRasterPos2f(rnd(0.0f, 100.0f), rnd(0.0f, 100.0f));
    }
  }
  glDisable(GL_DEPTH_TEST);
  logStore();
  /* Unpack modes at compile time: the list keeps the bitmap as it was read then. */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
  for (k = 0; k < 8; ++k) bits[k] = (GLubyte)(0x81 | (1 << k));
  glNewList(7, GL_COMPILE);
  glColor3f(1.0f, 1.0f, 0.0f);
  glRasterPos2i(100, 100);
  glBitmap(8, 8, 0.0f, 0.0f, 9.0f, 0.0f, bits);
  glBitmap(8, 8, 0.0f, 0.0f, 9.0f, 0.0f, bits);
  glEndList();
  for (k = 0; k < 8; ++k) bits[k] = 0;
  glPixelStorei(GL_UNPACK_LSB_FIRST, 1);
  glCallList(7);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  logFloats("after the list", 4, pos);
  glBitmap(-1, 2, 0.0f, 0.0f, 0.0f, 0.0f, bits);
  logError("negative width");
  glBitmap(0, 0, 0.0f, 0.0f, 5.0f, 6.0f, NULL);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  logFloats("an empty bitmap moves", 4, pos);
  logError("no error");
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 128, draw);
}
