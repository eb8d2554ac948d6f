/* Lecture slide "OpenGL - Materiais" (first sample): glMaterialfv(GL_FRONT, GL_DIFFUSE, ...)
 * before each object; desenha1 and desenha2 are two spheres here. */
#include <GL/glu.h>

#include "offscreen.h"

static void desenha1(void) {
  glPushMatrix();
  glTranslatef(-0.6f, 0.0f, 0.0f);
  glutSolidSphere(0.5, 32, 16);
  glPopMatrix();
}

static void desenha2(void) {
  glPushMatrix();
  glTranslatef(0.6f, 0.0f, 0.0f);
  glutSolidSphere(0.5, 32, 16);
  glPopMatrix();
}

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 192, 96);
  /* Colours as GL reads them: RGBA, 4 floats. */
  const GLfloat vermelho[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  const GLfloat azul[4] = {0.0f, 0.0f, 1.0f, 1.0f};
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.2, 1.2, -0.6, 0.6, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);

  glMaterialfv(GL_FRONT, GL_DIFFUSE, vermelho);
  desenha1();
  glMaterialfv(GL_FRONT, GL_DIFFUSE, azul);
  desenha2();
  return offscreenClose(&o, "lecture_03_materials");
}
