/* glShadeModel: GL_FLAT takes every primitive's colour from its provoking vertex (the last
 * vertex of a triangle, the first of a polygon), GL_SMOOTH interpolates; glGet reports it. */
#include "harness.h"

static void tri(float x0, float y0) {
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(x0, y0);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(x0 + 28.0f, y0);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(x0, y0 + 28.0f);
  glEnd();
}

static void draw(void) {
  GLint mode = 0;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glGetIntegerv(GL_SHADE_MODEL, &mode);
  expectInt("default GL_SMOOTH", mode, GL_SMOOTH);
  logInts("GL_SHADE_MODEL default", 1, &mode);
  tri(2.0f, 2.0f);
  glShadeModel(GL_FLAT);
  glGetIntegerv(GL_SHADE_MODEL, &mode);
  logInts("GL_SHADE_MODEL after GL_FLAT", 1, &mode);
  tri(34.0f, 2.0f);
  glBegin(GL_POLYGON);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(10.0f, 34.0f);
  glColor3f(0.0f, 1.0f, 1.0f);
  glVertex2f(54.0f, 34.0f);
  glColor3f(1.0f, 0.0f, 1.0f);
  glVertex2f(54.0f, 60.0f);
  glVertex2f(10.0f, 60.0f);
  glEnd();
  glShadeModel(GL_SMOOTH);
  expectPixel("flat triangle: last vertex", 40, 8, 0, 0, 255, 255, 0);
  expectPixel("flat polygon: first vertex", 30, 50, 255, 255, 0, 255, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
