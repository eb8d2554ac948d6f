/* glCallLists and glListBase (GL 2.1 §5.4): eight lists each drawing one coloured cell and
 * moving right, called by names of every type (GL_BYTE with a negative offset, the unsigned
 * and signed shorts and ints, GL_FLOAT, GL_2_BYTES / GL_3_BYTES / GL_4_BYTES big-endian);
 * the base read when the call runs, also from a compiled glCallLists (compiled with one base,
 * run with another); GL_LIST_BASE read back; errors: n < 0 (GL_INVALID_VALUE), a bad type
 * (GL_INVALID_ENUM), glListBase between glBegin and glEnd (GL_INVALID_OPERATION). */
#include "harness.h"

static GLuint first;

static void cellList(GLuint list, float r, float g, float b) {
  glNewList(list, GL_COMPILE);
  glColor3f(r, g, b);
  glBegin(GL_QUADS);
  glVertex2f(0.1f, 0.1f);
  glVertex2f(0.9f, 0.1f);
  glVertex2f(0.9f, 0.9f);
  glVertex2f(0.1f, 0.9f);
  glEnd();
  glTranslatef(1.0f, 0.0f, 0.0f);
  glEndList();
}

static void row(float y) {
  glLoadIdentity();
  glTranslatef(0.0f, y, 0.0f);
}

static void draw(void) {
  const GLubyte ubytes[3] = {0, 1, 2};
  const GLbyte bytes[2] = {-1, 0};
  const GLushort ushorts[2] = {3, 4};
  const GLshort shorts[1] = {5};
  const GLuint uints[1] = {6};
  const GLint ints[1] = {7};
  const GLfloat floats[2] = {1.0f, 2.75f}; /* 2.75 names list 2 */
  GLubyte two[4], three[3], four[4];
  GLint v = -1;
  GLuint compiled;
  int i;
  first = glGenLists(9);
  compiled = first + 8;
  for (i = 0; i < 8; ++i) {
    cellList(first + (GLuint)i, (float)(i & 1), (float)((i >> 1) & 1) * 0.8f + 0.1f,
             (float)((i >> 2) & 1) * 0.7f + 0.2f);
  }
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 8.0, 0.0, 5.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);

  glListBase(first);
  glGetIntegerv(GL_LIST_BASE, &v);
  expectInt("LIST_BASE", (GLint)((GLuint)v - first), 0);
  row(0.0f);
  glCallLists(3, GL_UNSIGNED_BYTE, ubytes);
  glCallLists(2, GL_UNSIGNED_SHORT, ushorts);
  glCallLists(1, GL_SHORT, shorts);
  glCallLists(1, GL_UNSIGNED_INT, uints);
  glCallLists(1, GL_INT, ints);

  row(1.0f); /* GL_BYTE -1 from base first + 1: list first */
  glListBase(first + 1);
  glCallLists(2, GL_BYTE, bytes);
  glListBase(first);
  glCallLists(2, GL_FLOAT, floats);

  /* 2-, 3- and 4-byte names: 0x0003 = 3, 0x000004 = 4, 0x00000005 = 5 */
  two[0] = 0;
  two[1] = 3;
  two[2] = 0;
  two[3] = 6;
  three[0] = 0;
  three[1] = 0;
  three[2] = 4;
  four[0] = 0;
  four[1] = 0;
  four[2] = 0;
  four[3] = 5;
  row(2.0f);
  glCallLists(2, GL_2_BYTES, two);
  glCallLists(1, GL_3_BYTES, three);
  glCallLists(1, GL_4_BYTES, four);

  /* compiled with base first, run with base first + 4: the base is read when it runs */
  glNewList(compiled, GL_COMPILE);
  glCallLists(3, GL_UNSIGNED_BYTE, ubytes);
  glEndList();
  row(3.0f);
  glListBase(first + 4);
  glCallList(compiled);
  glListBase(first);

  expectError("before the errors", GL_NO_ERROR);
  glCallLists(-1, GL_UNSIGNED_BYTE, ubytes);
  logError("n < 0");
  glCallLists(1, GL_DOUBLE, ubytes);
  logError("GL_DOUBLE");
  glCallLists(0, GL_UNSIGNED_BYTE, ubytes);
  logError("n = 0");
  row(4.0f);
  glBegin(GL_POINTS);
  glListBase(first + 1);
  glEnd();
  logError("glListBase inside glBegin");
  glGetIntegerv(GL_LIST_BASE, &v);
  expectInt("LIST_BASE unchanged", (GLint)((GLuint)v - first), 0);
  glDeleteLists(first, 9);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 40, draw);
}
