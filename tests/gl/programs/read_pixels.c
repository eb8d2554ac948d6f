/* glReadPixels after glFlush / glFinish: RGBA and RGB, GL_UNSIGNED_BYTE and GL_FLOAT, packing
 * alignment 1 and 4, a sub-rectangle, GL_DEPTH_COMPONENT as float; bottom-up rows (row 0 is
 * the bottom of the window). Values logged and the known quadrant colours checked. */
#include "harness.h"

static void quad(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}

static void draw(void) {
  GLubyte rgba[4 * 4 * 4], rgb[3 * 3 * 3 + 3];
  GLfloat rgbaF[2 * 2 * 4], depth[4];
  GLint ints[4];
  int k;
  for (k = 0; k < (int)sizeof rgb; ++k) rgb[k] = 0xAB; /* padding bytes stay as they were */
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 8.0, 0.0, 8.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glColor3ub(255, 0, 0);
  quad(0.0f, 0.0f, 4.0f, 4.0f, 0.5f);
  glColor3ub(0, 255, 0);
  quad(4.0f, 0.0f, 8.0f, 4.0f, 0.0f);
  glColor3ub(0, 0, 255);
  quad(0.0f, 4.0f, 4.0f, 8.0f, -0.5f);
  glColor3ub(10, 20, 30);
  quad(4.0f, 4.0f, 8.0f, 8.0f, 0.25f);
  glDisable(GL_DEPTH_TEST);
  glFlush();
  glFinish();
  glReadPixels(2, 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  for (k = 0; k < 4; ++k) {
    GLint row[16];
    int c;
    for (c = 0; c < 16; ++c) row[c] = rgba[16 * k + c];
    logInts(k == 0 ? "RGBA ubyte rows (bottom first)" : "  ", 16, row);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetIntegerv(GL_PACK_ALIGNMENT, ints);
  logInts("PACK_ALIGNMENT", 1, ints);
  glReadPixels(3, 3, 3, 3, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  for (k = 0; k < (int)sizeof rgb; k += 3) {
    ints[0] = rgb[k];
    ints[1] = rgb[k + 1];
    ints[2] = rgb[k + 2];
    logInts("RGB ubyte, alignment 1 (the last texel: untouched padding)", 3, ints);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(3, 3, 2, 2, GL_RGBA, GL_FLOAT, rgbaF);
  logFloats("RGBA float 2x2", 16, rgbaF);
  glReadPixels(1, 1, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  logFloats("DEPTH float at (1..2, 1..2)", 4, depth);
  glReadPixels(5, 5, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  logFloats("DEPTH float at (5..6, 5..6)", 4, depth);
  expectPixel("bottom left red", 1, 1, 255, 0, 0, 255, 0);
  expectPixel("top right", 6, 6, 10, 20, 30, 255, 0);
  {
    const GLfloat want[2] = {0.25f, 0.375f};
    GLfloat d0[4];
    glReadPixels(1, 1, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d0);
    /* ortho z 0.5 -> NDC -0.5 -> window depth 0.25; z 0.25 -> 0.375 (24-bit: within 1e-6) */
    expectFloats("depth bottom left", 1, d0, want, 1e-6f);
    expectFloats("depth top right", 1, depth, want + 1, 1e-6f);
  }
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 8, 8, draw);
}
