/* Lecture slide "OpenGL - Iluminação, Definir um foco de luz": LIGHT0 at (0, 0, 10) pointing
 * down -z with a 45° cutoff and exponent 0, over a finely tessellated floor (per-vertex
 * lighting needs vertices inside the cone to show its edge) and a sphere. */
#include <GL/glu.h>

#include "offscreen.h"

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 128, 128);
  /* The slide's diff[3] is one float short of glLightfv(GL_DIFFUSE)'s four: fixed. spotDir[3]
   * is right: GL_SPOT_DIRECTION reads three. */
  GLfloat diff[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  GLfloat pos[4] = {0.0f, 0.0f, 10.0f, 1.0f};
  GLfloat spotDir[3] = {0.0f, 0.0f, -1.0f};
  int i, j;
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(50.0, 1.0, 1.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0.0, -22.0, 14.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
  glEnable(GL_DEPTH_TEST);

  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diff);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spotDir);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0);  /* [0,90] or 180 */
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0); /* [0,128] */
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);

  /* The floor's vertices sit at odd multiples of 0.25 so that none lies exactly on the cone
   * (radius 10 at z = 0): a vertex on the boundary is in or out by rounding alone. */
  glNormal3f(0.0f, 0.0f, 1.0f);
  for (j = 0; j < 64; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 64; ++i) {
      glVertex3f(-15.75f + 0.5f * (float)i, -15.75f + 0.5f * (float)(j + 1), 0.0f);
      glVertex3f(-15.75f + 0.5f * (float)i, -15.75f + 0.5f * (float)j, 0.0f);
    }
    glEnd();
  }
  glTranslatef(3.0f, 0.0f, 2.0f);
  glutSolidSphere(2.0, 32, 16);
  return offscreenClose(&o, "lecture_08_spot_light");
}
