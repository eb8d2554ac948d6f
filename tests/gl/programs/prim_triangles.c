/* GL_TRIANGLES (the lecture's "GL_TRIANGLE" is not a primitive): unlit triangles with a colour
 * per vertex (smooth), one with a single colour (probe), and a leftover vertex GL ignores. */
#include "harness.h"

static void draw(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(4.0f, 4.0f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(40.0f, 6.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(10.0f, 36.0f);
  glColor3f(0.25f, 0.5f, 0.75f);
  glVertex2f(36.0f, 30.0f);
  glVertex2f(60.0f, 30.0f);
  glVertex2f(48.0f, 60.0f);
  glVertex2f(2.0f, 60.0f); /* incomplete triangle: ignored */
  glVertex2f(20.0f, 60.0f);
  glEnd();
  expectPixel("flat", 48, 40, 64, 128, 191, 255, 1);
  expectPixel("ignored", 12, 58, 0, 0, 0, 0, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
