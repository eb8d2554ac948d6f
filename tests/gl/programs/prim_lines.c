/* GL_LINES: horizontal, vertical and diagonal width-1 segments with a colour per endpoint
 * (smooth shading interpolates along the line). Probes on pixels a horizontal line through
 * pixel centres must cover. */
#include "harness.h"

static void draw(void) {
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_LINES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(4.5f, 8.5f);
  glVertex2f(60.5f, 8.5f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(8.5f, 12.5f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(8.5f, 60.5f);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(14.0f, 14.0f);
  glColor3f(0.0f, 1.0f, 1.0f);
  glVertex2f(58.0f, 50.0f);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(60.0f, 14.0f);
  glVertex2f(20.0f, 58.0f);
  glVertex2f(30.0f, 30.0f); /* odd vertex: ignored */
  glEnd();
  expectPixel("horizontal", 30, 8, 255, 0, 0, 255, 0);
  expectPixel("below", 30, 7, 0, 0, 0, 0, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
