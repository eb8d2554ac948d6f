/* GL_POLYGON: a convex octagon, lit, with the flat-shading colour taken from its first vertex
 * (GL 2.1 table 2.12), then a smooth one beside it. */
#include <math.h>

#include "harness.h"

static void octagon(float cx, float r) {
  int i;
  glBegin(GL_POLYGON);
  for (i = 0; i < 8; ++i) {
    const float a = 6.2831853f * (float)i / 8.0f;
    glNormal3f(0.6f * cosf(a), 0.6f * sinf(a), 0.8f);
    glVertex2f(cx + r * cosf(a), r * sinf(a));
  }
  glEnd();
}

static void draw(void) {
  const GLfloat dir[4] = {1.0f, 0.0f, 1.0f, 0.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.0, 2.0, -1.0, 1.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glShadeModel(GL_FLAT);
  octagon(-1.0f, 0.9f);
  glShadeModel(GL_SMOOTH);
  octagon(1.0f, 0.9f);
  glDisable(GL_LIGHTING);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 64, draw);
}
