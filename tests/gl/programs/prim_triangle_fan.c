/* GL_TRIANGLE_FAN, lit: a cone-like fan around a centre vertex, normals tilted outward, a point
 * light; the default material (diffuse 0.8, ambient 0.2) under the default LIGHT0 colours. */
#include <math.h>

#include "harness.h"

static void draw(void) {
  int i;
  const GLfloat pos[4] = {0.0f, 0.0f, 2.0f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glBegin(GL_TRIANGLE_FAN);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex3f(0.0f, 0.0f, 0.5f);
  for (i = 0; i <= 10; ++i) {
    const float a = 6.2831853f * (float)i / 10.0f;
    glNormal3f(0.7f * cosf(a), 0.7f * sinf(a), 0.714f);
    glVertex3f(0.9f * cosf(a), 0.9f * sinf(a), 0.0f);
  }
  glEnd();
  glDisable(GL_LIGHTING);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
