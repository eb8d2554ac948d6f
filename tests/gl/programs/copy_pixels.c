/* glCopyPixels (GL 2.1 §4.3.3): a random pattern copied 60 times — random source rectangles
 * inside the window, destinations at random raster positions, pixel zoom
 * (1, -1, 2, -2, 3, -3), overlapping source and destination, pixel transfer, the scissor test —
 * then GL_DEPTH copies read back; the errors. */
#include <stdio.h>

#include "harness.h"

static unsigned seed = 99u;
static unsigned next(void) {
  seed = seed * 1664525u + 1013904223u;
  return seed;
}
static int irnd(int n) {
  return (int)((next() >> 8) % (unsigned)n);
}

static const float kZooms[] = {1.0f, 1.0f, -1.0f, 2.0f, -2.0f, 3.0f, -3.0f}; /* draw_pixels.c: why whole */

static void draw(void) {
  GLubyte pattern[16 * 16 * 4];
  GLfloat depth[6];
  int n, k;
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 96.0, 0.0, 96.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  for (k = 0; k < (int)sizeof pattern; ++k) pattern[k] = (GLubyte)(next() >> 24);
  glRasterPos2i(0, 0);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, pattern);
  glRasterPos2i(40, 40);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, pattern);
  for (n = 0; n < 60; ++n) {
    glPixelZoom(kZooms[irnd(7)], kZooms[irnd(7)]);
    if (irnd(5) == 0) {
      glPixelTransferf(GL_BLUE_SCALE, 0.5f);
      glPixelTransferf(GL_RED_BIAS, 0.25f);
    } else {
      glPixelTransferf(GL_BLUE_SCALE, 1.0f);
      glPixelTransferf(GL_RED_BIAS, 0.0f);
    }
    if (irnd(6) == 0) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(irnd(96), irnd(96), 10 + irnd(40), 10 + irnd(40));
    } else {
      glDisable(GL_SCISSOR_TEST);
    }
    glRasterPos2i(4 + irnd(88), 4 + irnd(88));
    {
      /* Sources inside the window: outside it GL leaves the result undefined, and Mesa draws
       * an uninitialized texture's texels there. */
      const int w = 1 + irnd(20), h = 1 + irnd(20);
      glCopyPixels(irnd(96 - w), irnd(96 - h), w, h, GL_COLOR);
    }
  }
  glDisable(GL_SCISSOR_TEST);
  glPixelZoom(1.0f, 1.0f);
  glPixelTransferf(GL_BLUE_SCALE, 1.0f);
  glPixelTransferf(GL_RED_BIAS, 0.0f);
  /* Depth: a ramp of quads, copied, read back. */
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  for (k = 0; k < 6; ++k) {
    const float z = -0.9f + 0.3f * (float)k;
    glBegin(GL_QUADS);
    glVertex3f((float)(2 * k), 90.0f, -z);
    glVertex3f((float)(2 * k + 2), 90.0f, -z);
    glVertex3f((float)(2 * k + 2), 92.0f, -z);
    glVertex3f((float)(2 * k), 92.0f, -z);
    glEnd();
  }
  glColor3f(0.0f, 1.0f, 0.5f);
  glRasterPos2i(20, 80);
  glCopyPixels(0, 90, 12, 2, GL_DEPTH);
  glDisable(GL_DEPTH_TEST);
  for (k = 0; k < 6; ++k) {
    glReadPixels(20 + 2 * k, 80, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth[k]);
  }
  logFloats("copied depth", 6, depth);
  glCopyPixels(0, 0, -1, 1, GL_COLOR);
  logError("negative width");
  glCopyPixels(0, 0, 1, 1, 0x1234);
  logError("bad type");
  glCopyPixels(0, 0, 1, 1, GL_STENCIL);
  logError("GL_STENCIL without a stencil buffer");
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 96, 96, draw);
}
