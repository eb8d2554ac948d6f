/* Lecture slides "Reflexão Especular - Phong" and "OpenGL - Materiais"
 * (glMaterialf(GL_FRONT, GL_SHININESS, valor), 0..128): the same sphere with shininess 1, 8,
 * 32 and 128: the larger the exponent, the smaller the highlight. */
#include <GL/glu.h>

#include "offscreen.h"

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 256, 64);
  const GLfloat diffuse[4] = {0.6f, 0.1f, 0.1f, 1.0f}, white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat pos[4] = {-1.0f, 1.0f, 2.0f, 0.0f};
  const float shininess[4] = {1.0f, 8.0f, 32.0f, 128.0f};
  int k;
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-4.0, 4.0, -1.0, 1.0, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  for (k = 0; k < 4; ++k) {
    glMaterialf(GL_FRONT, GL_SHININESS, shininess[k]);
    glPushMatrix();
    glTranslatef(-3.0f + 2.0f * (float)k, 0.0f, 0.0f);
    glutSolidSphere(0.9, 48, 24);
    glPopMatrix();
  }
  return offscreenClose(&o, "lecture_12_shininess");
}
