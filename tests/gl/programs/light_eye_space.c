/* Light positions and spot directions are stored in eye space: glLightfv(GL_POSITION) and
 * (GL_SPOT_DIRECTION) are transformed by the modelview current at the call (the direction by
 * its upper 3x3), and glGetLightfv returns the transformed values (GL 2.1 §2.14.2). The
 * lecture's light-positioning demo: a light given before the view transform moves with the
 * eye, after it stays in the world; w = 0 vs w = 1. Values and a lit image. */
#include <GL/glu.h>
#include <stdio.h>

#include "harness.h"

static void logLight(GLenum light, const char* when) {
  GLfloat p[4], d[3];
  char label[96];
  glGetLightfv(light, GL_POSITION, p);
  glGetLightfv(light, GL_SPOT_DIRECTION, d);
  sprintf(label, "%s POSITION", when);
  logFloats(label, 4, p);
  sprintf(label, "%s SPOT_DIRECTION", when);
  logFloats(label, 3, d);
}

static void draw(void) {
  const GLfloat point[4] = {1.0f, 2.0f, 3.0f, 1.0f}, directional[4] = {0.0f, 1.0f, 1.0f, 0.0f};
  const GLfloat homogeneous[4] = {2.0f, 4.0f, 6.0f, 2.0f};
  const GLfloat spotDir[3] = {0.0f, 0.0f, -1.0f};
  const GLfloat want[4] = {1.0f, 2.0f, 3.0f, 1.0f};
  GLfloat got[4];
  int i, j;
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, point);
  glGetLightfv(GL_LIGHT0, GL_POSITION, got);
  expectFloats("identity modelview", 4, got, want, 0.0f);
  logLight(GL_LIGHT0, "identity");
  glTranslatef(10.0f, 0.0f, 0.0f);
  glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
  glLightfv(GL_LIGHT1, GL_POSITION, point);
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spotDir);
  glLightfv(GL_LIGHT2, GL_POSITION, directional); /* w = 0: the translation does not apply */
  glLightfv(GL_LIGHT3, GL_POSITION, homogeneous); /* kept as given, not divided by w */
  logLight(GL_LIGHT1, "translate rotate, point");
  logLight(GL_LIGHT2, "translate rotate, directional");
  logLight(GL_LIGHT3, "translate rotate, w = 2");
  glLoadIdentity();
  gluLookAt(3.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glScalef(2.0f, 1.0f, 0.5f);
  glLightfv(GL_LIGHT4, GL_POSITION, point);
  glLightfv(GL_LIGHT4, GL_SPOT_DIRECTION, spotDir); /* not renormalized by GL */
  logLight(GL_LIGHT4, "lookAt scale");
  logLight(GL_LIGHT5, "untouched");

  /* the image: a floor lit by a light given in eye space (before gluLookAt: it stays at the
   * eye, a headlight) on the left half, and given in world space on the right half */
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, 1.0, 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  for (i = 0; i < 2; ++i) {
    const GLfloat eyeLight[4] = {0.0f, 0.0f, 0.0f, 1.0f}, worldLight[4] = {1.0f, 1.0f, 0.0f, 1.0f};
    glViewport(64 * i, 0, 64, 64);
    glLoadIdentity();
    if (i == 0) glLightfv(GL_LIGHT0, GL_POSITION, eyeLight);
    gluLookAt(0.0, 3.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    if (i == 1) glLightfv(GL_LIGHT0, GL_POSITION, worldLight);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (j = 0; j < 16; ++j) {
      int k;
      glBegin(GL_QUAD_STRIP);
      for (k = 0; k <= 16; ++k) {
        glVertex3f(-2.0f + 0.25f * (float)k, 0.0f, -2.0f + 0.25f * (float)(j + 1));
        glVertex3f(-2.0f + 0.25f * (float)k, 0.0f, -2.0f + 0.25f * (float)j);
      }
      glEnd();
    }
  }
  glViewport(0, 0, 128, 64);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 64, draw);
}
