/* The modelview stack: glPushMatrix / glPopMatrix, glTranslate{f,d}, glRotate{f,d},
 * glScale{f,d}, glLoadMatrix{f,d}, glMultMatrix{f,d}, glLoadIdentity; the matrices read back
 * with glGetFloatv / glGetDoublev (GL_MODELVIEW_MATRIX, column-major) and
 * GL_MODELVIEW_STACK_DEPTH; a little lit scene drawn with them. */
#include "harness.h"

static void square(void) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0.5f, -0.5f);
  glVertex2f(0.5f, 0.5f);
  glVertex2f(-0.5f, 0.5f);
  glEnd();
}

static void logTop(const char* label) {
  GLfloat m[16];
  GLint depth = 0;
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  logFloats(label, 16, m);
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  logInts("  depth", 1, &depth);
}

static void draw(void) {
  const GLfloat shear[16] = {1, 0, 0, 0, 0.5f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const GLdouble shearD[16] = {1, 0.25, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const GLfloat moved[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1.5f, -1.5f, 0, 1};
  const GLdouble movedD[16] = {0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, -1.5, -1.5, 0, 1};
  GLdouble md[16];
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-2.5, 2.5, -2.5, 2.5, -2.0, 2.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  logTop("identity");
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glPushMatrix();
  glTranslatef(-1.5f, 1.5f, 0.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  logTop("translate rotate");
  square();
  glPushMatrix();
  glScalef(0.5f, 0.5f, 1.0f);
  glTranslated(0.0, 0.0, 0.5);
  logTop("pushed scale translate");
  glPopMatrix();
  glPopMatrix();
  logTop("popped twice");
  glPushMatrix();
  glTranslated(0.0, 1.5, 0.0);
  glRotated(45.0, 1.0, 1.0, 0.0); /* axis normalized by GL */
  glScaled(1.2, 1.2, 1.2);
  logTop("translate rotate(axis 1,1,0) scale");
  square();
  glPopMatrix();
  glPushMatrix();
  glTranslatef(1.5f, 1.5f, 0.0f);
  glMultMatrixf(shear);
  glMultMatrixd(shearD);
  logTop("mult shear");
  square();
  glPopMatrix();
  glLoadMatrixf(moved);
  logTop("load moved");
  square();
  glLoadMatrixd(movedD);
  glRotatef(-60.0f, 0.0f, 1.0f, 0.0f);
  glGetDoublev(GL_MODELVIEW_MATRIX, md);
  logDoubles("load movedD rotate y (doubles)", 16, md);
  square();
  glLoadIdentity();
  glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
  glTranslatef(-1.5f, 0.0f, 0.0f); /* rotation applied after: lands at (0, -1.5) */
  square();
  glLoadIdentity();
  glDisable(GL_LIGHTING);
  /* the last square: centre (0, -1.5) -> pixel (32, 12): lit 0.84 */
  expectPixel("rotate then translate", 32, 13, 214, 214, 214, 255, 1);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
