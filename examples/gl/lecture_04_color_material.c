/* Lecture slide "OpenGL - Materiais" (second sample, "OU"): the same picture with
 * glColorMaterial(GL_FRONT, GL_DIFFUSE) and GL_COLOR_MATERIAL, so glColor sets the diffuse
 * material. Equal to lecture_03_materials pixel for pixel. */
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
  const GLfloat vermelho[3] = {1.0f, 0.0f, 0.0f}; /* glColor3fv reads 3: 3 is right here */
  const GLfloat azul[3] = {0.0f, 0.0f, 1.0f};
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.2, 1.2, -0.6, 0.6, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);

  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glColor3fv(vermelho);
  desenha1();
  glColor3fv(azul);
  desenha2();
  return offscreenClose(&o, "lecture_04_color_material");
}
