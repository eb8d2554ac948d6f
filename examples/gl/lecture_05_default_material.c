/* Lecture slide "OpenGL - Materiais": "if no material is defined for an object, it renders as
 * on the right": a sphere meant to be blue (glColor3f without GL_COLOR_MATERIAL), lit by a red
 * light. Left: with a blue material set; right: no material, so the default (diffuse 0.8 grey)
 * reflects the red light: red, not blue. */
#include <GL/glu.h>

#include "offscreen.h"

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 192, 96);
  const GLfloat red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
  const GLfloat blue[4] = {0.0f, 0.0f, 1.0f, 1.0f};
  const GLfloat pos[4] = {1.0f, 1.0f, 2.0f, 0.0f};
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.2, 1.2, -0.6, 0.6, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
  glLightfv(GL_LIGHT0, GL_SPECULAR, red);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glColor3f(0.0f, 0.0f, 1.0f); /* has no effect on a lit object without GL_COLOR_MATERIAL */

  glPushMatrix();
  glTranslatef(-0.6f, 0.0f, 0.0f);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue); /* a blue material, under red light */
  glutSolidSphere(0.5, 32, 16);
  glPopMatrix();

  glPushMatrix();
  glTranslatef(0.6f, 0.0f, 0.0f);
  {
    const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f}, diffuse[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient); /* back to GL's defaults: no material */
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
  }
  glutSolidSphere(0.5, 32, 16);
  glPopMatrix();
  return offscreenClose(&o, "lecture_05_default_material");
}
