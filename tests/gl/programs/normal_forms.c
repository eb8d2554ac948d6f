/* glNormal3 in every form (b, s, i, f, d; v), lit: byte/short/int normals map to [-1, 1]
 * (GL 2.1 table 2.9) and are not normalized, so the diffuse term scales with their length
 * unless GL_NORMALIZE is on. Each cell is a lit quad with one normal. */
#include "harness.h"

static int k = 0;

static void cell(void) {
  const float x = 2.0f + 10.0f * (float)(k % 6), y = 2.0f + 10.0f * (float)(k / 6);
  glVertex2f(x, y);
  glVertex2f(x + 8, y);
  glVertex2f(x + 8, y + 8);
  glVertex2f(x, y + 8);
  ++k;
}

static void draw(void) {
  const GLbyte b[3] = {0, 0, 127};
  const GLshort s[3] = {0, 16383, 16383};
  const GLint i[3] = {0, 0, 1073741823};
  const GLfloat f[3] = {0.6f, 0.0f, 0.8f};
  const GLdouble d[3] = {-0.6, 0.0, 0.8};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  cell();
  glNormal3fv(f);
  cell();
  glNormal3d(0.0, 0.6, 0.8);
  cell();
  glNormal3dv(d);
  cell();
  glNormal3b(0, 0, 127);
  cell();
  glNormal3bv(b);
  cell();
  glNormal3s(0, 0, 16383);
  cell();
  glNormal3sv(s);
  cell();
  glNormal3i(0, 0, 2147483647);
  cell();
  glNormal3iv(i);
  cell();
  glNormal3f(0.0f, 0.0f, 0.5f);
  cell(); /* half length: diffuse halves */
  glNormal3f(0.0f, 0.0f, -1.0f);
  cell(); /* facing away: ambient only */
  glEnd();
  glDisable(GL_LIGHTING);
  /* 0.04 + 0.8·(N·L): N = (0,0,1) -> 0.84; N = (0,0,0.5) -> 0.44; away -> 0.04. */
  expectPixel("3f", 6, 6, 214, 214, 214, 255, 1);
  expectPixel("3b", 6 + 40, 6, 214, 214, 214, 255, 1);
  expectPixel("half length", 6 + 40, 6 + 10, 112, 112, 112, 255, 1);
  expectPixel("away", 6 + 50, 6 + 10, 10, 10, 10, 255, 1);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
