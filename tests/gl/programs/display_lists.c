/* Display lists: glGenLists (a contiguous range), glNewList with GL_COMPILE and
 * GL_COMPILE_AND_EXECUTE, lists holding glBegin/glEnd geometry, glMaterial, glLight, matrix
 * and enable calls, a list calling another (glCallList nests), glIsList, glDeleteLists (an
 * empty list and a deleted one call as no-ops), GL_LIST_INDEX / GL_LIST_MODE read back. */
#include "harness.h"

static void draw(void) {
  const GLfloat red[4] = {0.9f, 0.2f, 0.1f, 1.0f}, green[4] = {0.1f, 0.8f, 0.2f, 1.0f};
  const GLfloat dir[4] = {0.5f, 0.5f, 1.0f, 0.0f}, pos[4] = {0.0f, 0.0f, 1.0f, 0.0f};
  GLint v[2] = {0, 0};
  GLboolean is[3];
  const GLuint base = glGenLists(4);
  const GLuint square = base, lightUp = base + 1, redSquare = base + 2, unused = base + 3;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 4.0, 0.0, 2.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  expectInt("glGenLists non-zero", base != 0, 1);

  glNewList(square, GL_COMPILE);
  glGetIntegerv(GL_LIST_INDEX, v); /* glGet is executed immediately, not compiled */
  glGetIntegerv(GL_LIST_MODE, v + 1);
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(0.1f, 0.1f);
  glVertex2f(0.9f, 0.1f);
  glVertex2f(0.9f, 0.9f);
  glVertex2f(0.1f, 0.9f);
  glEnd();
  glTranslatef(1.0f, 0.0f, 0.0f); /* compiled: each call moves one step right */
  glEndList();
  v[0] = (GLint)((GLuint)v[0] - base); /* log the index relative to base */
  logInts("LIST_INDEX-base, LIST_MODE inside", 2, v);
  expectInt("LIST_MODE inside", v[1], GL_COMPILE);
  glGetIntegerv(GL_LIST_INDEX, v);
  logInts("LIST_INDEX after", 1, v);

  glNewList(lightUp, GL_COMPILE_AND_EXECUTE); /* executes now too: LIGHTING on */
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEndList();
  is[0] = glIsEnabled(GL_LIGHTING);
  logBools("LIGHTING after COMPILE_AND_EXECUTE", 1, is);

  glNewList(redSquare, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
  glCallList(square); /* nested */
  glEndList();

  glCallList(redSquare);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
  glCallList(square);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glCallList(lightUp); /* re-sets the compiled position (0.5, 0.5, 1, 0) */
  glCallList(redSquare);
  glCallList(unused); /* never defined: nothing */
  is[0] = glIsList(square);
  is[1] = glIsList(unused);
  glDeleteLists(square, 1);
  is[2] = glIsList(square);
  logBools("IsList square, unused, square after delete", 3, is);
  glCallList(square);    /* deleted: nothing (the translate does not happen either) */
  glCallList(redSquare); /* its nested call is gone, its material call is not */
  glLoadIdentity();
  glTranslatef(0.0f, 1.0f, 0.0f);
  glDisable(GL_LIGHTING);
  glColor3f(1.0f, 1.0f, 1.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(0.1f, 0.1f);
  glVertex2f(0.9f, 0.1f);
  glVertex2f(0.5f, 0.9f);
  glEnd();
  glDeleteLists(base, 4);
  glDisable(GL_LIGHTING);
  expectPixel("no fourth square", 112, 16, 0, 0, 0, 0, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 64, draw);
}
