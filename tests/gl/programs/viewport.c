/* glViewport: the same lit triangle into four viewports (one partly outside the window, one
 * non-square), GL_VIEWPORT read back; the viewport maps NDC
 * [-1, 1] to [x, x + w] (GL 2.1 §2.11.1). */
#include "harness.h"

static void tri(void) {
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(-1.0f, -1.0f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(1.0f, -1.0f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(0.0f, 1.0f);
  glEnd();
}

static void draw(void) {
  GLint v[4] = {0, 0, 0, 0};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glGetIntegerv(GL_VIEWPORT, v);
  logInts("VIEWPORT default (the window)", 4, v);
  glViewport(0, 0, 32, 32);
  tri();
  glViewport(32, 0, 32, 16);
  tri();
  glViewport(40, 40, 40, 40); /* extends past the window */
  tri();
  glViewport(2, 34, 20, 28);
  tri();
  glGetIntegerv(GL_VIEWPORT, v);
  logInts("VIEWPORT last", 4, v);
  glViewport(0, 0, 64, 64);
  expectPixel("first viewport", 16, 12, 74, 82, 100, 255, 1);
  expectPixel("outside every viewport", 30, 50, 0, 0, 0, 0, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
