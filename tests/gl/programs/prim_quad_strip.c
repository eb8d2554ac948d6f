/* GL_QUAD_STRIP, lit, GL_FLAT: a bent strip whose quads each take the colour lit at their last
 * vertex (GL 2.1 table 2.12: quad strip i uses vertex 2i + 2, counting from 1). */
#include <math.h>

#include "harness.h"

static void draw(void) {
  int i;
  const GLfloat dir[4] = {-0.5f, 0.2f, 1.0f, 0.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glShadeModel(GL_FLAT);
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 6; ++i) {
    const float a = -1.0f + 2.0f * (float)i / 6.0f;
    glNormal3f(sinf(a), 0.0f, cosf(a));
    glVertex3f(0.8f * sinf(a), -0.7f, 0.8f * cosf(a));
    glNormal3f(sinf(a), 0.3f, cosf(a));
    glVertex3f(0.8f * sinf(a), 0.7f, 0.8f * cosf(a));
  }
  glEnd();
  glShadeModel(GL_SMOOTH);
  glDisable(GL_LIGHTING);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
