/* Lecture slide "Cálculo da iluminação em ambos os lados": GL_LIGHT_MODEL_TWO_SIDE. A cut-open
 * cylinder whose inside shows: one-sided (left) the inside is lit with the outward normal (it
 * faces away from the light: dark); two-sided (right) back faces use the negated normal and the
 * back material (yellow). */
#include <GL/glu.h>
#include <math.h>

#include "offscreen.h"

static void openCylinder(void) {
  int i;
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 24; ++i) {
    const float a = 3.14159265f * 1.25f * (float)i / 24.0f - 0.3f;
    glNormal3f(cosf(a), 0.0f, -sinf(a));
    /* top before bottom: counter-clockwise seen from outside, so the outward normal belongs to
     * the front faces and the inside shows back faces */
    glVertex3f(0.6f * cosf(a), 0.8f, -0.6f * sinf(a));
    glVertex3f(0.6f * cosf(a), -0.8f, -0.6f * sinf(a));
  }
  glEnd();
}

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 192, 96);
  const GLfloat front[4] = {0.3f, 0.5f, 0.9f, 1.0f}, back[4] = {0.9f, 0.8f, 0.2f, 1.0f};
  const GLfloat pos[4] = {0.5f, 1.0f, 2.0f, 0.0f};
  int k;
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
  for (k = 0; k < 2; ++k) {
    glViewport(96 * k, 0, 96, 96);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    gluLookAt(0.0, 1.5, 3.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, k == 0 ? GL_FALSE : GL_TRUE);
    openCylinder();
  }
  return offscreenClose(&o, "lecture_11_two_side");
}
