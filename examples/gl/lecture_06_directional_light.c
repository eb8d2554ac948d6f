/* Lecture slide "OpenGL - Iluminação, Definir uma luz direccional": LIGHT0 with w = 0, so the
 * position (0, 0, 1) is the direction the light comes from; a sphere and a torus under it. */
#include <GL/glu.h>

#include "offscreen.h"

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 192, 96);
  /* The slide declares GLfloat amb[3] = {0.2, 0.2, 0.2} and diff[3]: glLightfv(GL_AMBIENT)
   * and (GL_DIFFUSE) read four floats (RGBA), so GL reads past the end of a 3-float array.
   * Fixed: four floats, alpha 1. */
  GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  GLfloat diff[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  GLfloat pos[4] = {0.0f, 0.0f, 1.0f, 0.0f}; /* 0.0: directional; the position is a direction */
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(30.0, 2.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0.0, 1.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glEnable(GL_DEPTH_TEST);

  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diff);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);

  glPushMatrix();
  glTranslatef(-0.9f, 0.0f, 0.0f);
  glutSolidSphere(0.6, 32, 16);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(0.9f, 0.0f, 0.0f);
  glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
  glutSolidTorus(0.2, 0.45, 16, 32);
  glPopMatrix();
  return offscreenClose(&o, "lecture_06_directional_light");
}
