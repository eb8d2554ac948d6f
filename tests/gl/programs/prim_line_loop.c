/* GL_LINE_LOOP: a closed pentagon-like loop (the last vertex joins the first), glColor4f. */
#include "harness.h"

static void draw(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_LINE_LOOP);
  glColor4f(1.0f, 0.5f, 0.0f, 1.0f);
  glVertex2f(8.5f, 8.5f);
  glColor4f(0.0f, 1.0f, 0.5f, 1.0f);
  glVertex2f(56.5f, 8.5f);
  glColor4f(0.5f, 0.0f, 1.0f, 1.0f);
  glVertex2f(56.5f, 40.5f);
  glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
  glVertex2f(32.0f, 58.0f);
  glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
  glVertex2f(8.5f, 40.5f);
  glEnd();
  expectPixel("closing edge", 8, 24, 255, 64, 0, 255, 2);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
