/* GL_TRIANGLE_STRIP, lit: a curved ribbon whose vertex normals follow a cylinder, one
 * directional light, smooth shading (Gouraud). */
#include <math.h>

#include "harness.h"

static void draw(void) {
  int i;
  const GLfloat dir[4] = {0.3f, 0.4f, 1.0f, 0.0f};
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
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i <= 12; ++i) {
    const float a = -1.2f + 2.4f * (float)i / 12.0f;
    glNormal3f(sinf(a), 0.0f, cosf(a));
    glVertex3f(0.9f * sinf(a), -0.8f, 0.9f * cosf(a));
    glVertex3f(0.9f * sinf(a), 0.8f, 0.9f * cosf(a));
  }
  glEnd();
  glDisable(GL_LIGHTING);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
