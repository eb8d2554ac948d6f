/* Lecture slide "Iluminação - OpenGL, Código OpenGL" (first sample): a triangle in the y = 0
 * plane with a normal given before every vertex, lit by the default LIGHT0 (directional, from
 * the viewer). Seen from above, so the normal (0, 1, 0) faces the camera. */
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

  /* The slide writes glBegin(GL_TRIANGLE): there is no such primitive (it does not compile);
   * GL_TRIANGLES is meant. */
  glBegin(GL_TRIANGLES);
  glNormal3f(0, 1, 0);
  glVertex3f(0, 0, 0);
  glNormal3f(0, 1, 0);
  glVertex3f(0, 0, 1);
  glNormal3f(0, 1, 0);
  glVertex3f(1, 0, 0);
  glEnd();
  return offscreenClose(&o, "lecture_01_triangle_normals");
}
