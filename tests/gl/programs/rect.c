/* glRect in its eight forms (d, f, i, s and their vector forms), GL 2.1 §2.10: each the polygon
 * (x1, y1), (x2, y1), (x2, y2), (x1, y2); smooth-shaded and lit with the current normal; one
 * compiled into a display list; corners given the other way round (a clockwise polygon, culled
 * with GL_CULL_FACE on); glRect between glBegin and glEnd is GL_INVALID_OPERATION and adds no
 * vertex to the primitive being drawn. */
#include "harness.h"

static void draw(void) {
  const GLdouble d1[2] = {1.1, 0.1}, d2[2] = {1.9, 0.9};
  const GLfloat f1[2] = {3.1f, 0.1f}, f2[2] = {3.9f, 0.9f};
  const GLint i1[2] = {5, 1}, i2[2] = {6, 2};
  const GLshort s1[2] = {7, 1}, s2[2] = {8, 2};
  const GLfloat dir[4] = {0.3f, 0.4f, 1.0f, 0.0f};
  GLuint list;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 8.0, 0.0, 4.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_FLAT);
  glColor3f(0.9f, 0.3f, 0.2f);
  glRectd(0.1, 0.1, 0.9, 0.9);
  glColor3f(0.2f, 0.8f, 0.3f);
  glRectdv(d1, d2);
  glColor3f(0.2f, 0.3f, 0.9f);
  glRectf(2.1f, 0.1f, 2.9f, 0.9f);
  glColor3f(0.9f, 0.9f, 0.2f);
  glRectfv(f1, f2);
  glColor3f(0.9f, 0.2f, 0.9f);
  glRecti(4, 1, 5, 2);
  glColor3f(0.2f, 0.9f, 0.9f);
  glRectiv(i1, i2);
  glColor3f(0.6f, 0.6f, 0.6f);
  glRects(6, 1, 7, 2);
  glColor3f(1.0f, 0.5f, 0.0f);
  glRectsv(s1, s2);

  /* lit, with the current normal */
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glNormal3f(0.0f, 0.0f, 1.0f);
  list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glRectf(0.1f, 2.1f, 1.9f, 2.9f);
  glEndList();
  glTranslatef(0.0f, 0.5f, 0.0f);
  glCallList(list);
  glDisable(GL_LIGHTING);

  /* the other way round: clockwise, culled */
  glEnable(GL_CULL_FACE);
  glColor3f(1.0f, 1.0f, 1.0f);
  glRectf(2.9f, 2.1f, 2.1f, 2.9f); /* culled */
  glRectf(3.1f, 2.1f, 3.9f, 2.9f); /* drawn */
  glDisable(GL_CULL_FACE);

  expectError("before the errors", GL_NO_ERROR);
  glColor3f(0.5f, 0.5f, 1.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(4.1f, 2.1f);
  glRectf(6.0f, 3.0f, 7.0f, 3.9f); /* refused: adds no vertex */
  glVertex2f(5.9f, 2.1f);
  glVertex2f(5.0f, 2.9f);
  glEnd();
  logError("glRect inside glBegin");
  glDeleteLists(list, 1);
  expectPixel("culled rect", 20, 24, 0, 0, 0, 0, 0);
  expectPixel("drawn rect", 28, 24, 255, 255, 255, 255, 0);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 32, draw);
}
