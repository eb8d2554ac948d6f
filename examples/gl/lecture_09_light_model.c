/* Lecture slide "OpenGL - Iluminação, Algumas Propriedades Globais" (global ambient and the
 * specular computation): GL_LIGHT_MODEL_AMBIENT, then GL_LIGHT_MODEL_LOCAL_VIEWER GL_FALSE
 * (left: highlights computed for a viewer at infinity) and GL_TRUE (right) on a row of shiny
 * spheres seen at a wide angle. */
#include <GL/glu.h>

#include "offscreen.h"

static void row(void) {
  int i;
  for (i = -2; i <= 2; ++i) {
    glPushMatrix();
    glTranslatef(1.1f * (float)i, 0.0f, 0.0f);
    glutSolidSphere(0.4, 32, 16);
    glPopMatrix();
  }
}

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 256, 64);
  /* The slide writes GLfloat mod_amb[3] = {0.2, 0.2, 0.2, 1.0}: four initializers for three
   * elements (a constraint violation in C) and glLightModelfv(GL_LIGHT_MODEL_AMBIENT) reads
   * four. Fixed: mod_amb[4]. */
  GLfloat mod_amb[4] = {0.2f, 0.2f, 0.2f, 1.0f};
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f}, pos[4] = {0.0f, 3.0f, 3.0f, 1.0f};
  const GLfloat blue[4] = {0.2f, 0.3f, 0.8f, 1.0f};
  int k;
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, mod_amb);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
  for (k = 0; k < 2; ++k) {
    glViewport(128 * k, 0, 128, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(70.0, 2.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 2.6, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, k == 0 ? GL_FALSE : GL_TRUE);
    row();
  }
  return offscreenClose(&o, "lecture_09_light_model");
}
