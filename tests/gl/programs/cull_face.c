/* GL_CULL_FACE with glCullFace(GL_BACK, GL_FRONT, GL_FRONT_AND_BACK) and glFrontFace(GL_CW,
 * GL_CCW): each row draws a CCW and a CW triangle pair; the state is read back with glGet. */
#include "harness.h"

static void pair(float y0) {
  glBegin(GL_TRIANGLES);
  glColor3f(0.0f, 1.0f, 0.0f); /* counter-clockwise */
  glVertex2f(2.0f, y0);
  glVertex2f(28.0f, y0);
  glVertex2f(15.0f, y0 + 12.0f);
  glColor3f(1.0f, 0.0f, 1.0f); /* clockwise */
  glVertex2f(34.0f, y0);
  glVertex2f(47.0f, y0 + 12.0f);
  glVertex2f(60.0f, y0);
  glEnd();
}

static void draw(void) {
  GLint v[2] = {0, 0};
  GLboolean on = GL_TRUE;
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glGetIntegerv(GL_CULL_FACE_MODE, v);
  glGetIntegerv(GL_FRONT_FACE, v + 1);
  logInts("CULL_FACE_MODE FRONT_FACE default", 2, v);
  on = glIsEnabled(GL_CULL_FACE);
  logBools("CULL_FACE default", 1, &on);
  pair(50.0f); /* no culling */
  glEnable(GL_CULL_FACE);
  pair(36.0f); /* default: cull back (CW) */
  glCullFace(GL_FRONT);
  pair(22.0f); /* cull CCW */
  glFrontFace(GL_CW);
  pair(8.0f); /* front is now CW: cull CW */
  glCullFace(GL_FRONT_AND_BACK);
  pair(-4.0f); /* nothing (partly off-screen) */
  glGetIntegerv(GL_CULL_FACE_MODE, v);
  glGetIntegerv(GL_FRONT_FACE, v + 1);
  logInts("CULL_FACE_MODE FRONT_FACE last", 2, v);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  glDisable(GL_CULL_FACE);
  expectPixel("no cull CW", 47, 53, 255, 0, 255, 255, 0);
  expectPixel("cull back: CW gone", 47, 39, 0, 0, 0, 0, 0);
  expectPixel("cull back: CCW kept", 15, 39, 0, 255, 0, 255, 0);
  expectPixel("cull front: CCW gone", 15, 25, 0, 0, 0, 0, 0);
  expectPixel("front CW, cull front: CW gone", 47, 11, 0, 0, 0, 0, 0);
  expectPixel("front CW, cull front: CCW kept", 15, 11, 0, 255, 0, 255, 0);
  expectPixel("FRONT_AND_BACK", 15, 2, 0, 0, 0, 0, 0);
  expectError("error", GL_NO_ERROR);
}

int main(int argc, char** argv) {
  return harnessRun(argc, argv, 64, 64, draw);
}
