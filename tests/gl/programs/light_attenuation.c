/* Point light attenuation 1/(kc + kl·d + kq·d²) (GL 2.1 §2.14.1; no min(·, 1), unlike the
 * lecture's compromise): a light 2 units in front of three quads with kc only, kl only and kq
 * only, then kc < 1 (attenuation above 1 brightens). glLightf and glLightfv. */
#include "harness.h"

static void quadAt(float x0, float kc, float kl, float kq) {
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, kc);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, kl);
  glLightfv(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, &kq);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(x0, -0.5f);
  glVertex2f(x0 + 0.8f, -0.5f);
  glVertex2f(x0 + 0.8f, 0.5f);
  glVertex2f(x0, 0.5f);
  glEnd();
}

static void draw(void) {
  const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  const GLfloat kd[4] = {0.5f, 0.5f, 0.5f, 1.0f};
  const GLfloat pos[4] = {0.0f, 0.0f, 2.0f, 1.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.0, 2.0, -1.0, 1.0, -3.0, 3.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  glMaterialfv(GL_FRONT, GL_AMBIENT, black);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, kd);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  quadAt(-1.9f, 2.0f, 0.0f, 0.0f);
  quadAt(-0.9f, 0.0f, 1.0f, 0.0f);
  quadAt(0.1f, 0.0f, 0.0f, 1.0f);
  quadAt(1.1f, 0.25f, 0.0f, 0.0f);
  glDisable(GL_LIGHTING);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 64, draw);
}
