/* Lecture slide "OpenGL - Iluminação, Definir um ponto de luz": LIGHT0 with w = 1, a point at
 * (0, 0, 10) (given here after the view transform: a position in the world), lighting a floor
 * and a sphere; with the slide's default attenuation (1, 0, 0) distance does not dim it, so a
 * second picture half uses GL_QUADRATIC_ATTENUATION to show the lecture's f_att. */
#include <GL/glu.h>

#include "offscreen.h"

static void scene(void) {
  int i, j;
  glNormal3f(0.0f, 0.0f, 1.0f);
  for (j = 0; j < 20; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 20; ++i) {
      glVertex3f(-4.0f + 0.4f * (float)i, -4.0f + 0.4f * (float)(j + 1), -1.0f);
      glVertex3f(-4.0f + 0.4f * (float)i, -4.0f + 0.4f * (float)j, -1.0f);
    }
    glEnd();
  }
  glutSolidSphere(0.8, 32, 16);
}

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 192, 96);
  /* The slide's amb[3] and diff[3] are one float short of what glLightfv reads: fixed, as in
   * lecture_06_directional_light. */
  GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  GLfloat diff[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  GLfloat pos[4] = {0.0f, 0.0f, 10.0f, 1.0f}; /* 1.0: a point light */
  int k;
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  for (k = 0; k < 2; ++k) {
    glViewport(96 * k, 0, 96, 96);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, -7.0, 4.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diff);
    if (k == 1) {
      pos[2] = 2.0f;
      glLightfv(GL_LIGHT0, GL_POSITION, pos);
      glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.2f);
      glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.08f);
    }
    scene();
  }
  return offscreenClose(&o, "lecture_07_point_light");
}
