/* glDepthFunc with all eight functions and glClearDepth: in each column a far quad (eye
 * z = -0.5, window depth 0.75) is drawn, then a near one (z = +0.5, depth 0.25) crossing it; what
 * shows where they overlap, and over the cleared depth 0.5, depends on the function. glIsEnabled
 * and glGetIntegerv(GL_DEPTH_FUNC) report the state. */
#include "harness.h"

static const GLenum kFuncs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                 GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

static void quad(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}

static void draw(void) {
  GLint func = 0;
  GLfloat clear = 0.0f;
  GLboolean on = GL_TRUE;
  int i;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &clear);
  logFloats("DEPTH_CLEAR_VALUE default", 1, &clear);
  glClearDepth(0.5);
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &clear);
  logFloats("DEPTH_CLEAR_VALUE", 1, &clear);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glGetIntegerv(GL_DEPTH_FUNC, &func);
  logInts("DEPTH_FUNC default", 1, &func);
  on = glIsEnabled(GL_DEPTH_TEST);
  logBools("DEPTH_TEST default", 1, &on);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 32.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  for (i = 0; i < 8; ++i) {
    const float x = 8.0f * (float)i;
    glDepthFunc(kFuncs[i]);
    glColor3f(0.0f, 0.0f, 1.0f);
    quad(x + 1.0f, 2.0f, x + 7.0f, 20.0f, -0.5f); /* far: depth 0.75 (glOrtho negates z) */
    glColor3f(1.0f, 0.5f, 0.0f);
    quad(x + 1.0f, 12.0f, x + 7.0f, 30.0f, 0.5f); /* near: depth 0.25 */
  }
  glGetIntegerv(GL_DEPTH_FUNC, &func);
  logInts("DEPTH_FUNC last", 1, &func);
  glDepthFunc(GL_LESS);
  glDisable(GL_DEPTH_TEST);
  /* GL_LESS (column 1): the far quad fails against 0.5, the near one passes everywhere */
  expectPixel("LESS far only", 12, 6, 0, 0, 0, 0, 0);
  expectPixel("LESS overlap", 12, 16, 255, 128, 0, 255, 1);
  /* GL_GREATER (column 4): the far quad passes, the near one fails where the far one is and
   * against the clear value 0.5 */
  expectPixel("GREATER overlap", 36, 16, 0, 0, 255, 255, 0);
  expectPixel("GREATER near only", 36, 26, 0, 0, 0, 0, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 32, draw);
}
