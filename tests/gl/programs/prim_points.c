/* GL_POINTS: eight size-1 points at pixel centres, one colour each (glColor3f), unlit.
 * Probe: a point at (x + 0.5, y + 0.5) covers exactly pixel (x, y). */
#include "harness.h"

static void draw(void) {
  int i;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 32.0, 0.0, 32.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_POINTS);
  for (i = 0; i < 8; ++i) {
    glColor3f((float)(i & 1), (float)((i >> 1) & 1), (float)((i >> 2) & 1));
    glVertex2f(2.5f + 3.0f * (float)i, 4.5f + 2.0f * (float)i);
  }
  glEnd();
  expectPixel("point1", 5, 6, 255, 0, 0, 255, 0);
  expectPixel("point7", 23, 18, 255, 255, 255, 255, 0);
  expectPixel("between", 4, 5, 0, 0, 0, 0, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 32, 32, draw);
}
