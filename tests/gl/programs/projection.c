/* The projection stack: glFrustum and glOrtho (both multiply the current matrix), glPush/
 * PopMatrix on GL_PROJECTION, GL_PROJECTION_MATRIX and GL_PROJECTION_STACK_DEPTH read back; a
 * lit box of quads in perspective on the left, orthographic on the right (two viewports). */
#include "harness.h"

static void box(void) {
  glBegin(GL_QUADS);
  glNormal3f(0.0f, 0.0f, 1.0f);
  glVertex3f(-0.5f, -0.5f, 0.5f);
  glVertex3f(0.5f, -0.5f, 0.5f);
  glVertex3f(0.5f, 0.5f, 0.5f);
  glVertex3f(-0.5f, 0.5f, 0.5f);
  glNormal3f(1.0f, 0.0f, 0.0f);
  glVertex3f(0.5f, -0.5f, 0.5f);
  glVertex3f(0.5f, -0.5f, -0.5f);
  glVertex3f(0.5f, 0.5f, -0.5f);
  glVertex3f(0.5f, 0.5f, 0.5f);
  glNormal3f(0.0f, 1.0f, 0.0f);
  glVertex3f(-0.5f, 0.5f, 0.5f);
  glVertex3f(0.5f, 0.5f, 0.5f);
  glVertex3f(0.5f, 0.5f, -0.5f);
  glVertex3f(-0.5f, 0.5f, -0.5f);
  glEnd();
}

static void draw(void) {
  GLfloat m[16];
  GLint depth = 0;
  const GLfloat pos[4] = {1.0f, 2.0f, 3.0f, 0.0f};
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glPushMatrix();
  glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 10.0);
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  logFloats("frustum", 16, m);
  glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &depth);
  logInts("projection depth pushed", 1, &depth);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-40.0f, 0.0f, 1.0f, 0.0f);
  glViewport(0, 0, 64, 64);
  box();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glOrtho(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  logFloats("ortho", 16, m);
  glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &depth);
  logInts("projection depth popped", 1, &depth);
  glMatrixMode(GL_MODELVIEW);
  glViewport(64, 0, 64, 64);
  box();
  glViewport(0, 0, 128, 64);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 128, 64, draw);
}
