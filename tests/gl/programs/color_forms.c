/* glColor3/4 in every type and vector form, unlit: integer forms map to [0, 1] linearly
 * (GL 2.1 table 2.9: ub c/255, b (2c+1)/255, us c/65535, ...); float forms are clamped at
 * rasterization. Each form fills one cell; probes check the conversions. */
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
  const GLfloat f3[3] = {0.2f, 0.4f, 0.6f}, f4[4] = {0.6f, 0.4f, 0.2f, 1.0f};
  const GLdouble d3[3] = {0.1, 0.9, 0.5}, d4[4] = {0.9, 0.1, 0.5, 1.0};
  const GLubyte ub3[3] = {10, 128, 250}, ub4[4] = {250, 128, 10, 255};
  const GLint i3[3] = {2147483647, 0, 1073741823};
  const GLuint ui4[4] = {0u, 4294967295u, 2147483648u, 4294967295u};
  const GLshort s3[3] = {32767, 16383, 0};
  const GLushort us4[4] = {65535, 0, 32768, 65535};
  const GLbyte b3[3] = {127, 63, 0};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.5f, 0.25f);
  cell();
  glColor4f(0.25f, 0.5f, 1.0f, 1.0f);
  cell();
  glColor3fv(f3);
  cell();
  glColor4fv(f4);
  cell();
  glColor3d(0.3, 0.3, 0.9);
  cell();
  glColor3dv(d3);
  cell();
  glColor4d(0.5, 0.5, 0.5, 1.0);
  cell();
  glColor4dv(d4);
  cell();
  glColor3ub(255, 128, 0);
  cell();
  glColor3ubv(ub3);
  cell();
  glColor4ub(0, 128, 255, 255);
  cell();
  glColor4ubv(ub4);
  cell();
  glColor3iv(i3);
  cell();
  glColor4uiv(ui4);
  cell();
  glColor3sv(s3);
  cell();
  glColor4usv(us4);
  cell();
  glColor3bv(b3);
  cell();
  glColor3f(2.0f, -1.0f, 0.5f);
  cell(); /* clamped to [0, 1] */
  glEnd();
  expectPixel("3f", 6, 6, 255, 128, 64, 255, 1);
  expectPixel("3ub", 6 + 20, 6 + 10, 255, 128, 0, 255, 0);
  expectPixel("clamped", 6 + 50, 6 + 20, 255, 0, 128, 255, 1);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
