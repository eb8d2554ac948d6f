/* glClearColor, glClearDepth and glClear with each buffer bit: a clear of the colour buffer
 * alone leaves depth as it was (a depth-tested quad shows it), clear colours are clamped to
 * [0, 1] (GL 2.1 §4.2.3) and read back with glGetFloatv(GL_COLOR_CLEAR_VALUE). */
#include "harness.h"

static void quad(float x0, float x1, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, -1.0f, z);
  glVertex3f(x1, -1.0f, z);
  glVertex3f(x1, 1.0f, z);
  glVertex3f(x0, 1.0f, z);
  glEnd();
}

static void draw(void) {
  GLfloat c[4] = {0, 0, 0, 0};
  glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
  logFloats("COLOR_CLEAR_VALUE default", 4, c);
  glClearColor(1.5f, 0.25f, -0.5f, 0.75f);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
  logFloats("COLOR_CLEAR_VALUE after (1.5, 0.25, -0.5, 0.75)", 4, c);
  glClearDepth(0.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  expectPixel("clamped clear", 3, 3, 255, 64, 0, 191, 0);
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT); /* depth stays 0: every depth-tested fragment fails */
  glEnable(GL_DEPTH_TEST);
  glColor3f(1.0f, 1.0f, 1.0f);
  quad(-1.0f, 0.0f, 0.0f);
  glClear(GL_DEPTH_BUFFER_BIT); /* now 1: the quad passes */
  quad(0.0f, 1.0f, 0.0f);
  glDisable(GL_DEPTH_TEST);
  glClear(0); /* clears nothing */
  expectPixel("depth 0 kept: left quad rejected", 8, 16, 51, 102, 153, 255, 0);
  expectPixel("depth cleared: right quad drawn", 24, 16, 255, 255, 255, 255, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 32, 32, draw);
}
