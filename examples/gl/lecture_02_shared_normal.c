/* Lecture slide "Iluminação - OpenGL, Código OpenGL" (second sample): the same triangle with a
 * single glNormal3f before the vertices; the normal is current state, so every vertex gets it
 * and the picture equals the first sample's. */
#include <GL/glu.h>

#include "offscreen.h"

int main(int argc, char** argv) {
  Offscreen o = offscreenOpen(argc, argv, 128, 128);
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  gluPerspective(40.0, 1.0, 0.5, 10.0);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(0.5, 2.0, 0.8, 0.4, 0.0, 0.4, 0.0, 0.0, -1.0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);

  /* Fixed as in the first sample: GL_TRIANGLE is not a primitive, GL_TRIANGLES is. */
  glBegin(GL_TRIANGLES);
  glNormal3f(0, 1, 0);
  glVertex3f(0, 0, 0);

  glVertex3f(0, 0, 1);

  glVertex3f(1, 0, 0);
  glEnd();
  return offscreenClose(&o, "lecture_02_shared_normal");
}
