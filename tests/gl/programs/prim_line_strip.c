/* GL_LINE_STRIP: a zig-zag of connected segments, one colour per vertex (glColor3ub). */
#include "harness.h"

static void draw(void) {
  int i;
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_LINE_STRIP);
  for (i = 0; i < 8; ++i) {
    glColor3ub((GLubyte)(32 * i), (GLubyte)(255 - 32 * i), 128);
    glVertex2f(4.0f + 8.0f * (float)i, (i & 1) ? 56.0f : 8.0f);
  }
  glEnd();
  glBegin(GL_LINE_STRIP);
  glColor3ub(255, 255, 255);
  glVertex2f(2.5f, 60.5f);
  glVertex2f(61.5f, 60.5f);
  glEnd();
  expectPixel("top", 30, 60, 255, 255, 255, 255, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
