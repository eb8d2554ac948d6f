/* GL_LIGHT_MODEL_LOCAL_VIEWER: with an infinite viewer the eye vector is (0,0,1) everywhere;
 * with a local viewer it points to the eye at the origin, so highlights on a flat floor seen in
 * perspective move. Left half GL_FALSE (glLightModeli), right half GL_TRUE (glLightModelf);
 * glGetBooleanv reports the setting. */
#include "harness.h"

static void floorAt(float x0) {
  int i, j;
  const int n = 24;
  glNormal3f(0.0f, 1.0f, 0.0f);
  for (j = 0; j < n; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= n; ++i) {
      const float x = x0 + 1.8f * (float)i / (float)n;
      glVertex3f(x, -0.5f, -1.0f - 3.0f * (float)j / (float)n);
      glVertex3f(x, -0.5f, -1.0f - 3.0f * (float)(j + 1) / (float)n);
    }
    glEnd();
  }
}

static void draw(void) {
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat pos[4] = {0.0f, 1.0f, -2.0f, 1.0f};
  GLboolean local = GL_TRUE;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.25, 0.25, 0.5, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
  glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &local);
  logBools("LOCAL_VIEWER default", 1, &local);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  floorAt(-1.9f);
  glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
  glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER, &local);
  logBools("LOCAL_VIEWER after 1.0f", 1, &local);
  floorAt(0.1f);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
  glDisable(GL_LIGHTING);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 64, draw);
}
